// How the scene's shapes become Box2D shapes, shared by the query world (world.cpp) and the
// dynamic copy of the stability test (stability_step.cpp).
#pragma once

#include "scene/scene.hpp"
#include "world/world_parameters.hpp"

#include <box2d/b2_math.h>
#include <box2d/b2_polygon_shape.h>

namespace segman {

inline b2Vec2 to_b2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }
inline Vec2 from_b2(const b2Vec2& v) { return Vec2(v.x, v.y); }

/// The exact Box2D form of a rounded box: the core rectangle (size - 2r, centred at box.center in
/// the owner's frame) with skin radius m_radius = r, i.e. the Minkowski sum of the core with a disc
/// of radius r. Box2D's default skin (b2_polygonRadius = 1 cm) is never used. Cores thinner than
/// parameters.min_core_half_extent are widened to it and the radius shrunk by as much.
b2PolygonShape rounded_box_polygon(const RoundedBox& box, const WorldParameters& parameters);

}  // namespace segman
