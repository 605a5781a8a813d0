#include "scene/shape_outline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace segman {

std::vector<Vec2> shape_outline(const RoundedBox& shape, int k) {
  std::vector<Vec2> core;
  for (const Vec2& v : core_vertices(shape))
    if (core.empty() || (v - core.back()).norm() > 1e-12) core.push_back(v);
  while (core.size() > 1 && (core.front() - core.back()).norm() <= 1e-12) core.pop_back();
  const double r = shape.corner_radius;
  const std::size_t n = core.size();
  std::vector<Vec2> polygon;
  if (n == 1) {
    const int segments = 4 * std::max(k, 1);
    for (int j = 0; j < segments; ++j) {
      const double angle = 2.0 * std::numbers::pi * j / segments;
      polygon.push_back(core[0] + r * Vec2(std::cos(angle), std::sin(angle)));
    }
    return polygon;
  }
  if (n < 3) throw std::invalid_argument("shape_outline: the core needs 1 or at least 3 distinct vertices");
  std::vector<Vec2> normals(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = core[(i + 1) % n] - core[i];
    normals[i] = Vec2(e.y(), -e.x()).normalized();  // outward: the core is counter-clockwise
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = normals[(i + n - 1) % n];
    const Vec2& b = normals[i];
    if (!(r > 0.0)) {
      polygon.push_back(core[i]);
    } else if (k <= 0) {
      polygon.push_back(core[i] + r * (a + b) / (1.0 + a.dot(b)));
    } else {
      const double from = std::atan2(a.y(), a.x());
      double span = std::atan2(b.y(), b.x()) - from;
      while (span < 0.0) span += 2.0 * std::numbers::pi;
      const int segments = std::max(1, static_cast<int>(std::ceil(k * span / (0.5 * std::numbers::pi))));
      for (int j = 0; j <= segments; ++j) {
        const double angle = from + span * j / segments;
        const Vec2 p = core[i] + r * Vec2(std::cos(angle), std::sin(angle));
        if (!polygon.empty() && (p - polygon.back()).norm() < 1e-12) continue;
        polygon.push_back(p);
      }
    }
  }
  if (polygon.size() > 1 && (polygon.front() - polygon.back()).norm() < 1e-12) polygon.pop_back();
  return polygon;
}

}  // namespace segman
