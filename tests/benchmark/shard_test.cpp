// --shard K/N and `table DIR...`: 3 shards run separately and merged give the unsharded rows.
#include "bench_process.hpp"

#include "benchmark/run_record.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace segman::benchmark;
using namespace segman::benchmark::testing;

namespace {

/// The deterministic part of each row (no times, no memory), sorted by run.
std::vector<std::string> deterministic_rows(const fs::path& runs_csv) {
  std::vector<std::string> rows;
  for (const auto& r : read_runs_csv(runs_csv).records)
    rows.push_back(r.run.stem() + " " + r.paper_name + " " + r.category + " " +
                   std::string(to_string(r.status)) + " " + (r.pnp ? std::to_string(*r.pnp) : "-") +
                   " " + fs::path(r.plan_file).filename().string() + " " + r.reason);
  std::sort(rows.begin(), rows.end());
  return rows;
}

}  // namespace

TEST_CASE("shards: 3 shards merged by `table` equal the unsharded run", "[benchmark]") {
  TempDir tmp;
  const std::vector<std::string> protocol{"--tasks",  "corner,wall", "--planner", "diag-fail,diag-invalid",
                                          "--repeats", "3",          "--seed",    "5"};
  const auto run = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = protocol;
    args.insert(args.end(), extra.begin(), extra.end());
    const BenchResult result = run_bench(args, tmp.path());
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
  };
  run({"--out", (tmp / "whole").string()});
  std::vector<std::string> table_args{"table"};
  for (int k = 1; k <= 3; ++k) {
    const fs::path shard = tmp / ("shard-" + std::to_string(k));
    run({"--shard", std::to_string(k) + "/3", "--out", shard.string()});
    CHECK(read_runs_csv(shard / "runs.csv").records.size() == 4);  // 12 runs / 3
    table_args.push_back(shard.string());
  }
  table_args.insert(table_args.end(), {"--out", (tmp / "merged").string()});
  const BenchResult merged = run_bench(table_args, tmp.path());
  INFO(merged.err);
  REQUIRE(merged.exit_code == 0);

  const auto whole_rows = deterministic_rows(tmp / "whole" / "runs.csv");
  REQUIRE(whole_rows.size() == 12);
  CHECK(deterministic_rows(tmp / "merged" / "runs.csv") == whole_rows);
  CHECK(read_text(tmp / "merged" / "table.csv") == read_text(tmp / "whole" / "table.csv"));
  // Seeds of the whole list (base 5): repeats 0..2 have seeds 5..7 in every shard.
  CHECK_THAT(whole_rows.front(), Catch::StartsWith("corner-diag-fail-r0-s5 "));
  // Merged plan paths point at the shards' plan files.
  for (const auto& r : read_runs_csv(tmp / "merged" / "runs.csv").records)
    if (!r.plan_file.empty()) CHECK(fs::is_regular_file(tmp / "merged" / r.plan_file));

  // The merged folder is itself a folder `table` can rebuild, in the same order.
  const std::string merged_table = read_text(tmp / "merged" / "table.csv");
  REQUIRE(run_bench({"table", (tmp / "merged").string()}, tmp.path()).exit_code == 0);
  CHECK(read_text(tmp / "merged" / "table.csv") == merged_table);

  // Merging into a folder that holds a runs.csv is refused.
  const BenchResult again = run_bench({"table", (tmp / "shard-1").string(), (tmp / "shard-2").string(),
                                       "--out", (tmp / "merged").string()},
                                      tmp.path());
  CHECK(again.exit_code == 2);
  const BenchResult no_out = run_bench({"table", (tmp / "shard-1").string(), (tmp / "shard-2").string()},
                                       tmp.path());
  CHECK(no_out.exit_code == 2);
  CHECK_THAT(no_out.err, Catch::Contains("needs --out"));
}
