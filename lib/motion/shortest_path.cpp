#include "motion/shortest_path.hpp"


#include "manipulation_plan/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>

namespace segman {

namespace {

/// Points this close to a polygon's side count as on it, metres: far below any tolerance of the
/// validator, far above the rounding of the sums that place the sides.
constexpr double kOnSide = 1e-9;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// A polygon prepared for the search: outward unit normals and offsets of its sides (inside:
/// n . x < c for every side).
struct Obstacle {
  const ConvexPolygon* polygon = nullptr;
  std::vector<Vec2> normals;
  std::vector<double> offsets;

  explicit Obstacle(const ConvexPolygon& p) : polygon(&p) {
    const auto& v = p.vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vec2 edge = v[(i + 1) % v.size()] - v[i];
      const Vec2 n = Vec2(edge.y(), -edge.x()).normalized();
      normals.push_back(n);
      offsets.push_back(n.dot(v[i]));
    }
  }

  /// Depth of q inside (> 0) or its distance to the nearest side's line outside (<= 0), and
  /// that side.
  std::pair<double, std::size_t> depth(const Vec2& q) const {
    double depth = std::numeric_limits<double>::infinity();
    std::size_t side = 0;
    for (std::size_t i = 0; i < normals.size(); ++i) {
      const double d = offsets[i] - normals[i].dot(q);
      if (d < depth) {
        depth = d;
        side = i;
      }
    }
    return {depth, side};
  }
  bool strictly_contains(const Vec2& q) const {
    if ((q.array() <= polygon->lower.array()).any() || (q.array() >= polygon->upper.array()).any())
      return false;
    return depth(q).first > kOnSide;
  }

  /// Whether the open segment p-q passes through the interior (Cyrus-Beck clipping against the
  /// interior shrunk by kOnSide: grazing a side or a vertex is not entering).
  bool blocks(const Vec2& p, const Vec2& q) const {
    const Vec2 lo = p.cwiseMin(q), hi = p.cwiseMax(q);
    if ((hi.array() <= polygon->lower.array()).any() || (lo.array() >= polygon->upper.array()).any())
      return false;
    const Vec2 d = q - p;
    double t0 = 0.0, t1 = 1.0;
    for (std::size_t i = 0; i < normals.size(); ++i) {
      const double room = offsets[i] - kOnSide - normals[i].dot(p);  // inside while t * rate < room
      const double rate = normals[i].dot(d);
      if (std::abs(rate) < 1e-15) {
        if (room <= 0.0) return false;
        continue;
      }
      const double t = room / rate;
      if (rate > 0.0)
        t1 = std::min(t1, t);
      else
        t0 = std::max(t0, t);
      if (t0 >= t1) return false;
    }
    return t1 - t0 > 1e-12;
  }
};

/// A node of the visibility graph: a polygon vertex (with its neighbours on the polygon, for the
/// tangency test) or an endpoint (no polygon).
struct Node {
  Vec2 at;
  bool vertex = false;
  Vec2 before = Vec2::Zero(), after = Vec2::Zero();
};

/// A shortest path bends only at polygon vertices it is tangent to: leaving or reaching vertex
/// `node` from `other`, both polygon neighbours of the vertex lie on one side of the line.
bool tangent(const Node& node, const Vec2& other) {
  if (!node.vertex) return true;
  const Vec2 direction = node.at - other;
  const double a = cross(direction, node.before - node.at);
  const double b = cross(direction, node.after - node.at);
  return a * b >= -1e-18;
}

/// Distance from `p` to the box [lower, upper] (0 inside).
double box_distance(const Vec2& p, const Vec2& lower, const Vec2& upper) {
  return (p.cwiseMax(lower).cwiseMin(upper) - p).norm();
}

/// Whether some point of the box [lower, upper] is within `length` of start and goal together;
/// dist(start, box) + dist(goal, box) is at most that sum at any point of the box.
bool within_reach(const Vec2& lower, const Vec2& upper, const Vec2& start, const Vec2& goal,
                  double length) {
  return box_distance(start, lower, upper) + box_distance(goal, lower, upper) <= length;
}

/// A way out of every obstacle containing `point`, through the nearest side each time; nothing
/// when it does not get out in a few steps (obstacles nested around the point).
std::optional<std::vector<Vec2>> leave(const std::vector<Obstacle>& obstacles, const Vec2& point) {
  std::vector<Vec2> way{point};
  for (int step = 0; step < 4; ++step) {
    const Obstacle* inside = nullptr;
    for (const Obstacle& o : obstacles)
      if (o.strictly_contains(way.back())) {
        inside = &o;
        break;
      }
    if (!inside) return way;
    const auto [depth, side] = inside->depth(way.back());
    way.push_back(way.back() + (depth + 2 * kOnSide) * inside->normals[side]);
  }
  return std::nullopt;
}

}  // namespace

