#include "generator/clutter.hpp"

#include "generator/draw.hpp"
#include "generator/families.hpp"
#include "manipulation_plan/validator.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_validation.hpp"
#include "world/scene_check.hpp"
#include "world/world.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace segman::generator {

namespace {

const double kPi = std::acos(-1.0);
constexpr double kInf = std::numeric_limits<double>::infinity();

Vec2 perp(const Vec2& v) { return Vec2(-v.y(), v.x()); }
Vec2 unit(double angle) { return Vec2(std::cos(angle), std::sin(angle)); }

/// Distance from `p` to the segment a-b.
double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double polyline_distance(const Vec2& p, const std::vector<Vec2>& path) {
  double d = path.empty() ? kInf : (p - path.front()).norm();
  for (std::size_t i = 1; i < path.size(); ++i) d = std::min(d, segment_distance(p, path[i - 1], path[i]));
  return d;
}

/// The farthest any point of `shape` (in its body's frame) lies from the body origin.
double bounding_radius(const RoundedBox& shape) {
  double r = 0.0;
  for (const Vec2& v : core_vertices(shape)) r = std::max(r, v.norm());
  return r + shape.corner_radius;
}

/// The extent of `shape` (body frame) along the unit direction `d`: max over its points of d . x.
double support(const RoundedBox& shape, const Vec2& d) {
  double s = -kInf;
  for (const Vec2& v : core_vertices(shape)) s = std::max(s, d.dot(v));
  return s + shape.corner_radius;
}

/// Area of a shape: its core polygon grown by its skin.
double shape_area(const RoundedBox& shape) {
  const std::vector<Vec2> v = core_vertices(shape);
  double area = 0.0, perimeter = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    area += 0.5 * (a.x() * b.y() - a.y() * b.x());
    perimeter += (b - a).norm();
  }
  if (v.size() < 3) area = 0.0, perimeter = v.size() == 2 ? 2.0 * (v[1] - v[0]).norm() : 0.0;
  const double r = shape.corner_radius;
  return area + perimeter * r + kPi * r * r;
}

/// A convex polygon: `n` points on an ellipse of half-axes a, b at angles spread round it, in order
/// (so counter-clockwise and strictly convex), the body centre inside.
RoundedBox ellipse_polygon(Draw& draw, int n, double a, double b, double skin, double angle) {
  std::vector<Vec2> vertices;
  const double start = draw.between(0.0, 2.0 * kPi), step = 2.0 * kPi / n;
  for (int i = 0; i < n; ++i) {
    const double t = start + i * step + draw.between(-0.2, 0.2) * step;
    vertices.emplace_back(a * std::cos(t), b * std::sin(t));
  }
  return RoundedBox{Vec2::Zero(), Vec2::Zero(), skin, angle, ShapeKind::Polygon, std::move(vertices)};
}

/// A movable or goal object's shape (body frame, at the origin): a box, a disc or a polygon, at
/// any angle, of extent `size`.
RoundedBox body_shape(Draw& draw, double size, int kind) {
  const double angle = draw.between(-kPi, kPi);
  switch (kind) {
    case 0: {
      const Vec2 extent(size, size * draw.between(0.7, 1.0));
      return RoundedBox{Vec2::Zero(), extent, 0.02, angle, ShapeKind::Box, {}};
    }
    case 1: {
      RoundedBox disc = make_disc(Vec2::Zero(), 0.5 * size);
      disc.angle = 0.0;
      return disc;
    }
    default: {
      const double skin = draw.between(0.0, 0.015);
      const double a = 0.5 * size - skin;
      return ellipse_polygon(draw, draw.between(3, 6), a, a * draw.between(0.8, 1.0), skin, angle);
    }
  }
}

/// A clutter item's shape at `centre`: a turned box, a disc or a convex polygon.
RoundedBox clutter_shape(Draw& draw, const Vec2& centre) {
  const int kind = draw.below(3);
  const double angle = draw.between(-kPi, kPi);
  if (kind == 0) {
    const Vec2 extent(draw.between(0.1, 0.7), draw.between(0.06, 0.25));
    return RoundedBox{centre, extent, draw.between(0.0, 0.5 * std::min(0.06, extent.y())), angle, ShapeKind::Box, {}};
  }
  if (kind == 1) return make_disc(centre, draw.between(0.05, 0.18));
  const double skin = draw.between(0.0, 0.02);
  const double a = draw.between(0.08, 0.3);
  RoundedBox polygon = ellipse_polygon(draw, draw.between(3, 7), a, a * draw.between(0.5, 1.0), skin, angle);
  polygon.center = centre;
  return polygon;
}

/// The witness's motion as shapes to keep walls away from: the agent disc and the carried body at
/// points at most `step` apart along every segment, and every body where it rests (its start and
/// where the witness leaves it).
class WitnessSweep {
 public:
  static constexpr double step = 0.005;  ///< metres between samples

