#include "planner/multi_object/goal_object_sequence.hpp"

#include "manipulation_plan/plan.hpp"
#include "manipulation_plan/validator.hpp"
#include "scene/input_error.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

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
                                  const MultiObjectParameters& parameters) {
  if (scene.more_goals.empty()) return planner.solve(scene, seed, deadline);

  const std::vector<ObjectGoal> goals = scene.object_goals();
  const int n = static_cast<int>(goals.size());
  // A goal object is placed when it lies at its goal within the validator's tolerance.
  const double placed_within = ValidatorTolerances{}.goal;
  Configuration config = scene.initial_configuration();
  std::vector<int> all(n);
  for (int k = 0; k < n; ++k) all[k] = k;
  std::vector<int> remaining = order_of(scene, config, all, parameters, report, true);
  std::vector<int> placed;
  PlanningOutcome result;
  result.status = PlanningOutcome::Status::Solved;

  for (int attempt = 0; !remaining.empty(); ++attempt) {
    if (attempt >= parameters.placements_per_object * n) {
      result.status = PlanningOutcome::Status::Failed;
      result.reason = "goal objects: " + std::to_string(attempt) +
                      " placements tried, " + std::to_string(remaining.size()) +
                      " still to place, first " + quote(goals[remaining.front()].object);
      return result;
    }
    if (deadline.expired()) {
      result.status = PlanningOutcome::Status::Timeout;
      result.reason = "deadline expired before placing " + quote(goals[remaining.front()].object);
      return result;
    }
    const int k = remaining.front();
    // First with the placed objects fixed; then, if that fails, movable too.
    PlanningOutcome outcome;
    bool moved_placed = false;
    for (const bool placed_movable : {false, true}) {
      if (placed_movable && placed.empty()) break;
      std::vector<int> movable = remaining;
      if (placed_movable) movable.insert(movable.end(), placed.begin(), placed.end());
      const Scene sub = placement_scene(scene, config, k, movable);
      // Attempt 0 uses the run's seed itself; later ones draw from it.
      const std::uint64_t sub_seed = seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(attempt);
      outcome = planner.solve(sub, sub_seed, deadline);
      moved_placed = placed_movable;
      if (outcome.status == PlanningOutcome::Status::Solved) {
        const std::vector<Configuration> along = configurations_along(sub, outcome.plan);
        config = along.back();
        break;
      }
      if (outcome.status == PlanningOutcome::Status::Timeout) break;
    }
    if (outcome.status != PlanningOutcome::Status::Solved) {
      outcome.reason = "goal object " + quote(goals[k].object) + ": " + outcome.reason;
      outcome.plan = result.plan;
      return outcome;
    }
    const int before = static_cast<int>(result.plan.segments.size());
    for (Segment& segment : outcome.plan.segments) result.plan.append(std::move(segment));
    if (report)
      report->placements.push_back(
          {goals[k].object, moved_placed, static_cast<int>(result.plan.segments.size()) - before});
    remaining.erase(remaining.begin());
    placed.push_back(k);
    // A placed object moved off its goal is to be placed again, and the rest ordered anew.
    std::vector<int> displaced;
    for (const int p : placed)
      if (!at_goal(config, scene, goals[p], placed_within)) displaced.push_back(p);
    if (!displaced.empty()) {
      for (const int d : displaced) {
        placed.erase(std::find(placed.begin(), placed.end(), d));
        remaining.push_back(d);
      }
      remaining = order_of(scene, config, remaining, parameters, report, false);
      if (report) ++report->reorders;
    }
    spdlog::debug("goal objects: placed {} ({} of {}), {} to go", goals[k].object, placed.size(), n,
                  remaining.size());
  }
  return result;
}

}  // namespace segman
