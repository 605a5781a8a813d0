#include "world/box2d_shapes.hpp"

#include <algorithm>

namespace segman {

b2PolygonShape rounded_box_polygon(const RoundedBox& box, const WorldParameters& parameters) {
  const Vec2 half = 0.5 * box.size;
  // The core must have a face of non-zero length on both axes (see WorldParameters); the skin
  // shrinks by what the core grows so that the outer extents are exact.
  const double radius =
      std::clamp(box.corner_radius, 0.0, std::max(0.0, half.minCoeff() - parameters.min_core_half_extent));
  const Vec2 core = half.array() - radius;

  b2PolygonShape polygon;
  polygon.SetAsBox(static_cast<float>(core.x()), static_cast<float>(core.y()), to_b2(box.center), 0.0f);
  polygon.m_radius = static_cast<float>(radius);  // after SetAsBox: replaces b2_polygonRadius
  return polygon;
}

}  // namespace segman
