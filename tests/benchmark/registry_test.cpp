// The planner registry and deadline (planner/planner.hpp) as the benchmark uses them, and the
// single-run verdicts of the diagnostic planners (benchmark/single_run.hpp).
#include "benchmark/single_run.hpp"
#include "planner/diagnostic_planners.hpp"
#include "planner/planner.hpp"
#include "scene/input_error.hpp"
#include "world/scene_check.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <thread>

using namespace segman;

TEST_CASE("registry: diagnostics are usable by name but never listed", "[benchmark]") {
  auto& registry = PlannerRegistry::instance();
  const auto names = registry.names();
  for (const char* diag : {"diag-crash", "diag-hang", "diag-fail", "diag-invalid", "diag-oom"}) {
    CHECK(std::find(names.begin(), names.end(), diag) == names.end());
    const auto planner = registry.make(diag);
    REQUIRE(planner);
    CHECK(planner->name() == diag);
  }
  CHECK(registry.make("no-such-planner") == nullptr);
  CHECK_THROWS_WITH(benchmark::make_planner("no-such-planner"),
                    Catch::Contains("unknown planner 'no-such-planner'") &&
                        !Catch::Contains("diag-"));
}

TEST_CASE("registry: a later registration replaces an earlier one of the same name",
          "[benchmark]") {
  PlannerRegistry registry;
  registry.add("x", "first", [] { return std::make_unique<FailingPlanner>(); });
  registry.add("y", "hidden", [] { return std::make_unique<FailingPlanner>(); }, true);
  registry.add("x", "second", [] { return std::make_unique<CrashingPlanner>(); });
  CHECK(registry.names() == std::vector<std::string>{"x"});
  CHECK(registry.description("x") == "second");
  CHECK(registry.make("x")->name() == "diag-crash");
  CHECK(registry.description("nothing").empty());
}

TEST_CASE("deadline: none for seconds <= 0, expired once passed", "[benchmark]") {
  CHECK_FALSE(Deadline(0.0).expired());
  CHECK(std::isinf(Deadline(-1.0).remaining_seconds()));
  const Deadline tiny(1e-9);
  std::this_thread::sleep_for(std::chrono::milliseconds(1));
  CHECK(tiny.expired());
  CHECK(tiny.remaining_seconds() == 0.0);
  const Deadline hour(3600.0);
  CHECK_FALSE(hour.expired());
  CHECK(hour.remaining_seconds() <= 3600.0);
  CHECK(hour.remaining_seconds() > 0.0);
  CHECK(std::string(to_string(PlanningOutcome::Status::Timeout)) == "timeout");
}

TEST_CASE("single run: a claimed plan is only solved once validated", "[benchmark]") {
  const Scene scene = load_task_scene(std::string(SEGMAN_SCENES_DIR) + "/corner.json");
  InvalidPlanPlanner invalid;
  const auto claimed = benchmark::plan_once(scene, invalid, "diag-invalid", 3, 10.0);
  CHECK(claimed.status == benchmark::RunStatus::Invalid);
  CHECK_THAT(claimed.reason, Catch::StartsWith("plan rejected by the validator: "));
  REQUIRE(claimed.plan);
  CHECK(claimed.plan->task == "corner");
  CHECK(claimed.plan->planner == "diag-invalid");
  CHECK(claimed.plan->seed == 3);
  CHECK(claimed.pnp == 0);

  // The runner's re-validation of a plan file: one for another task is refused before any check.
  Plan other = *claimed.plan;
  other.task = "wall";
  const auto verdict = benchmark::judge_claimed_plan(scene, other);
  CHECK(verdict.status == benchmark::RunStatus::Invalid);
  CHECK(verdict.reason == "plan rejected: the plan is for task 'wall', the scene is 'corner'");

  FailingPlanner failing;
  const auto failed = benchmark::plan_once(scene, failing, "diag-fail", 3, 10.0);
  CHECK(failed.status == benchmark::RunStatus::Failed);
  CHECK(failed.reason == FailingPlanner::kReason);
  CHECK_FALSE(failed.plan);
  CHECK(benchmark::single_run_line("corner", 3, "diag-fail", failed).rfind(
            "corner seed=3 planner=diag-fail failed (diag-fail gives up on purpose) time=", 0) == 0);
}
