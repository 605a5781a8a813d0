#include "benchmark/run_list.hpp"

#include "scene/input_error.hpp"

#include <charconv>

namespace segman::benchmark {

std::string RunSpec::stem() const {
  return task + "-" + planner + "-r" + std::to_string(repeat) + "-s" + std::to_string(seed);
}

std::uint64_t seed_for_repeat(std::uint64_t base_seed, int repeat) {
  return base_seed + static_cast<std::uint64_t>(repeat);
}

Shard Shard::parse(const std::string& text) {
  const auto bad = [&text] {
    return InputError("--shard", "", quote(text) + " is not K/N with 1 <= K <= N");
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw bad();
  Shard shard;
  const auto number = [](const char* first, const char* last, int& out) {
    const auto [end, ec] = std::from_chars(first, last, out);
    return ec == std::errc() && end == last && first != last;
  };
  const char* s = text.data();
  if (!number(s, s + slash, shard.index) || !number(s + slash + 1, s + text.size(), shard.count))
    throw bad();
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) throw bad();
  return shard;
}

std::vector<RunSpec> make_run_list(const std::vector<std::string>& tasks,
                                   const std::vector<std::string>& planners, int repeats,
                                   std::uint64_t base_seed, const Shard& shard) {
  std::vector<RunSpec> runs;
  std::size_t position = 0;
  for (int repeat = 0; repeat < repeats; ++repeat)
    for (const auto& task : tasks)
      for (const auto& planner : planners)
        if (shard.contains(position++))
          runs.push_back({task, planner, repeat, seed_for_repeat(base_seed, repeat)});
  return runs;
}

}  // namespace segman::benchmark
