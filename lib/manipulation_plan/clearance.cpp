#include "manipulation_plan/clearance.hpp"

#include "scene/input_error.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace segman {
namespace {

/// A point's distance to the axis-aligned rectangle [-half, half] (0 inside).
double rectangle_distance(const Vec2& p, const Vec2& half) {
  return (p.cwiseAbs() - half).cwiseMax(0.0).norm();
}

/// A point's distance to the segment a-b.
double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

/// The part of the segment a + t (b - a), t in [0, 1], inside the closed rectangle [-half, half]
/// (Liang-Barsky clipping): false when it misses the rectangle.
bool clip(const Vec2& a, const Vec2& b, const Vec2& half, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      // Inside while side * (a + t d) <= half.
      const double rate = side * d[axis];
      const double room = half[axis] - side * a[axis];
      if (rate == 0.0) {
        if (room < 0.0) return false;
        continue;
      }
      const double t = room / rate;
      if (rate > 0.0) t1 = std::min(t1, t);
      else t0 = std::max(t0, t);
    }
  }
  return t0 <= t1;
}

/// The lower bound of a shape's signed distance to a point of the axis-aligned box [lo, hi]:
/// the distance between that box and the shape's bounding box `bounds`.
double bounds_gap(const Vec2& lo, const Vec2& hi, const Bounds& bounds) {
  const Vec2 gap = (bounds.lower - hi).cwiseMax(lo - bounds.upper).cwiseMax(0.0);
  return gap.norm();
}

/// The signed distance of `p` to a convex shape in its general form (core polygon in the world
/// frame, grown by its skin): outside, the distance to the nearest core edge; inside, minus the
/// distance to the nearest edge's line.
double convex_signed_distance(const Vec2& p, const std::vector<Vec2>& core, double skin) {
  if (core.size() == 1) return (p - core[0]).norm() - skin;
  bool inside = core.size() >= 3;
  double outside = std::numeric_limits<double>::infinity(), depth = inside ? -std::numeric_limits<double>::infinity() : 0.0;
  for (std::size_t i = 0; i < core.size(); ++i) {
    const Vec2& a = core[i];
    const Vec2& b = core[(i + 1) % core.size()];
    outside = std::min(outside, point_segment_distance(p, a, b));
    const Vec2 e = b - a;
    if (e.norm() > 0.0) {
      const double side = (e.x() * (p - a).y() - e.y() * (p - a).x()) / e.norm();  // > 0: left, inside
      if (side < 0.0) inside = false;
      depth = std::max(depth, -side);
    }
  }
  return (inside ? depth : outside) - skin;
}

/// Whether the segments a-b and c-d cross or touch.
bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  // Collinear or touching: an endpoint of one on the other.
  return point_segment_distance(c, a, b) == 0.0 || point_segment_distance(d, a, b) == 0.0 ||
         point_segment_distance(a, c, d) == 0.0 || point_segment_distance(b, c, d) == 0.0;
}

/// `shape`'s core vertices (core_vertices) without repeats: a box whose core is a point or a
/// segment would otherwise have edges of no length.
std::vector<Vec2> distinct_core(const RoundedBox& shape) {
  std::vector<Vec2> core = core_vertices(shape);
  core.erase(std::unique(core.begin(), core.end()), core.end());
  while (core.size() > 1 && core.back() == core.front()) core.pop_back();
  return core;
}

