// Hostile input through the command line, as a user meets it: every file of
// tests/data/hostile/cases.json makes segman_bench exit with the stated code and, when it is 2,
// print exactly one line on stderr containing the stated text. Nothing may crash, hang or spread
// an error over several lines.
#include "benchmark/bench_process.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

using namespace segman::benchmark::testing;

namespace {

const fs::path kData = SEGMAN_TEST_DATA_DIR;

/// "{data}" in an argument stands for tests/data.
std::string expand(std::string arg) {
  const std::string token = "{data}";
  if (const auto at = arg.find(token); at != std::string::npos)
    arg.replace(at, token.size(), kData.string());
  return arg;
}

}  // namespace

TEST_CASE("hostile input files: the stated exit code and one line naming the problem",
          "[app][hostile]") {
  const auto cases = nlohmann::json::parse(read_text(kData / "hostile" / "cases.json"))["cases"];
  REQUIRE(cases.size() > 0);
  for (const auto& c : cases) {
    std::vector<std::string> args;
    for (const auto& a : c["args"]) args.push_back(expand(a.get<std::string>()));
    const std::string expected = expand(c["stderr"].get<std::string>());
    TempDir tmp;
    const BenchResult result = run_bench(args, tmp.path());
    INFO("case " << c["name"].get<std::string>() << "\nstderr: " << result.err);
    CHECK(result.exit_code == c["exit"].get<int>());
    CHECK_THAT(result.err, Catch::Contains(expected));
    if (result.exit_code == 2) {
      CHECK(line_count(tmp / "stderr.txt") == 1);
      CHECK(result.err.rfind("segman_bench: ", 0) == 0);
      CHECK(result.err.back() == '\n');
    }
  }
}
