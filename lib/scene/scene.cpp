#include "scene/scene.hpp"

#include <cmath>
#include <algorithm>
#include <limits>

namespace segman {

int Scene::body_index(std::string_view name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

int Scene::goal_object_index() const { return body_index(goal_object); }

std::vector<ObjectGoal> Scene::object_goals() const {
  std::vector<ObjectGoal> all{{goal_object, goal}};
  all.insert(all.end(), more_goals.begin(), more_goals.end());
  return all;
}

std::vector<int> Scene::movable_obstacle_indices() const {
  std::vector<int> indices;
  indices.reserve(movable_obstacles.size());
  for (const auto& name : movable_obstacles) indices.push_back(body_index(name));
  return indices;
}

Configuration Scene::initial_configuration() const {
  Configuration config;
  config.agent = agent.position;
  config.bodies.reserve(bodies.size());
  for (const auto& body : bodies) config.bodies.push_back(body.position);
  return config;
}

}  // namespace segman

namespace segman {

bool is_axis_aligned(const RoundedBox& shape) {
  return shape.kind == ShapeKind::Disc || (shape.kind == ShapeKind::Box && shape.angle == 0.0);
}

namespace {

Vec2 turned(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

}  // namespace

std::vector<Vec2> core_vertices(const RoundedBox& shape) {
  switch (shape.kind) {
    case ShapeKind::Disc:
      return {shape.center};
    case ShapeKind::Box: {
      const Vec2 h = (0.5 * shape.size).array() - shape.corner_radius;
      std::vector<Vec2> corners{Vec2(-h.x(), -h.y()), Vec2(h.x(), -h.y()), Vec2(h.x(), h.y()), Vec2(-h.x(), h.y())};
      for (Vec2& v : corners) v = shape.center + (shape.angle == 0.0 ? v : turned(v, shape.angle));
      return corners;
    }
    case ShapeKind::Polygon: {
      std::vector<Vec2> vertices;
      vertices.reserve(shape.vertices.size());
      for (const Vec2& v : shape.vertices) vertices.push_back(shape.center + turned(v, shape.angle));
      return vertices;
    }
  }
  return {};
}

RoundedBox grown(const RoundedBox& box, double margin) {
  RoundedBox out = box;  // angle, kind and vertices kept: the skin grows, for every form
  if (out.kind != ShapeKind::Polygon) out.size += Vec2::Constant(2 * margin);
  out.corner_radius += margin;
  return out;
}

Bounds shape_bounds(const RoundedBox& shape) {
  // The axis-aligned forms exactly as they always were computed (centre -+ half the size), so
  // that scenes of formats 1 to 3 see the same numbers to the last bit.
  if (is_axis_aligned(shape)) return Bounds{shape.center - 0.5 * shape.size, shape.center + 0.5 * shape.size};
  Bounds b{Vec2::Constant(std::numeric_limits<double>::infinity()),
           Vec2::Constant(-std::numeric_limits<double>::infinity())};
  for (const Vec2& v : core_vertices(shape)) {
    b.lower = b.lower.cwiseMin(v);
    b.upper = b.upper.cwiseMax(v);
  }
  b.lower.array() -= shape.corner_radius;
  b.upper.array() += shape.corner_radius;
  return b;
}

bool regions_overlap(const RoundedBox& a, const RoundedBox& b) {
  if (a.angle == 0.0 && b.angle == 0.0) return ((a.center - b.center).cwiseAbs() - (a.size + b.size) / 2).maxCoeff() < 0.0;
  const RoundedBox sharp_a{a.center, a.size, 0.0, a.angle, ShapeKind::Box, {}};
  const RoundedBox sharp_b{b.center, b.size, 0.0, b.angle, ShapeKind::Box, {}};
  const std::vector<Vec2> pa = core_vertices(sharp_a), pb = core_vertices(sharp_b);
  // Separated when some edge normal of either has all of one on or below all of the other.
  const auto separated_along_edges_of = [](const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Vec2 e = p[(k + 1) % p.size()] - p[k];
      const Vec2 n(e.y(), -e.x());  // outward for a counter-clockwise polygon
      double max_p = -std::numeric_limits<double>::infinity(), min_q = std::numeric_limits<double>::infinity();
      for (const Vec2& v : p) max_p = std::max(max_p, n.dot(v));
      for (const Vec2& v : q) min_q = std::min(min_q, n.dot(v));
      if (min_q >= max_p) return true;
    }
    return false;
  };
  return !separated_along_edges_of(pa, pb) && !separated_along_edges_of(pb, pa);
}

}  // namespace segman