/// segment_clearance for a convex shape in its general form (`core`: distinct_core, counter-
/// clockwise in the world frame, grown by `skin`), exactly. Where the segment crosses the core, the depth
/// max_i n_i . (p - v_i) over the edges' outward unit normals is convex and piecewise linear
/// along it, so its minimum lies at an end of the crossing part (Cyrus-Beck clipping) or where
/// two of the terms are equal; where it misses the core, the closest pair of a segment and a
/// convex polygon has an endpoint of one of them on the other.
double convex_segment_clearance(const Vec2& a, const Vec2& b, const std::vector<Vec2>& core,
                                double skin) {
  const Vec2 d = b - a;
  if (core.size() >= 3) {
    struct Term {
      double at_a, rate;  // n . (a - v) and n . d: the term is at_a + t rate
    };
    std::vector<Term> terms;
    terms.reserve(core.size());
    for (std::size_t i = 0; i < core.size(); ++i) {
      const Vec2 e = core[(i + 1) % core.size()] - core[i];
      const Vec2 n = Vec2(e.y(), -e.x()) / e.norm();  // outward for a counter-clockwise polygon
      terms.push_back({n.dot(a - core[i]), n.dot(d)});
    }
    double t0 = 0.0, t1 = 1.0;
    bool crosses = true;
    for (const Term& term : terms) {  // inside while at_a + t rate <= 0
      if (term.rate == 0.0) {
        if (term.at_a > 0.0) crosses = false;
      } else if (term.rate > 0.0) {
        t1 = std::min(t1, -term.at_a / term.rate);
      } else {
        t0 = std::max(t0, -term.at_a / term.rate);
      }
    }
    if (crosses && t0 <= t1) {
      const auto depth = [&](double t) {
        double worst = -std::numeric_limits<double>::infinity();
        for (const Term& term : terms) worst = std::max(worst, term.at_a + t * term.rate);
        return worst;
      };
      double best = std::min(depth(t0), depth(t1));
      for (std::size_t i = 0; i < terms.size(); ++i)
        for (std::size_t j = i + 1; j < terms.size(); ++j) {
          const double rate = terms[i].rate - terms[j].rate;
          if (rate == 0.0) continue;
          const double t = (terms[j].at_a - terms[i].at_a) / rate;
          if (t > t0 && t < t1) best = std::min(best, depth(t));
        }
      return best - skin;
    }
  }
  if (core.size() == 1) return point_segment_distance(core[0], a, b) - skin;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < core.size(); ++i) {
    const Vec2& v = core[i];
    const Vec2& w = core[(i + 1) % core.size()];
    if (core.size() == 2 && i == 1) break;  // a segment core has one edge
    if (segments_meet(a, b, v, w)) return -skin;
    best = std::min({best, point_segment_distance(a, v, w), point_segment_distance(b, v, w),
                     point_segment_distance(v, a, b)});
  }
  if (core.size() == 2) best = std::min(best, point_segment_distance(core[1], a, b));
  return best - skin;
}

}  // namespace

RoundedBox configuration_obstacle(const RoundedBox& fixed, const RoundedBox& moving) {
  if (is_axis_aligned(fixed) && is_axis_aligned(moving))
    return RoundedBox{fixed.center - moving.center, fixed.size + moving.size,
                      fixed.corner_radius + moving.corner_radius};
  // A moving disc (the agent: a rounded box whose core is a point) grows `fixed` by its radius,
  // whatever its form: no hull needed.
  if (moving.kind == ShapeKind::Disc ||
      (moving.kind == ShapeKind::Box && moving.size == Vec2::Constant(2 * moving.corner_radius))) {
    RoundedBox sum = grown(fixed, moving.corner_radius);
    sum.center -= moving.center;
    return sum;
  }
  // Turned boxes and polygons: the sum of the cores is the convex hull of every difference of
  // their vertices (both convex), grown by both skins. Vertices relative to the sum's centre.
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_2> differences, hull;
  for (const Vec2& f : core_vertices(fixed))
    for (const Vec2& m : core_vertices(moving)) {
      const Vec2 d = (f - fixed.center) - (m - moving.center);
      differences.emplace_back(d.x(), d.y());
    }
  CGAL::convex_hull_2(differences.begin(), differences.end(), std::back_inserter(hull));  // counter-clockwise
  std::vector<Vec2> vertices;
  for (const auto& p : hull) vertices.emplace_back(p.x(), p.y());
  return RoundedBox{fixed.center - moving.center, Vec2::Zero(), fixed.corner_radius + moving.corner_radius, 0.0,
                    ShapeKind::Polygon, std::move(vertices)};
}


double signed_distance(const Vec2& p, const RoundedBox& box) {
  if (!is_axis_aligned(box)) return convex_signed_distance(p, core_vertices(box), box.corner_radius);
  const Vec2 core_half = (box.size / 2).array() - box.corner_radius;
  const Vec2 q = (p - box.center).cwiseAbs() - core_half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - box.corner_radius;
}

