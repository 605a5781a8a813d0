// The planner registry and deadline (planner/planner.hpp) as the benchmark uses them, and the
// single-run verdicts of the diagnostic planners (benchmark/single_run.hpp).
#include "benchmark/single_run.hpp"
#include "support/diagnostic_planners.hpp"
#include "manipulation_plan/corner_plans.hpp"
#include "planner/planner.hpp"
#include "scene/input_error.hpp"
#include "world/scene_check.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <thread>

using namespace segman;

TEST_CASE("registry: the shipped registry has no diagnostics; registered, they are hidden",
          "[benchmark]") {
  for (const char* diag : {"diag-crash", "diag-hang", "diag-fail", "diag-invalid", "diag-oom"})
    CHECK(PlannerRegistry::instance().make(diag) == nullptr);
  CHECK(PlannerRegistry::instance().names() ==
        std::vector<std::string>{"segman", "levit-random", "levit-bottleneck", "hmap"});
  PlannerRegistry registry = PlannerRegistry::instance();
  register_diagnostic_planners(registry);
  const auto names = registry.names();
  for (const char* diag : {"diag-crash", "diag-hang", "diag-fail", "diag-invalid", "diag-oom"}) {
    CHECK(std::find(names.begin(), names.end(), diag) == names.end());
    const auto planner = registry.make(diag);
    REQUIRE(planner);
    CHECK(planner->name() == diag);
  }
  CHECK(names == PlannerRegistry::instance().names());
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

namespace {

/// A planner that claims a fixed plan.
class FixedPlanPlanner final : public Planner {
 public:
  explicit FixedPlanPlanner(Plan plan) : plan_(std::move(plan)) {}
  std::string name() const override { return "fixed"; }
  PlanningOutcome solve(const Scene&, std::uint64_t, const Deadline&) override {
    return PlanningOutcome{PlanningOutcome::Status::Solved, plan_, "", true};
  }

 private:
  Plan plan_;
};

}  // namespace

TEST_CASE("single run: a solved plan is shortened, measured, and its ratio is near 1",
          "[benchmark]") {
  // The hand-made Corner plan (tests/plan/corner_plans.hpp, 7.7622 m): its first transit bends
  // where a straight line is free, 2.030394 m instead of 2.136932; its third goes round the
  // released object with a 0.1 m gap, where the shortest way hugs it: 0.13 m along its top, a
  // quarter arc of radius 0.22 (0.345575 m), 0.13 m down its side, 0.605575 m in all, to within
  // 1.5 mm (the search's obstacles are 0.25 mm smaller, its arcs chords). The two carries are
  // straight already: 2 x hypot(1.6, 1.6).
  const Scene scene = test::corner_scene();
  FixedPlanPlanner planner(test::valid_corner_plan());
  const auto result = benchmark::plan_once(scene, planner, "fixed", 1, 10.0);
  REQUIRE(result.status == benchmark::RunStatus::Solved);
  REQUIRE(result.shortening);
  CHECK(result.shortening->segments == 2);
  CHECK(result.shortening->accepted == 2);
  CHECK(result.shortening->before_m == Approx(test::valid_corner_plan_length()));
  const double shortest = 2.030394 + 0.605575 + 2 * std::hypot(1.6, 1.6);
  REQUIRE(result.measures);
  // The 5 mm margin round the object's corners costs about half a millimetre.
  CHECK(result.measures->lengths.agent_m <= shortest + 1e-3);
  CHECK(result.measures->lengths.agent_m >= shortest - 0.0015);
  CHECK(result.measures->lengths.object_m == Approx(2 * std::hypot(1.6, 1.6)));
  CHECK(result.measures->lengths.obstacle_m == 0.0);
  CHECK(result.measures->agent_bound_m <= result.measures->lengths.agent_m);
  CHECK(*result.measures->agent_ratio >= 1.0);
  CHECK(*result.measures->agent_ratio <= 1.003);
  CHECK(result.pnp == 2);
  CHECK_THAT(benchmark::single_run_line("corner", 1, "fixed", result),
             Catch::Contains(" pnp=2 path=7.16m ratio=1.00"));

  // Switched off, the plan is the planner's, and its ratio says how much longer it is.
  PlanShorteningParameters off;
  off.enabled = false;
  const auto kept = benchmark::plan_once(scene, planner, "fixed", 1, 10.0, off);
  REQUIRE(kept.status == benchmark::RunStatus::Solved);
  CHECK_FALSE(kept.shortening);
  CHECK(kept.measures->lengths.agent_m == Approx(test::valid_corner_plan_length()));
  CHECK(*kept.measures->agent_ratio == Approx(test::valid_corner_plan_length() /
                                              result.measures->agent_bound_m));
}

TEST_CASE("single run: the shortening does not make a rejected claim valid", "[benchmark]") {
  // The first transit bends 8 cm deep into the object (at (1.4, -1.35), 0.139 m from its core's
  // corner, which the agent must keep 0.22 m away from); the straight line that would replace it
  // is free, but the planner's plan is the claim.
  const Scene scene = test::corner_scene();
  Plan plan = test::valid_corner_plan();
  plan.segments[0].agent_path = {{0.0, 0.0}, {1.4, -1.35}, {1.6, -1.25}};
  FixedPlanPlanner planner(plan);
  const auto result = benchmark::plan_once(scene, planner, "fixed", 1, 10.0);
  CHECK(result.status == benchmark::RunStatus::Invalid);
  CHECK_THAT(result.reason, Catch::Contains("penetrates"));
  REQUIRE(result.plan);
  CHECK(result.plan->segments[0].agent_path == plan.segments[0].agent_path);
  CHECK_FALSE(result.measures);
}
