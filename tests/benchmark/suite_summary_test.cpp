// The generated suite's summary (suite_summary.hpp): runs grouped by family and by number of
// movable obstacles, against counts and medians worked out by hand.
#include "benchmark/suite_summary.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace segman;
using namespace segman::benchmark;

namespace {

RunRecord run(const std::string& task, const std::string& planner, RunStatus status, double time,
              std::optional<int> pnp) {
  RunRecord r;
  r.run.task = task;
  r.run.planner = planner;
  r.status = status;
  r.time_s = time;
  r.pnp = pnp;
  return r;
}

}  // namespace

TEST_CASE("suite summary: by family, by movables and overall, per planner", "[benchmark][suite]") {
  const std::map<std::string, SuiteTask> tasks{
      {"grid-000", {"grid", 0}}, {"grid-001", {"grid", 2}}, {"rooms-000", {"rooms", 2}}};
  const std::vector<RunRecord> records{
      run("grid-000", "segman", RunStatus::Solved, 1.0, 2),
      run("grid-001", "segman", RunStatus::Failed, 7.0, std::nullopt),
      run("rooms-000", "segman", RunStatus::Solved, 3.0, 5),
      run("rooms-000", "hmap", RunStatus::Timeout, 60.0, std::nullopt),
      run("wall", "segman", RunStatus::Solved, 0.5, 1),  // not a generated scene: left out
  };
  const auto rows = suite_summary(records, tasks, {"segman", "hmap"});
  // family grid (segman), rooms (segman, hmap); movables 0 (segman), 2 (segman, hmap); all (segman, hmap).
  REQUIRE(rows.size() == 8);
  CHECK(rows[0].grouping == "family");
  CHECK(rows[0].group == "grid");
  CHECK(rows[0].planner == "segman");
  CHECK(rows[0].tasks == 2);
  CHECK(rows[0].runs == 2);
  CHECK(rows[0].solved == 1);
  CHECK(rows[0].solved_pct() == Approx(50.0));
  CHECK(*rows[0].median_s == Approx(4.0));         // (1 + 7) / 2: the failure counts at its time
  CHECK(*rows[0].median_solved_s == Approx(1.0));
  CHECK(*rows[0].mean_pnp == Approx(2.0));
  CHECK(rows[2].group == "rooms");
  CHECK(rows[2].planner == "hmap");
  CHECK(rows[2].solved == 0);
  CHECK_FALSE(rows[2].median_solved_s);
  CHECK_FALSE(rows[2].mean_pnp);
  CHECK(rows[4].grouping == "movables");
  CHECK(rows[4].group == "2");
  CHECK(rows[4].planner == "segman");
  CHECK(rows[4].runs == 2);
  CHECK(*rows[4].median_s == Approx(5.0));  // 7 and 3
  CHECK(*rows[4].mean_pnp == Approx(5.0));
  CHECK(rows[5].group == "2");
  CHECK(rows[5].planner == "hmap");
  CHECK(rows[6].grouping == "all");
  CHECK(rows[6].runs == 3);
  CHECK(*rows[6].median_s == Approx(3.0));  // 1, 3, 7
  CHECK(*rows[6].mean_pnp == Approx(3.5));  // 2 and 5
  const std::string csv = suite_summary_csv(rows);
  CHECK(csv.rfind("grouping,group,planner,tasks,runs,solved,solved_pct,median_s,p90_s,median_solved_s,"
                  "mean_pnp,mean_agent_path_m,mean_wall_clearance_m,min_wall_clearance_m\n", 0) == 0);
  CHECK(csv.find("family,grid,segman,2,2,1,50.0,4.000,7.000,1.000,2.00,,,\n") != std::string::npos);
  CHECK(suite_summary_markdown(rows, "t").find("| all | all | segman | 3 | 2/3 (66.7 %) | 3.00 |") !=
        std::string::npos);
}

