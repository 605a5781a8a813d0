// Hostile input through the command line, as a user meets it: every file of
// tests/data/hostile/cases.json makes segman_bench exit with the stated code and, when it is 2,
// print exactly one line on stderr containing the stated text. Nothing may crash, hang or spread
// an error over several lines.
#include "benchmark/bench_process.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

using namespace segman::benchmark::testing;

namespace {

const fs::path kData = SEGMAN_TEST_DATA_DIR;

/// "{data}" in an argument stands for tests/data, "{tmp}" for the case's own temporary folder.
std::string expand(std::string arg, const fs::path& tmp) {
  for (const auto& [token, value] :
       {std::pair<std::string, std::string>{"{data}", kData.string()}, {"{tmp}", tmp.string()}})
    if (const auto at = arg.find(token); at != std::string::npos) arg.replace(at, token.size(), value);
  return arg;
}

}  // namespace

TEST_CASE("hostile input files: the stated exit code and one line naming the problem",
          "[app][hostile]") {
  const auto cases = nlohmann::json::parse(read_text(kData / "hostile" / "cases.json"))["cases"];
  REQUIRE(cases.size() > 0);
  for (const auto& c : cases) {
    TempDir tmp;
    std::vector<std::string> args;
    for (const auto& a : c["args"]) args.push_back(expand(a.get<std::string>(), tmp.path()));
    const BenchResult result = run_bench(args, tmp.path());
    INFO("case " << c["name"].get<std::string>() << "\nstdout: " << result.out
                 << "\nstderr: " << result.err);
    CHECK(result.exit_code == c["exit"].get<int>());
    CHECK_THAT(result.err, Catch::Contains(c["stderr"].get<std::string>()));
    CHECK_THAT(result.out, Catch::Contains(c.value("stdout", "")));
    CHECK(line_count(tmp / "stdout.txt") <= 1);
    if (result.exit_code == 2) {
      CHECK(line_count(tmp / "stderr.txt") == 1);
      CHECK(result.err.rfind("segman_bench: ", 0) == 0);
      CHECK(result.err.back() == '\n');
    }
  }
}
