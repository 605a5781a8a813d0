#include "scene/scene_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace segman {
namespace {

const double kPi = std::acos(-1.0);

/// The angle in (-pi, pi].
double wrapped(double angle) {
  double a = std::remainder(angle, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

std::string number_text(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

class Motion {
 public:
  Motion(const Scene& scene, const PlaneTransform& t)
      : pivot_(0.5 * (scene.arena_min + scene.arena_max)), mirror_(t.mirror), shift_(t.shift) {
    const double quarter_turns = t.rotate_degrees / 90.0;
    // Exact sines and cosines for multiples of 90 degrees, so that such a turn moves an
    // axis-aligned scene to an axis-aligned scene with no rounding beyond the additions.
    if (quarter_turns == std::round(quarter_turns)) {
      const long k = ((static_cast<long>(std::round(quarter_turns)) % 4) + 4) % 4;
      static constexpr double kCos[4] = {1.0, 0.0, -1.0, 0.0}, kSin[4] = {0.0, 1.0, 0.0, -1.0};
      cos_ = kCos[k];
      sin_ = kSin[k];
      quarter_turns_ = static_cast<int>(k);
      angle_ = k * kPi / 2;
    } else {
      angle_ = t.rotate_degrees * kPi / 180.0;
      cos_ = std::cos(angle_);
      sin_ = std::sin(angle_);
    }
  }

  /// A direction or an offset (no pivot, no shift).
  Vec2 linear(const Vec2& v) const {
    const Vec2 m(mirror_ ? -v.x() : v.x(), v.y());
    return Vec2(cos_ * m.x() - sin_ * m.y(), sin_ * m.x() + cos_ * m.y());
  }

  Vec2 point(const Vec2& p) const { return pivot_ + linear(p - pivot_) + shift_; }

  /// A shape's angle after the motion: mirrored (a -> -a), then turned.
  double angle(double a) const { return wrapped((mirror_ ? -a : a) + angle_); }

  /// A shape in a frame whose origin `frame_point` moves with it (walls: the centre is a world
  /// point; parts: the centre is an offset in the body's frame).
  RoundedBox shape(const RoundedBox& s, bool centre_is_point) const {
    RoundedBox out = s;
    out.center = centre_is_point ? point(s.center) : linear(s.center);
    if (s.kind == ShapeKind::Polygon) {
      if (mirror_) {
        for (Vec2& v : out.vertices) v.x() = -v.x();
        std::reverse(out.vertices.begin(), out.vertices.end());
      }
      out.angle = angle(s.angle);
    } else if (s.kind == ShapeKind::Box && s.angle == 0.0 && quarter_turns_ >= 0) {
      // Axis-aligned stays axis-aligned (a rectangle is its own mirror image).
      if (quarter_turns_ % 2 == 1) std::swap(out.size.x(), out.size.y());
    } else {
      out.angle = angle(s.angle);
    }
    return out;
  }

  Goal goal(const Goal& g) const {
    Goal out = g;
    const RoundedBox region = shape(goal_region(g), true);
    out.center = region.center;
    out.size = region.size;
    out.angle = region.angle;
    return out;
  }

 private:
  Vec2 pivot_;
  bool mirror_;
  Vec2 shift_;
  double angle_ = 0.0, cos_ = 1.0, sin_ = 0.0;
  int quarter_turns_ = -1;  ///< 0..3 for a multiple of 90 degrees, else -1
};

}  // namespace

Vec2 transform_point(const Scene& scene, const PlaneTransform& t, const Vec2& p) {
  return Motion(scene, t).point(p);
}

Vec2 transform_direction(const Scene& scene, const PlaneTransform& t, const Vec2& v) {
  return Motion(scene, t).linear(v);
}

Scene transform_scene(const Scene& scene, const PlaneTransform& t) {
  const Motion motion(scene, t);
  Scene out = scene;
  // The arena: the bounding box of its four moved corners.
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec2& c : {scene.arena_min, Vec2(scene.arena_max.x(), scene.arena_min.y()), scene.arena_max,
                        Vec2(scene.arena_min.x(), scene.arena_max.y())}) {
    lo = lo.cwiseMin(motion.point(c));
    hi = hi.cwiseMax(motion.point(c));
  }
  out.arena_min = lo;
  out.arena_max = hi;
  for (NamedBox& w : out.walls) w.box = motion.shape(w.box, true);
  for (Body& body : out.bodies) {
    body.position = motion.point(body.position);
    for (NamedBox& part : body.parts) part.box = motion.shape(part.box, false);
  }
  out.agent.position = motion.point(scene.agent.position);
  out.goal = motion.goal(scene.goal);
  for (ObjectGoal& g : out.more_goals) g.goal = motion.goal(g.goal);

  std::string suffix, what;
  if (t.rotate_degrees != 0.0) {
    suffix += "-rot" + number_text(t.rotate_degrees);
    what += " --rotate " + number_text(t.rotate_degrees);
  }
  if (t.mirror) {
    suffix += "-mirror";
    what += " --mirror";
  }
  if (t.shift != Vec2::Zero()) {
    suffix += "-shift";
    what += " --shift " + number_text(t.shift.x()) + "," + number_text(t.shift.y());
  }
  out.task = scene.task + suffix;
  out.source = scene.source + (scene.source.empty() ? "" : "; ") + "transform" + (what.empty() ? " (identity)" : what);
  return out;
}

}  // namespace segman
