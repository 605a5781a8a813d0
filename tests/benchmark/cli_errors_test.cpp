// Bad input to the protocol's command line: one line on stderr, exit code 2, nothing written and
// nothing already computed touched.
#include "bench_process.hpp"

#include <catch2/catch.hpp>

using namespace segman::benchmark::testing;

namespace {

void check_rejected(const std::vector<std::string>& args, const std::string& message) {
  TempDir tmp;
  const BenchResult result = run_bench(args, tmp.path());
  INFO(result.err);
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Catch::Contains(message));
  CHECK(line_count(tmp / "stderr.txt") == 1);
  CHECK(result.out.empty());
}

}  // namespace

TEST_CASE("protocol CLI: bad input is exit 2 with one line", "[benchmark]") {
  check_rejected({"--all", "--planner", "no-such-planner", "--out", "/nonexistent/x"},
                 "unknown planner 'no-such-planner'");
  check_rejected({"--tasks", "corner,nowhere", "--planner", "diag-fail"},
                 "--tasks: unknown task 'nowhere'");
  check_rejected({"--scene", "corner", "--seed", "-3"}, "--seed");
  check_rejected({"--filter", "^zzz", "--planner", "diag-fail"}, "matches no task");
  check_rejected({"--filter", "(", "--planner", "diag-fail"}, "not a valid regular expression");
  check_rejected({"--all", "--planner", "diag-fail", "--shard", "4/3"}, "--shard");
  check_rejected({"--all", "--repeats", "0"}, "--repeats");
  check_rejected({"--all", "--scene", "corner"}, "excludes");
  check_rejected({"--resume", "/nonexistent-run-folder"}, "not a folder");
  check_rejected({"--scene", "corner", "--planner", "diag-fail,diag-hang"}, "one planner");
}

TEST_CASE("generate CLI: bad knobs are exit 2 with one line", "[benchmark][generator]") {
  check_rejected({"generate", "--family", "clutter", "--clutter", "0.1-0.9", "--out", "x"}, "--clutter");
  check_rejected({"generate", "--family", "clutter", "--clutter", "dense", "--out", "x"}, "--clutter");
  check_rejected({"generate", "--family", "clutter", "--movables", "0-12", "--out", "x"}, "--movables");
  check_rejected({"generate", "--family", "clutter", "--goals", "3", "--out", "x"}, "--goals");
  check_rejected({"generate", "--family", "grid", "--rotate", "ten", "--out", "x"}, "--rotate");
  check_rejected({"generate", "--family", "grid", "--rotate", "nan", "--out", "x"}, "--rotate");
  check_rejected({"generate", "--family", "grid", "--rotate", "720", "--out", "x"}, "--rotate");
}

TEST_CASE("protocol CLI: the default planner is SeGMan", "[benchmark]") {
  TempDir tmp;
  const BenchResult result = run_bench({"--scene", "corner"}, tmp.path());
  INFO(result.err);
  CHECK(result.exit_code == 0);
  CHECK(result.out.rfind("corner seed=1 planner=segman solved ", 0) == 0);
}

TEST_CASE("protocol CLI: an existing --out folder is never overwritten", "[benchmark]") {
  TempDir tmp;
  const fs::path out = tmp / "earlier";
  fs::create_directory(out);
  { std::ofstream(out / "runs.csv") << "precious\n"; }
  const BenchResult result =
      run_bench({"--tasks", "corner", "--planner", "diag-fail", "--out", out.string()}, tmp.path());
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Catch::Contains("already exists"));
  CHECK(read_text(out / "runs.csv") == "precious\n");
  CHECK(fs::directory_iterator(out) != fs::directory_iterator());
  CHECK(std::distance(fs::directory_iterator(out), fs::directory_iterator()) == 1);
}

TEST_CASE("protocol CLI: an unwritable --out is exit 2", "[benchmark]") {
  TempDir tmp;
  { std::ofstream(tmp / "file") << "x"; }
  const BenchResult result = run_bench(
      {"--tasks", "corner", "--planner", "diag-fail", "--out", (tmp / "file" / "run").string()},
      tmp.path());
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Catch::Contains("--out"));
}
