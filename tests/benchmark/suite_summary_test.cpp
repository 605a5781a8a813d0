// The generated suite's summary (suite_summary.hpp): runs grouped by family and by number of
// movable obstacles, against counts and medians worked out by hand.
#include "benchmark/suite_summary.hpp"

#include <catch2/catch.hpp>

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
  CHECK(csv.rfind("grouping,group,planner,tasks,runs,solved,solved_pct,median_s,median_solved_s,"
                  "mean_pnp\n", 0) == 0);
  CHECK(csv.find("family,grid,segman,2,2,1,50.0,4.000,1.000,2.00\n") != std::string::npos);
  CHECK(suite_summary_markdown(rows, "t").find("| all | all | segman | 3 | 2/3 (66.7 %) | 3.00 |") !=
        std::string::npos);
}
