#include "optimization/clearance.hpp"

#include "manipulation_plan/clearance.hpp"

#include <algorithm>
#include <cmath>

namespace segman {

MovingShape MovingShape::agent(double radius, BodyMask ignore) {
  MovingShape shape;
  shape.disc_radius = radius;
  shape.ignore = ignore;
  return shape;
}

MovingShape MovingShape::carrying(double radius, int body, const Vec2& offset, BodyMask ignore) {
  MovingShape shape;
  shape.disc_radius = radius;
  shape.body = body;
  shape.body_offset = offset;
  shape.ignore = ignore;
  return shape;
}

MovingShape MovingShape::object(int body, double clearance, BodyMask ignore) {
  MovingShape shape;
  shape.body = body;
  shape.clearance = clearance;
  shape.ignore = ignore;
  return shape;
}

BodyMask MovingShape::disc_ignore() const { return body >= 0 ? ignore | body_bit(body) : ignore; }

ClearanceModel::ClearanceModel(const World& world, const KomoParameters& params)
    : world_(world), params_(params) {}

double ClearanceModel::evaluate(const MovingShape& shape, const Vec2& point, const Vec2& offset,
                                int relieved_body, Gradient* gradient) {
  const double required = params_.collision_margin + shape.clearance;
  const double query_range = params_.proximity_range + required;
  terms_.clear();
  const auto collect = [&](bool on_body) {
    for (const Proximity& p : proximities_) {
      const bool relieved = p.other.kind == ShapeRef::Kind::Body && p.other.index == relieved_body;
      terms_.push_back({p.distance - (relieved ? shape.clearance : required), p.normal, on_body});
    }
  };
  if (shape.disc_radius > 0.0) {
    proximities_.clear();
    world_.disc_proximities(point, shape.disc_radius, shape.disc_ignore(), query_range,
                            proximities_);
    collect(false);
  }
  if (shape.body >= 0) {
    proximities_.clear();
    world_.body_proximities(shape.body, point + offset, shape.ignore, query_range, proximities_);
    collect(true);
  }

  // Soft-min -1/beta log(sum_i exp(-beta v_i) + exp(-beta range)), shifted by the smallest term
  // for numerical stability. The constant term `range` stands for "nothing nearer": a shape that
  // enters the query range contributes exp(-beta * range) ~ 1e-13, so the value is continuous.
  const double beta = params_.softmin_sharpness;
  const double range = params_.proximity_range;
  double lowest = range;
  for (const Term& term : terms_) lowest = std::min(lowest, term.value);
  double sum = std::exp(-beta * (range - lowest));
  Vec2 d_point = Vec2::Zero();
  Vec2 d_offset = Vec2::Zero();
  for (const Term& term : terms_) {
    const double weight = std::exp(-beta * (term.value - lowest));
    sum += weight;
    // d(value_i)/d(point) = normal: the normal points from the world shape to the moving shape.
    d_point += weight * term.normal;
    if (term.on_body) d_offset += weight * term.normal;
  }
  if (gradient != nullptr) {
    gradient->point = d_point / sum;
    gradient->offset = d_offset / sum;
  }
  return lowest - std::log(sum) / beta;
}

bool is_free(const World& world, const MovingShape& shape, const Vec2& point, double tolerance) {
  if (shape.clearance <= 0.0) {
    if (shape.disc_radius > 0.0 &&
        world.disc_collides(point, shape.disc_radius, shape.disc_ignore(), tolerance)) {
      return false;
    }
    return shape.body < 0 ||
           !world.body_collides(shape.body, point + shape.body_offset, shape.ignore, tolerance);
  }
  // A required clearance cannot be asked of the boolean checks: look at the distances.
  std::vector<Proximity> nearby;
  const double within = shape.clearance - tolerance;
  if (shape.disc_radius > 0.0) {
    world.disc_proximities(point, shape.disc_radius, shape.disc_ignore(), within, nearby);
  }
  if (shape.body >= 0) {
    world.body_proximities(shape.body, point + shape.body_offset, shape.ignore, within, nearby);
  }
  return std::none_of(nearby.begin(), nearby.end(),
                      [&](const Proximity& p) { return p.distance < within; });
}

namespace {

/// Every body bit: a boolean check with this mask ignored sees the walls only.
constexpr BodyMask kEveryBody = ~BodyMask{0};

/// One configuration-space obstacle of a moving part against a wall, and what a motion must keep
/// from it (find_penetrations).
struct WallObstacle {
  RoundedBox box;
  double required = 0.0;
};

/// The parts of `shape` relative to the trajectory point: the disc, then the body's parts.
std::vector<RoundedBox> moving_parts(const World& world, const MovingShape& shape) {
  std::vector<RoundedBox> parts;
  const double r = shape.disc_radius;
  if (r > 0.0) parts.push_back(RoundedBox{Vec2::Zero(), Vec2(2 * r, 2 * r), r});
  if (shape.body >= 0)
    for (const NamedBox& part : world.scene().bodies[shape.body].parts)
      parts.push_back(part_at(part, shape.body_offset));
  return parts;
}

/// The walls' configuration obstacles that a part of `shape` can come within `clearance` of
/// along the edges [first_edge, last_edge) of `path` (bounding boxes), each with what it must
/// keep: `clearance`, or the distance at the motion's first point where that is smaller.
std::vector<WallObstacle> wall_obstacles(const World& world, const MovingShape& shape,
                                         const std::vector<Vec2>& path, int first_edge,
                                         int last_edge, double clearance) {
  Vec2 lo = path[first_edge], hi = path[first_edge];
  for (int i = first_edge + 1; i <= last_edge; ++i) {
    lo = lo.cwiseMin(path[i]);
    hi = hi.cwiseMax(path[i]);
  }
  std::vector<WallObstacle> obstacles;
  for (const RoundedBox& part : moving_parts(world, shape)) {
    const Bounds reach = shape_bounds(part);
    const Vec2 swept_lo = lo + reach.lower - Vec2::Constant(clearance);
    const Vec2 swept_hi = hi + reach.upper + Vec2::Constant(clearance);
    for (const NamedBox& wall : world.scene().walls) {
      const Bounds bounds = shape_bounds(wall.box);
      if ((bounds.lower.array() > swept_hi.array()).any() ||
          (bounds.upper.array() < swept_lo.array()).any())
        continue;
      RoundedBox obstacle = configuration_obstacle(wall.box, part);
      const double at_start = signed_distance(path[first_edge], obstacle);
      obstacles.push_back({std::move(obstacle), std::min(clearance, at_start)});
    }
  }
  return obstacles;
}

/// The point of the edge a-b closest to `box`: the distance along an edge is convex, so a
/// golden-section search finds it (to 1e-9 of the edge).
double closest_parameter(const Vec2& a, const Vec2& b, const RoundedBox& box) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  const auto at = [&](double s) { return signed_distance(a + s * (b - a), box); };
  double lo = 0.0, hi = 1.0;
  double s1 = hi - ratio * (hi - lo), s2 = lo + ratio * (hi - lo);
  double f1 = at(s1), f2 = at(s2);
  while (hi - lo > 1e-9) {
    if (f1 <= f2) {
      hi = s2;
      s2 = s1;
      f2 = f1;
      s1 = hi - ratio * (hi - lo);
      f1 = at(s1);
    } else {
      lo = s1;
      s1 = s2;
      f1 = f2;
      s2 = lo + ratio * (hi - lo);
      f2 = at(s2);
    }
  }
  return (lo + hi) / 2;
}

}  // namespace