  WitnessSweep(const Scene& scene, const Plan& plan) : scene_(scene) {
    const double r = scene.agent.radius;
    for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
      double radius = 0.0;
      for (const NamedBox& part : scene.bodies[b].parts) radius = std::max(radius, part.box.center.norm() + bounding_radius(part.box));
      body_radius_.push_back(radius);
      all_bodies_ |= body_bit(static_cast<int>(b));
    }
    for (const Configuration& c : configurations_along(scene, plan))
      for (std::size_t b = 0; b < c.bodies.size(); ++b) samples_.push_back({false, Vec2::Zero(), static_cast<int>(b), c.bodies[b]});
    for (const Segment& s : plan.segments) {
      const int body = s.kind == Segment::Kind::Transfer ? scene.body_index(s.object) : -1;
      const auto add = [&](const Vec2& p) {
        samples_.push_back({true, p, -1, Vec2::Zero()});
        if (body >= 0) samples_.push_back({false, Vec2::Zero(), body, p + s.offset});
      };
      add(s.agent_path.front());
      for (std::size_t i = 1; i < s.agent_path.size(); ++i) {
        const Vec2 a = s.agent_path[i - 1], b = s.agent_path[i];
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
        for (int k = 1; k <= n; ++k) add(a + (b - a) * (static_cast<double>(k) / n));
      }
    }
    (void)r;
  }

  /// Whether `walls` keep at least `gap` from the whole continuous witness motion (the samples
  /// are `step` apart and distances 1-Lipschitz, so `gap + step / 2` at the samples suffices).
  bool clear(const std::vector<RoundedBox>& walls, double gap) const {
    Scene probe;
    probe.arena_min = scene_.arena_min;
    probe.arena_max = scene_.arena_max;
    probe.agent = scene_.agent;
    probe.bodies = scene_.bodies;
    Vec2 lo = Vec2::Constant(kInf), hi = -lo;
    for (std::size_t i = 0; i < walls.size(); ++i) {
      probe.walls.push_back({fmt::format("probe{}", i), walls[i]});
      const Bounds b = shape_bounds(walls[i]);
      lo = lo.cwiseMin(b.lower);
      hi = hi.cwiseMax(b.upper);
    }
    const World world(probe);
    const double need = gap + 0.5 * step;
    std::vector<Proximity> found;
    for (const Sample& s : samples_) {
      const Vec2 at = s.agent_sample ? s.agent : s.body_position;
      const double reach = (s.agent_sample ? scene_.agent.radius : body_radius_[static_cast<std::size_t>(s.body)]) + need;
      if ((at.array() < lo.array() - reach).any() || (at.array() > hi.array() + reach).any()) continue;
      found.clear();
      if (s.agent_sample) world.disc_proximities(s.agent, scene_.agent.radius, all_bodies_, need, found);
      else world.body_proximities(s.body, s.body_position, all_bodies_, need, found);
      for (const Proximity& p : found)
        if (p.distance < need) return false;
    }
    return true;
  }

  /// A random sampled agent or carried-body position of the witness's segments.
  Vec2 random_point(Draw& draw) const {
    const Sample& s = samples_[static_cast<std::size_t>(draw.below(static_cast<int>(samples_.size())))];
    return s.agent_sample ? s.agent : s.body_position;
  }

 private:
  struct Sample {
    bool agent_sample;
    Vec2 agent;
    int body;
    Vec2 body_position;
  };
  const Scene& scene_;
  std::vector<Sample> samples_;
  std::vector<double> body_radius_;
  BodyMask all_bodies_ = 0;
};

/// A barrier: the line {x : n . x = s} across the interior, its clipped ends at t1 < t2 along
/// v = perp(n), one gate at t_gate, and what its gate holds.
struct Barrier {
  Vec2 n, v;
  double s = 0.0, t1 = 0.0, t2 = 0.0, t_gate = 0.0;
  double thickness = 0.1;
  double length = 0.1;  ///< the gate's corridor length along n
  std::vector<int> blockers;  ///< bodies in the gate, nearest the first room first
  Vec2 point(double t, double along = 0.0) const { return s * n + t * v + along * n; }
  Vec2 gate(double along = 0.0) const { return point(t_gate, along); }
};

/// Clips the line s n + t v to the square [-h, h]^2: false when it misses it.
bool clip_line(const Vec2& n, double s, double h, double& t1, double& t2) {
  const Vec2 v = perp(n), o = s * n;
  t1 = -kInf, t2 = kInf;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(v[k]) < 1e-12) {
      if (std::abs(o[k]) > h) return false;
      continue;
    }
    double a = (-h - o[k]) / v[k], b = (h - o[k]) / v[k];
    if (a > b) std::swap(a, b);
    t1 = std::max(t1, a), t2 = std::min(t2, b);
  }
  return t1 < t2;
}

class Builder {
 public:
  Builder(const GenerationParameters& p, Draw& draw, int movables, int goal_count)
      : p_(p), c_(p.clutter), draw_(draw), k_(movables), goal_count_(goal_count), h_(0.5 * p.clutter.interior) {}

  /// One candidate; the reason it was refused in `why`.
  std::optional<ClutterScene> build(std::string& why) {
    if (!lay_barriers(why) || !place_bodies(why) || !lay_witness(why) || !raise_barriers(why)) return std::nullopt;
    strew_clutter();
    return finish(why);
  }

 private:
  double r() const { return p_.lattice.agent_radius; }

  int room_of(const Vec2& x) const {
    int room = 0;
    for (const Barrier& b : barriers_) room += b.n.dot(x) > b.s;
    return room;
  }
  double barrier_distance(const Vec2& x) const {
    double d = kInf;
    for (const Barrier& b : barriers_) d = std::min(d, std::abs(b.n.dot(x) - b.s));
    return d;
  }

