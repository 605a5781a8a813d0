#include "planner/phase2/log_shapes.hpp"

#include "scene/shape_outline.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace segman {

double signed_area(const Polygon2& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % n];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

double area(const PolygonWithHoles2& region) {
  double a = std::abs(signed_area(region.outer));
  for (const Polygon2& hole : region.holes) a -= std::abs(signed_area(hole));
  return a;
}

Polygon2 disc_polygon(const Vec2& centre, double radius, int segments) {
  if (segments < 3 || !(radius > 0.0))
    throw std::invalid_argument("disc_polygon: needs >= 3 segments and a positive radius");
  Polygon2 polygon;
  polygon.reserve(segments);
  for (int k = 0; k < segments; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / segments;
    polygon.emplace_back(centre.x() + radius * std::cos(angle),
                         centre.y() + radius * std::sin(angle));
  }
  return polygon;
}

Polygon2 footprint_polygon(const RoundedBox& box, int corner_segments_per_quarter) {
  if (!is_axis_aligned(box)) return shape_outline(box, corner_segments_per_quarter);
  const Vec2 half = 0.5 * box.size;
  if (!(half.x() > 0.0 && half.y() > 0.0))
    throw std::invalid_argument("footprint_polygon: box extents must be positive");
  const double r = std::min({box.corner_radius, half.x(), half.y()});
  const Vec2& c = box.center;
  if (corner_segments_per_quarter <= 0 || !(r > 0.0)) {
    return {c + Vec2(-half.x(), -half.y()), c + Vec2(half.x(), -half.y()),
            c + Vec2(half.x(), half.y()), c + Vec2(-half.x(), half.y())};
  }
  // Corner circles are centred on the core rectangle's corners, visited counter-clockwise
  // (+,+) -> (-,+) -> (-,-) -> (+,-); the arc of corner q spans the angles [q, q + 1] * pi/2,
  // and the straight sides join the end of one arc to the start of the next.
  const Vec2 core = half - Vec2(r, r);
  const Vec2 corner_centres[4] = {c + Vec2(core.x(), core.y()), c + Vec2(-core.x(), core.y()),
                                  c + Vec2(-core.x(), -core.y()), c + Vec2(core.x(), -core.y())};
  const int k = corner_segments_per_quarter;
  Polygon2 polygon;
  polygon.reserve(4 * (k + 1));
  for (int q = 0; q < 4; ++q) {
    for (int j = 0; j <= k; ++j) {
      const double angle = (q + static_cast<double>(j) / k) * 0.5 * std::numbers::pi;
      const Vec2 p = corner_centres[q] + r * Vec2(std::cos(angle), std::sin(angle));
      // With a zero core extent (r = half side) consecutive corners share their tangent point.
      if (!polygon.empty() && (p - polygon.back()).norm() < 1e-12) continue;
      polygon.push_back(p);
    }
  }
  if (polygon.size() > 1 && (polygon.front() - polygon.back()).norm() < 1e-12) polygon.pop_back();
  return polygon;
}

}  // namespace segman