namespace {

/// `polygon` with its last vertices dropped where they repeat the first, and its bounds; nothing
/// when fewer than 3 vertices remain.
std::optional<ConvexPolygon> closed(ConvexPolygon polygon) {
  while (polygon.vertices.size() > 1 && (polygon.vertices.front() - polygon.vertices.back()).norm() <= kOnSide)
    polygon.vertices.pop_back();
  if (polygon.vertices.size() < 3) return std::nullopt;
  polygon.lower = polygon.upper = polygon.vertices.front();
  for (const Vec2& v : polygon.vertices) {
    polygon.lower = polygon.lower.cwiseMin(v);
    polygon.upper = polygon.upper.cwiseMax(v);
  }
  return polygon;
}

/// inscribed_polygon for the general form: the core polygon (turned into the world frame) moved
/// inwards by what the shrink takes beyond the skin, each vertex's arc of the remaining skin
/// replaced by chords of sagitta at most `sag` (vertices on the arc).
std::optional<ConvexPolygon> inscribed_convex(const RoundedBox& shape, double shrink, double sag) {
  std::vector<Vec2> core;
  for (const Vec2& v : core_vertices(shape))
    if (core.empty() || (v - core.back()).norm() > kOnSide) core.push_back(v);
  while (core.size() > 1 && (core.front() - core.back()).norm() <= kOnSide) core.pop_back();
  const double radius = std::max(0.0, shape.corner_radius - shrink);
  const double inward = std::max(0.0, shrink - shape.corner_radius);
  const std::size_t n = core.size();
  ConvexPolygon polygon;
  if (n == 1) {  // a disc: the point grown by the radius
    if (!(radius > 0.0)) return std::nullopt;
    const int chords = std::max(3, static_cast<int>(std::ceil(std::numbers::pi / std::acos(1.0 - std::min(1.0, sag / radius)))));
    for (int k = 0; k < chords; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / chords;
      polygon.vertices.push_back(core[0] + radius * Vec2(std::cos(angle), std::sin(angle)));
    }
  } else {
    if (n < 3) return std::nullopt;  // a segment core: leaving the obstacle out keeps a lower bound
    std::vector<Vec2> normals(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 e = core[(i + 1) % n] - core[i];
      normals[i] = Vec2(e.y(), -e.x()).normalized();  // outward, counter-clockwise polygon
    }
    std::vector<Vec2> moved(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& a = normals[(i + n - 1) % n];
      const Vec2& b = normals[i];
      moved[i] = core[i] - inward * (a + b) / (1.0 + a.dot(b));
    }
    // An edge that flipped: the shrink swallowed it; the obstacle is left out (still a bound).
    for (std::size_t i = 0; i < n; ++i)
      if ((moved[(i + 1) % n] - moved[i]).dot(core[(i + 1) % n] - core[i]) <= 0.0) return std::nullopt;
    for (std::size_t i = 0; i < n; ++i) {
      const double from = std::atan2(normals[(i + n - 1) % n].y(), normals[(i + n - 1) % n].x());
      double span = std::atan2(normals[i].y(), normals[i].x()) - from;
      while (span < 0.0) span += 2.0 * std::numbers::pi;
      int chords = 1;
      if (radius > sag) chords = std::max(1, static_cast<int>(std::ceil(span / (2.0 * std::acos(1.0 - sag / radius)))));
      const int points = radius > 0.0 ? chords + 1 : 1;
      for (int k = 0; k < points; ++k) {
        const double angle = from + span * k / chords;
        const Vec2 p = moved[i] + radius * Vec2(std::cos(angle), std::sin(angle));
        if (polygon.vertices.empty() || (p - polygon.vertices.back()).norm() > kOnSide) polygon.vertices.push_back(p);
      }
    }
  }
  return closed(std::move(polygon));
}

/// The polygon round the core rectangle [center - core_half, center + core_half] whose corners
/// follow arcs of `radius` with `chords` pieces per quarter: vertices on the arcs (`tangent`
/// false: inscribed), or where tangents to them meet (`tangent` true: enclosing, the sides' lines
/// among the tangents). Nothing when it has fewer than three distinct vertices.
std::optional<ConvexPolygon> rounded_polygon(const Vec2& center, const Vec2& core_half, double radius,
                                             int chords, bool tangent) {
  const double step = std::numbers::pi / 2 / chords;
  const double out = tangent ? radius / std::cos(step / 2) : radius;
  ConvexPolygon polygon;
  const Vec2 corners[4] = {{core_half.x(), -core_half.y()},
                           {core_half.x(), core_half.y()},
                           {-core_half.x(), core_half.y()},
                           {-core_half.x(), -core_half.y()}};
  for (int c = 0; c < 4; ++c) {
    const double first = std::numbers::pi / 2 * (c - 1);  // -90, 0, 90, 180 degrees
    const int points = radius > 0.0 ? (tangent ? chords : chords + 1) : 1;
    for (int k = 0; k < points; ++k) {
      const double angle = first + step * (k + (tangent ? 0.5 : 0.0));
      const Vec2 p = center + corners[c] + out * Vec2(std::cos(angle), std::sin(angle));
      if (polygon.vertices.empty() || (p - polygon.vertices.back()).norm() > kOnSide)
        polygon.vertices.push_back(p);
    }
  }
  return closed(std::move(polygon));
}

}  // namespace

