#include "planner/phase1/pick_plan.hpp"

#include "motion/bi_rrt.hpp"
#include "optimization/grasp.hpp"
#include "optimization/pick.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace segman {

namespace {

/// The first grasp guess: just outside the body, on the side facing the agent, so that the
/// shortest reach is tried first.
Vec2 grasp_guess_facing(const World& world, const Vec2& agent, int body) {
  const Vec2 centre = world.body_position(body);
  Vec2 towards = agent - centre;
  if (towards.norm() < 1e-9) towards = Vec2::UnitX();
  return centre + towards.normalized() * (world.scene().agent.radius + 0.5 * towards.norm());
}

}  // namespace

PickPlan find_pick_plan(const World& world, const Vec2& agent, int body, BodyMask passable,
                        const SegmanParameters& params, std::mt19937_64& rng,
                        const Deadline& deadline, const ReachabilityGrid* grid) {
  PickPlan out;
  const std::string& name = world.scene().bodies[body].name;
  std::vector<Vec2> reachable_sides;
  if (grid != nullptr) {
    for (const Vec2& side : grasp_candidates(world, body, world.scene().agent.radius, agent,
                                             params.komo.penetration_tolerance,
                                             params.komo.wall_clearance))
      if (grid->may_connect(agent, side)) reachable_sides.push_back(side);
    std::stable_sort(reachable_sides.begin(), reachable_sides.end(),
                     [&](const Vec2& a, const Vec2& b) {
                       return (a - agent).norm() < (b - agent).norm();
                     });
  }
  for (int trial = 0; trial < params.pick_plan_trials && !deadline.expired(); ++trial) {
    ++out.trials;
    PickProblem problem;
    problem.body = body;
    // Trial 0 starts from the facing side; later trials let solve_pick restart from random
    // touch points (its tries after the first are random), seeded from the run's generator.
    problem.initial_guess = grasp_guess_facing(world, agent, body);
    if (trial < static_cast<int>(reachable_sides.size())) {
      problem.initial_guess = reachable_sides[trial];
    } else if (trial > 0) {
      std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
      const double a = angle(rng);
      problem.initial_guess = world.body_position(body) + Vec2(std::cos(a), std::sin(a));
    }
    const PickResult grasp = solve_pick(world, problem, rng, params.komo);
    if (!grasp.feasible) {
      spdlog::debug("pick plan '{}': grasp trial {} infeasible ({})", name, trial, grasp.reason);
      out.reason = "no feasible grasp: " + grasp.reason;
      continue;
    }
    if (grid != nullptr && !grid->may_connect(agent, grasp.grasp)) {
      spdlog::debug("pick plan '{}': grasp trial {} at ({:.3f}, {:.3f}) is not in the agent's free "
                    "component", name, trial, grasp.grasp.x(), grasp.grasp.y());
      out.reason = "no agent path to the grasp: not in the agent's free component";
      continue;
    }
    RrtParameters rrt = params.pick_path;
    rrt.seed = rng();
    rrt.stop = deadline.stop_condition();
    const PathResult path = plan_agent_path(world, agent, grasp.grasp, passable, rrt);
    spdlog::debug("pick plan '{}': grasp trial {} at ({:.3f}, {:.3f}), Bi-RRT {} ({} waypoints)",
                  name, trial, grasp.grasp.x(), grasp.grasp.y(), path.found ? "found" : path.failure,
                  path.waypoints.size());
    if (path.found) {
      out.found = true;
      out.agent_path = path.waypoints;
      out.reason.clear();
      return out;
    }
    out.reason = "no agent path to the grasp: " + path.failure;
  }
  if (out.reason.empty()) out.reason = "deadline expired";
  return out;
}

}  // namespace segman
