#include "planner/regrasp_route.hpp"

#include "motion/reachability_grid.hpp"
#include "optimization/grasp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <queue>
#include <unordered_map>

namespace segman {

namespace {

constexpr float kUnreached = std::numeric_limits<float>::infinity();
constexpr int kSteps[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};

/// The object's places on the lattice and what is known of each, computed on first use.
class PlaceLattice {
 public:
  PlaceLattice(const World& world, int object, double step, BodyMask passable)
      : world_(world), object_(object), step_(step), start_(world.body_position(object)),
        passable_(passable) {
    const Scene& scene = world.scene();
    i0_ = static_cast<int>(std::ceil((scene.arena_min.x() - start_.x()) / step));
    j0_ = static_cast<int>(std::ceil((scene.arena_min.y() - start_.y()) / step));
    nx_ = static_cast<int>(std::floor((scene.arena_max.x() - start_.x()) / step)) - i0_ + 1;
    ny_ = static_cast<int>(std::floor((scene.arena_max.y() - start_.y()) / step)) - j0_ + 1;
    object_free_.assign(static_cast<std::size_t>(std::max(0, nx_ * ny_)), -1);
  }

  int size() const { return nx_ * ny_; }
  int width() const { return nx_; }
  int height() const { return ny_; }
  int id(int i, int j) const { return j * nx_ + i; }
  /// Lattice indices of the object's start.
  int start_id() const { return id(-i0_, -j0_); }
  Vec2 place(int id) const {
    return start_ + step_ * Vec2(id % nx_ + i0_, id / nx_ + j0_);
  }
  /// The place nearest `p` (clamped into the lattice).
  int nearest(const Vec2& p) const {
    const Vec2 g = (p - start_) / step_;
    const int i = std::clamp(static_cast<int>(std::lround(g.x())) - i0_, 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>(std::lround(g.y())) - j0_, 0, ny_ - 1);
    return id(i, j);
  }
  bool object_free(int id) {
    if (object_free_[id] < 0) object_free_[id] = !world_.body_collides(object_, place(id), passable_);
    return object_free_[id] == 1;
  }