double segment_clearance(const Vec2& a, const Vec2& b, const RoundedBox& box) {
  if (!is_axis_aligned(box)) return convex_segment_clearance(a, b, distinct_core(box), box.corner_radius);
  const Vec2 half = (box.size / 2).array() - box.corner_radius;
  const Vec2 p = a - box.center, q = b - box.center;
  double t0 = 0.0, t1 = 1.0;
  if (!clip(p, q, half, t0, t1)) {
    // Disjoint from the core: the closest pair of two convex polygons has a vertex of one of them.
    double d = std::min(rectangle_distance(p, half), rectangle_distance(q, half));
    for (const double sx : {-1.0, 1.0})
      for (const double sy : {-1.0, 1.0})
        d = std::min(d, point_segment_distance(Vec2(sx * half.x(), sy * half.y()), p, q));
    return d - box.corner_radius;
  }
  // Inside the core the depth max(|x| - hx, |y| - hy) is piecewise linear and convex along the
  // segment: its minimum is at an end of the clipped part, where x or y crosses 0, or where the
  // two terms are equal (four choices of signs).
  const Vec2 d = q - p;
  const auto depth_at = [&](double t) { return signed_distance(a + t * (b - a), box); };
  double best = std::min(depth_at(t0), depth_at(t1));
  const auto consider = [&](double t) {
    if (std::isfinite(t) && t > t0 && t < t1) best = std::min(best, depth_at(t));
  };
  for (int axis = 0; axis < 2; ++axis)
    if (d[axis] != 0.0) consider(-p[axis] / d[axis]);
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0}) {
      // sx x(t) - hx = sy y(t) - hy
      const double rate = sx * d.x() - sy * d.y();
      if (rate != 0.0) consider((half.x() - half.y() - sx * p.x() + sy * p.y()) / rate);
    }
  return best;
}

double path_clearance(const std::vector<Vec2>& path, const RoundedBox& box, double cap) {
  double best = cap;
  if (path.size() == 1) return std::min(cap, signed_distance(path.front(), box));
  // Once per path, not per edge: a turned shape's bounds and core cost sines and cosines.
  const Bounds bounds = shape_bounds(box);
  const bool turned = !is_axis_aligned(box);
  const std::vector<Vec2> core = turned ? distinct_core(box) : std::vector<Vec2>{};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 lo = path[i - 1].cwiseMin(path[i]), hi = path[i - 1].cwiseMax(path[i]);
    // The bounding boxes' gap bounds the distance from below only when they are apart.
    if (const double gap = bounds_gap(lo, hi, bounds); gap > 0.0 && gap >= best) continue;
    best = std::min(best, turned ? convex_segment_clearance(path[i - 1], path[i], core, box.corner_radius)
                                 : segment_clearance(path[i - 1], path[i], box));
  }
  return best;
}

std::vector<RoundedBox> moving_shapes(const Scene& scene, const Segment& segment) {
  const double r = scene.agent.radius;
  std::vector<RoundedBox> moving{{Vec2::Zero(), Vec2(2 * r, 2 * r), r}};
  const int carried =
      segment.kind == Segment::Kind::Transfer ? scene.body_index(segment.object) : -1;
  if (carried >= 0)
    for (const NamedBox& part : scene.bodies[carried].parts)
      moving.push_back(part_at(part, segment.offset));
  return moving;
}

std::vector<SegmentObstacle> segment_obstacles(const Scene& scene, const Configuration& before,
                                               const Segment& segment) {
  const std::vector<RoundedBox> moving = moving_shapes(scene, segment);
  const int carried =
      segment.kind == Segment::Kind::Transfer ? scene.body_index(segment.object) : -1;
  std::vector<SegmentObstacle> obstacles;
  for (std::size_t m = 0; m < moving.size(); ++m) {
    const int part = static_cast<int>(m) - 1;
    for (int w = 0; w < static_cast<int>(scene.walls.size()); ++w)
      obstacles.push_back({configuration_obstacle(scene.walls[w].box, moving[m]), true, w, part});
    for (int b = 0; b < static_cast<int>(scene.bodies.size()); ++b)
      if (b != carried)
        for (const NamedBox& fixed : scene.bodies[b].parts)
          obstacles.push_back({configuration_obstacle(part_at(fixed, before.bodies[b]), moving[m]), false, b, part});
  }
  return obstacles;
}

