#include "planner/baselines/levit_planner.hpp"

#include "parameter_table/parameter_table.hpp"

#include "motion/bi_rrt.hpp"
#include "motion/free_space.hpp"
#include "motion/goal_distance_field.hpp"
#include "motion/reachability_grid.hpp"
#include "manipulation_plan/polyline.hpp"
#include "manipulation_plan/validator.hpp"
#include "planner/manipulation_state.hpp"
#include "planner/phase2/blocked_path.hpp"
#include "planner/phase2/object_subsets.hpp"
#include "planner/regrasp_placement.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <random>

namespace segman {

namespace {

struct LevitNode {
  int id = 0;
  int parent = -1;
  int depth = 0;  ///< subproblems solved from the root
  ManipulationState state;
  double h = 0.0;  ///< the goal object's free-space distance to the goal
  double f = 0.0;  ///< h + depth_weight * depth + reexpansion_weight * expansions
  int expansions = 0;
};

/// One solve() of LevitPlanner: the forward search of levit_planner.hpp.
class LevitSearch {
 public:
  LevitSearch(const Scene& scene, World& world, const LevitParameters& params,
              LevitPlanner::Subgoals kind, std::mt19937_64& rng, const Deadline& deadline,
              LevitPlanner::Effort& effort)
      : scene_(scene),
        world_(world),
        params_(params),
        kind_(kind),
        rng_(rng),
        deadline_(deadline),
        effort_(effort),
        goal_object_(scene.goal_object_index()),
        movable_(scene.movable_obstacle_indices()),
        reach_params_(reachability_parameters(params.primitives)),
        field_(world, goal_object_, body_mask(movable_), scene.goal.center, params.distance_cell) {
    objects_.push_back(goal_object_);
    objects_.insert(objects_.end(), movable_.begin(), movable_.end());
    if (kind_ == LevitPlanner::Subgoals::Bottleneck) {
      bottlenecks_ = find_bottlenecks(world_, body_mask(objects_), params_.bottlenecks);
      for (const Bottleneck& b : bottlenecks_)
        spdlog::debug("levit: bottleneck at ({:.3f}, {:.3f}), clearance {:.3f} m",
                      b.position.x(), b.position.y(), b.clearance);
    }
  }

  PlanningOutcome run(const std::string& planner_name) {
    PlanningOutcome outcome;
    LevitNode root;
    root.state = ManipulationState::initial(scene_);
    root.h = field_.distance(root.state.configuration.bodies[goal_object_]);
    root.f = root.h;
    nodes_.push_back(std::move(root));
    std::vector<int> open = {0};
    while (!open.empty()) {
      if (deadline_.expired()) return not_solved(PlanningOutcome::Status::Timeout, "deadline expired in the search");
      if (effort_.expansions >= params_.max_expansions)
        return not_solved(PlanningOutcome::Status::Failed,
                          "expansion limit (" + std::to_string(params_.max_expansions) + ") reached");
      // Best first: lowest f, the older node on ties (deterministic).
      const auto best = std::min_element(open.begin(), open.end(), [this](int a, int b) {
        return nodes_[a].f < nodes_[b].f || (nodes_[a].f == nodes_[b].f && a < b);
      });
      const int id = *best;
      open.erase(best);
      ++effort_.expansions;
      if (std::optional<Plan> plan = expand(id, open)) {
        outcome.status = PlanningOutcome::Status::Solved;
        outcome.plan = std::move(*plan);
        outcome.plan.planner = planner_name;
        return outcome;
      }
      // A node may be expanded again, with fresh subgoals and solver seeds, behind its equals.
      LevitNode& node = nodes_[id];
      if (++node.expansions < params_.expansions_per_node) {
        node.f += params_.reexpansion_weight;
        open.push_back(id);
      }
    }
    return not_solved(PlanningOutcome::Status::Failed, "every node expanded without a solution");
  }

 private:
  static PlanningOutcome not_solved(PlanningOutcome::Status status, std::string reason) {
    PlanningOutcome outcome;
    outcome.status = status;
    outcome.reason = std::move(reason);
    return outcome;
  }

