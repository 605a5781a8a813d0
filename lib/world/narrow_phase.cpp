#include "world/narrow_phase.hpp"

#include "world/box2d_shapes.hpp"

#include <box2d/b2_circle_shape.h>
#include <box2d/b2_collision.h>
#include <box2d/b2_distance.h>

namespace segman::narrow_phase {
namespace {

b2Transform translation(const Vec2& offset) { return b2Transform(to_b2(offset), b2Rot(0.0f)); }

/// The unit vector along `v`, or `fallback` when v vanishes.
Vec2 direction_or(const Vec2& v, const Vec2& fallback) {
  const double length = v.norm();
  return length > 0.0 ? Vec2(v / length) : fallback;
}

/// A Proximity from the deepest point of a manifold whose Box2D shape A is the world shape and
/// B the query shape: b2WorldManifold's normal then points from the world shape to the query, as
/// Proximity::normal does. Its `points[i]` are midway between the two surfaces along the normal,
/// `separations[i]` apart, which gives both witness points.
Proximity deepest_point(const b2WorldManifold& manifold, int point_count) {
  int deepest = 0;
  for (int i = 1; i < point_count; ++i) {
    if (manifold.separations[i] < manifold.separations[deepest]) deepest = i;
  }
  const double separation = manifold.separations[deepest];
  const Vec2 normal = from_b2(manifold.normal);
  const Vec2 middle = from_b2(manifold.points[deepest]);
  Proximity result;
  result.distance = separation;
  result.normal = normal;
  result.point_on_query = middle + 0.5 * separation * normal;
  result.point_on_other = middle - 0.5 * separation * normal;
  return result;
}

/// A Proximity from GJK between the cores (radii not applied): the surfaces are the witness points
/// pushed out along the normal by each skin radius.
Proximity from_core_distance(const b2DistanceOutput& gjk, double query_radius, double other_radius,
                             const Vec2& fallback_normal) {
  const Vec2 on_query_core = from_b2(gjk.pointA);
  const Vec2 on_other_core = from_b2(gjk.pointB);
  Proximity result;
  result.normal = direction_or(on_query_core - on_other_core, fallback_normal);
  result.distance = static_cast<double>(gjk.distance) - query_radius - other_radius;
  result.point_on_query = on_query_core - query_radius * result.normal;
  result.point_on_other = on_other_core + other_radius * result.normal;
  return result;
}

b2DistanceOutput core_distance(const b2Shape& query, const b2Shape& other, const b2Transform& other_xf) {
  b2DistanceInput input;
  input.proxyA.Set(&query, 0);
  input.proxyB.Set(&other, 0);
  input.transformA.SetIdentity();
  input.transformB = other_xf;
  input.useRadii = false;  // with radii, b2Distance reports every overlap as 0
  b2SimplexCache cache;
  cache.count = 0;
  b2DistanceOutput output;
  b2Distance(&output, &cache, &input);
  return output;
}

b2CircleShape disc_at_origin(double radius) {
  b2CircleShape disc;
  disc.m_p.SetZero();
  disc.m_radius = static_cast<float>(radius);
  return disc;
}

/// The contact of `disc` (at the origin) with `polygon`: false when they are apart (d > 0),
/// otherwise true with `contact` holding the one contact point (separation = signed distance).
bool disc_contact(const b2CircleShape& disc, const b2PolygonShape& polygon, const b2Transform& polygon_xf,
                  b2WorldManifold& contact) {
  b2Transform disc_xf;
  disc_xf.SetIdentity();
  b2Manifold manifold;
  b2CollidePolygonAndCircle(&manifold, &polygon, polygon_xf, &disc, disc_xf);
  if (manifold.pointCount == 0) return false;
  contact.Initialize(&manifold, polygon_xf, polygon.m_radius, disc_xf, disc.m_radius);
  return true;
}

/// `p`, or nothing when it lies beyond `margin`: the one cut every query makes.
std::optional<Proximity> within(const Proximity& p, double margin) {
  if (p.distance > margin) return std::nullopt;
  return p;
}

}  // namespace

std::optional<Proximity> disc_polygon(double radius, const b2PolygonShape& polygon, const Vec2& offset,
                                      double margin) {
  const b2CircleShape disc = disc_at_origin(radius);
  const b2Transform polygon_xf = translation(offset);
  b2WorldManifold contact;
  if (disc_contact(disc, polygon, polygon_xf, contact)) {  // touching or overlapping: d <= 0
    Proximity result = deepest_point(contact, 1);
    return within(result, margin);
  }
  if (margin <= 0.0) return std::nullopt;  // separated, so d > 0 >= margin

  const b2DistanceOutput gjk = core_distance(disc, polygon, polygon_xf);
  const Vec2 away_from_polygon = direction_or(-offset - from_b2(polygon.m_centroid), Vec2::UnitX());
  Proximity result = from_core_distance(gjk, disc.m_radius, polygon.m_radius, away_from_polygon);
  return within(result, margin);
}

bool disc_penetrates(double radius, const b2PolygonShape& polygon, const Vec2& offset, double tolerance) {
  const b2CircleShape disc = disc_at_origin(radius);
  b2WorldManifold contact;
  return disc_contact(disc, polygon, translation(offset), contact) && contact.separations[0] < -tolerance;
}

std::optional<Proximity> polygon_polygon(const b2PolygonShape& query, const b2PolygonShape& other,
                                         const Vec2& offset, double margin, double core_contact_gap) {
  const b2Transform other_xf = translation(offset);
  const b2DistanceOutput gjk = core_distance(query, other, other_xf);
  const Vec2 centre_normal = direction_or(from_b2(query.m_centroid) - offset - from_b2(other.m_centroid), Vec2::UnitX());
  // GJK's core distance is 0 for overlapping cores, so "core distance - skins > margin" says
  // nothing once they touch: a negative margin (a check with a tolerance) would drop a deep
  // overlap of two sharp shapes. Only cores apart by more than the gap may end the query here.
  if (gjk.distance > core_contact_gap) {
    if (gjk.distance - query.m_radius - other.m_radius > margin) return std::nullopt;
    return from_core_distance(gjk, query.m_radius, other.m_radius, centre_normal);
  }

  // The cores overlap (or all but touch): the separating-axis depth of the manifold. Box2D's
  // shape A is the world shape so that the manifold normal points towards the query.
  b2Transform query_xf;
  query_xf.SetIdentity();
  b2Manifold manifold;
  b2CollidePolygons(&manifold, &other, other_xf, &query, query_xf);
  if (manifold.pointCount == 0) {
    // Only when both skins are 0 and the cores are apart by less than core_contact_gap: GJK's
    // answer is then the exact (tiny, positive) distance.
    return within(from_core_distance(gjk, query.m_radius, other.m_radius, centre_normal), margin);
  }
  b2WorldManifold world_manifold;
  world_manifold.Initialize(&manifold, other_xf, other.m_radius, query_xf, query.m_radius);
  Proximity result = deepest_point(world_manifold, manifold.pointCount);
  return within(result, margin);
}

std::optional<Proximity> disc_disc(double radius, const b2CircleShape& circle, const Vec2& offset, double margin) {
  const Vec2 centre = offset + from_b2(circle.m_p);
  const double gap = centre.norm();
  Proximity result;
  result.distance = gap - radius - circle.m_radius;
  if (result.distance > margin) return std::nullopt;
  result.normal = direction_or(-centre, Vec2::UnitX());
  result.point_on_query = -radius * result.normal;
  result.point_on_other = centre + static_cast<double>(circle.m_radius) * result.normal;
  return result;
}

std::optional<Proximity> polygon_disc(const b2PolygonShape& query, const b2CircleShape& circle, const Vec2& offset,
                                      double margin, double core_contact_gap) {
  const b2Transform circle_xf = translation(offset);
  const b2DistanceOutput gjk = core_distance(query, circle, circle_xf);
  const Vec2 centre_normal =
      direction_or(from_b2(query.m_centroid) - offset - from_b2(circle.m_p), Vec2::UnitX());
  // As in polygon_polygon: only a core apart from the centre may end the query here.
  if (gjk.distance > core_contact_gap) {
    if (gjk.distance - query.m_radius - circle.m_radius > margin) return std::nullopt;
    return from_core_distance(gjk, query.m_radius, circle.m_radius, centre_normal);
  }

  // The disc centre is in or at the core: the manifold's separation is its signed distance. Here
  // Box2D's shape A is the query, so the manifold normal points from the query to the disc.
  b2Transform query_xf;
  query_xf.SetIdentity();
  b2Manifold manifold;
  b2CollidePolygonAndCircle(&manifold, &query, query_xf, &circle, circle_xf);
  if (manifold.pointCount == 0)
    return within(from_core_distance(gjk, query.m_radius, circle.m_radius, centre_normal), margin);
  b2WorldManifold contact;
  contact.Initialize(&manifold, query_xf, query.m_radius, circle_xf, circle.m_radius);
  const Vec2 n = from_b2(contact.normal);
  const double separation = contact.separations[0];
  const Vec2 middle = from_b2(contact.points[0]);
  Proximity result;
  result.distance = separation;
  result.normal = -n;
  result.point_on_query = middle - 0.5 * separation * n;
  result.point_on_other = middle + 0.5 * separation * n;
  return within(result, margin);
}

std::optional<Proximity> shape_pair(const b2Shape& query, const b2Shape& other, const Vec2& offset, double margin,
                                    double core_contact_gap) {
  const bool other_is_circle = other.GetType() == b2Shape::e_circle;
  if (query.GetType() == b2Shape::e_circle) {
    // The query disc moved to the origin, the results moved back.
    const auto& disc = static_cast<const b2CircleShape&>(query);
    const Vec2 centre = from_b2(disc.m_p);
    auto result = other_is_circle
                      ? disc_disc(disc.m_radius, static_cast<const b2CircleShape&>(other), offset - centre, margin)
                      : disc_polygon(disc.m_radius, static_cast<const b2PolygonShape&>(other), offset - centre, margin);
    if (result) {
      result->point_on_query += centre;
      result->point_on_other += centre;
    }
    return result;
  }
  const auto& polygon = static_cast<const b2PolygonShape&>(query);
  if (other_is_circle)
    return polygon_disc(polygon, static_cast<const b2CircleShape&>(other), offset, margin, core_contact_gap);
  return polygon_polygon(polygon, static_cast<const b2PolygonShape&>(other), offset, margin, core_contact_gap);
}

bool disc_penetrates_shape(double radius, const b2Shape& other, const Vec2& offset, double tolerance) {
  if (other.GetType() != b2Shape::e_circle)
    return disc_penetrates(radius, static_cast<const b2PolygonShape&>(other), offset, tolerance);
  const auto& circle = static_cast<const b2CircleShape&>(other);
  return (offset + from_b2(circle.m_p)).norm() - radius - circle.m_radius < -tolerance;
}

}  // namespace segman::narrow_phase
