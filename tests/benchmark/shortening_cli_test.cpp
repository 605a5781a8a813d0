// The plan shortening through the command line: on by default, --no-shortening off, recorded in
// the run folder's manifest and followed by every run of the protocol.
#include "bench_process.hpp"

#include "benchmark/run_record.hpp"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

using namespace segman::benchmark;
using namespace segman::benchmark::testing;

TEST_CASE("shortening CLI: the protocol records --no-shortening and its runs follow it",
          "[benchmark]") {
  TempDir tmp;
  const auto protocol = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args{"--tasks", "corner", "--repeats", "1", "--jobs", "1",
                                  "--no-plots", "--out", (tmp / name).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const BenchResult result = run_bench(args, tmp.path());
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
    const auto manifest = nlohmann::json::parse(read_text(tmp / name / "manifest.json"));
    const auto records = read_runs_csv(tmp / name / "runs.csv").records;
    REQUIRE(records.size() == 1);
    REQUIRE(records[0].status == RunStatus::Solved);
    return std::pair{manifest.at("plan_shortening").get<bool>(), records[0]};
  };
  const auto [on, shortened] = protocol("on", {});
  const auto [off, kept] = protocol("off", {"--no-shortening"});
  CHECK(on);
  CHECK_FALSE(off);
  // Corner at seed 1: the same plan but for its paths, and the shortened one no longer. The
  // bound is the same: it depends on the segments' endpoints only.
  CHECK(shortened.pnp == kept.pnp);
  CHECK(*shortened.agent_path_m <= *kept.agent_path_m);
  CHECK(*shortened.agent_path_bound_m == Approx(*kept.agent_path_bound_m));
  CHECK(*shortened.agent_path_ratio >= 1.0);
  CHECK(*kept.agent_path_ratio >= *shortened.agent_path_ratio);
  CHECK(*kept.shortening_s == 0.0);

  // A resumed protocol is the manifest's: --no-shortening cannot redefine it.
  const BenchResult resumed =
      run_bench({"--resume", (tmp / "on").string(), "--no-shortening"}, tmp.path());
  CHECK(resumed.exit_code == 2);
}
