#include "optimization/reach_guess.hpp"

#include "optimization/grasp.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace segman {

namespace {

/// Spacing of the samples that decide whether the straight segment clears the body (metres).
constexpr double kSegmentCheckStep = 0.01;

/// The boundary of an axis-aligned rectangle, parameterised by arc length u counter-clockwise
/// from its bottom-left corner.
class RectangleLoop {
 public:
  RectangleLoop(const Vec2& lo, const Vec2& hi) : lo_(lo), hi_(hi), size_(hi - lo) {}

  double perimeter() const { return 2.0 * (size_.x() + size_.y()); }

  /// Arc length of the boundary point nearest `p` (a point inside goes to its nearest side).
  double coordinate(const Vec2& p) const {
    const Vec2 q = p.cwiseMax(lo_).cwiseMin(hi_);
    // Distances to the four sides decide which side q lies on (ties: the first listed).
    const std::array<double, 4> gap = {q.y() - lo_.y(), hi_.x() - q.x(), hi_.y() - q.y(),
                                       q.x() - lo_.x()};
    const int side = static_cast<int>(std::min_element(gap.begin(), gap.end()) - gap.begin());
    switch (side) {
      case 0: return q.x() - lo_.x();                                   // bottom, left to right
      case 1: return size_.x() + (q.y() - lo_.y());                     // right, upwards
      case 2: return size_.x() + size_.y() + (hi_.x() - q.x());         // top, right to left
      default: return 2.0 * size_.x() + size_.y() + (hi_.y() - q.y());  // left, downwards
    }
  }

  /// The boundary point at arc length u (taken modulo the perimeter).
  Vec2 point(double u) const {
    const double p = perimeter();
    u = std::fmod(std::fmod(u, p) + p, p);
    if (u <= size_.x()) return {lo_.x() + u, lo_.y()};
    u -= size_.x();
    if (u <= size_.y()) return {hi_.x(), lo_.y() + u};
    u -= size_.y();
    if (u <= size_.x()) return {hi_.x() - u, hi_.y()};
    u -= size_.x();
    return {lo_.x(), hi_.y() - u};
  }

  /// Arc lengths of the corners, counter-clockwise from the bottom-left one.
  std::array<double, 4> corners() const {
    return {0.0, size_.x(), size_.x() + size_.y(), 2.0 * size_.x() + size_.y()};
  }

 private:
  Vec2 lo_, hi_, size_;
};

bool segment_clears_body(const World& world, int body, double radius, const Vec2& a,
                         const Vec2& b) {
  const int samples = std::max(2, static_cast<int>(std::ceil((b - a).norm() / kSegmentCheckStep)));
  // The ends touch the body (a grasp), so only the interior has to keep a positive distance.
  for (int k = 1; k < samples; ++k) {
    const Vec2 p = a + (b - a) * (static_cast<double>(k) / samples);
    if (world.disc_body_distance(p, radius, body).distance < 0.0) return false;
  }
  return true;
}

}  // namespace

std::vector<Vec2> reach_path_guess(const World& world, int body, double radius, double clearance,
                                   const Vec2& start, const Vec2& grasp) {
  if (segment_clears_body(world, body, radius, start, grasp)) return {start, grasp};

  const BodyBounds bounds = body_bounds(world, body);
  const Vec2 grow = Vec2::Constant(radius + clearance);
  const RectangleLoop loop(bounds.center - bounds.half_size - grow,
                           bounds.center + bounds.half_size + grow);
  const double from = loop.coordinate(start);
  const double to = loop.coordinate(grasp);
  const double p = loop.perimeter();
  const double counter_clockwise = std::fmod(to - from + p, p);
  const double direction = counter_clockwise <= p / 2.0 ? 1.0 : -1.0;
  const double travel = direction > 0.0 ? counter_clockwise : p - counter_clockwise;

  std::vector<Vec2> path = {start, loop.point(from)};
  // Corners passed on the way, in travel order.
  std::vector<double> passed;
  for (double corner : loop.corners()) {
    const double along = std::fmod(direction * (corner - from) + 2.0 * p, p);
    if (along > 0.0 && along < travel) passed.push_back(along);
  }
  std::sort(passed.begin(), passed.end());
  for (double along : passed) path.push_back(loop.point(from + direction * along));
  path.push_back(loop.point(to));
  path.push_back(grasp);
  return path;
}

}  // namespace segman
