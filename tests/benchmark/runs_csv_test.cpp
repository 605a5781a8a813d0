// runs.csv: round trip, quoting, and what a killed writer leaves (benchmark/run_record.hpp).
#include "bench_process.hpp"

#include "benchmark/csv.hpp"
#include "benchmark/run_record.hpp"
#include "scene/input_error.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace segman::benchmark;
using segman::benchmark::testing::read_text;
using segman::benchmark::testing::TempDir;

namespace {

RunRecord sample(int repeat, RunStatus status, std::string reason) {
  RunRecord r;
  r.run = {"corner", "segman", repeat, static_cast<std::uint64_t>(1 + repeat)};
  r.paper_name = "Corner";
  r.category = "no-obstacle";
  r.status = status;
  r.time_s = 0.25 * (repeat + 1);
  r.wall_s = 0.5 * (repeat + 1);
  if (status == RunStatus::Solved) r.pnp = 3;
  r.peak_rss_mib = 12.5;
  if (status == RunStatus::Solved)
    r.profile = segman::TimeBreakdown{0.125, 0.0625, 0.03125, 0.004, 9, 7};
  r.reason = std::move(reason);
  return r;
}

}  // namespace

TEST_CASE("runs.csv: rows written one by one read back equal", "[benchmark]") {
  TempDir dir;
  {
    RunsCsvWriter writer(dir / "runs.csv");
    writer.write(sample(0, RunStatus::Solved, ""));
    // Already on disk before the writer is closed: a killed runner keeps it.
    CHECK(read_text(dir / "runs.csv").find("corner,Corner") != std::string::npos);
    writer.write(sample(1, RunStatus::Failed, "said \"no\", then\nstopped"));
  }
  const auto contents = read_runs_csv(dir / "runs.csv");
  CHECK_FALSE(contents.dropped_truncated_row);
  REQUIRE(contents.records.size() == 2);
  const RunRecord& failed = contents.records[1];
  CHECK(failed.run == RunSpec{"corner", "segman", 1, 2});
  CHECK(failed.status == RunStatus::Failed);
  CHECK(failed.reason == "said \"no\", then stopped");  // one line
  CHECK(failed.time_s == Approx(0.5));
  CHECK(failed.wall_s == Approx(1.0));
  CHECK_FALSE(failed.pnp);
  CHECK(contents.records[0].pnp == 3);
  CHECK(contents.records[0].peak_rss_mib == Approx(12.5));
  // The time breakdown: kept where there is one, empty where there is none.
  REQUIRE(contents.records[0].profile);
  const segman::TimeBreakdown& solved = *contents.records[0].profile;
  CHECK(solved.optimizer_s == Approx(0.125));
  CHECK(solved.rrt_s == Approx(0.0625));
  CHECK(solved.validation_s == Approx(0.03125));
  CHECK(solved.validator_s == Approx(0.004));
  CHECK(solved.solver_runs == 9);
  CHECK(solved.feasible_solver_runs == 7);
  CHECK_FALSE(failed.profile);
}

TEST_CASE("runs.csv: a last row cut short is dropped, a malformed one is an error", "[benchmark]") {
  TempDir dir;
  write_runs_csv(dir / "runs.csv", {sample(0, RunStatus::Solved, "")});
  const std::string complete = read_text(dir / "runs.csv");
  { std::ofstream(dir / "runs.csv", std::ios::app) << "corner,Corner,no-obstacle,seg"; }
  const auto contents = read_runs_csv(dir / "runs.csv");
  CHECK(contents.dropped_truncated_row);
  CHECK(contents.records.size() == 1);

  { std::ofstream(dir / "bad.csv") << complete << "corner,Corner,no-obstacle,segman,x,2,solved,1,1,3,1,,,,,,,,,,,,,,,,,,,,,\n"; }
  CHECK_THROWS_WITH(read_runs_csv(dir / "bad.csv"), Catch::Contains("line 3 repeat"));
  { std::ofstream(dir / "status.csv") << complete << "corner,Corner,no-obstacle,segman,1,2,great,1,1,3,1,,,,,,,,,,,,,,,,,,,,,\n"; }
  CHECK_THROWS_AS(read_runs_csv(dir / "status.csv"), segman::InputError);
  CHECK(read_runs_csv(dir / "missing.csv").records.empty());
}

TEST_CASE("csv: an unterminated last row is dropped, or kept when asked and complete",
          "[benchmark]") {
  using segman::benchmark::parse_csv;
  using segman::benchmark::UnterminatedRow;
  // The benchmark's own files end every row with '\n': without one, the row was being written.
  const auto dropped = parse_csv("a,b\n1,2\n3,4", "t.csv");
  CHECK(dropped.rows.size() == 1);
  CHECK(dropped.truncated_last_row);
  // A hand-written file (the paper's table) may end without one: a complete row is kept ...
  const auto kept = parse_csv("a,b\n1,2\n3,4", "t.csv", UnterminatedRow::KeepIfComplete);
  REQUIRE(kept.rows.size() == 2);
  CHECK(kept.rows[1] == std::vector<std::string>{"3", "4"});
  CHECK_FALSE(kept.truncated_last_row);
  // ... an incomplete one is not.
  const auto short_row = parse_csv("a,b\n1,2\n3", "t.csv", UnterminatedRow::KeepIfComplete);
  CHECK(short_row.rows.size() == 1);
  CHECK(short_row.truncated_last_row);
}

TEST_CASE("runs.csv: one written before the path and time columns reads, without them",
          "[benchmark]") {
  // 20 runs (Wall Easy, Corner) of a protocol run folder written before those columns existed.
  const auto fixture = std::filesystem::path(SEGMAN_TEST_DATA_DIR) / "runs-before-time-columns";
  const auto contents = read_runs_csv(fixture / "runs.csv");
  REQUIRE(contents.records.size() == 20);
  for (const RunRecord& r : contents.records) {
    CHECK(r.status == RunStatus::Solved);
    CHECK_FALSE(r.agent_path_m);
    CHECK_FALSE(r.agent_path_ratio);
    CHECK_FALSE(r.shortening_s);
    CHECK_FALSE(r.profile);
  }
  // Written again, it gets the columns, empty.
  TempDir dir;
  write_runs_csv(dir / "runs.csv", contents.records);
  const auto again = read_runs_csv(dir / "runs.csv");
  REQUIRE(again.records.size() == 20);
  CHECK(runs_csv_line(again.records[7]) == runs_csv_line(contents.records[7]));
  CHECK(runs_csv_line(again.records[7]).find(",,,,,,\n") != std::string::npos);
}
