#include "motion/lattice_path.hpp"

#include "manipulation_plan/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

namespace segman {
namespace {

/// The validity rule of a motion from `a` to `b`: the states strictly between them at most
/// `step` apart grown by `margin`, and `b` itself (grown unless it is an endpoint of the query).
/// An edge of the start or the goal may instead keep the strict rule of a contact exit
/// (leaves_without_entering_walls, checked every contact_exit_check_step): an endpoint touching an object beside a wall (an
/// agent left on the box it placed, in a corridor 3 cm wider than itself) has no lattice point
/// within one cell whose edge's grown midpoint clears both, and the search never left it,
/// although the agent moves off freely. No contact exits (contact_exit_length 0), no such edges.
class MotionCheck {
 public:
  MotionCheck(const FreeSpace& space, const Vec2& start, const Vec2& goal, const RrtParameters& p)
      : space_(space), start_(start), goal_(goal), step_(p.check_step()),
        margin_(p.interior_margin()), endpoint_tolerance_(p.endpoint_tolerance),
        exit_step_(p.contact_exit_length > 0.0 ? p.contact_exit_check_step : 0.0),
        near_(p.motion_resolution) {}

  bool state_free(const Vec2& q) const {
    if (q == start_ || q == goal_) return space_.is_free(q, 0.0, endpoint_tolerance_);
    return space_.is_free(q, margin_, 0.0);
  }

  bool interior_free(const Vec2& a, const Vec2& b) const {
    const Vec2 delta = b - a;
    const int pieces = static_cast<int>(std::ceil(delta.norm() / step_));
    for (int k = 1; k < pieces; ++k)
      if (!space_.is_free(a + delta * (static_cast<double>(k) / pieces), margin_, 0.0)) return false;
    return true;
  }

  /// An edge of the lattice search: a lattice edge by interior_free, an endpoint's edge by it or
  /// by the contact-exit rule.
  bool edge_free(const Vec2& a, const Vec2& b) const {
    if (interior_free(a, b)) return true;
    if (exit_step_ <= 0.0) return false;
    if (a == start_)
      return leaves_without_entering_walls(space_, a, a, b, exit_step_, endpoint_tolerance_, near_);
    if (b == goal_)
      return leaves_without_entering_walls(space_, b, b, a, exit_step_, endpoint_tolerance_, near_);
    return false;
  }

  bool motion_free(const Vec2& a, const Vec2& b) const { return interior_free(a, b) && state_free(b); }

