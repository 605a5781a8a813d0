#include "optimization/grasp.hpp"

#include "optimization/clearance.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace segman {

namespace {

/// Newton iterations of project_to_touch; the signed distance to a rounded box is exact after one
/// (two when the closest feature changes), the rest are a safety net for compound bodies.
constexpr int kProjectionIterations = 4;
/// Candidates closer than this are the same grasp (metres).
constexpr double kSameGrasp = 1e-6;
/// Steps of slide_off_walls: one per wall the slide meets (two suffice beside one wall, where
/// the first step is exact on a flat face and the second absorbs the touch projection).
constexpr int kSlideSteps = 4;
/// A wall whose normal the contact's tangent carries less of than this cannot be slid away from
/// (it faces the grasp: sliding 1 mm would take more than 5 mm along the face).
constexpr double kSlideMinShare = 0.2;
/// What a slide adds beyond the clearance lacking, so rounding leaves it on the free side (metres).
constexpr double kSlideExtra = 1e-6;
/// Every body ignored: a slide looks at the walls only.
constexpr BodyMask kWallsOnly = ~BodyMask{0};

}  // namespace

Vec2 project_to_touch(const World& world, int body, double radius, Vec2 point) {
  for (int i = 0; i < kProjectionIterations; ++i) {
    const Proximity p = world.disc_body_distance(point, radius, body);
    if (std::abs(p.distance) < 1e-9) break;
    point -= p.distance * p.normal;
  }
  return point;
}

namespace {

/// The box bounding `body`'s parts along axes turned by `angle` (0: the world's, computed as it
/// always was).
BodyBounds bounds_along(const World& world, int body, double angle) {
  const Eigen::Matrix2d axes = angle == 0.0 ? Eigen::Matrix2d::Identity()
                                            : Eigen::Rotation2Dd(angle).toRotationMatrix();
  const Vec2 origin = world.body_position(body);
  Vec2 lo = Vec2::Constant(INFINITY);
  Vec2 hi = Vec2::Constant(-INFINITY);
  for (const NamedBox& part : world.scene().bodies[body].parts) {
    // The part in the frame's coordinates: its centre seen along the axes, its angle less the
    // frame's (a polygon's vertices are in its own frame and turn with it).
    RoundedBox shape = part_at(part, origin);
    if (angle != 0.0) {
      shape.center = axes.transpose() * shape.center;
      shape.angle -= angle;
    }
    const Bounds box = shape_bounds(shape);  // exact extents, turned parts too
    lo = lo.cwiseMin(box.lower);
    hi = hi.cwiseMax(box.upper);
  }
  const Vec2 centre = (lo + hi) / 2.0;
  return {angle == 0.0 ? centre : Vec2(axes * centre), (hi - lo) / 2.0, axes};
}

}  // namespace

BodyBounds body_bounds(const World& world, int body) { return bounds_along(world, body, 0.0); }

BodyBounds body_frame_bounds(const World& world, int body) {
  const Body& b = world.scene().bodies[body];
  // The angle the parts share modulo a quarter turn, in [-45, 45) degrees.
  constexpr double kQuarter = std::numbers::pi / 2;
  constexpr double kSameAngle = 1e-9;  // radians
  std::optional<double> shared;
  for (const NamedBox& part : b.parts) {
    if (part.box.kind == ShapeKind::Disc) continue;
    const double a = part.box.angle - kQuarter * std::floor(part.box.angle / kQuarter + 0.5);
    if (!shared) shared = a;
    else if (std::abs(*shared - a) > kSameAngle) return body_bounds(world, body);  // none shared
  }
  return bounds_along(world, body, shared.value_or(0.0));
}

Vec2 side_middle(const BodyBounds& bounds, int axis, double sign, double radius) {
  return bounds.center + sign * bounds.axis(axis) * (bounds.half_size[axis] + radius);
}

std::optional<Vec2> free_side_contact(const World& world, const BodyBounds& bounds, int axis,
                                      double sign, double radius, BodyMask ignore,
                                      double tolerance) {
  const Vec2 middle = side_middle(bounds, axis, sign, radius);
  const Vec2 along = bounds.axis(1 - axis);
  const double extent = bounds.half_size[1 - axis];
  // Out from the middle, alternately to either end, in steps of an eighth of the radius.
  const double step = radius / 8.0;
  for (int k = 0; k * step <= extent + 1e-12; ++k)
    for (const double s : {1.0, -1.0}) {
      if (k == 0 && s < 0.0) continue;
      const Vec2 place = middle + s * std::min(k * step, extent) * along;
      if (!world.disc_collides(place, radius, ignore, tolerance)) return place;
    }
  return std::nullopt;
}