ContactBodies contact_bodies(const Scene& scene, const Plan& plan, std::size_t k) {
  ContactBodies contact;
  const auto transfer_of = [&](std::size_t j) {
    const Segment& s = plan.segments[j];
    return s.kind == Segment::Kind::Transfer ? scene.body_index(s.object) : -1;
  };
  if (k + 1 < plan.segments.size()) contact.grasped = transfer_of(k + 1);
  if (k > 0) contact.released = transfer_of(k - 1);
  return contact;
}

std::vector<double> obstacle_clearances(const std::vector<SegmentObstacle>& obstacles,
                                        const std::vector<Vec2>& path, double cap) {
  std::vector<double> clearances;
  clearances.reserve(obstacles.size());
  for (const SegmentObstacle& o : obstacles) clearances.push_back(path_clearance(path, o.obstacle, cap));
  return clearances;
}

PlanClearance plan_clearance(const Scene& scene, const Plan& plan) {
  /// How much deeper than at its grasp or release point an agent-body pair may come and still be
  /// a contact: the rounding of the distances, far below any tolerance. 1 um.
  constexpr double kContactSlack = 1e-6;
  PlanClearance result;
  const std::vector<Configuration> along = configurations_along(scene, plan);
  const auto moving_name = [&](const Segment& segment, int part) {
    return part < 0 ? std::string("agent") : "carried body " + quote(segment.object);
  };
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const Segment& segment = plan.segments[k];
    if (segment.agent_path.empty()) continue;
    const std::vector<SegmentObstacle> obstacles = segment_obstacles(scene, along[k], segment);
    const ContactBodies contact = contact_bodies(scene, plan, k);
    // The agent's pairs with a contact body are judged as a whole (every part of the body).
    struct ContactPair {
      int body = -1;
      double along = std::numeric_limits<double>::infinity();  // smallest over the segment
      double at_contact = std::numeric_limits<double>::infinity();  // at the grasp/release point
    };
    ContactPair pairs[2] = {{contact.grasped}, {contact.released}};
    if (pairs[1].body == pairs[0].body) pairs[1].body = -1;
    for (const SegmentObstacle& o : obstacles) {
      ContactPair* pair = nullptr;
      if (!o.wall && o.moving_part < 0)
        for (ContactPair& c : pairs)
          if (c.body >= 0 && c.body == o.index) pair = &c;
      if (pair) {
        pair->along = std::min(pair->along, path_clearance(segment.agent_path, o.obstacle));
        if (o.index == contact.grasped)
          pair->at_contact = std::min(pair->at_contact, signed_distance(segment.agent_path.back(), o.obstacle));
        if (o.index == contact.released)
          pair->at_contact = std::min(pair->at_contact, signed_distance(segment.agent_path.front(), o.obstacle));
        continue;
      }
      double& best = o.wall ? result.walls_m : result.bodies_m;
      const double d = path_clearance(segment.agent_path, o.obstacle, best);
      if (d >= best) continue;
      best = d;
      const std::string other = o.wall ? "wall " + quote(scene.walls[o.index].name)
                                       : "body " + quote(scene.bodies[o.index].name);
      (o.wall ? result.walls_segment : result.bodies_segment) = static_cast<int>(k);
      (o.wall ? result.walls_pair : result.bodies_pair) = moving_name(segment, o.moving_part) + ", " + other;
    }
    for (const ContactPair& c : pairs) {
      if (c.body < 0) continue;
      if (c.along >= c.at_contact - kContactSlack) {
        ++result.contacts;
      } else if (c.along < result.bodies_m) {
        result.bodies_m = c.along;
        result.bodies_segment = static_cast<int>(k);
        result.bodies_pair = "agent, body " + quote(scene.bodies[c.body].name);
      }
    }
  }
  return result;
}

}  // namespace segman
