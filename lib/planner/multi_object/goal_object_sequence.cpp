#include "planner/multi_object/goal_object_sequence.hpp"

#include "manipulation_plan/plan.hpp"
#include "manipulation_plan/validator.hpp"
#include "scene/input_error.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace segman {

namespace {

/// `scene` with its agent and bodies where `config` has them.
Scene scene_at(const Scene& scene, const Configuration& config) {
  Scene now = scene;
  now.agent.position = config.agent;
  for (std::size_t b = 0; b < now.bodies.size(); ++b) now.bodies[b].position = config.bodies[b];
  return now;
}

/// The placement order of `remaining` from the scene as it stands, as indices of object_goals().
std::vector<int> order_of(const Scene& scene, const Configuration& config,
                          const std::vector<int>& remaining, const MultiObjectParameters& parameters,
                          SequenceReport* report, bool first) {
  const PlacementFacts facts = placement_facts(scene_at(scene, config), remaining, parameters);
  const PlacementOrder chosen = choose_order(facts.problem);
  std::vector<int> order;
  for (const int i : chosen.order) order.push_back(facts.objects[i]);
  if (report && first) {
    report->first_order = order;
    report->estimated_travel = chosen.travel;
    report->dropped_precedences = static_cast<int>(chosen.dropped.size());
  }
  spdlog::debug("goal objects: order of {} object(s), {} precedence(s) kept, {} dropped, "
                "estimated travel {:.2f} m",
                order.size(), chosen.kept.size(), chosen.dropped.size(), chosen.travel);
  return order;
}

bool at_goal(const Configuration& config, const Scene& scene, const ObjectGoal& g, double tolerance) {
  return (config.bodies[scene.body_index(g.object)] - g.goal.center).norm() <= tolerance;
}

}  // namespace

Scene placement_scene(const Scene& scene, const Configuration& config, int k,
                      const std::vector<int>& movable) {
  const std::vector<ObjectGoal> goals = scene.object_goals();
  Scene sub = scene_at(scene, config);
  sub.goal_object = goals[k].object;
  sub.goal = goals[k].goal;
  sub.more_goals.clear();
  for (const int m : movable)
    if (m != k) sub.movable_obstacles.push_back(goals[m].object);
  return sub;
}