  /// Expands node `id`: its children join `open`; returns the plan when a subproblem put the
  /// goal object at the goal.
  std::optional<Plan> expand(int id, std::vector<int>& open) {
    const LevitNode node = nodes_[id];  // a copy: nodes_ grows below
    int children = 0;
    for (int body : objects_) {
      if (deadline_.expired()) break;
      world_.set_configuration(node.state.configuration);
      std::optional<ManipulationState> base = reached(node.state, body);
      if (!base) continue;
      std::vector<Vec2> subgoals;
      if (body == goal_object_) subgoals.push_back(scene_.goal.center);
      for (const Vec2& p : generate_subgoals(body)) subgoals.push_back(p);
      // Regrasp transits are screened in this configuration (the object has not moved yet).
      const ReachabilityGrid grid(world_, 0, params_.primitives.reachability_cell);
      for (const Vec2& subgoal : subgoals) {
        if (deadline_.expired()) break;
        std::optional<ManipulationState> moved = solve_subproblem(*base, body, subgoal, grid);
        if (!moved) continue;
        const bool at_goal = body == goal_object_ && subgoal == scene_.goal.center;
        if (at_goal) {
          spdlog::debug("levit: node {} (depth {}): the goal object reached the goal", id,
                        node.depth);
          return std::move(moved->plan);
        }
        if (is_duplicate(moved->configuration)) continue;
        LevitNode child;
        child.id = static_cast<int>(nodes_.size());
        child.parent = id;
        child.depth = node.depth + 1;
        child.h = field_.distance(moved->configuration.bodies[goal_object_]);
        if (!std::isfinite(child.h)) continue;
        child.f = child.h + params_.depth_weight * child.depth;
        child.state = std::move(*moved);
        open.push_back(child.id);
        nodes_.push_back(std::move(child));
        ++children;
      }
    }
    spdlog::debug("levit: expanded node {} (depth {}, h {:.3f}, f {:.3f}): {} children", id,
                  node.depth, node.h, node.f, children);
    return std::nullopt;
  }

  /// `state` extended by the agent's transit to a grasp of `body` (none when it touches the body
  /// already); empty when the agent cannot reach it. The World must be in state's configuration.
  std::optional<ManipulationState> reached(const ManipulationState& state, int body) {
    const Vec2 agent = state.configuration.agent;
    const double gap = world_.disc_body_distance(agent, scene_.agent.radius, body).distance;
    if (std::abs(gap) <= ValidatorTolerances{}.touch) return state;
    const PickPlan pick =
        find_pick_plan_if_approachable(world_, agent, body, reach_params_, rng_, deadline_);
    if (!pick.found) return std::nullopt;
    ManipulationState base = state;
    if (!commit_transit(base, scene_, pick.agent_path).empty()) return std::nullopt;
    return base;
  }

  /// One subproblem: `body` from base to `subgoal` by one pick-and-place (see the header), with
  /// regrasps through the free space (place_with_regrasps) as SeGMan's Phase I places its goal
  /// object; `grid` is the agent's free space in base's configuration.
  std::optional<ManipulationState> solve_subproblem(const ManipulationState& base, int body,
                                                    const Vec2& subgoal,
                                                    const ReachabilityGrid& grid) {
    ++effort_.subproblems;
    world_.set_configuration(base.configuration);
    RrtParameters rrt = RrtParameters::object_path(0);
    rrt.seed = rng_();
    rrt.stop = deadline_.stop_condition();
    const PathResult path = plan_object_path(world_, body, subgoal, {}, rrt);
    if (!path.found) return std::nullopt;
    const SegmanParameters& p = params_.primitives;
    PickAndPlaceProblem problem;
    problem.agent_start = base.configuration.agent;
    problem.body = body;
    problem.subgoal = subgoal;
    problem.slices = std::clamp(
        static_cast<int>(std::ceil(path_length(path.waypoints) / params_.carry_step)),
        params_.min_slices, params_.max_slices);
    problem.object_path_guess = path.waypoints;
    if (body == goal_object_) {
      problem.placement = Placement::Hard;
    } else {
      problem.placement = Placement::Soft;
      problem.placement_weight = p.phase2.relocation_position_weight;
    }
    const Vec2 from = base.configuration.bodies[body];
    const PlacementCheck moved_enough = [&](const ManipulationState& placed) {
      return (placed.configuration.bodies[body] - from).norm() >= p.phase2.min_relocation;
    };
    const TransitScreen screen = [&grid](const Vec2& a, const Vec2& b) {
      return grid.may_connect(a, b);
    };
    ManipulationState moved = base;
    const bool solved =
        place_with_regrasps(world_, scene_, moved, problem, p, rng_, deadline_, screen, moved_enough);
    spdlog::debug("levit: '{}' to ({:.3f}, {:.3f}): {}", scene_.bodies[body].name, subgoal.x(),
                  subgoal.y(), solved ? "solved" : "infeasible");
    if (!solved) return std::nullopt;
    ++effort_.solved_subproblems;
    return moved;
  }

