// Table statistics against hand-computed values (benchmark/table.hpp), from a hand-made runs.csv.
#include "bench_process.hpp"

#include "benchmark/csv.hpp"
#include "benchmark/protocol.hpp"
#include "benchmark/run_record.hpp"
#include "benchmark/table.hpp"
#include "scene/input_error.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

using namespace segman::benchmark;
namespace fs = std::filesystem;
using segman::benchmark::testing::read_text;
using segman::benchmark::testing::TempDir;

namespace {

// corner/segman: solved in 1, 2 and 4 s with 3, 4 and 8 PnP, one failure, one timeout.
//   mean time = 7/3 = 2.3333 s; sample std = sqrt(((1-7/3)^2 + (2-7/3)^2 + (4-7/3)^2) / 2)
//             = sqrt((16/9 + 1/9 + 25/9) / 2) = sqrt(7/3) = 1.5275 s;
//   solved = 3/5 = 60 %; mean PnP = 15/3 = 5.
// wall/segman: one solved run (6 s, 2 PnP) of 4: std 0 by the paper's convention, 25 %.
// pcg-1/segman: nothing solved: no time, no PnP, 0 %.
// The failed/timeout/crashed rows carry times and PnP that must NOT enter the means.
constexpr const char* kRunsCsv =
    "task,paper_name,category,planner,repeat,seed,status,time_s,wall_s,pnp,peak_rss_mib,plan_file,reason\n"
    "corner,Corner,no-obstacle,segman,0,1,solved,1.0,1.1,3,10.0,plans/corner-segman-r0-s1.json,\n"
    "corner,Corner,no-obstacle,segman,1,2,solved,2.0,2.1,4,10.0,plans/corner-segman-r1-s2.json,\n"
    "corner,Corner,no-obstacle,segman,2,3,failed,0.5,0.6,,10.0,,\"no pick plan, gave up\"\n"
    "corner,Corner,no-obstacle,segman,3,4,solved,4.0,4.1,8,10.0,plans/corner-segman-r3-s4.json,\n"
    "corner,Corner,no-obstacle,segman,4,5,timeout,1000.0,1000.0,,10.0,,cut off\n"
    "wall,Wall,no-obstacle,segman,0,1,solved,6.0,6.1,2,12.0,plans/wall-segman-r0-s1.json,\n"
    "wall,Wall,no-obstacle,segman,1,2,invalid,3.0,3.1,40,12.0,plans/wall-segman-r1-s2.json,rejected\n"
    "wall,Wall,no-obstacle,segman,2,3,crashed,0.1,0.1,,12.0,,killed by SIGSEGV\n"
    "wall,Wall,no-obstacle,segman,3,4,failed,0.2,0.3,,12.0,,stuck\n"
    "pcg-1,PCG 1,no-obstacle,segman,0,1,failed,0.3,0.4,,9.0,,stuck\n";

const TableRow& row_of(const std::vector<TableRow>& rows, const std::string& task) {
  for (const auto& r : rows)
    if (r.task == task) return r;
  FAIL("no row for " << task);
  return rows.front();
}

}  // namespace

