// How the scene's shapes become Box2D shapes, shared by the query world (world.cpp) and the
// dynamic copy of the stability test (stability_step.cpp).
#pragma once

#include "scene/scene.hpp"
#include "scene/scene_limits.hpp"
#include "world/world_parameters.hpp"

#include <box2d/b2_circle_shape.h>
#include <box2d/b2_math.h>
#include <box2d/b2_polygon_shape.h>
#include <box2d/b2_settings.h>

namespace segman {

static_assert(SceneLimits{}.max_polygon_vertices <= static_cast<std::size_t>(b2_maxPolygonVertices),
              "every polygon a scene may hold must be one b2PolygonShape");

inline b2Vec2 to_b2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }
inline Vec2 from_b2(const b2Vec2& v) { return Vec2(v.x, v.y); }

/// The exact Box2D form of a rounded box: the core rectangle (size - 2r, centred at box.center in
/// the owner's frame, turned by box.angle) with skin radius m_radius = r, i.e. the Minkowski sum
/// of the core with a disc of radius r. Box2D's default skin (b2_polygonRadius = 1 cm) is never
/// used. Cores thinner than parameters.min_core_half_extent are widened to it and the radius
/// shrunk by as much. For a polygon (ShapeKind::Polygon): its core vertices, turned and placed at
/// box.center, taken as they are (no hull, no welding of close vertices, which b2PolygonShape::Set
/// would do at 2.5 mm), with the skin radius as m_radius.
b2PolygonShape rounded_box_polygon(const RoundedBox& box, const WorldParameters& parameters);

/// A disc (ShapeKind::Disc) as a b2CircleShape at box.center: exact.
b2CircleShape disc_circle(const RoundedBox& box);

/// The one Box2D shape of a wall or a part: a circle for a disc, a polygon otherwise.
struct Box2dShape {
  b2PolygonShape polygon;
  b2CircleShape circle;
  bool is_circle = false;
  const b2Shape& shape() const {
    return is_circle ? static_cast<const b2Shape&>(circle) : static_cast<const b2Shape&>(polygon);
  }
};
Box2dShape box2d_shape(const RoundedBox& box, const WorldParameters& parameters);

}  // namespace segman