  bool lay_barriers(std::string& why) {
    const int gates_needed = (k_ + 2) / 3;  // at most 3 movables in a gate
    const int count = std::min(3, std::max(gates_needed, draw_.between(c_.barriers.min, c_.barriers.max)));
    main_axis_ = draw_.between(-kPi, kPi);
    const Vec2 c = unit(main_axis_);
    const double reach = h_ * (std::abs(c.x()) + std::abs(c.y()));
    barriers_.clear();
    for (int b = 0; b < count; ++b) {
      Barrier bar;
      bar.n = unit(main_axis_ + draw_.between(-c_.barrier_tilt, c_.barrier_tilt));
      bar.v = perp(bar.n);
      const double spread = 0.9 * reach;
      bar.s = -spread + (b + 1) * 2.0 * spread / (count + 1) + draw_.between(-0.12, 0.12);
      if (!clip_line(bar.n, bar.s, h_, bar.t1, bar.t2) || bar.t2 - bar.t1 < 1.6) {
        why = "a barrier line too short inside the arena";
        return false;
      }
      bar.t_gate = draw_.between(bar.t1 + 0.55, bar.t2 - 0.55);
      bar.thickness = draw_.between(c_.barrier_thickness.min, c_.barrier_thickness.max);
      barriers_.push_back(bar);
    }
    // Consecutive barriers never cross inside the interior (apart by 0.4 m at its edge), and
    // apart by barrier_spacing at their gates, where the witness turns between them.
    for (int b = 0; b + 1 < count; ++b) {
      const Barrier &a = barriers_[static_cast<std::size_t>(b)], &d = barriers_[static_cast<std::size_t>(b + 1)];
      for (const double t : {d.t1, d.t2})
        if (a.n.dot(d.point(t)) - a.s < 0.4) return why = "barriers too close", false;
      for (const double t : {a.t1, a.t2})
        if (d.s - d.n.dot(a.point(t)) < 0.4) return why = "barriers too close", false;
      if (a.n.dot(d.gate()) - a.s < c_.barrier_spacing || d.s - d.n.dot(a.gate()) < c_.barrier_spacing)
        return why = "barriers too close", false;
    }
    return true;
  }

  /// A point of `room`, at least `margin` from every barrier line and `wall_margin` from the fence.
  std::optional<Vec2> point_in_room(int room, double margin, double wall_margin) {
    for (int tries = 0; tries < 200; ++tries) {
      const Vec2 x(draw_.between(-h_ + wall_margin, h_ - wall_margin), draw_.between(-h_ + wall_margin, h_ - wall_margin));
      if (room_of(x) == room && barrier_distance(x) >= margin) return x;
    }
    return std::nullopt;
  }

  Body make_body(const std::string& name, const Vec2& at) {
    const double size = draw_.between(c_.body_size.min, c_.body_size.max);
    return Body{name, at, {NamedBox{name, body_shape(draw_, size, draw_.below(3))}}};
  }

  double radius_of(int body) const { return bounding_radius(scene_.bodies[static_cast<std::size_t>(body)].parts[0].box); }

  bool place_bodies(std::string& why) {
    scene_ = Scene{};
    scene_.task = "clutter";  // named by the suite (families.cpp)
    scene_.paper_name = "Clutter";
    scene_.category = "with-obstacle";
    scene_.source = kGeneratorProgram;
    const double h = h_, t = p_.lattice.outer_wall;
    scene_.arena_min = Vec2::Constant(-h - t);
    scene_.arena_max = Vec2::Constant(h + t);
    const double outer = 2.0 * (h + t);
    scene_.walls.push_back({"outwall_bottom", {Vec2(0.0, -h - 0.5 * t), Vec2(outer, t), 0.0}});
    scene_.walls.push_back({"outwall_top", {Vec2(0.0, h + 0.5 * t), Vec2(outer, t), 0.0}});
    scene_.walls.push_back({"outwall_left", {Vec2(-h - 0.5 * t, 0.0), Vec2(t, 2.0 * h), 0.0}});
    scene_.walls.push_back({"outwall_right", {Vec2(h + 0.5 * t, 0.0), Vec2(t, 2.0 * h), 0.0}});
    fence_walls_ = scene_.walls.size();
    std::vector<Body> movables;
    // The movables: spread over the gates (at most 3 a gate), in a row along the gate's axis.
    // The movables: spread evenly over the gates (which gates take one more is drawn), in a row
    // along each gate's axis.
    const int gates = static_cast<int>(barriers_.size());
    std::vector<int> order(barriers_.size());
    std::iota(order.begin(), order.end(), 0);
    draw_.shuffle(order);
    std::vector<int> per_gate(barriers_.size(), 0);
    for (int i = 0; i < gates; ++i) per_gate[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] = k_ / gates + (i < k_ % gates);
    int name = 1;
    for (std::size_t b = 0; b < barriers_.size(); ++b) {
      Barrier& bar = barriers_[b];
      const double space = 0.04;
      std::vector<Body> row;
      std::vector<double> depth;
      for (int j = 0; j < per_gate[b]; ++j) {
        row.push_back(make_body(fmt::format("obj{}", name++), Vec2::Zero()));
        const RoundedBox& shape = row.back().parts[0].box;
        depth.push_back(std::max(support(shape, bar.n), support(shape, -bar.n)));
      }
      if (row.empty()) {
        bar.length = std::max(bar.thickness, draw_.between(0.06, 0.4));
        continue;
      }
      bar.length = std::accumulate(depth.begin(), depth.end(), 0.0, [](double s, double d) { return s + 2.0 * d; }) +
                   space * static_cast<double>(row.size() + 1);
      double along = -0.5 * bar.length + space;
      for (std::size_t j = 0; j < row.size(); ++j) {
        row[j].position = bar.gate(along + depth[j]);
        along += 2.0 * depth[j] + space;
        bar.blockers.push_back(static_cast<int>(movables.size()) + 1);  // after the goal object
        movables.push_back(row[j]);
      }
    }
    const int last = static_cast<int>(barriers_.size());
    // The goal object, with room round it for the agent to walk behind it.
    Body object = make_body("obj", Vec2::Zero());
    const double ro = bounding_radius(object.parts[0].box);
    // Off the first gate's approach, where the agent walks to the movables.
    const Barrier& first = barriers_.front();
    std::optional<Vec2> o;
    for (int tries = 0; tries < 50 && !o; ++tries) {
      o = point_in_room(0, ro + 2.0 * r() + 0.15, ro + 2.0 * r() + 0.08);
      if (o && segment_distance(*o, first.gate(-0.5 * first.length - r() - 0.3), first.gate()) < ro + r() + 0.08) o.reset();
    }
    const auto g = point_in_room(last, ro + 0.3, ro + 0.03);
    if (!o || !g || (*g - *o).norm() < c_.min_goal_distance) return why = "no room for the goal object and its goal", false;
    object.position = *o;
    scene_.bodies.push_back(object);
    scene_.goal_object = "obj";
    scene_.goal = Goal{"goal", *g, Vec2(0.2, 0.2), draw_.between(-kPi, kPi)};
    const auto a = point_in_room(0, r() + 0.15, r() + 0.05);
    if (!a || (*a - *o).norm() < ro + r() + 0.1) return why = "no room for the agent", false;
    scene_.agent = Agent{"ego", *a, r()};
    for (const Body& m : movables) {
      scene_.movable_obstacles.push_back(m.name);
      scene_.bodies.push_back(m);
    }
    return true;
  }