TEST_CASE("table: mean, sample std, solved %, mean PnP of a hand-made runs.csv", "[benchmark]") {
  TempDir dir;
  { std::ofstream(dir / "runs.csv") << kRunsCsv; }
  const auto contents = read_runs_csv(dir / "runs.csv");
  REQUIRE(contents.records.size() == 10);
  CHECK(contents.records[2].reason == "no pick plan, gave up");

  const auto rows = make_table(contents.records, {"pcg-1", "wall", "corner"});
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].task == "pcg-1");  // the given task order
  CHECK(rows[2].task == "corner");

  const TableRow& corner = row_of(rows, "corner");
  CHECK(corner.runs == 5);
  REQUIRE(corner.mean_s);
  CHECK(*corner.mean_s == Approx(7.0 / 3.0));
  CHECK(*corner.std_s == Approx(std::sqrt(7.0 / 3.0)));
  CHECK(corner.solved_pct == Approx(60.0));
  CHECK(*corner.pnp_count == Approx(5.0));
  CHECK(corner.statuses.at(RunStatus::Solved) == 3);
  CHECK(corner.statuses.at(RunStatus::Timeout) == 1);

  const TableRow& wall = row_of(rows, "wall");
  CHECK(*wall.mean_s == Approx(6.0));
  CHECK(*wall.std_s == 0.0);
  CHECK(wall.solved_pct == Approx(25.0));
  CHECK(*wall.pnp_count == Approx(2.0));

  const TableRow& pcg = row_of(rows, "pcg-1");
  CHECK_FALSE(pcg.mean_s);
  CHECK_FALSE(pcg.std_s);
  CHECK_FALSE(pcg.pnp_count);
  CHECK(pcg.solved_pct == 0.0);

  // A runs.csv older than the path columns: the path means are empty.
  CHECK_FALSE(corner.agent_path_m);
  CHECK_FALSE(corner.agent_path_ratio);
  CHECK(table_csv(rows) ==
        "task,paper_name,category,planner,mean_s,std_s,solved_pct,pnp_count,agent_path_m,"
        "object_path_m,obstacle_path_m,agent_path_ratio,optimizer_share,wall_clearance_mean_m,"
        "wall_clearance_min_m,body_clearance_mean_m,body_clearance_min_m,duration_s\n"
        "pcg-1,PCG 1,no-obstacle,segman,,,0,,,,,,,,,,,\n"
        "wall,Wall,no-obstacle,segman,6.0000,0.0000,25,2,,,,,,,,,,\n"
        "corner,Corner,no-obstacle,segman,2.3333,1.5275,60,5,,,,,,,,,,\n");
}

TEST_CASE("table: mean path lengths and ratio over the solved runs that have them", "[benchmark]") {
  // corner/segman: solved with agent paths 6 and 9 m (ratios 1.2 and 1.5), goal object 2 and
  // 3 m, obstacles 0 and 1 m; a failed run's lengths (never written, but if they were) do not
  // count. Means: 7.5 m, 2.5 m, 0.5 m, 1.35. The optimizer took 0.5 of 1 s and 0.6 of 2 s: a
  // mean share of (0.5 + 0.3) / 2 = 40 %.
  TempDir dir;
  {
    std::ofstream(dir / "runs.csv")
        << "task,paper_name,category,planner,repeat,seed,status,time_s,wall_s,pnp,peak_rss_mib,"
           "plan_file,reason,agent_path_m,object_path_m,obstacle_path_m,agent_path_bound_m,"
           "agent_path_ratio,shortening_s,optimizer_s,rrt_s,validation_s,validator_s,solver_runs,"
           "feasible_solver_runs\n"
           "corner,Corner,no-obstacle,segman,0,1,solved,1.0,1.1,3,10.0,p0.json,,6.0,2.0,0.0,5.0,1.2,0.001,"
           "0.5,0.2,0.1,0.01,4,3\n"
           "corner,Corner,no-obstacle,segman,1,2,solved,2.0,2.1,4,10.0,p1.json,,9.0,3.0,1.0,6.0,1.5,0.002,"
           "0.6,0.3,0.1,0.01,5,5\n"
           "corner,Corner,no-obstacle,segman,2,3,failed,0.5,0.6,,10.0,,stuck,100,100,100,1,100,,"
           "0.5,0,0,0,2,0\n";
  }
  const auto contents = read_runs_csv(dir / "runs.csv");
  REQUIRE(contents.records.size() == 3);
  CHECK(*contents.records[1].agent_path_bound_m == Approx(6.0));
  CHECK(*contents.records[1].shortening_s == Approx(0.002));
  CHECK_FALSE(contents.records[2].shortening_s);
  const auto rows = make_table(contents.records, {"corner"});
  REQUIRE(rows.size() == 1);
  CHECK(*rows[0].agent_path_m == Approx(7.5));
  CHECK(*rows[0].object_path_m == Approx(2.5));
  CHECK(*rows[0].obstacle_path_m == Approx(0.5));
  CHECK(*rows[0].agent_path_ratio == Approx(1.35));
  CHECK(*rows[0].optimizer_share == Approx(0.4));
  CHECK_THAT(table_markdown(rows, {}, "t"),
             Catch::Contains("| Corner | no-obstacle | segman | 3 | 66.7 | 1.500 ± 0.707 | 3.5 | "
                             "7.50 | 2.50 | 0.50 | 1.350 | 40 |"));
  // Written and read back, the table keeps them.
  write_file_atomically(dir / "table.csv", table_csv(rows));
  const auto back = read_table_csv(dir / "table.csv");
  CHECK(*back[0].agent_path_ratio == Approx(1.35));
  CHECK(*back[0].optimizer_share == Approx(0.4));
  // ... and runs.csv too.
  write_runs_csv(dir / "again.csv", contents.records);
  CHECK(*read_runs_csv(dir / "again.csv").records[0].agent_path_m == Approx(6.0));
}

