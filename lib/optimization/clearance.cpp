#include "optimization/clearance.hpp"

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

std::vector<PenetrationSite> find_penetrations(const World& world, const MovingShape& shape,
                                               const std::vector<Vec2>& path, int first_edge,
                                               int last_edge, double check_step, double tolerance) {
  std::vector<PenetrationSite> sites;
  for (int edge = first_edge; edge < last_edge; ++edge) {
    const Vec2& a = path[edge];
    const Vec2& b = path[edge + 1];
    const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / check_step)));
    // Sample 0 of an edge is the last sample of the previous one: check it on the first edge only.
    for (int k = edge == first_edge ? 0 : 1; k <= samples; ++k) {
      const double s = static_cast<double>(k) / samples;
      if (!is_free(world, shape, a + s * (b - a), tolerance)) {
        sites.push_back({edge, s});
        break;
      }
    }
  }
  return sites;
}

}  // namespace segman