  /// The agent's distance behind `body` along `d` (the agent at position - s d) that leaves it
  /// c_.grasp_gap from the body: the distance grows with s once the disc is clear (convexity).
  double grasp_distance(int body, const Vec2& d) const {
    Scene alone;
    alone.arena_min = scene_.arena_min;
    alone.arena_max = scene_.arena_max;
    alone.agent = scene_.agent;
    alone.bodies = {scene_.bodies[static_cast<std::size_t>(body)]};
    const World world(alone);
    const Vec2 at = alone.bodies[0].position;
    double lo = 0.0, hi = 2.0;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (world.disc_body_distance(at - mid * d, r(), 0).distance < c_.grasp_gap ? lo : hi) = mid;
    }
    return hi;
  }

  /// Agent waypoints through the gates from room `from` to room `to`, on each gate's axis.
  void through_gates(std::vector<Vec2>& path, int from, int to) const {
    const auto mouth = [&](const Barrier& b) { return 0.5 * b.length + r() + 0.1; };
    for (int b = from; b < to; ++b) {
      const Barrier& bar = barriers_[static_cast<std::size_t>(b)];
      path.push_back(bar.gate(-mouth(bar)));
      path.push_back(bar.gate(mouth(bar)));
    }
    for (int b = from - 1; b >= to; --b) {
      const Barrier& bar = barriers_[static_cast<std::size_t>(b)];
      path.push_back(bar.gate(mouth(bar)));
      path.push_back(bar.gate(-mouth(bar)));
    }
  }

  /// Agent waypoints from `at` round body `body` to its grasp at position - s d (approached from
  /// behind along d, passing the body on the side the agent comes from).
  void round_to_grasp(std::vector<Vec2>& path, const Vec2& at, int body, const Vec2& d, double s) const {
    const Vec2 x = scene_.bodies[static_cast<std::size_t>(body)].position;
    const Vec2 side = perp(d);
    const double sign = side.dot(at - x) >= 0.0 ? 1.0 : -1.0;
    const double w = r() + radius_of(body) + 0.06, back = std::max(s + 0.08, w);
    if (d.dot(at - x) > -back + 1e-9) {  // not yet behind the body: pass it on the side first
      path.push_back(x + sign * w * side + std::max(0.0, d.dot(at - x)) * d);
      path.push_back(x + sign * w * side - back * d);
    }
    path.push_back(x - back * d);
    path.push_back(x - s * d);
  }

  /// `path` with a detour round each body at rest that an edge passes too close to (two waypoints
  /// beside it, on the far side of the edge from the body); `resting` holds centre and radius.
  std::vector<Vec2> detoured(const std::vector<Vec2>& path, const std::vector<std::pair<Vec2, double>>& resting) const {
    std::vector<Vec2> out = path;
    for (int pass = 0; pass < 4; ++pass) {
      std::vector<Vec2> next = detoured_once(out, resting);
      if (next.size() == out.size()) break;
      out = std::move(next);
    }
    return out;
  }
  std::vector<Vec2> detoured_once(const std::vector<Vec2>& path, const std::vector<std::pair<Vec2, double>>& resting) const {
    std::vector<Vec2> out{path.front()};
    for (std::size_t i = 1; i < path.size(); ++i) {
      const Vec2 a = out.back(), b = path[i];
      if ((b - a).norm() > 1e-9)
        for (const auto& [centre, radius] : resting) {
          const double w = r() + radius + 0.05;
          if (segment_distance(centre, a, b) >= w || (centre - a).norm() < w || (centre - b).norm() < w) continue;
          const Vec2 d = (b - a).normalized(), side = perp(d);
          double sign = side.dot(centre - a) > 0.0 ? -1.0 : 1.0;
          const auto inside = [&](double sg) {
            return ((centre + 1.1 * w * (sg * side - d)).array().abs() < h_ - r() - 0.01).all() &&
                   ((centre + 1.1 * w * (sg * side + d)).array().abs() < h_ - r() - 0.01).all();
          };
          if (!inside(sign) && inside(-sign)) sign = -sign;
          out.push_back(centre + 1.1 * w * (sign * side - d));
          out.push_back(centre + 1.1 * w * (sign * side + d));
          break;
        }
      out.push_back(b);
    }
    return out;
  }

  /// After a release, the agent first steps straight back from the body it let go.
  void retreat(std::vector<Vec2>& path) const {
    if (witness_.segments.empty() || witness_.segments.back().kind != Segment::Kind::Transfer) return;
    // Far enough that the detours round the body it let go can start (detoured).
    const Segment& last = witness_.segments.back();
    const double far = r() + radius_of(scene_.body_index(last.object)) + 0.06 - last.offset.norm();
    const Vec2 back = path.back() - std::max(0.08, far) * last.offset.normalized();
    if ((back.array().abs() < h_ - r() - 0.01).all()) path.push_back(back);
  }

  static void add(Plan& plan, Segment::Kind kind, std::vector<Vec2> path, const std::string& object = {},
                  const Vec2& offset = Vec2::Zero()) {
    // Drop repeated points (a zero-length step checks nothing and reads oddly).
    std::vector<Vec2> clean;
    for (const Vec2& q : path)
      if (clean.empty() || (q - clean.back()).norm() > 1e-9) clean.push_back(q);
    plan.segments.push_back(Segment{kind, object, offset, std::move(clean)});
  }

  /// Object-centre waypoints carrying a body through the gates from room `from` to room `to`
  /// with the agent at offset `-s d` behind it: straight along each gate's axis, far enough past
  /// it that the agent is out too.
  void carry_through(std::vector<Vec2>& path, int from, int to, double s) const {
    const double tail = s + r() + 0.06;
    for (int b = from; b < to; ++b) {
      const Barrier& bar = barriers_[static_cast<std::size_t>(b)];
      path.push_back(bar.gate(-0.5 * bar.length - 0.05));
      path.push_back(bar.gate(0.5 * bar.length + tail));
    }
    for (int b = from - 1; b >= to; --b) {
      const Barrier& bar = barriers_[static_cast<std::size_t>(b)];
      path.push_back(bar.gate(0.5 * bar.length + 0.05));
      path.push_back(bar.gate(-0.5 * bar.length - tail));
    }
  }

  bool lay_witness(std::string& why) {
    witness_ = Plan{};
    const Vec2 c = unit(main_axis_);
    const int last = static_cast<int>(barriers_.size());
    const int obj = 0;
    // The goal object's route, fixed first: its transfer with the agent behind it along c.
    const double so = grasp_distance(obj, c);
    std::vector<Vec2> route{scene_.bodies[0].position};
    carry_through(route, 0, last, so);
    route.push_back(scene_.goal.center);
    std::vector<Vec2> agent_route;
    for (const Vec2& q : route) agent_route.push_back(q - so * c);
    const double ro = radius_of(obj);
    for (const Vec2& q : agent_route)
      if ((q.array().abs() > h_ - r()).any()) return why = "the goal object's route leaves the arena", false;

    Vec2 at = scene_.agent.position;
    int room = 0;
    std::vector<std::pair<Vec2, double>> parked;  // centre and radius of each parked movable
    std::vector<int> moved;
    for (int b = 0; b < last; ++b) {
      const Barrier& bar = barriers_[static_cast<std::size_t>(b)];
      for (const int j : bar.blockers) {
        const double sj = grasp_distance(j, bar.n);
        const double rj = radius_of(j);
        const Vec2 xj = scene_.bodies[static_cast<std::size_t>(j)].position;
        std::vector<Vec2> walk{at};
        retreat(walk);
        through_gates(walk, room, b);
        room = b;
        walk.push_back(bar.gate(-0.5 * bar.length - r() - 0.1));
        walk.push_back(xj - sj * bar.n);
        std::vector<std::pair<Vec2, double>> resting = parked;
        resting.emplace_back(scene_.bodies[0].position, ro);
        for (const Barrier& other : barriers_)
          for (const int m : other.blockers)
            if (m != j && std::find(moved.begin(), moved.end(), m) == moved.end())
              resting.emplace_back(scene_.bodies[static_cast<std::size_t>(m)].position, radius_of(m));
        walk = detoured(walk, resting);
        moved.push_back(j);
        // Where it goes: out of the gate's mouth, then sideways along the barrier's face.
        const double depth = std::max(support(scene_.bodies[static_cast<std::size_t>(j)].parts[0].box, bar.n),
                                      support(scene_.bodies[static_cast<std::size_t>(j)].parts[0].box, -bar.n));
        std::optional<std::vector<Vec2>> carry;
        for (int tries = 0; tries < c_.witness_tries && !carry; ++tries) {
          const double off_face = draw_.between(0.05, 0.8);
          const Vec2 mouth = bar.gate(-0.5 * bar.length - depth - off_face);
          if ((mouth.array().abs() > h_ - rj - 0.02).any() || ((mouth - sj * bar.n).array().abs() > h_ - r() - 0.02).any())
            continue;
          // Beside the mouth along the barrier's face, or anywhere in the room.
          Vec2 spot = mouth + (draw_.unit() < 0.5 ? -1.0 : 1.0) * draw_.between(0.35, 1.6) * bar.v +
                      draw_.between(-0.1, 0.0) * bar.n;
          if (draw_.unit() < 0.5) spot = point_in_room(b, rj + 0.05 + 0.5 * bar.thickness, rj + 0.02).value_or(spot);
          if ((spot.array().abs() > h_ - rj - 0.02).any() || (spot - sj * bar.n).array().abs().maxCoeff() > h_ - r() - 0.1)
            continue;
          if (room_of(spot) != b || barrier_distance(spot) < rj + 0.05 + 0.5 * bar.thickness) continue;
          if (polyline_distance(spot, route) < rj + ro + 0.04 || polyline_distance(spot, agent_route) < rj + r() + 0.04)
            continue;
          const Vec2 x0 = scene_.bodies[0].position;
          bool apart = segment_distance(x0, mouth, spot) > rj + ro + 0.04 &&
                       segment_distance(x0, mouth - sj * bar.n, spot - sj * bar.n) > r() + ro + 0.04;
          for (const auto& [q, rq] : parked)
            apart = apart && segment_distance(q, mouth, spot) > rj + rq + 0.04 &&
                    segment_distance(q, mouth - sj * bar.n, spot - sj * bar.n) > r() + rq + 0.04;
          if (!apart) continue;
          carry = std::vector<Vec2>{xj - sj * bar.n, mouth - sj * bar.n, spot - sj * bar.n};
          parked.emplace_back(spot, rj);
        }
        if (!carry) return why = "no spot to park a movable", false;
        add(witness_, Segment::Kind::Transit, walk);
        add(witness_, Segment::Kind::Transfer, *carry, scene_.bodies[static_cast<std::size_t>(j)].name, sj * bar.n);
        at = carry->back();
      }
    }
    // Back to the goal object, round it, and carry it to its goal.
    std::vector<Vec2> walk{at};
    retreat(walk);
    through_gates(walk, room, 0);
    round_to_grasp(walk, walk.back(), obj, c, so);
    walk = detoured(walk, parked);
    add(witness_, Segment::Kind::Transit, walk);
    add(witness_, Segment::Kind::Transfer, agent_route, "obj", so * c);
    at = agent_route.back();
    if (goal_count_ > 1 && !second_goal_object(at, route, agent_route, parked, why)) return false;
    witness_.task = "witness";
    witness_.planner = "generator-witness";
    // Without walls but the fence the witness must already hold.
    const ValidationResult bare = validate_plan(scene_, witness_);
    if (!bare.valid) return why = "the witness fails among the bodies alone", false;
    return true;
  }

  /// A second goal object in the last room, carried back to a goal in the first one.
  bool second_goal_object(const Vec2& at, const std::vector<Vec2>& route, const std::vector<Vec2>& agent_route,
                          const std::vector<std::pair<Vec2, double>>& parked, std::string& why) {
    const int last = static_cast<int>(barriers_.size());
    const Vec2 c = unit(main_axis_);
    Body second = make_body("gobj2", Vec2::Zero());
    const double r2 = bounding_radius(second.parts[0].box);
    for (int tries = 0; tries < c_.witness_tries; ++tries) {
      const auto o = point_in_room(last, r2 + 2.0 * r() + 0.15, r2 + 2.0 * r() + 0.08);
      const auto g = point_in_room(0, r2 + 0.3, r2 + 0.03);
      if (!o || !g || (*g - *o).norm() < c_.min_goal_distance) continue;
      bool apart = polyline_distance(*o, route) > r2 + radius_of(0) + 0.05 &&
                   polyline_distance(*o, agent_route) > r2 + r() + 0.05 &&
                   (*g - scene_.bodies[0].position).norm() > r2 + radius_of(0) + 0.05 &&
                   (*o - scene_.goal.center).norm() > r2 + radius_of(0) + 0.1 && (*o - at).norm() > r2 + r() + 0.05 &&
                   (*g - scene_.agent.position).norm() > r2 + r() + 0.05;
      for (const auto& [q, rq] : parked) apart = apart && (*o - q).norm() > r2 + rq + 0.05 && (*g - q).norm() > r2 + rq + 0.05;
      if (!apart) continue;
      second.position = *o;
      const int index = static_cast<int>(scene_.bodies.size());
      scene_.bodies.push_back(second);
      scene_.more_goals.push_back({"gobj2", Goal{"goal2", *g, Vec2(0.2, 0.2), draw_.between(-kPi, kPi)}});
      const double s2 = grasp_distance(index, -c);
      std::vector<Vec2> walk{at};
      retreat(walk);
      round_to_grasp(walk, walk.back(), index, -c, s2);
      std::vector<std::pair<Vec2, double>> resting = parked;
      resting.emplace_back(scene_.goal.center, radius_of(0));
      walk = detoured(walk, resting);
      std::vector<Vec2> carried{*o};
      carry_through(carried, last, 0, s2);
      carried.push_back(*g);
      std::vector<Vec2> agent_path;
      for (const Vec2& q : carried) agent_path.push_back(q + s2 * c);
      add(witness_, Segment::Kind::Transit, walk);
      add(witness_, Segment::Kind::Transfer, agent_path, "gobj2", -s2 * c);
      return true;
    }
    return why = "no room for the second goal object", false;
  }

  /// Each barrier's two halves and their jambs, pushed towards the gate until they leave the
  /// witness the gate's drawn gap.
  bool raise_barriers(std::string& why) {
    sweep_.emplace(scene_, witness_);
    for (std::size_t b = 0; b < barriers_.size(); ++b) {
      const Barrier& bar = barriers_[b];
      const double gap = draw_.between(c_.gate_gap.min, c_.gate_gap.max);
      const double angle = std::atan2(bar.v.y(), bar.v.x());
      for (const double side : {-1.0, 1.0}) {
        const int jamb = draw_.below(3);
        const double width = draw_.between(0.1, 0.3);
        const double taper = draw_.between(0.0, 0.3) * bar.length;
        const double corner = draw_.between(0.0, std::min(0.02, 0.5 * bar.thickness));
        const double end = side < 0 ? bar.t1 : bar.t2;
        const auto pieces = [&](double u) {
          std::vector<RoundedBox> out;
          double outer = u + width;  // where the jamb ends and the barrier's half goes on
          if (jamb == 1 && bar.length <= 0.32) {
            out.push_back(make_disc(bar.point(bar.t_gate + side * (u + 0.5 * bar.length)), 0.5 * bar.length));
            outer = u + 0.5 * bar.length;
          } else if (jamb == 2) {
            const double w = 0.5 * width, l = 0.5 * bar.length;
            std::vector<Vec2> v = side > 0 ? std::vector<Vec2>{{-w, -l}, {w, -l + taper}, {w, l - taper}, {-w, l}}
                                           : std::vector<Vec2>{{w, -l}, {w, l}, {-w, l - taper}, {-w, -l + taper}};
            out.push_back(RoundedBox{bar.point(bar.t_gate + side * (u + w)), Vec2::Zero(), 0.0, angle,
                                     ShapeKind::Polygon, std::move(v)});
          } else {
            out.push_back(RoundedBox{bar.point(bar.t_gate + side * (u + 0.5 * width)), Vec2(width, bar.length),
                                     std::min(corner, 0.5 * std::min(width, bar.length)), angle, ShapeKind::Box, {}});
          }
          // The half from just inside the jamb to the fence, reaching into it as far as the arena allows.
          const double from = bar.t_gate + side * (outer - 0.02);
          for (double e = 0.09; e >= -1e-9; e -= 0.01) {
            const double to = end + side * std::max(e, 0.0);
            RoundedBox half{bar.point(0.5 * (from + to)), Vec2(std::abs(to - from), bar.thickness), corner, angle,
                            ShapeKind::Box, {}};
            const Bounds bounds = shape_bounds(half);
            if ((bounds.lower.array() >= scene_.arena_min.array()).all() &&
                (bounds.upper.array() <= scene_.arena_max.array()).all()) {
              out.push_back(half);
              break;
            }
          }
          return out;
        };
        double lo = 0.0, hi = std::min(0.9, side < 0 ? bar.t_gate - bar.t1 - 0.15 : bar.t2 - bar.t_gate - 0.15) - width;
        if (hi <= 0.0 || !sweep_->clear(pieces(hi), gap)) return why = "the witness crosses a barrier away from its gate", false;
        for (int i = 0; i < 16; ++i) {
          const double mid = 0.5 * (lo + hi);
          (sweep_->clear(pieces(mid), gap) ? hi : lo) = mid;
        }
        const std::vector<RoundedBox> made = pieces(hi);
        if (made.size() < 2) return why = "a barrier cannot reach the fence", false;
        for (std::size_t i = 0; i < made.size(); ++i)
          scene_.walls.push_back({fmt::format("barrier{}_{}{}", b + 1, side < 0 ? 'a' : 'b', i == 0 ? "_jamb" : ""), made[i]});
      }
    }
    return true;
  }

  /// Free clutter until the drawn share of the interior is covered (or the tries run out): each
  /// item where it leaves the witness its drawn gap; two in five pushed against the witness.
  void strew_clutter() {
    density_ = draw_.between(c_.density.min, c_.density.max);
    const double target = density_ * (2.0 * h_) * (2.0 * h_);
    double covered = 0.0;
    int items = 0;
    for (int tries = 0; tries < c_.clutter_tries && covered < target; ++tries) {
      const double gap = draw_.between(c_.clutter_gap.min, c_.clutter_gap.max);
      RoundedBox item = clutter_shape(draw_, Vec2::Zero());
      const auto at = [&](const Vec2& centre) {
        RoundedBox placed = item;
        placed.center = centre;
        return placed;
      };
      const auto inside = [&](const RoundedBox& s) {
        const Bounds b = shape_bounds(s);
        return (b.lower.array() >= scene_.arena_min.array()).all() && (b.upper.array() <= scene_.arena_max.array()).all();
      };
      std::optional<RoundedBox> chosen;
      if (draw_.unit() < 0.4) {
        const Vec2 from = sweep_->random_point(draw_);
        const Vec2 dir = unit(draw_.between(-kPi, kPi));
        double lo = 0.0, hi = 1.2;
        if (inside(at(from + hi * dir)) && sweep_->clear({at(from + hi * dir)}, gap)) {
          for (int i = 0; i < 12; ++i) {
            const double mid = 0.5 * (lo + hi);
            (inside(at(from + mid * dir)) && sweep_->clear({at(from + mid * dir)}, gap) ? hi : lo) = mid;
          }
          chosen = at(from + hi * dir);
        }
      } else {
        const RoundedBox placed = at(Vec2(draw_.between(-h_, h_), draw_.between(-h_, h_)));
        if (inside(placed) && sweep_->clear({placed}, gap)) chosen = placed;
      }
      if (!chosen) continue;
      scene_.walls.push_back({fmt::format("clutter{}", ++items), *chosen});
      covered += shape_area(*chosen);
    }
    clutter_items_ = items;
  }

  std::optional<ClutterScene> finish(std::string& why) {
    try {
      validate_scene(scene_, "clutter");
      check_initial_state(scene_, "clutter");
    } catch (const InputError&) {
      return why = "the scene breaks a loader rule", std::nullopt;
    }
    const ValidationResult verdict = validate_plan(scene_, witness_);
    if (!verdict.valid) return why = "the validator refuses the witness", std::nullopt;
    // Every movable critical: with it fixed and the other movables removed, the goal object
    // alone provably cannot translate to its goal.
    BodyMask others = 0;
    for (std::size_t b = 1; b < scene_.bodies.size(); ++b) others |= body_bit(static_cast<int>(b));
    const double tolerance = ValidatorTolerances{}.penetration;
    for (const int j : scene_.movable_obstacle_indices())
      if (!translation_blocked(scene_, 0, scene_.bodies[0].position, scene_.goal.center, c_.proof_cell, tolerance,
                               others & ~body_bit(j)))
        return why = "a movable not proven critical", std::nullopt;
    ClutterScene made;
    made.scene = scene_;
    made.witness = witness_;
    GeneratorRecord& record = made.scene.generator.emplace();
    record.parameters["density"] = density_;
    record.parameters["clutter_items"] = clutter_items_;
    record.parameters["barriers"] = static_cast<double>(barriers_.size());
    record.parameters["main_axis"] = main_axis_;
    record.parameters["agent_radius"] = r();
    record.parameters["movables"] = k_;
    record.certificate["witness_pnp"] = verdict.pnp_count;
    record.certificate["witness_path_m"] = verdict.path_length;
    if (verdict.clearance) record.certificate["witness_clearance_m"] = verdict.clearance->walls_m;
    record.certificate["critical_movables"] = k_;
    return made;
  }

  const GenerationParameters& p_;
  const ClutterParameters& c_;
  Draw& draw_;
  int k_, goal_count_;
  double h_;
  double main_axis_ = 0.0, density_ = 0.0;
  int clutter_items_ = 0;
  std::size_t fence_walls_ = 0;
  std::vector<Barrier> barriers_;
  Scene scene_;
  Plan witness_;
  std::optional<WitnessSweep> sweep_;
};

}  // namespace