bool path_keeps_wall_clearance(const World& world, const MovingShape& shape,
                               const std::vector<Vec2>& path, double clearance) {
  if (path.empty() || clearance <= 0.0) return true;
  if (path.size() == 1) return keeps_wall_clearance(world, shape, path.front(), clearance);
  const int last = static_cast<int>(path.size()) - 1;
  for (const WallObstacle& wall : wall_obstacles(world, shape, path, 0, last, clearance))
    if (wall.required - path_clearance(path, wall.box, wall.required) > 1e-9) return false;
  return true;
}

bool keeps_wall_clearance(const World& world, const MovingShape& shape, const Vec2& point,
                          double clearance) {
  if (shape.disc_radius > 0.0 &&
      world.disc_collides(point, shape.disc_radius + clearance, kEveryBody, 0.0))
    return false;
  return shape.body < 0 ||
         !world.body_collides(shape.body, point + shape.body_offset, kEveryBody, -clearance);
}

std::vector<PenetrationSite> find_penetrations(const World& world, const MovingShape& shape,
                                               const std::vector<Vec2>& path, int first_edge,
                                               int last_edge, double check_step, double tolerance,
                                               double wall_clearance) {
  std::vector<PenetrationSite> sites;
  if (first_edge >= last_edge) return sites;
  const std::vector<WallObstacle> walls =
      wall_clearance > 0.0
          ? wall_obstacles(world, shape, path, first_edge, last_edge, wall_clearance)
          : std::vector<WallObstacle>{};
  for (int edge = first_edge; edge < last_edge; ++edge) {
    const Vec2& a = path[edge];
    const Vec2& b = path[edge + 1];
    const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / check_step)));
    bool penetrates = false;
    // Sample 0 of an edge is the last sample of the previous one: check it on the first edge only.
    for (int k = edge == first_edge ? 0 : 1; k <= samples; ++k) {
      const double s = static_cast<double>(k) / samples;
      if (!is_free(world, shape, a + s * (b - a), tolerance)) {
        sites.push_back({edge, s});
        penetrates = true;
        break;
      }
    }
    if (penetrates) continue;
    // The exact wall check: the obstacle the edge falls furthest short of, at its closest point.
    const WallObstacle* closest = nullptr;
    double shortfall = 0.0;
    for (const WallObstacle& wall : walls) {
      const double reached = path_clearance({a, b}, wall.box, wall.required);
      if (wall.required - reached > std::max(shortfall, 1e-9)) {
        shortfall = wall.required - reached;
        closest = &wall;
      }
    }
    if (closest != nullptr) sites.push_back({edge, closest_parameter(a, b, closest->box), true});
  }
  return sites;
}

}  // namespace segman
