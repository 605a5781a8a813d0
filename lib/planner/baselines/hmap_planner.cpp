#include "planner/baselines/hmap_planner.hpp"

#include "parameter_table/parameter_table.hpp"

#include "motion/free_space.hpp"
#include "manipulation_plan/polyline.hpp"
#include "planner/blockage_rounds.hpp"
#include "planner/manipulation_state.hpp"
#include "planner/phase2/blocked_path.hpp"
#include "planner/relocation.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace segman {

namespace {

/// H-MaP's relocation strategy for one blockage (see hmap_planner.hpp).
class BlockingObstacleRelocation {
 public:
  BlockingObstacleRelocation(const Scene& scene, World& world, const HmapParameters& params,
                             std::mt19937_64& rng, const Deadline& deadline)
      : scene_(scene),
        world_(world),
        params_(params),
        rng_(rng),
        deadline_(deadline),
        reach_params_(reachability_parameters(params.phase1)) {}

  /// Moves the obstacles on the blocked path; "" on success, else why it failed. `state` is
  /// extended by the relocations made (the World follows it).
  std::string run(ManipulationState& state, const Blockage& blockage, int& relocations) {
    const BlockedPath blocked = blockage.path;
    const std::vector<int> movable = scene_.movable_obstacle_indices();
    const BlockedPathQuery query(world_, blockage, params_.phase1);
    const PathResult relaxed = query.path_with_removed(state.configuration.agent, movable, rng_, deadline_);
    if (!relaxed.found) return std::string("no path even without the movable obstacles (") +
                               to_string(blocked) + ")";
    const std::vector<Vec2> path = densify(relaxed.waypoints, params_.path_check_step);
    for (int body : blocking_obstacles(path, blocked, movable)) {
      if (deadline_.expired()) return "deadline expired";
      if (!relocate_off_path(state, body, path, blocked))
        return "no feasible relocation subgoal for '" + scene_.bodies[body].name + "'";
      ++relocations;
    }
    return "";
  }

 private:
  /// The footprint that sweeps the blocked path at q: the agent disc (type 0) or the goal
  /// object's bound (type 1), as a rounded box.
  RoundedBox swept_at(const Vec2& q, BlockedPath blocked) const {
    if (blocked != BlockedPath::GoalObjectToGoal) {
      const double r = scene_.agent.radius;
      return RoundedBox{q, Vec2::Constant(2.0 * r), r};
    }
    RoundedBox box = object_as_agent_footprint(scene_, scene_.goal_object_index(), 0.0);
    box.center += q;
    return box;
  }

  RoundedBox body_box_at(int body, const Vec2& origin) const {
    RoundedBox box = object_as_agent_footprint(scene_, body, 0.0);
    box.center += origin;
    return box;
  }

  /// The movable obstacles the path's footprint overlaps, in the order the path meets them.
  std::vector<int> blocking_obstacles(const std::vector<Vec2>& path, BlockedPath blocked,
                                      const std::vector<int>& movable) const {
    std::vector<int> order;
    for (const Vec2& q : path) {
      const RoundedBox swept = swept_at(q, blocked);
      for (int body : movable) {
        if (std::find(order.begin(), order.end(), body) != order.end()) continue;
        if (rounded_box_distance(swept, body_box_at(body, world_.body_position(body))) < 0.0)
          order.push_back(body);
      }
    }
    return order;
  }

  /// The nearest free positions of `body` whose bound keeps off the path's footprint.
  std::vector<Vec2> off_path_candidates(int body, const std::vector<Vec2>& path,
                                        BlockedPath blocked) const {
    std::vector<Vec2> candidates;
    const Vec2 from = world_.body_position(body);
    constexpr double kTwoPi = 6.283185307179586;
    for (int ring = 1; ring <= params_.rings; ++ring) {
      for (int k = 0; k < params_.ring_directions; ++k) {
        const double angle = kTwoPi * k / params_.ring_directions;
        const Vec2 p = from + ring * params_.ring_step * Vec2(std::cos(angle), std::sin(angle));
        if (world_.body_collides(body, p)) continue;
        const RoundedBox box = body_box_at(body, p);
        bool clear = true;
        for (const Vec2& q : path) {
          if (rounded_box_distance(box, swept_at(q, blocked)) < 0.0) {
            clear = false;
            break;
          }
        }
        if (clear) candidates.push_back(p);
        if (static_cast<int>(candidates.size()) == params_.relocation_candidates)
          return candidates;
      }
    }
    return candidates;
  }

  bool relocate_off_path(ManipulationState& state, int body, const std::vector<Vec2>& path,
                         BlockedPath blocked) {
    world_.set_configuration(state.configuration);
    const PickPlan pick = find_pick_plan_if_approachable(world_, state.configuration.agent, body,
                                                         reach_params_, rng_, deadline_);
    if (!pick.found) {
      spdlog::debug("hmap: '{}' blocks the path but cannot be reached", scene_.bodies[body].name);
      return false;
    }
    ManipulationState base = state;
    if (!commit_transit(base, scene_, pick.agent_path).empty()) return false;
    KomoParameters komo = params_.phase1.komo;
    komo.pick_and_place_retries = params_.phase1.phase2.relocation_retries;
    for (const Vec2& subgoal : off_path_candidates(body, path, blocked)) {
      if (deadline_.expired()) break;
      Relocation moved = relocate_by_pick_and_place(world_, scene_, base, body, subgoal,
                                                    params_.phase1.phase2, komo, rng_);
      spdlog::debug("hmap: relocating '{}' to ({:.3f}, {:.3f}): {}", scene_.bodies[body].name,
                    subgoal.x(), subgoal.y(), moved.moved ? "feasible" : moved.reason);
      if (moved.moved) {
        state = std::move(*moved.moved);
        return true;
      }
    }
    world_.set_configuration(state.configuration);
    return false;
  }

  const Scene& scene_;
  World& world_;
  const HmapParameters& params_;
  std::mt19937_64& rng_;
  const Deadline& deadline_;
  SegmanParameters reach_params_;
};

}  // namespace

PlanningOutcome HmapPlanner::solve(const Scene& scene, std::uint64_t seed,
                                   const Deadline& deadline) {
  counts_ = {};
  relocations_ = 0;
  World world(scene);
  std::mt19937_64 rng(seed);
  HybridManipulation waypoints(scene, world, params_.phase1, rng, deadline,
                               params_.phase1.subgoal_policy);
  BlockingObstacleRelocation relocation(scene, world, params_, rng, deadline);
  const ClearBlockage relocate = [&](ManipulationState& state, const Blockage& blocked,
                                     int) -> std::optional<ClearingFailure> {
    const std::string failed = relocation.run(state, blocked, relocations_);
    world.set_configuration(state.configuration);
    if (failed.empty()) return std::nullopt;
    return ClearingFailure{deadline.expired() ? PlanningOutcome::Status::Timeout
                                              : PlanningOutcome::Status::Failed,
                           "relocation: " + failed};
  };
  PlanningOutcome outcome =
      solve_in_blockage_rounds(scene, waypoints, ManipulationState::initial(scene),
                               params_.max_relocation_rounds, relocate, name(), seed);
  counts_ = waypoints.subgoal_counts();
  return outcome;
}

nlohmann::ordered_json HmapPlanner::parameters_json(bool describe) const {
  return parameters_to_json(params_, describe);
}

}  // namespace segman