 private:
  const World& world_;
  int object_;
  double step_;
  Vec2 start_;
  BodyMask passable_;
  int i0_ = 0, j0_ = 0, nx_ = 0, ny_ = 0;
  std::vector<signed char> object_free_;  ///< -1 unknown, 0 collides, 1 free
};

/// The object's wall-and-body distance to `goal` over the lattice (8-connected Dijkstra from the
/// places within a step of the goal, each starting at its distance to the goal).
std::vector<float> distances_to_goal(PlaceLattice& lattice, const Vec2& goal, double step) {
  std::vector<float> distance(lattice.size(), kUnreached);
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const int centre = lattice.nearest(goal);
  const int ci = centre % lattice.width(), cj = centre / lattice.width();
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      const int i = ci + di, j = cj + dj;
      if (i < 0 || j < 0 || i >= lattice.width() || j >= lattice.height()) continue;
      const int id = lattice.id(i, j);
      if (!lattice.object_free(id)) continue;
      distance[id] = static_cast<float>((lattice.place(id) - goal).norm());
      open.emplace(distance[id], id);
    }
  while (!open.empty()) {
    const auto [d, id] = open.top();
    open.pop();
    if (d > distance[id]) continue;
    const int i = id % lattice.width(), j = id / lattice.width();
    for (const auto& s : kSteps) {
      const int ni = i + s[0], nj = j + s[1];
      if (ni < 0 || nj < 0 || ni >= lattice.width() || nj >= lattice.height()) continue;
      const int n = lattice.id(ni, nj);
      const float nd = d + static_cast<float>(step * std::hypot(s[0], s[1]));
      if (nd >= distance[n] || !lattice.object_free(n)) continue;
      distance[n] = nd;
      open.emplace(nd, n);
    }
  }
  return distance;
}

/// The grasp offsets (agent - object origin) of `object`: every candidate grasp, wherever a wall
/// is (the lattice search decides where each is free); near duplicates merged.
std::vector<Vec2> grasp_offsets(const World& world, int object, const Vec2& agent) {
  const Vec2 at = world.body_position(object);
  std::vector<Vec2> offsets;
  for (const Vec2& grasp : grasp_candidates(world, object, world.scene().agent.radius, agent,
                                            std::numeric_limits<double>::infinity())) {
    const Vec2 offset = grasp - at;
    if (std::none_of(offsets.begin(), offsets.end(),
                     [&](const Vec2& o) { return (o - offset).norm() < 1e-3; }))
      offsets.push_back(offset);
  }
  return offsets;
}


/// The search of plan_regrasp_route (towards `goal`, with its heuristic) or of route_to_a_place
/// (no goal: Dijkstra, ended by the first state `accept` takes); `weight` multiplies the heuristic.
RegraspRoute search_route(const World& world, int object, const Vec2& agent,
                          const std::optional<Vec2>& goal, const PlaceTest& accept,
                          const RegraspRouteParameters& params,
                          const std::function<bool()>& should_stop, BodyMask passable,
                          float weight) {
  RegraspRoute route;
  const double step = params.lattice_step;
  const double radius = world.scene().agent.radius;
  const BodyMask held = body_bit(object) | passable;  // the disc ignores these
  PlaceLattice lattice(world, object, step, passable);
  if (lattice.size() <= 0) {
    route.failure = "the object lies outside the arena";
    return route;
  }
  const std::vector<Vec2> sides = grasp_offsets(world, object, agent);
  const int n_sides = static_cast<int>(sides.size());
  if (n_sides == 0 || n_sides > 32) {
    route.failure = "the object has no grasp sides the search can track";
    return route;
  }
  // Without a goal, no heuristic, and every place is a candidate.
  const std::vector<float> to_goal = goal ? distances_to_goal(lattice, *goal, step)
                                          : std::vector<float>(lattice.size(), 0.0f);
  const int start = lattice.start_id();
  if (goal && to_goal[start] == kUnreached) {
    route.failure = "the object has no lattice route to the goal with the agent left out";
    return route;
  }

  // Per place and side, whether the agent disc is free there: -1 unknown, 0 no, 1 yes.
  std::vector<signed char> agent_free(static_cast<std::size_t>(lattice.size()) * n_sides, -1);
  const auto agent_ok = [&](int id, int side) {
    signed char& known = agent_free[static_cast<std::size_t>(id) * n_sides + side];
    if (known < 0) known = !world.disc_collides(lattice.place(id) + sides[side], radius, held);
    return known == 1;
  };
  // A carry between two places at a fixed side: both ends (known free) and the middle.
  const auto carry_ok = [&](const Vec2& from, const Vec2& to, int side) {
    const Vec2 middle = 0.5 * (from + to);
    return !world.body_collides(object, middle, passable) &&
           !world.disc_collides(middle + sides[side], radius, held);
  };
  // Per place, which sides the agent can get between (a bit mask per side), on first use.
  const BodyPlaceReachability reachability(world, object, step, passable);
  std::unordered_map<int, std::vector<std::uint32_t>> connected;
  const auto side_links = [&](int id) -> const std::vector<std::uint32_t>& {
    auto found = connected.find(id);
    if (found != connected.end()) return found->second;
    ++route.places_flooded;
    const Vec2 p = lattice.place(id);
    std::vector<Vec2> grasps;
    std::vector<int> which;  // side of each grasp
    for (int a = 0; a < n_sides; ++a)
      if (agent_ok(id, a)) {
        grasps.push_back(p + sides[a]);
        which.push_back(a);
      }
    const std::vector<std::uint32_t> joined = reachability.links_with_body_at(p, grasps);
    std::vector<std::uint32_t> links(n_sides, 0);
    for (std::size_t a = 0; a < grasps.size(); ++a)
      for (std::size_t b = 0; b < grasps.size(); ++b)
        if (joined[a] & (1u << b)) links[which[a]] |= 1u << which[b];
    return connected.emplace(id, std::move(links)).first->second;
  };

  const std::size_t states = static_cast<std::size_t>(lattice.size()) * n_sides;
  std::vector<float> cost(states, kUnreached);
  std::vector<std::int32_t> parent(states, -1);
  // Open entries: f, then -g (ties to the deeper state: fewer expansions across open ground),
  // then the state; a state >= `states` is the deferred regrasp of state - states, whose
  // reachability flood is paid only when the search gets to its cost (most routes need none).
  struct Item {
    float f, g;
    std::int32_t state;
    bool operator>(const Item& o) const { return f != o.f ? f > o.f : g < o.g; }
  };
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const std::int32_t n_states = static_cast<std::int32_t>(states);
  {
    // The agent starts wherever it is: every side it can get to with the object where it is.
    const Vec2 p = lattice.place(start);
    const ReachabilityGrid grid = reachability.with_body_at(p);
    for (int s = 0; s < n_sides; ++s) {
      if (!agent_ok(start, s) || !grid.may_connect(agent, p + sides[s])) continue;
      const std::int32_t state = static_cast<std::int32_t>(start * n_sides + s);
      cost[state] = 0.0f;
      open.push({weight * to_goal[start], 0.0f, state});
    }
  }
  if (open.empty()) {
    route.failure = "the agent reaches no side of the object where it is";
    route.no_side_reached = true;
    return route;
  }
  std::int32_t reached = -1;
  while (!open.empty()) {
    if (route.expansions % 256 == 0 && should_stop && should_stop()) {
      route.failure = "stopped";
      return route;
    }
    if (route.expansions >= params.max_expansions) {
      route.failure = "expansion limit (" + std::to_string(params.max_expansions) + ") reached";
      return route;
    }
    const Item top = open.top();
    open.pop();
    const bool regrasp = top.state >= n_states;
    const std::int32_t state = regrasp ? top.state - n_states : top.state;
    const int id = state / n_sides, side = state % n_sides;
    const float g = cost[state];
    if (top.g > g + 1e-6f) continue;  // a stale entry: the state was reached cheaper since
    const auto relax = [&](std::int32_t next, float next_cost, int next_id) {
      if (next_cost + 1e-6f >= cost[next]) return;
      cost[next] = next_cost;
      parent[next] = state;
      open.push({next_cost + weight * to_goal[next_id], next_cost, next});
    };
    if (regrasp) {
      const std::uint32_t links = side_links(id)[side];
      for (int other = 0; other < n_sides; ++other)
        if (links & (1u << other))
          relax(static_cast<std::int32_t>(id * n_sides + other),
                g + static_cast<float>(params.regrasp_cost), id);
      continue;
    }
    ++route.expansions;
    const Vec2 p = lattice.place(id);
    // The goal: the last carry goes straight from a place within a step of it.
    if (goal && (p - *goal).norm() <= 1.5 * step && !world.body_collides(object, *goal, passable) &&
        !world.disc_collides(*goal + sides[side], radius, held) && carry_ok(p, *goal, side)) {
      reached = state;
      break;
    }
    if (!goal && accept(p, p + sides[side])) {
      reached = state;
      break;
    }
    const int i = id % lattice.width(), j = id / lattice.width();
    for (const auto& s : kSteps) {
      const int ni = i + s[0], nj = j + s[1];
      if (ni < 0 || nj < 0 || ni >= lattice.width() || nj >= lattice.height()) continue;
      const int n = lattice.id(ni, nj);
      if (to_goal[n] == kUnreached || !lattice.object_free(n) || !agent_ok(n, side)) continue;
      if (!carry_ok(p, lattice.place(n), side)) continue;
      relax(static_cast<std::int32_t>(n * n_sides + side),
            g + static_cast<float>(step * std::hypot(s[0], s[1])), n);
    }
    const float regrasp_g = g + static_cast<float>(params.regrasp_cost);
    open.push({regrasp_g + weight * to_goal[id], g, state + n_states});
  }
  if (reached < 0) {
    route.failure = "no route the agent can push or pull the object along";
    return route;
  }

  // Back from the goal: a change of side at one place starts a new leg.
  std::vector<std::int32_t> chain;
  for (std::int32_t s = reached; s >= 0; s = parent[s]) chain.push_back(s);
  std::reverse(chain.begin(), chain.end());
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const int id = chain[k] / n_sides, side = chain[k] % n_sides;
    if (route.legs.empty() || sides[side] != route.legs.back().grasp_offset)
      route.legs.push_back({sides[side], {}});
    std::vector<Vec2>& path = route.legs.back().object_path;
    const Vec2 p = lattice.place(id);
    if (path.empty() || (path.back() - p).norm() > 1e-9) path.push_back(p);
  }
  std::vector<Vec2>& last = route.legs.back().object_path;
  if (goal && (last.back() - *goal).norm() > 1e-9) last.push_back(*goal);
  // A leg is its corners: a place on a straight line between its neighbours goes.
  for (RouteLeg& leg : route.legs) {
    std::vector<Vec2> corners;
    for (const Vec2& p : leg.object_path) {
      while (corners.size() >= 2) {
        const Vec2 a = corners.back() - corners[corners.size() - 2];
        const Vec2 b = p - corners.back();
        if (std::abs(a.x() * b.y() - a.y() * b.x()) > 1e-9 || a.dot(b) <= 0.0) break;
        corners.pop_back();
      }
      corners.push_back(p);
    }
    leg.object_path = std::move(corners);
  }
  // A leg of one place (a regrasp followed at once by another) carries nothing.
  std::erase_if(route.legs, [](const RouteLeg& leg) { return leg.object_path.size() < 2; });
  route.found = true;
  return route;
}

}  // namespace

RegraspRoute plan_regrasp_route(const World& world, int object, const Vec2& agent,
                                const Vec2& goal, const RegraspRouteParameters& params,
                                const std::function<bool()>& should_stop, BodyMask passable) {
  return search_route(world, object, agent, goal, {}, params, should_stop, passable, 1.0f);
}

RegraspRoute find_any_regrasp_route(const World& world, int object, const Vec2& agent,
                                    const Vec2& goal, const RegraspRouteParameters& params,
                                    const std::function<bool()>& should_stop, BodyMask passable) {
  return search_route(world, object, agent, goal, {}, params, should_stop, passable,
                      static_cast<float>(params.existence_heuristic_weight));
}

RegraspRoute route_to_a_place(const World& world, int object, const Vec2& agent,
                              const PlaceTest& accept, const RegraspRouteParameters& params,
                              const std::function<bool()>& should_stop, BodyMask passable) {
  return search_route(world, object, agent, std::nullopt, accept, params, should_stop, passable,
                      1.0f);
}

}  // namespace segman
