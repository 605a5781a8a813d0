#include "world/box2d_shapes.hpp"

#include <algorithm>
#include <cmath>

namespace segman {
namespace {

/// A b2PolygonShape from counter-clockwise convex vertices (validated by the scene loader),
/// filled as b2PolygonShape::SetAsBox fills its box: vertices, unit outward normals, centroid.
b2PolygonShape convex_polygon(const std::vector<Vec2>& vertices, double radius) {
  b2PolygonShape polygon;
  const int n = static_cast<int>(vertices.size());
  polygon.m_count = n;
  // The centroid in double (the vertices are in the owner's frame, near its origin).
  double twice_area = 0.0;
  Vec2 weighted = Vec2::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec2& a = vertices[i];
    const Vec2& b = vertices[(i + 1) % n];
    const double cross = a.x() * b.y() - a.y() * b.x();
    twice_area += cross;
    weighted += cross * (a + b);
  }
  const Vec2 centroid = weighted / (3.0 * twice_area);
  for (int i = 0; i < n; ++i) polygon.m_vertices[i] = to_b2(vertices[i]);
  for (int i = 0; i < n; ++i) {
    const Vec2 edge = vertices[(i + 1) % n] - vertices[i];
    const Vec2 normal = Vec2(edge.y(), -edge.x()).normalized();
    polygon.m_normals[i] = to_b2(normal);
  }
  polygon.m_centroid = to_b2(centroid);
  polygon.m_radius = static_cast<float>(radius);
  return polygon;
}

}  // namespace

b2PolygonShape rounded_box_polygon(const RoundedBox& box, const WorldParameters& parameters) {
  if (box.kind == ShapeKind::Polygon) return convex_polygon(core_vertices(box), box.corner_radius);
  const Vec2 half = 0.5 * box.size;
  // The core must have a face of non-zero length on both axes (see WorldParameters); the skin
  // shrinks by what the core grows so that the outer extents are exact.
  const double radius =
      std::clamp(box.corner_radius, 0.0, std::max(0.0, half.minCoeff() - parameters.min_core_half_extent));
  const Vec2 core = half.array() - radius;

  b2PolygonShape polygon;
  polygon.SetAsBox(static_cast<float>(core.x()), static_cast<float>(core.y()), to_b2(box.center),
                   static_cast<float>(box.angle));
  polygon.m_radius = static_cast<float>(radius);  // after SetAsBox: replaces b2_polygonRadius
  return polygon;
}

b2CircleShape disc_circle(const RoundedBox& box) {
  b2CircleShape circle;
  circle.m_p = to_b2(box.center);
  circle.m_radius = static_cast<float>(box.corner_radius);
  return circle;
}

Box2dShape box2d_shape(const RoundedBox& box, const WorldParameters& parameters) {
  Box2dShape shape;
  shape.is_circle = box.kind == ShapeKind::Disc;
  if (shape.is_circle)
    shape.circle = disc_circle(box);
  else
    shape.polygon = rounded_box_polygon(box, parameters);
  return shape;
}

}  // namespace segman