std::optional<ConvexPolygon> inscribed_polygon(const RoundedBox& box, double shrink, double sag) {
  if (!(sag > 0.0)) throw std::invalid_argument("inscribed_polygon: the sagitta must be positive");
  if (!is_axis_aligned(box)) return inscribed_convex(box, shrink, sag);
  // The shrunk box: the corner radius gives way first, then the core.
  const double radius = std::max(0.0, box.corner_radius - shrink);
  const Vec2 core_half =
      (box.size / 2).array() - box.corner_radius - std::max(0.0, shrink - box.corner_radius);
  if ((core_half.array() < 0.0).any() || ((core_half.array() <= 0.0).all() && radius <= 0.0))
    return std::nullopt;
  // Chords of a quarter arc: one spanning angle a sags by r (1 - cos(a / 2)).
  int chords = 1;
  if (radius > sag) {
    const double span = 2.0 * std::acos(1.0 - sag / radius);
    chords = std::max(1, static_cast<int>(std::ceil(std::numbers::pi / 2 / span)));
  }
  return rounded_polygon(box.center, core_half, radius, chords, false);
}

std::optional<ConvexPolygon> enclosing_polygon(const RoundedBox& box, double sag) {
  if (!(sag > 0.0)) throw std::invalid_argument("enclosing_polygon: the sagitta must be positive");
  // A turned shape: the polygon inscribed in it grown by the sagitta lies at least its skin from
  // the core, so it contains the shape, and within `sag` of it.
  if (!is_axis_aligned(box)) return inscribed_convex(box, -sag, sag);
  const double radius = box.corner_radius;
  const Vec2 core_half = (box.size / 2).array() - radius;
  // Tangents at angles a apart meet at radius / cos(a / 2): that is at most radius + sag.
  int chords = 1;
  if (radius > 0.0) {
    const double span = 2.0 * std::acos(radius / (radius + sag));
    chords = std::max(1, static_cast<int>(std::ceil(std::numbers::pi / 2 / span)));
  }
  return rounded_polygon(box.center, core_half, radius, chords, true);
}