PlanningOutcome plan_goal_objects(Planner& planner, const Scene& scene, std::uint64_t seed,
                                  const Deadline& deadline, SequenceReport* report,
                                  const MultiObjectParameters* overrides) {
  if (scene.more_goals.empty()) return planner.solve(scene, seed, deadline);
  const MultiObjectParameters parameters =
      overrides ? *overrides : planner.multi_object_parameters();

  const std::vector<ObjectGoal> goals = scene.object_goals();
  const int n = static_cast<int>(goals.size());
  // A goal object is placed when it lies at its goal within the validator's tolerance.
  const double placed_within = ValidatorTolerances{}.goal;
  std::vector<int> all(n);
  for (int k = 0; k < n; ++k) all[k] = k;
  // The search over orders: one level per state reached by a placement, the objects still to
  // place in their order, and those that failed from that state (tried again after the others).
  struct Level {
    Configuration config;
    Plan plan;                  ///< from the scene's initial configuration to `config`
    std::vector<int> placed;
    std::vector<int> remaining;
    std::vector<int> failed;    ///< objects of `remaining` the planner could not place from here
    int placed_here = -1;       ///< the object whose placement made the next level
  };
  std::vector<Level> levels(1);
  levels[0].config = scene.initial_configuration();
  levels[0].remaining = order_of(scene, levels[0].config, all, parameters, report, true);
  std::optional<PlanningOutcome> first_failure;  ///< the first placement that failed: its reason is reported
  int attempt = 0;  // placements tried (an undone one counts once; undoing itself does not)
  for (;;) {
    Level& level = levels.back();
    if (level.remaining.empty()) break;
    const auto not_failed_here = [&](int r) {
      return std::find(level.failed.begin(), level.failed.end(), r) == level.failed.end();
    };
    const auto untried = std::find_if(level.remaining.begin(), level.remaining.end(), not_failed_here);
    if (untried == level.remaining.end()) {
      // Every object failed from this state: undo the placement that made it.
      if (levels.size() == 1) {
        first_failure->plan = level.plan;
        return *first_failure;
      }
      levels.pop_back();
      Level& parent = levels.back();
      spdlog::debug("goal objects: every object still to place failed after {}; that placement "
                    "undone",
                    goals[parent.placed_here].object);
      parent.failed.push_back(parent.placed_here);
      if (report) ++report->reorders;
      continue;
    }
    if (attempt >= parameters.placements_per_object * n) {
      PlanningOutcome result;
      result.status = PlanningOutcome::Status::Failed;
      result.reason = "goal objects: " + std::to_string(attempt) + " placements tried, " +
                      std::to_string(level.remaining.size()) + " still to place, first " +
                      quote(goals[*untried].object);
      if (first_failure) result.reason += "; " + first_failure->reason;
      result.plan = level.plan;
      return result;
    }
    if (deadline.expired()) {
      PlanningOutcome result;
      result.status = PlanningOutcome::Status::Timeout;
      result.reason = "deadline expired before placing " + quote(goals[*untried].object);
      result.plan = level.plan;
      return result;
    }
    const int k = *untried;
    ++attempt;
    // While the search could go elsewhere, this placement gets a share of the time left.
    const bool alternatives =
        parameters.backtrack &&
        (levels.size() > 1 ||
         std::count_if(level.remaining.begin(), level.remaining.end(), not_failed_here) > 1);
    // (Deadline(0) has no limit: an unlimited run stays unlimited, a limited one gets > 0 s.)
    const double left = deadline.remaining_seconds();
    const Deadline placement_deadline(
        !std::isfinite(left) ? 0.0
                             : std::max(1e-6, alternatives ? parameters.placement_time_share * left
                                                           : left));
    // First with the placed objects fixed; then, if that fails, movable too.
    PlanningOutcome outcome;
    bool moved_placed = false;
    Configuration after = level.config;
    for (const bool placed_movable : {false, true}) {
      if (placed_movable && level.placed.empty()) break;
      std::vector<int> movable = level.remaining;
      if (placed_movable) movable.insert(movable.end(), level.placed.begin(), level.placed.end());
      const Scene sub = placement_scene(scene, level.config, k, movable);
      // Attempt 0 uses the run's seed itself; later ones draw from it.
      const std::uint64_t sub_seed = seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(attempt - 1);
      outcome = planner.solve(sub, sub_seed, placement_deadline);
      moved_placed = placed_movable;
      if (outcome.status == PlanningOutcome::Status::Solved) {
        after = configurations_along(sub, outcome.plan).back();
        break;
      }
      if (outcome.status == PlanningOutcome::Status::Timeout) break;
    }
    if (outcome.status != PlanningOutcome::Status::Solved) {
      outcome.reason = "goal object " + quote(goals[k].object) + ": " + outcome.reason;
      if (outcome.status == PlanningOutcome::Status::Timeout && deadline.expired()) {
        outcome.plan = level.plan;
        return outcome;
      }
      if (outcome.status == PlanningOutcome::Status::Timeout)
        outcome.reason += " (its share of the time)";
      outcome.status = PlanningOutcome::Status::Failed;
      spdlog::debug("goal objects: {} not placed ({}); the others first", goals[k].object,
                    outcome.reason);
      if (!first_failure) first_failure = outcome;
      if (!parameters.backtrack) {
        first_failure->plan = level.plan;
        return *first_failure;
      }
      level.failed.push_back(k);
      continue;
    }
    Level next;
    next.config = after;
    next.plan = level.plan;
    const int before = static_cast<int>(next.plan.segments.size());
    for (Segment& segment : outcome.plan.segments) next.plan.append(std::move(segment));
    if (report)
      report->placements.push_back(
          {goals[k].object, moved_placed, static_cast<int>(next.plan.segments.size()) - before});
    next.placed = level.placed;
    next.placed.push_back(k);
    next.remaining = level.remaining;
    next.remaining.erase(std::find(next.remaining.begin(), next.remaining.end(), k));
    // A placed object moved off its goal is to be placed again, and the rest ordered anew.
    std::vector<int> displaced;
    for (const int p : next.placed)
      if (!at_goal(next.config, scene, goals[p], placed_within)) displaced.push_back(p);
    if (!displaced.empty()) {
      for (const int d : displaced) {
        next.placed.erase(std::find(next.placed.begin(), next.placed.end(), d));
        next.remaining.push_back(d);
      }
      next.remaining = order_of(scene, next.config, next.remaining, parameters, report, false);
      if (report) ++report->reorders;
    }
    spdlog::debug("goal objects: placed {} ({} of {}), {} to go", goals[k].object,
                  next.placed.size(), n, next.remaining.size());
    level.placed_here = k;
    levels.push_back(std::move(next));
  }
  PlanningOutcome result;
  result.status = PlanningOutcome::Status::Solved;
  result.plan = std::move(levels.back().plan);
  return result;
}

}  // namespace segman