 private:
  const FreeSpace& space_;
  Vec2 start_, goal_;
  double step_, margin_, endpoint_tolerance_, exit_step_, near_;
};

/// Greedy shortcut: from each kept point, the farthest later point reachable by one valid
/// straight motion.
std::vector<Vec2> shortcut(const std::vector<Vec2>& path, const MotionCheck& check) {
  std::vector<Vec2> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !check.motion_free(path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace

LatticePath plan_lattice_path(const FreeSpace& space, const Vec2& start, const Vec2& goal,
                              const RrtParameters& parameters) {
  LatticePath result;
  const double h = parameters.lattice_cell;
  const Vec2 origin = space.lower();
  const int nx = std::max(1, static_cast<int>(std::floor((space.upper().x() - origin.x()) / h)));
  const int ny = std::max(1, static_cast<int>(std::floor((space.upper().y() - origin.y()) / h)));
  const int points = nx * ny;
  // Nodes 0 .. points-1 are lattice points (centres of the cells), `points` the start and
  // `points + 1` the goal.
  const int start_node = points, goal_node = points + 1;
  const auto position = [&](int n) {
    if (n == start_node) return start;
    if (n == goal_node) return goal;
    return Vec2(origin.x() + (n % nx + 0.5) * h, origin.y() + (n / nx + 0.5) * h);
  };
  const auto cell_of = [&](const Vec2& q, int& i, int& j) {
    i = std::clamp(static_cast<int>(std::floor((q.x() - origin.x()) / h)), 0, nx - 1);
    j = std::clamp(static_cast<int>(std::floor((q.y() - origin.y()) / h)), 0, ny - 1);
  };
  const MotionCheck check(space, start, goal, parameters);
  // Lattice validity, evaluated lazily: 0 unknown, 1 free, 2 blocked.
  std::vector<std::uint8_t> validity(static_cast<std::size_t>(points), 0);
  const auto point_free = [&](int n) {
    std::uint8_t& v = validity[static_cast<std::size_t>(n)];
    if (v == 0) v = check.state_free(position(n)) ? 1 : 2;
    return v == 1;
  };
  std::vector<double> cost(static_cast<std::size_t>(points + 2), std::numeric_limits<double>::infinity());
  std::vector<int> parent(static_cast<std::size_t>(points + 2), -1);
  std::vector<std::uint8_t> closed(static_cast<std::size_t>(points + 2), 0);
  using Entry = std::tuple<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto relax = [&](int from, int to, double length) {
    const double c = cost[static_cast<std::size_t>(from)] + length;
    if (c >= cost[static_cast<std::size_t>(to)]) return;
    cost[static_cast<std::size_t>(to)] = c;
    parent[static_cast<std::size_t>(to)] = from;
    open.push({c + (position(to) - goal).norm(), to});
  };
  cost[static_cast<std::size_t>(start_node)] = 0.0;
  open.push({(start - goal).norm(), start_node});
  int gi = 0, gj = 0;
  cell_of(goal, gi, gj);
  while (!open.empty()) {
    const int n = std::get<1>(open.top());
    open.pop();
    if (closed[static_cast<std::size_t>(n)]) continue;
    closed[static_cast<std::size_t>(n)] = 1;
    if (n == goal_node) break;
    if (result.expanded == parameters.lattice_max_points) return result;  // the cap: not exhausted
    if (parameters.stop && parameters.stop()) return result;             // the caller's deadline
    ++result.expanded;
    const Vec2 p = position(n);
    int ci = 0, cj = 0;
    cell_of(p, ci, cj);
    // The start joins the lattice points of its own and the surrounding cells; a lattice point
    // its 8 neighbours; the goal joins from the points of its own and the surrounding cells.
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int i = ci + di, j = cj + dj;
        if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
        const int m = i + j * nx;
        if (m == n || closed[static_cast<std::size_t>(m)] || !point_free(m)) continue;
        const Vec2 q = position(m);
        if (check.edge_free(p, q)) relax(n, m, (q - p).norm());
      }
    if (n != start_node && std::abs(ci - gi) <= 1 && std::abs(cj - gj) <= 1 &&
        check.edge_free(p, goal) && check.state_free(goal))
      relax(n, goal_node, (goal - p).norm());
  }
  if (!closed[static_cast<std::size_t>(goal_node)]) {
    result.exhausted = true;
    return result;
  }
  std::vector<Vec2> path;
  for (int n = goal_node; n >= 0; n = parent[static_cast<std::size_t>(n)]) path.push_back(position(n));
  std::reverse(path.begin(), path.end());
  result.found = true;
  result.waypoints = densify(shortcut(path, check), parameters.range);
  return result;
}

PathDisproof lattice_disproves_path(const FreeSpace& space, const Vec2& start, const Vec2& goal,
                                    const RrtParameters& parameters) {
  PathDisproof result;
  const Vec2 lower = space.lower();
  const Vec2 extent = space.upper() - lower;
  // Points lower + (i, j) h, i = 0..nx, j = 0..ny, reaching exactly the upper bound: every point
  // of the space then has a lattice point within h / 2 per axis.
  const int nx = std::max(1, static_cast<int>(std::ceil(extent.x() / parameters.disproof_cell)));
  const int ny = std::max(1, static_cast<int>(std::ceil(extent.y() / parameters.disproof_cell)));
  const long points = static_cast<long>(nx + 1) * (ny + 1);
  if (points > parameters.lattice_max_points) return result;
  const Vec2 h(extent.x() / nx, extent.y() / ny);
  const double radius = 0.5 * h.norm() * (1.0 + 1e-9);
  const auto nearest = [&](const Vec2& q) {
    const int i = std::clamp(static_cast<int>(std::lround((q.x() - lower.x()) / h.x())), 0, nx);
    const int j = std::clamp(static_cast<int>(std::lround((q.y() - lower.y()) / h.y())), 0, ny);
    return i + j * (nx + 1);
  };
  const auto position = [&](int n) {
    return Vec2(lower.x() + (n % (nx + 1)) * h.x(), lower.y() + (n / (nx + 1)) * h.y());
  };
  const int source = nearest(start), target = nearest(goal);
  // The start's and the goal's nearest points are open by construction (the caller checked both
  // ends): reaching the goal's is the answer, and not testing them spares a space whose bounds
  // take no tolerance.
  if (source == target) return result;
  // 0 unseen, 1 queued or expanded, 2 closed by the test.
  std::vector<std::uint8_t> state(static_cast<std::size_t>(points), 0);
  const auto open_point = [&](int n) {
    ++result.checked;
    return space.may_be_free_within(position(n), radius, parameters.endpoint_tolerance);
  };
  // Best-first towards the goal: where a path exists the search usually ends after a few points.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  const Vec2 target_position = position(target);
  state[static_cast<std::size_t>(source)] = 1;
  queue.push({(position(source) - target_position).norm(), source});
  while (!queue.empty()) {
    const int n = queue.top().second;
    queue.pop();
    if (parameters.stop && parameters.stop()) return result;
    const int ci = n % (nx + 1), cj = n / (nx + 1);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int i = ci + di, j = cj + dj;
        if ((di == 0 && dj == 0) || i < 0 || j < 0 || i > nx || j > ny) continue;
        const int m = i + j * (nx + 1);
        if (m == target) return result;
        std::uint8_t& s = state[static_cast<std::size_t>(m)];
        if (s != 0) continue;
        s = open_point(m) ? 1 : 2;
        if (s == 1) queue.push({(position(m) - target_position).norm(), m});
      }
  }
  result.disproved = true;
  return result;
}

}  // namespace segman
