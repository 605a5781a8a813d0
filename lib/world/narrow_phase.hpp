// Signed distance between one query shape and one world shape, from Box2D's narrow phase.
//
// Every function works in a local frame chosen by the caller: the query shape sits at the origin
// and the world shape is translated by `offset` (computed in double). Box2D's float arithmetic
// then only sees coordinates of the size of the shapes, not of the arena, which keeps distances
// accurate to ~1e-7 m wherever the shapes are. Results are in that local frame.
//
// Which Box2D routine answers (all exact for axis-aligned convex shapes with skin radii):
//   - disc vs polygon, overlapping (d <= 0): b2CollidePolygonAndCircle + b2WorldManifold. Its
//     separation is the disc centre's signed distance to the core polygon (Euclidean in every
//     Voronoi region outside, max face separation inside) minus both radii.
//   - disc vs polygon, separated: b2Distance between the disc centre and the core (useRadii =
//     false, radii subtracted here, because with useRadii b2Distance clamps overlaps to 0).
//   - polygon vs polygon: b2Distance between the cores; when the cores overlap (gap below
//     WorldParameters::core_contact_gap, where GJK's witness points carry no direction) the
//     penetration comes from b2CollidePolygons (separating-axis depth of the deepest clip point).
//   - disc vs disc: in closed form (|c| - r1 - r2), in double.
//   - polygon vs disc: b2Distance between the core and the disc centre while apart by more than
//     core_contact_gap, else b2CollidePolygonAndCircle (the centre's signed distance to the core).
// Every shape is convex and may be turned: the routines take the polygon's vertices and normals
// as they are, so a turned box or a convex polygon is as exact as an axis-aligned box.
// Both pairs of formulas agree where they meet, so the distance is continuous across 0 and the
// normal is its gradient with respect to the query's position.
#pragma once

#include "world/world.hpp"

#include <box2d/b2_circle_shape.h>
#include <box2d/b2_polygon_shape.h>

#include <optional>

namespace segman::narrow_phase {

/// Signed distance (negative = penetration depth) between a disc of `radius` at the origin and
/// `polygon` translated by `offset`; nothing when it exceeds `margin` (which may be +infinity).
/// `other` of the result is left default: the caller knows what the polygon is.
std::optional<Proximity> disc_polygon(double radius, const b2PolygonShape& polygon, const Vec2& offset,
                                      double margin);

/// True when the disc penetrates the polygon deeper than `tolerance` (>= 0), i.e.
/// disc_polygon(...).distance < -tolerance, without computing witness points of separated shapes.
bool disc_penetrates(double radius, const b2PolygonShape& polygon, const Vec2& offset, double tolerance);

/// Signed distance between `query` at the origin and `other` translated by `offset`; nothing when
/// it exceeds `margin`. `core_contact_gap`: see WorldParameters.
std::optional<Proximity> polygon_polygon(const b2PolygonShape& query, const b2PolygonShape& other,
                                         const Vec2& offset, double margin, double core_contact_gap);

/// Signed distance between two discs: `radius` at the origin and `circle` translated by `offset`.
std::optional<Proximity> disc_disc(double radius, const b2CircleShape& circle, const Vec2& offset, double margin);

/// Signed distance between `query` at the origin and the disc `circle` translated by `offset`.
std::optional<Proximity> polygon_disc(const b2PolygonShape& query, const b2CircleShape& circle, const Vec2& offset,
                                      double margin, double core_contact_gap);

/// Any pair of the world's shapes (each a b2PolygonShape or a b2CircleShape, a circle's centre
/// m_p anywhere in its frame): `query` at the origin, `other` translated by `offset`.
std::optional<Proximity> shape_pair(const b2Shape& query, const b2Shape& other, const Vec2& offset, double margin,
                                    double core_contact_gap);

/// disc_penetrates for any world shape.
bool disc_penetrates_shape(double radius, const b2Shape& other, const Vec2& offset, double tolerance);

}  // namespace segman::narrow_phase