TEST_CASE("table: `table DIR` rebuilds table.csv and table.md beside a runs.csv", "[benchmark]") {
  TempDir dir;
  { std::ofstream(dir / "runs.csv") << kRunsCsv; }
  const fs::path paper = fs::path(SEGMAN_SCENES_DIR) / "paper/table1.csv";
  build_tables({dir.path()}, std::nullopt, paper);
  // No manifest: rows in the order the tasks first appear.
  const auto rows = read_table_csv(dir / "table.csv");
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].task == "corner");
  CHECK(*rows[0].mean_s == Approx(2.3333));
  CHECK(*rows[0].std_s == Approx(1.5275));
  CHECK(rows[0].solved_pct == Approx(60.0));
  const std::string md = read_text(dir / "table.md");
  CHECK_THAT(md, Catch::Contains("| Corner | no-obstacle | segman | 5 | 60 | 2.333 ± 1.528 | 5.0 |"));
  // The paper's SeGMan figures for Corner (0.62 ± 0.08 s, 100 %, 3.7 PnP) beside ours.
  CHECK_THAT(md, Catch::Contains("| SeGMan | 100 | 0.62 ± 0.08 | 3.7 |"));
  CHECK_THAT(md, Catch::Contains("10 runs, 4 solved, 3 failed, 1 timeout, 1 crashed, 1 invalid."));
}

TEST_CASE("table: rows follow the protocol's task and planner order, not finishing order",
          "[benchmark]") {
  const auto record = [](const char* task, const char* planner) {
    RunRecord r;
    r.run = {task, planner, 0, 1};
    return r;
  };
  // Finished in this order (parallel runs); the protocol listed tasks b, a and planners q, p.
  const auto rows = make_table({record("a", "p"), record("b", "p"), record("a", "q"),
                                record("c", "r"), record("b", "q")},
                               {"b", "a"}, {"q", "p"});
  std::vector<std::string> order;
  for (const auto& r : rows) order.push_back(r.task + "/" + r.planner);
  CHECK(order == std::vector<std::string>{"b/q", "b/p", "a/q", "a/p", "c/r"});
}

TEST_CASE("table: sample statistics of one value and of none", "[benchmark]") {
  CHECK_FALSE(sample_statistics({}));
  const auto one = sample_statistics({877.18});
  REQUIRE(one);
  CHECK(one->mean == Approx(877.18));
  CHECK(one->standard_deviation == 0.0);
  const auto two = sample_statistics({1.0, 3.0});  // mean 2, sqrt((1 + 1) / 1)
  CHECK(two->standard_deviation == Approx(std::sqrt(2.0)));
}

TEST_CASE("table: the paper's table1.csv reads in the same layout", "[benchmark]") {
  const fs::path paper = fs::path(SEGMAN_SCENES_DIR) / "paper/table1.csv";
  const auto rows = read_table_csv(paper);
  REQUIRE(rows.size() == 60);  // 15 tasks x 4 planners
  CHECK(rows[0].task == "maze-easy");
  CHECK(rows[0].planner == "SeGMan");
  CHECK(*rows[0].mean_s == Approx(2.66));
  CHECK(*rows[0].pnp_count == Approx(15.9));
  CHECK_FALSE(rows[5].mean_s);  // Maze Hard, Levit-Random: 0 % solved
}
