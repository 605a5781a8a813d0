#include "motion/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace segman {

AgentFreeSpace::AgentFreeSpace(const World& world, BodyMask passable)
    : FreeSpace(world.scene().arena_min, world.scene().arena_max),
      world_(world),
      radius_(world.scene().agent.radius),
      passable_(passable) {}

bool AgentFreeSpace::is_free(const Vec2& q, double margin, double tolerance) const {
  return !world_.disc_collides(q, radius_ + margin, passable_, tolerance);
}

bool AgentFreeSpace::walls_free(const Vec2& q, double margin, double tolerance) const {
  return !world_.disc_collides(q, radius_ + margin, ~BodyMask{0}, tolerance);
}

namespace {

/// Whether the axis-aligned rounded box of half sizes `half` and corner radius `radius` centred at
/// the origin holds the disc of radius `skin` at `p`.
bool holds(const Vec2& half, double radius, const Vec2& p, double skin) {
  const Vec2 q = p.cwiseAbs() - (half - Vec2::Constant(radius));
  const double outside = q.cwiseMax(0.0).norm() + std::min(std::max(q.x(), q.y()), 0.0) - radius;
  return outside <= -skin + 1e-12;
}

/// A footprint of `size` (in the frame of `points`, centred at the origin) with the largest corner
/// radius, from `radius` up to half its smaller side, that still holds every point grown by its
/// skin: raised to a side, a turned or polygonal object's footprint keeps the object's width in
/// every direction, not a square's diagonal (a square of the raised side turned 45° to a gate is
/// 41 % wider than the object that fits through it).
double roundest_corner(const Vec2& size, double radius,
                       const std::vector<std::pair<Vec2, double>>& points) {
  const Vec2 half = size / 2.0;
  const auto holds_all = [&](double r) {
    return std::all_of(points.begin(), points.end(),
                       [&](const auto& p) { return holds(half, r, p.first, p.second); });
  };
  double lo = radius, hi = 0.5 * size.minCoeff();
  if (!holds_all(lo)) return radius;
  if (holds_all(hi)) return hi;
  for (int i = 0; i < 40; ++i) {  // holding shrinks as the corners round: bisection
    const double mid = 0.5 * (lo + hi);
    (holds_all(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

RoundedBox object_as_agent_footprint(const Scene& scene, int body,
                                     double min_side_in_agent_diameters) {
  if (body < 0 || body >= static_cast<int>(scene.bodies.size()) || scene.bodies[body].parts.empty())
    throw std::invalid_argument("object_as_agent_footprint: no body " + std::to_string(body));
  Vec2 low = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 high = -low;
  double corner_radius = std::numeric_limits<double>::infinity();
  const std::vector<NamedBox>& parts = scene.bodies[body].parts;
  const double min_side = min_side_in_agent_diameters * 2.0 * scene.agent.radius;
  if (parts.size() == 1 && parts[0].box.kind == ShapeKind::Box && parts[0].box.angle != 0.0) {
    // A single turned box: the same rule in its own frame (each side at least min_side), so that
    // a turned scene gets the turned footprint of the unturned one.
    RoundedBox turned = parts[0].box;
    turned.size = turned.size.cwiseMax(Vec2::Constant(min_side));
    const Vec2 core = parts[0].box.size / 2.0 - Vec2::Constant(parts[0].box.corner_radius);
    std::vector<std::pair<Vec2, double>> corners;
    for (const double sx : {-1.0, 1.0})
      for (const double sy : {-1.0, 1.0})
        corners.emplace_back(Vec2(sx * core.x(), sy * core.y()), parts[0].box.corner_radius);
    turned.corner_radius = roundest_corner(turned.size, turned.corner_radius, corners);
    return turned;
  }
  // Other turned or polygonal parts by their bounding boxes (axis_aligned_cover).
  for (const NamedBox& part : parts) {
    const RoundedBox box = axis_aligned_cover(part.box);
    low = low.cwiseMin(box.center - box.size / 2);
    high = high.cwiseMax(box.center + box.size / 2);
    corner_radius = std::min(corner_radius, box.corner_radius);
  }
  RoundedBox footprint{(low + high) / 2, (high - low).cwiseMax(Vec2::Constant(min_side)),
                       corner_radius};
  // Turned or polygonal parts: the corners rounded as far as the parts allow (roundest_corner);
  // axis-aligned boxes and discs keep the footprint they always had.
  if (std::any_of(parts.begin(), parts.end(),
                  [](const NamedBox& part) { return !is_axis_aligned(part.box); })) {
    std::vector<std::pair<Vec2, double>> points;
    for (const NamedBox& part : parts)
      for (const Vec2& v : core_vertices(part.box))
        points.emplace_back(v - footprint.center, part.box.corner_radius);
    footprint.corner_radius = roundest_corner(footprint.size, footprint.corner_radius, points);
  }
  return footprint;
}

namespace {

/// The body's own footprint relative to its origin: a single turned or polygonal part as it is
/// (the World tests it exactly), else object_as_agent_footprint with no inflation.
RoundedBox own_footprint(const Scene& scene, int body) {
  const std::vector<NamedBox>& parts = scene.bodies.at(body).parts;
  if (parts.size() == 1 && !is_axis_aligned(parts[0].box)) return parts[0].box;
  return object_as_agent_footprint(scene, body, 0.0);
}

}  // namespace

ObjectFreeSpace::ObjectFreeSpace(const World& world, int body, const Vec2& goal,
                                 const ObjectSpaceOptions& options, const RrtParameters& parameters)
    : FreeSpace(world.scene().arena_min, world.scene().arena_max),
      world_(world),
      body_(body),
      start_(world.body_position(body)),
      goal_(goal),
      own_zone_radius_(parameters.object_own_footprint_zone_in_agent_diameters * 2.0 *
                       world.scene().agent.radius),
      own_(own_footprint(world.scene(), body)),
      inflated_(object_as_agent_footprint(world.scene(), body,
                                          parameters.object_min_side_in_agent_diameters)),
      ignore_(options.passable | body_bit(body)),
      blockers_(options.blockers) {
  if (const auto& parts = world.scene().bodies[body].parts; parts.size() > 1)
    for (const NamedBox& part : parts) parts_.push_back(part.box);
  // An end where the inflated footprint fits needs no zone: the path then keeps the room for the
  // agent right from the start (a zone in a corridor lets the first subgoals stray to where the
  // agent beside the object has none).
  const auto inflated_fits = [&](const Vec2& q) {
    RoundedBox box = inflated_;
    box.center += q;
    return !world_.box_collides(box, ignore_, parameters.endpoint_tolerance);
  };
  start_zone_ = !inflated_fits(start_);
  goal_zone_ = !inflated_fits(goal_);
}

bool ObjectFreeSpace::near_own_zone(const Vec2& q, double reach) const {
  return (start_zone_ && (q - start_).norm() < reach) || (goal_zone_ && (q - goal_).norm() < reach);
}

RoundedBox ObjectFreeSpace::footprint_at(const Vec2& q, double margin) const {
  RoundedBox box = grown(near_own_zone(q, own_zone_radius_) ? own_ : inflated_, margin);
  box.center += q;
  return box;
}

bool ObjectFreeSpace::box_is_free(const RoundedBox& box, double tolerance) const {
  // The blockers are few plain boxes outside the World: an exact analytic test is cheaper and
  // simpler than a second Box2D world built from a modified Scene copy.
  if (!blockers_.empty()) {
    const RoundedBox cover = axis_aligned_cover(box);  // box itself unless turned
    for (const RoundedBox& blocker : blockers_)
      if (rounded_box_distance(cover, blocker) < -tolerance) return false;
  }
  return !world_.box_collides(box, ignore_, tolerance);
}

bool ObjectFreeSpace::is_free(const Vec2& q, double margin, double tolerance) const {
  if (parts_.empty()) return box_is_free(footprint_at(q, margin), tolerance);
  return std::all_of(parts_.begin(), parts_.end(), [&](const RoundedBox& part) {
    RoundedBox box = grown(part, margin);
    box.center += q;
    return box_is_free(box, tolerance);
  });
}

bool ObjectFreeSpace::may_be_free_within(const Vec2& q, double radius, double tolerance) const {
  if (!parts_.empty()) return is_free(q, 0.0, tolerance + radius);
  RoundedBox box = near_own_zone(q, own_zone_radius_ + radius) ? own_ : inflated_;
  box.center += q;
  return box_is_free(box, tolerance + radius);
}

double rounded_box_distance(const RoundedBox& a, const RoundedBox& b) {
  // Core rectangles (size - 2r): the rounded boxes are their Minkowski sums with discs.
  const Vec2 half_cores = (a.size + b.size) / 2 - Vec2::Constant(a.corner_radius + b.corner_radius);
  const Vec2 gap = (a.center - b.center).cwiseAbs() - half_cores;  // per axis; < 0 = overlap
  const double core_distance = (gap.x() > 0 || gap.y() > 0)
                                   ? gap.cwiseMax(Vec2::Zero()).norm()
                                   : std::max(gap.x(), gap.y());  // minus the smallest overlap
  return core_distance - a.corner_radius - b.corner_radius;
}

RoundedBox axis_aligned_cover(const RoundedBox& shape) {
  if (is_axis_aligned(shape)) return shape;
  // The core's bounding box grown by the skin holds the core grown by the skin.
  RoundedBox core = shape;
  core.corner_radius = 0.0;
  const Bounds b = shape_bounds(core);
  return RoundedBox{0.5 * (b.lower + b.upper), b.upper - b.lower + Vec2::Constant(2 * shape.corner_radius),
                    shape.corner_radius};
}

bool path_is_free(const FreeSpace& space, const std::vector<Vec2>& path, double step,
                  double margin, double tolerance) {
  if (step <= 0) throw std::invalid_argument("path_is_free: step must be positive");
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!space.is_free(path[i], margin, tolerance)) return false;
    if (i + 1 == path.size()) break;
    const Vec2 delta = path[i + 1] - path[i];
    const int pieces = static_cast<int>(std::ceil(delta.norm() / step));
    for (int k = 1; k < pieces; ++k)
      if (!space.is_free(path[i] + delta * (static_cast<double>(k) / pieces), margin, tolerance))
        return false;
  }
  return true;
}

bool leaves_without_entering_walls(const FreeSpace& space, const Vec2& from, const Vec2& a,
                                   const Vec2& b, double step, double tolerance, double near) {
  if (step <= 0) throw std::invalid_argument("leaves_without_entering_walls: step must be positive");
  // The states of path_is_free(space, {a, b}, step, step / 2, tolerance), each also checked
  // against the walls where it is beyond `near`.
  const Vec2 delta = b - a;
  const int pieces = std::max(1, static_cast<int>(std::ceil(delta.norm() / step)));
  for (int k = 0; k <= pieces; ++k) {
    const Vec2 q = a + delta * (static_cast<double>(k) / pieces);
    if (!space.is_free(q, step / 2, tolerance)) return false;
    if ((q - from).norm() > near && !space.walls_free(q, step / 2, 0.0)) return false;
  }
  return true;
}

}  // namespace segman