  /// The variant's subgoals for `body` in the World's current configuration: free positions of
  /// its footprint, at least Phase2Parameters::min_relocation from where it is. Bottleneck: up to
  /// bottleneck_share of them at and beside the passages, nearest to the object first, the rest
  /// random (Corner has no passage at all; elsewhere the few passages alone starve the search).
  std::vector<Vec2> generate_subgoals(int body) {
    std::vector<Vec2> out;
    if (kind_ == LevitPlanner::Subgoals::Bottleneck) out = bottleneck_subgoals(body);
    add_random_subgoals(body, out);
    return out;
  }

  bool usable_subgoal(int body, const Vec2& p) const {
    return (p - world_.body_position(body)).norm() >= params_.primitives.phase2.min_relocation &&
           !world_.body_collides(body, p);
  }

  Vec2 half_extent(int body) const {
    return 0.5 * object_as_agent_footprint(scene_, body, 0.0).size;
  }

  /// Uniform over the disc of subgoal_radius (or the object's bounding diagonal, when larger)
  /// around the object, clipped to the arena, until `out` holds subgoals_per_object.
  void add_random_subgoals(int body, std::vector<Vec2>& out) {
    const Vec2 here = world_.body_position(body);
    const Vec2 half = half_extent(body);
    const Vec2 lower = scene_.arena_min + half, upper = scene_.arena_max - half;
    const int wanted = params_.subgoals_per_object;
    const double radius = std::max(params_.subgoal_radius, 2.0 * half.norm());
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    constexpr int kDrawsPerSubgoal = 200;  // most of a maze is wall: draw until enough fit
    for (int draw = 0; draw < kDrawsPerSubgoal * wanted && static_cast<int>(out.size()) < wanted;
         ++draw) {
      const Vec2 offset(unit(rng_), unit(rng_));
      if (offset.squaredNorm() > 1.0) continue;
      const Vec2 p = here + radius * offset;
      if ((p.array() < lower.array()).any() || (p.array() > upper.array()).any()) continue;
      if (usable_subgoal(body, p)) out.push_back(p);
    }
  }

  /// Each passage's centre and a position on either side of it along its direction, nearest to
  /// the object first, at most bottleneck_share x subgoals_per_object.
  std::vector<Vec2> bottleneck_subgoals(int body) const {
    const Vec2 here = world_.body_position(body);
    const Vec2 half = half_extent(body);
    std::vector<Vec2> out;
    for (const Bottleneck& b : bottlenecks_) {
      const double along = std::abs(b.through.dot(half));
      const double side = params_.bottleneck_side_offset * 2.0 * scene_.agent.radius + along;
      for (const Vec2& p : {b.position, Vec2(b.position + side * b.through),
                            Vec2(b.position - side * b.through)}) {
        if (usable_subgoal(body, p)) out.push_back(p);
      }
    }
    std::stable_sort(out.begin(), out.end(), [&](const Vec2& a, const Vec2& b) {
      return (a - here).squaredNorm() < (b - here).squaredNorm();
    });
    const auto wanted = static_cast<std::size_t>(
        std::lround(params_.bottleneck_share * params_.subgoals_per_object));
    if (out.size() > wanted) out.resize(wanted);
    return out;
  }

  bool is_duplicate(const Configuration& c) const {
    return std::any_of(nodes_.begin(), nodes_.end(), [&](const LevitNode& n) {
      for (std::size_t i = 0; i < c.bodies.size(); ++i)
        if ((c.bodies[i] - n.state.configuration.bodies[i]).norm() > params_.duplicate_distance)
          return false;
      return true;
    });
  }

  const Scene& scene_;
  World& world_;
  const LevitParameters& params_;
  LevitPlanner::Subgoals kind_;
  std::mt19937_64& rng_;
  const Deadline& deadline_;
  LevitPlanner::Effort& effort_;
  int goal_object_;
  std::vector<int> movable_;
  std::vector<int> objects_;  ///< the goal object, then the movable obstacles
  SegmanParameters reach_params_;
  GoalDistanceField field_;
  std::vector<Bottleneck> bottlenecks_;
  std::deque<LevitNode> nodes_;
};

}  // namespace

PlanningOutcome LevitPlanner::solve(const Scene& scene, std::uint64_t seed,
                                    const Deadline& deadline) {
  effort_ = {};
  World world(scene);
  std::mt19937_64 rng(seed);
  LevitSearch search(scene, world, params_, subgoals_, rng, deadline, effort_);
  PlanningOutcome outcome = search.run(name());
  if (outcome.status == PlanningOutcome::Status::Solved) outcome.plan.seed = seed;
  return outcome;
}

nlohmann::ordered_json LevitPlanner::parameters_json(bool describe) const {
  return parameters_to_json(params_, describe);
}

}  // namespace segman