std::optional<Vec2> slide_off_walls(const World& world, int body, double radius, const Vec2& grasp,
                                    double clearance, double tolerance) {
  const MovingShape disc = MovingShape::agent(radius);
  Vec2 place = grasp;
  std::vector<Proximity> walls;
  for (int step = 0; step <= kSlideSteps; ++step) {
    walls.clear();
    world.disc_proximities(place, radius, kWallsOnly, clearance, walls);
    const auto closest = std::min_element(walls.begin(), walls.end(), [](const Proximity& a, const Proximity& b) {
      return a.distance < b.distance;
    });
    if (closest == walls.end() || closest->distance >= clearance)
      return is_free(world, disc, place, tolerance) ? std::optional<Vec2>(place) : std::nullopt;
    if (step == kSlideSteps) break;
    const Vec2 touch_normal = world.disc_body_distance(place, radius, body).normal;
    const Vec2 tangent(-touch_normal.y(), touch_normal.x());
    const double share = closest->normal.dot(tangent);
    if (std::abs(share) < kSlideMinShare) break;
    place = project_to_touch(world, body, radius,
                             place + (clearance - closest->distance + kSlideExtra) / share * tangent);
  }
  return std::nullopt;
}

Vec2 slid_off_walls_or_kept(const World& world, int body, double radius, const Vec2& grasp,
                            double clearance, double tolerance) {
  if (!(clearance > 0.0)) return grasp;
  return slide_off_walls(world, body, radius, grasp, clearance, tolerance).value_or(grasp);
}

std::vector<Vec2> grasp_candidates(const World& world, int body, double radius, const Vec2& agent,
                                   double tolerance, double wall_clearance) {
  const Body& b = world.scene().bodies[body];
  const Vec2 origin = world.body_position(body);
  std::vector<Vec2> raw;
  // Middles of the sides first, then their ends (offset along the side to where the flat face
  // ends, so the contact stays flat): in a corridor only an off-centre grasp may fit beside a wall.
  for (const bool ends : {false, true}) {
    for (const NamedBox& part : b.parts) {
      const RoundedBox box = part_at(part, origin);
      if (!is_axis_aligned(box)) {
        // A turned box or a polygon: the middle of each core edge (then its two ends) pushed out
        // along the edge's normal by the skin and the radius, which touches the face exactly.
        const std::vector<Vec2> core = core_vertices(box);
        for (std::size_t k = 0; k < core.size(); ++k) {
          const Vec2 edge = core[(k + 1) % core.size()] - core[k];
          if (!(edge.norm() > 0.0)) continue;
          const Vec2 out = Vec2(edge.y(), -edge.x()).normalized() * (box.corner_radius + radius);
          if (ends) {
            raw.push_back(core[k] + out);
            raw.push_back(core[(k + 1) % core.size()] + out);
          } else {
            raw.push_back(core[k] + 0.5 * edge + out);
          }
        }
        continue;
      }
      const Vec2 reach = box.size / 2.0 + Vec2::Constant(radius);
      const Vec2 flat = (box.size / 2.0 - Vec2::Constant(box.corner_radius)).cwiseMax(0.0);
      const std::vector<double> alongs = ends ? std::vector<double>{-1.0, 1.0}
                                              : std::vector<double>{0.0};
      for (const double along : alongs) {
        raw.push_back(box.center + Vec2(-reach.x(), along * flat.y()));
        raw.push_back(box.center + Vec2(reach.x(), along * flat.y()));
        raw.push_back(box.center + Vec2(along * flat.x(), -reach.y()));
        raw.push_back(box.center + Vec2(along * flat.x(), reach.y()));
      }
    }
  }
  raw.push_back(project_to_touch(world, body, radius, agent));

  std::vector<Vec2> candidates;
  const MovingShape disc = MovingShape::agent(radius);
  for (Vec2 g : raw) {
    if (!is_free(world, disc, g, tolerance)) continue;
    g = slid_off_walls_or_kept(world, body, radius, g, wall_clearance, tolerance);
    const bool duplicate = std::any_of(candidates.begin(), candidates.end(),
                                       [&](const Vec2& c) { return (c - g).norm() < kSameGrasp; });
    if (!duplicate) candidates.push_back(g);
  }
  return candidates;
}

Vec2 random_grasp(const World& world, int body, double radius, std::mt19937_64& rng,
                  double tolerance, int draws) {
  const BodyBounds bounds = body_bounds(world, body);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  const double distance = bounds.half_size.norm() + radius;
  const MovingShape disc = MovingShape::agent(radius);
  Vec2 grasp = bounds.center;
  for (int draw = 0; draw < std::max(1, draws); ++draw) {
    const double a = angle(rng);
    grasp = project_to_touch(world, body, radius,
                             bounds.center + distance * Vec2(std::cos(a), std::sin(a)));
    if (is_free(world, disc, grasp, tolerance)) break;
  }
  return grasp;
}

}  // namespace segman