std::optional<RoundedBox> grown_box(const RoundedBox& box, double by) {
  if (!is_axis_aligned(box)) {  // a turned shape grows or shrinks by its skin
    if (box.corner_radius + by < 0.0) return std::nullopt;
    return grown(box, by);
  }
  const double radius = std::max(0.0, box.corner_radius + by);
  const Vec2 core_half = (box.size / 2).array() - box.corner_radius + std::min(0.0, box.corner_radius + by);
  if ((core_half.array() < 0.0).any() || ((core_half.array() <= 0.0).all() && radius <= 0.0))
    return std::nullopt;
  return RoundedBox{box.center, 2 * (core_half.array() + radius).matrix(), radius};
}

PolygonPath shortest_path_among(const std::vector<ConvexPolygon>& polygons, const Vec2& lower,
                                const Vec2& upper, const Vec2& start, const Vec2& goal,
                                InsideEndpoint inside, double max_length) {
  PolygonPath path;
  if (start == goal) {
    path.found = true;
    path.points = {start};
    return path;
  }
  std::vector<Obstacle> obstacles;
  obstacles.reserve(polygons.size());
  for (const ConvexPolygon& p : polygons) {
    if (!within_reach(p.lower, p.upper, start, goal, max_length)) continue;
    Obstacle o(p);
    if (inside == InsideEndpoint::Ignore && (o.strictly_contains(start) || o.strictly_contains(goal)))
      continue;
    obstacles.push_back(std::move(o));
  }
  // The endpoints the graph search connects: the given ones, or where the ways out of the
  // obstacles around them end.
  std::vector<Vec2> head{start}, tail{goal};
  if (inside == InsideEndpoint::Leave) {
    auto out_of_start = leave(obstacles, start);
    auto out_of_goal = leave(obstacles, goal);
    if (!out_of_start || !out_of_goal) return path;
    head = std::move(*out_of_start);
    tail = std::move(*out_of_goal);
    std::reverse(tail.begin(), tail.end());
  }
  const auto visible = [&obstacles](const Vec2& p, const Vec2& q) {
    return std::none_of(obstacles.begin(), obstacles.end(),
                        [&](const Obstacle& o) { return o.blocks(p, q); });
  };

  std::vector<Node> nodes{{head.back()}, {tail.front()}};
  const Vec2 from = head.back(), to = tail.front();
  if (!visible(from, to)) {
    for (const Obstacle& o : obstacles) {
      const auto& v = o.polygon->vertices;
      for (std::size_t i = 0; i < v.size(); ++i) {
        if ((v[i].array() < lower.array()).any() || (v[i].array() > upper.array()).any()) continue;
        if (std::any_of(obstacles.begin(), obstacles.end(),
                        [&](const Obstacle& other) { return other.strictly_contains(v[i]); }))
          continue;
        nodes.push_back({v[i], true, v[(i + v.size() - 1) % v.size()], v[(i + 1) % v.size()]});
      }
    }
  }
  // A* over the visibility graph, edges tested lazily: only when they would improve a node.
  const std::size_t n = nodes.size();
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  std::vector<double> cost(n, kInfinity);
  std::vector<std::size_t> parent(n, 0);
  std::vector<char> closed(n, 0);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[0] = 0.0;
  open.push({(to - from).norm(), 0});
  while (!open.empty()) {
    const std::size_t u = open.top().second;
    open.pop();
    if (closed[u]) continue;
    closed[u] = 1;
    if (u == 1) break;
    for (std::size_t v = 1; v < n; ++v) {
      if (closed[v]) continue;
      const double through = cost[u] + (nodes[v].at - nodes[u].at).norm();
      if (through >= cost[v] || through + (to - nodes[v].at).norm() >= cost[1]) continue;
      if (!tangent(nodes[u], nodes[v].at) || !tangent(nodes[v], nodes[u].at)) continue;
      if (!visible(nodes[u].at, nodes[v].at)) continue;
      cost[v] = through;
      parent[v] = u;
      open.push({through + (to - nodes[v].at).norm(), v});
    }
  }
  if (!closed[1]) return path;
  std::vector<Vec2> middle;
  for (std::size_t v = 1; v != 0; v = parent[v]) middle.push_back(nodes[v].at);
  middle.push_back(nodes[0].at);
  std::reverse(middle.begin(), middle.end());
  path.points = head;
  path.points.insert(path.points.end(), middle.begin() + 1, middle.end() - 1);
  path.points.insert(path.points.end(), tail.begin(), tail.end());
  path.found = true;
  path.length = path_length(path.points);
  return path;
}

