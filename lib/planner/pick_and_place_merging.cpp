#include "planner/pick_and_place_merging.hpp"

#include "motion/bi_rrt.hpp"
#include "motion/reachability_grid.hpp"
#include "manipulation_plan/clearance.hpp"
#include "manipulation_plan/validator.hpp"
#include "optimization/clearance.hpp"
#include "planner/manipulation_state.hpp"
#include "planner/regrasp_placement.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <optional>

namespace segman {

namespace {

using Kind = Segment::Kind;
/// Offsets of two transfers closer than this are the same grasp, metres.
constexpr double kSameGrasp = 1e-3;

std::vector<int> transfer_indices(const Plan& plan) {
  std::vector<int> transfers;
  for (int k = 0; k < static_cast<int>(plan.segments.size()); ++k)
    if (plan.segments[k].kind == Kind::Transfer) transfers.push_back(k);
  return transfers;
}

/// The first segment of the reach of transfer `first`: the transit before it, if any.
int reach_start(const Plan& plan, int first) {
  return first > 0 && plan.segments[first - 1].kind == Kind::Transit ? first - 1 : first;
}

/// A run of transfers merged into one: `first`..`last` (segment indices; one body, nothing else
/// carried in between), the reach of the first from segment `cut` on, and the body's path.
struct MergeSite {
  int cut = 0, first = 0, last = 0;
  int body = -1;
  std::vector<Vec2> object_path;  ///< the body's origin along the old transfers
};

MergeSite merge_site(const Scene& scene, const Plan& plan, int first, int last) {
  MergeSite site;
  site.cut = reach_start(plan, first);
  site.first = first;
  site.last = last;
  site.body = scene.body_index(plan.segments[first].object);
  for (int k = first; k <= last; ++k) {
    const Segment& segment = plan.segments[k];
    if (segment.kind != Kind::Transfer) continue;
    for (const Vec2& agent : segment.agent_path) {
      const Vec2 origin = agent + segment.offset;
      if (site.object_path.empty() || (origin - site.object_path.back()).norm() > 1e-9)
        site.object_path.push_back(origin);
    }
  }
  return site;
}

/// The old plan up to the site's reach, then the merged carry: the body along its old path, held
/// by the grasp of one of the old transfers (the first one's keeps the old reach; another one's
/// needs a Bi-RRT transit, asked only where `screen` allows). Nothing when no grasp works.
std::optional<ManipulationState> recarried(const Scene& scene, World& world, const Plan& plan,
                                           const std::vector<Configuration>& configurations,
                                           const MergeSite& site, const SegmanParameters& params,
                                           std::mt19937_64& rng, const TransitScreen& screen,
                                           const Deadline& deadline) {
  const Configuration& at_pick = configurations[site.first];
  // The old run's smallest exact clearance to a wall (manipulation_plan/clearance.hpp).
  double old_wall_clearance = params.komo.wall_clearance;
  for (int k = site.first; k <= site.last; ++k) {
    const std::vector<SegmentObstacle> obstacles = segment_obstacles(scene, configurations[k], plan.segments[k]);
    const std::vector<double> reached = obstacle_clearances(obstacles, plan.segments[k].agent_path, old_wall_clearance);
    for (std::size_t i = 0; i < obstacles.size(); ++i)
      if (obstacles[i].wall) old_wall_clearance = std::min(old_wall_clearance, reached[i]);
  }
  std::vector<Vec2> tried;
  for (int k = site.first; k <= site.last; ++k) {
    const Segment& old = plan.segments[k];
    if (old.kind != Kind::Transfer) continue;
    if (std::any_of(tried.begin(), tried.end(),
                    [&](const Vec2& o) { return (o - old.offset).norm() < kSameGrasp; }))
      continue;
    tried.push_back(old.offset);
    Segment carry;
    carry.kind = Kind::Transfer;
    carry.object = old.object;
    carry.offset = old.offset;
    for (const Vec2& origin : site.object_path) carry.agent_path.push_back(origin - old.offset);
    Configuration grasped = at_pick;
    grasped.agent = carry.agent_path.front();
    if (!validate_continuation(scene, grasped, {carry}).valid) continue;
    // The carry keeps the optimizer's wall clearance (KomoParameters::wall_clearance), or the
    // old run's where that was smaller, its new grasp included: the validator alone would let it
    // ride its 1 mm tolerance into a wall.
    const double radius = scene.agent.radius;
    // Less 1 um of rounding (the validator's resolution): a body the old run slid along a wall
    // keeps 0 from it, which the float distances may see as a hair below.
    const double wall_clearance = std::min(params.komo.wall_clearance, old_wall_clearance) - 1e-6;
    if (wall_clearance > 0.0 &&
        (!keeps_wall_clearance(world, MovingShape::agent(radius), grasped.agent, wall_clearance) ||
        !path_keeps_wall_clearance(world, MovingShape::carrying(radius, scene.body_index(old.object), old.offset),
                                   carry.agent_path, wall_clearance)))
      continue;

    ManipulationState state;
    state.configuration = configurations[site.cut];
    state.plan = plan;
    state.plan.segments.resize(site.cut);
    if ((grasped.agent - at_pick.agent).norm() < 1e-9) {
      for (int r = site.cut; r < site.first; ++r) state.plan.append(plan.segments[r]);
    } else {
      if (!screen(state.configuration.agent, grasped.agent)) continue;
      world.set_configuration(state.configuration);
      RrtParameters rrt = params.pick_path;
      rrt.seed = rng();
      rrt.stop = deadline.stop_condition();
      const PathResult reach =
          plan_agent_path(world, state.configuration.agent, grasped.agent, 0, rrt);
      if (!reach.found || !commit_transit(state, scene, reach.waypoints).empty()) continue;
    }
    state.plan.append(std::move(carry));
    state.configuration = configurations[site.last + 1];  // the body where the old run left it
    state.configuration.agent = site.object_path.back() - old.offset;
    return state;
  }
  return std::nullopt;
}

/// `state` (the plan up to the merged carry), a transit to where the old plan went on after the
/// site, and the rest of the old plan; nothing when there is no such transit or the result does
/// not validate.
std::optional<Plan> rejoined(const Scene& scene, World& world, const Plan& plan,
                             const MergeSite& site, const SegmanParameters& params,
                             std::mt19937_64& rng, ManipulationState state,
                             const Deadline& deadline) {
  // The old plan went on from the end of the transit after the site (the next grasp), or from
  // the start of the next segment. A plan that ends in a transit needs nothing after the merge.
  const int size = static_cast<int>(plan.segments.size());
  int rest = site.last + 1;
  std::optional<Vec2> rejoin;
  if (rest < size && plan.segments[rest].kind == Kind::Transit) {
    if (rest + 1 < size) rejoin = plan.segments[rest].agent_path.back();
    ++rest;
  } else if (rest < size) {
    rejoin = plan.segments[rest].agent_path.front();
  }
  if (rejoin && (*rejoin - state.configuration.agent).norm() > 1e-9) {
    world.set_configuration(state.configuration);
    RrtParameters rrt = params.pick_path;
    rrt.seed = rng();
    rrt.stop = deadline.stop_condition();
    const PathResult transit = plan_agent_path(world, state.configuration.agent, *rejoin, 0, rrt);
    if (!transit.found || !commit_transit(state, scene, transit.waypoints).empty())
      return std::nullopt;
  }
  for (int k = rest; k < size; ++k) state.plan.append(plan.segments[k]);
  if (!validate_plan(scene, state.plan).valid) return std::nullopt;
  return std::move(state.plan);
}

}  // namespace

MergeCounts merge_pick_and_places(const Scene& scene, World& world, Plan& plan,
                                  const SegmanParameters& params, std::mt19937_64& rng,
                                  const Deadline& deadline) {
  MergeCounts counts;
  for (int a = 0;; ++a) {
    const std::vector<int> transfers = transfer_indices(plan);
    const int size = static_cast<int>(transfers.size());
    if (a + 1 >= size) break;
    // The run of pick-and-places of the same body from `a` on.
    const std::string& object = plan.segments[transfers[a]].object;
    int run_end = a;
    while (run_end + 1 < size && plan.segments[transfers[run_end + 1]].object == object)
      ++run_end;
    if (run_end == a) continue;
    const std::vector<Configuration> configurations = configurations_along(scene, plan);
    // Every site from `a` starts its reach in the same configuration: one grid screens the new
    // reaches of all of them (built on first use, ~12 ms).
    std::optional<ReachabilityGrid> grid;
    const TransitScreen screen = [&](const Vec2& from, const Vec2& to) {
      if (!grid) {
        world.set_configuration(configurations[reach_start(plan, transfers[a])]);
        grid.emplace(world, 0, params.reachability_cell);
      }
      return grid->may_connect(from, to);
    };
    for (int b = run_end; b > a; --b) {
      if (deadline.expired()) return counts;
      ++counts.attempts;
      const MergeSite site = merge_site(scene, plan, transfers[a], transfers[b]);
      std::optional<Plan> merged;
      if (std::optional<ManipulationState> state =
              recarried(scene, world, plan, configurations, site, params, rng, screen, deadline))
        merged = rejoined(scene, world, plan, site, params, rng, std::move(*state), deadline);
      if (!merged) continue;
      spdlog::debug("merging: pick-and-places {}..{} of '{}' made one", a, b, object);
      plan = std::move(*merged);
      ++counts.merged;
      break;
    }
  }
  return counts;
}

}  // namespace segman