TEST_CASE("suite summary: 90th percentile, cells grouping and the growth of the median",
          "[benchmark][suite]") {
  // Movables 0, 1, 2, 4 on 13 cells and 2 movables on 17 cells; segman only.
  const std::map<std::string, SuiteTask> tasks{{"m0", {"grid", 0, 13}}, {"m1", {"grid", 1, 13}},
                                               {"m2", {"grid", 2, 13}}, {"m4", {"grid", 4, 13}},
                                               {"c17", {"grid", 2, 17}}};
  std::vector<RunRecord> records{run("m0", "segman", RunStatus::Solved, 0.5, 1),
                                 run("m1", "segman", RunStatus::Solved, 1.0, 2),
                                 run("m4", "segman", RunStatus::Solved, 8.0, 5),
                                 run("c17", "segman", RunStatus::Solved, 4.0, 3)};
  // Ten runs of m2: 1, 2, ..., 10 s; the median is 5.5 and the 90th percentile the 9th, 9 s.
  for (int k = 1; k <= 10; ++k) records.push_back(run("m2", "segman", RunStatus::Solved, k, 2));
  const auto rows = suite_summary(records, tasks, {"segman"});
  std::vector<std::string> groups;
  for (const auto& r : rows) groups.push_back(r.grouping + " " + r.group);
  CHECK(groups == std::vector<std::string>{"family grid", "movables 0", "movables 1", "movables 2",
                                           "movables 4", "cells 13", "cells 17", "all all"});
  // Movables 2: the m2 runs and c17's 4 s: 1, 2, 3, 4, 4, 5, ..., 10 (11 runs): median 5, p90
  // the ceil(9.9) = 10th, 9 s.
  CHECK(rows[3].runs == 11);
  CHECK(*rows[3].median_s == Approx(5.0));
  CHECK(*rows[3].p90_s == Approx(9.0));
  CHECK(*rows[2].p90_s == Approx(1.0));  // a single run is its own percentile
  // Cells 13: 0.5, 1, 1..10, 8 (13 runs): median the 7th smallest, 5; cells 17: 4.
  CHECK(*rows[5].median_s == Approx(5.0));
  CHECK(*rows[6].median_s == Approx(4.0));

  const auto steps = growth_steps(rows);
  // movables 1 -> 2: ln(5 / 1) / ln 2; 2 -> 4: ln(8 / 5) / ln 2; then the fit over 1, 2, 4
  // (ln x equally spaced: the slope from the first point to the last, ln 8 / ln 4 = 1.5);
  // cells 13 -> 17: ln(4 / 5) / ln(17 / 13), two points, no fit. Nothing starts at 0 movables.
  REQUIRE(steps.size() == 4);
  CHECK(steps[0].grouping == "movables");
  CHECK(steps[0].from == 1);
  CHECK(steps[0].to == 2);
  CHECK(steps[0].slope == Approx(std::log(5.0) / std::log(2.0)));
  CHECK(steps[1].slope == Approx(std::log(8.0 / 5.0) / std::log(2.0)));
  CHECK_FALSE(steps[1].fitted);
  CHECK(steps[2].fitted);
  CHECK(steps[2].from == 1);
  CHECK(steps[2].to == 4);
  CHECK(steps[2].slope == Approx(1.5));
  CHECK(steps[3].grouping == "cells");
  CHECK_FALSE(steps[3].fitted);
  CHECK(steps[3].slope == Approx(std::log(4.0 / 5.0) / std::log(17.0 / 13.0)));
  const std::string markdown = suite_summary_markdown(rows, "t");
  CHECK(markdown.find("| movables | 1 | 2 | segman | 2.32 |") != std::string::npos);
  CHECK(markdown.find("| movables | 1 | 4 | segman | 1.50 (fit) |") != std::string::npos);
}

TEST_CASE("suite summary: one cell count makes no cells rows", "[benchmark][suite]") {
  const std::map<std::string, SuiteTask> tasks{{"a", {"grid", 0, 13}}, {"b", {"grid", 1, 13}}};
  const auto rows = suite_summary({run("a", "segman", RunStatus::Solved, 1.0, 1),
                                   run("b", "segman", RunStatus::Solved, 2.0, 2)},
                                  tasks, {"segman"});
  for (const auto& r : rows) CHECK(r.grouping != "cells");
  CHECK(rows.size() == 4);  // family, movables 0 and 1, all
}

TEST_CASE("suite summary: by number of goal objects, with the agent's mean travel",
          "[benchmark][suite][multi]") {
  const std::map<std::string, SuiteTask> tasks{{"a", {"grid", 0, 13, 1}}, {"b", {"grid", 0, 13, 2}},
                                               {"c", {"grid", 1, 13, 2}}};
  RunRecord a = run("a", "segman", RunStatus::Solved, 1.0, 2);
  a.agent_path_m = 4.0;
  RunRecord b = run("b", "segman", RunStatus::Solved, 2.0, 4);
  b.agent_path_m = 10.0;
  RunRecord c = run("c", "segman", RunStatus::Solved, 3.0, 6);
  c.agent_path_m = 14.0;
  RunRecord d = run("c", "hmap", RunStatus::Failed, 0.5, std::nullopt);
  d.agent_path_m = 99.0;  // an unsolved run's path counts for nothing
  const auto rows = suite_summary({a, b, c, d}, tasks, {"segman", "hmap"});
  std::vector<std::string> groups;
  for (const auto& r : rows) groups.push_back(r.grouping + " " + r.group + " " + r.planner);
  CHECK(groups == std::vector<std::string>{"family grid segman", "family grid hmap",
                                           "movables 0 segman", "movables 1 segman",
                                           "movables 1 hmap", "goals 1 segman", "goals 2 segman",
                                           "goals 2 hmap", "all all segman", "all all hmap"});
  CHECK(*rows[6].mean_agent_path_m == Approx(12.0));  // (10 + 14) / 2
  CHECK(*rows[6].mean_pnp == Approx(5.0));
  CHECK_FALSE(rows[7].mean_agent_path_m);
  CHECK(*rows[8].mean_agent_path_m == Approx(28.0 / 3.0));
  CHECK(suite_summary_csv(rows).find("goals,2,segman,2,2,2,100.0,2.500,3.000,2.500,5.00,12.00,,\n") !=
        std::string::npos);
}