SegmentSpace segment_space(const Scene& scene, const Configuration& before, const Segment& segment) {
  SegmentSpace space;
  space.lower = Vec2::Constant(-std::numeric_limits<double>::infinity());
  space.upper = Vec2::Constant(std::numeric_limits<double>::infinity());
  for (const RoundedBox& m : moving_shapes(scene, segment)) {
    if (is_axis_aligned(m)) {
      space.lower = space.lower.cwiseMax(scene.arena_min - m.center + m.size / 2);
      space.upper = space.upper.cwiseMin(scene.arena_max - m.center - m.size / 2);
    } else {  // the reference point's room: the arena less the moving shape's exact extents
      const Bounds extent = shape_bounds(m);
      space.lower = space.lower.cwiseMax(scene.arena_min - extent.lower);
      space.upper = space.upper.cwiseMin(scene.arena_max - extent.upper);
    }
  }
  for (const SegmentObstacle& o : segment_obstacles(scene, before, segment))
    space.obstacles.push_back(o.obstacle);
  return space;
}

PolygonPath shortest_path_in(const SegmentSpace& space, const Vec2& start, const Vec2& goal,
                             const ShortestPathParameters& parameters, double max_length) {
  std::vector<ConvexPolygon> polygons;
  polygons.reserve(space.obstacles.size());
  for (const RoundedBox& box : space.obstacles) {
    const Bounds bounds = shape_bounds(box);
    if (!within_reach(bounds.lower, bounds.upper, start, goal, max_length)) continue;
    if (parameters.enclose) {
      if (const auto grown = grown_box(box, -parameters.shrink))
        if (auto polygon = enclosing_polygon(*grown, parameters.sag)) polygons.push_back(std::move(*polygon));
    } else if (auto polygon = inscribed_polygon(box, parameters.shrink, parameters.sag)) {
      polygons.push_back(std::move(*polygon));
    }
  }
  const Vec2 slack = Vec2::Constant(parameters.arena_slack);
  return shortest_path_among(polygons, space.lower - slack, space.upper + slack, start, goal,
                             parameters.inside, max_length);
}

PolygonPath shortest_path_keeping(const SegmentSpace& space, const Vec2& start, const Vec2& goal,
                                  double clearance) {
  std::vector<double> ladder{clearance};
  if (clearance > 0.0) ladder.push_back(0.0);
  for (const double kept : ladder) {
    ShortestPathParameters keeping = ShortestPathParameters::clearance_keeping();
    keeping.shrink = -kept;  // enclosing polygons of the boxes grown by `kept`
    if (PolygonPath path = shortest_path_in(space, start, goal, keeping); path.found) return path;
  }
  return shortest_path_in(space, start, goal, ShortestPathParameters::candidate());
}

double agent_path_lower_bound(const Scene& scene, const Plan& plan, double margin_m) {
  const std::vector<Configuration> along = configurations_along(scene, plan);
  double bound = 0.0;
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const Segment& segment = plan.segments[k];
    if (segment.agent_path.size() < 2) continue;
    const Vec2& start = segment.agent_path.front();
    const Vec2& goal = segment.agent_path.back();
    SegmentSpace space = segment_space(scene, along[k], segment);
    ShortestPathParameters parameters = ShortestPathParameters::lower_bound();
    if (margin_m > 0.0) {
      // Each obstacle grown by what a path must keep from it; inscribed polygons stay inside.
      const std::vector<double> kept =
          obstacle_clearances(segment_obstacles(scene, along[k], segment), segment.agent_path, margin_m);
      std::vector<RoundedBox> grown;
      for (std::size_t i = 0; i < space.obstacles.size(); ++i)
        if (const auto box = grown_box(space.obstacles[i], kept[i])) grown.push_back(*box);
      space.obstacles = std::move(grown);
      parameters.shrink = 0.0;
    }
    // The segment's own path avoids the obstacles: no shorter one leaves its ellipse.
    const PolygonPath shortest =
        shortest_path_in(space, start, goal, parameters, path_length(segment.agent_path) + 1e-6);
    bound += shortest.found ? shortest.length : (goal - start).norm();
  }
  return bound;
}

}  // namespace segman