bool translation_blocked(const Scene& scene, int object, const Vec2& from, const Vec2& to, double cell,
                         double tolerance, std::uint64_t ignore) {
  const World world(scene);
  const Vec2 lo = scene.arena_min;
  const int nx = static_cast<int>(std::ceil((scene.arena_max.x() - lo.x()) / cell));
  const int ny = static_cast<int>(std::ceil((scene.arena_max.y() - lo.y()) / cell));
  const auto cell_of = [&](const Vec2& x) {
    const int i = std::clamp(static_cast<int>(std::floor((x.x() - lo.x()) / cell)), 0, nx - 1);
    const int j = std::clamp(static_cast<int>(std::floor((x.y() - lo.y()) / cell)), 0, ny - 1);
    return i + j * nx;
  };
  const double closed = tolerance + cell * std::sqrt(0.5);
  // 0 unknown, 1 open, 2 closed.
  std::vector<std::uint8_t> state(static_cast<std::size_t>(nx * ny), 0);
  // Every shape the object overlaps (margin 0), not World::body_collides with a tolerance: with
  // a negative margin the narrow phase drops a pair of overlapping sharp polygons whose skins
  // add up to less than it (it reads GJK's 0 for overlapping cores as their distance).
  std::vector<Proximity> touching;
  const auto open = [&](int c) {
    std::uint8_t& s = state[static_cast<std::size_t>(c)];
    if (s == 0) {
      const Vec2 centre = lo + Vec2((c % nx + 0.5) * cell, (c / nx + 0.5) * cell);
      touching.clear();
      world.body_proximities(object, centre, ignore, 0.0, touching);
      s = std::any_of(touching.begin(), touching.end(), [&](const Proximity& p) { return p.distance < -closed; }) ? 2 : 1;
    }
    return s == 1;
  };
  const int start = cell_of(from), goal = cell_of(to);
  std::vector<std::uint8_t> seen(state.size(), 0);
  std::vector<int> stack{start};
  seen[static_cast<std::size_t>(start)] = 1;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    if (c == goal) return false;
    const int i = c % nx, j = c / nx;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int a = i + di, b = j + dj;
        if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx || b >= ny) continue;
        const int n = a + b * nx;
        if (seen[static_cast<std::size_t>(n)] || !open(n)) continue;
        seen[static_cast<std::size_t>(n)] = 1;
        stack.push_back(n);
      }
  }
  return true;
}

std::optional<ClutterScene> generate_clutter_scene(const GenerationParameters& p, int index, std::string* why) {
  Draw draw = scene_draw(p.seed, index);
  const int k = movables_for(p, index);
  const int goal_count = goals_for(p, index);
  Refusals refusals;
  for (int attempt = 1; attempt <= p.attempts; ++attempt) {
    Builder builder(p, draw, k, goal_count);
    std::string reason;
    std::optional<ClutterScene> made = builder.build(reason);
    if (!made) {
      refusals.add(reason);
      continue;
    }
    made->attempts = attempt;
    made->scene.generator->certificate["attempts"] = attempt;
    return made;
  }
  if (why) *why = refusals.most_common();
  return std::nullopt;
}

}  // namespace segman::generator
