#include "manipulation_plan/validator.hpp"

#include "scene/input_error.hpp"
#include "world/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <limits>
#include <stdexcept>
#include <vector>

namespace segman {
namespace {

/// A length in metres in messages: 4 significant digits keeps sub-millimetre depths readable.
std::string metres(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g m", x);
  return buffer;
}
std::string point(const Vec2& p) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "(%.4f, %.4f)", p.x(), p.y());
  return buffer;
}

/// Where along the plan a check happens: a waypoint, or a point interpolated `along` metres past
/// it towards the next waypoint.
struct Location {
  int segment = -1;
  int waypoint = -1;
  double along = 0.0;

  std::string describe() const {
    if (segment < 0) return "plan";
    std::string text = "segment " + std::to_string(segment);
    text += " waypoint " + std::to_string(waypoint);
    if (along > 0.0) text += " +" + metres(along);
    return text;
  }
};

Violation violation(const Location& at, std::string_view kind, std::string bodies, double depth,
                    const std::string& what) {
  return Violation{at.segment, at.waypoint, std::string(kind), std::move(bodies), depth,
                   at.describe() + ": " + what};
}

/// How far a footprint with extents [low, high] sticks out of the arena (<= 0: inside).
double arena_overshoot(const Scene& scene, const Vec2& low, const Vec2& high) {
  return std::max((scene.arena_min - low).maxCoeff(), (high - scene.arena_max).maxCoeff());
}

/// Finite and within Plan::kMaxCoordinate: everything the replay can compute with.
bool plausible(const Vec2& p) {
  return p.allFinite() && p.cwiseAbs().maxCoeff() <= Plan::kMaxCoordinate;
}

/// Its own, not plan/polyline.hpp's: the validator shares no code with the planner it checks.
double polyline_length(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

/// A pair of shapes the motion of a segment can press together: a moving shape (the agent,
/// moving = -1, or part `moving` of the carried body) and a world shape.
struct PairKey {
  int moving = -1;
  int kind = 0;  ///< ShapeRef::Kind of the world shape
  int index = -1;
  int part = 0;
  auto operator<=>(const PairKey&) const = default;
};

struct PairDistance {
  PairKey key;
  double distance = 0.0;
};

/// What the replay learnt at one point of a segment: the first rule broken there, if any, and the
/// signed distance of every pair closer than the margin, sorted by key.
struct Probe {
  Location at;
  double s = 0.0;  ///< arc length from the edge's first vertex
  Vec2 agent = Vec2::Zero();
  std::optional<Violation> violation;
  std::vector<PairDistance> pairs;

  std::optional<double> distance(const PairKey& key) const {
    const auto it = std::lower_bound(pairs.begin(), pairs.end(), key,
                                     [](const PairDistance& p, const PairKey& k) { return p.key < k; });
    if (it == pairs.end() || it->key != key) return std::nullopt;
    return it->distance;
  }
};

/// Replays a plan on its own World, tracking where every body is. Bodies change position only at
/// the release of a transfer that carries them, which is what makes "objects not carried never
/// move" checkable: a transfer must pick its object up from the tracked position.
class PlanReplay {
 public:
  /// Replays from `start` (agent and body positions), e.g. the scene's initial configuration.
  PlanReplay(const Scene& scene, const ValidatorTolerances& tolerances, const Configuration& start)
      : scene_(scene), tol_(tolerances), margin_(0.5 * tolerances.interpolation_step), world_(scene),
        config_(start) {
    world_.set_configuration(config_);
  }

  /// Every segment check, in order; the first violation.
  std::optional<Violation> replay(const std::vector<Segment>& segments) {
    Vec2 previous_end = config_.agent;
    for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
      if (auto v = check_segment(s, segments[s], previous_end)) return v;
      previous_end = segments[s].agent_path.back();
    }
    return std::nullopt;
  }

  /// positionDiff(goal object, goal) at the end of `segments` (already replayed), for every goal
  /// object of the scene, each at its own goal; the first one missed is the violation.
  std::optional<Violation> check_goal(const std::vector<Segment>& segments) const {
    const int last = static_cast<int>(segments.size()) - 1;
    const Location at{last, last < 0 ? -1 : static_cast<int>(segments[last].agent_path.size()) - 1};
    for (const ObjectGoal& g : scene_.object_goals()) {
      const Vec2& end = config_.bodies[scene_.body_index(g.object)];
      const double distance = (end - g.goal.center).norm();
      if (distance <= tol_.goal) continue;
      return violation(at, violation_kind::kGoalMissed, g.object + ", " + g.goal.name, distance,
                       "goal object " + quote(g.object) + " ends at " + point(end) + ", " +
                           metres(distance) + " from the centre of its goal " + quote(g.goal.name) +
                           " " + point(g.goal.center) + " (tolerance " + metres(tol_.goal) + ")");
    }
    return std::nullopt;
  }

  /// The largest distance of a goal object from its goal's centre.
  double goal_distance() const {
    double worst = 0.0;
    for (const ObjectGoal& g : scene_.object_goals())
      worst = std::max(worst, (config_.bodies[scene_.body_index(g.object)] - g.goal.center).norm());
    return worst;
  }

 private:
  std::optional<Violation> check_segment(int s, const Segment& segment, const Vec2& previous_end) {
    const Location start{s, 0};
    if (segment.agent_path.empty())
      return violation(start, violation_kind::kEmptySegment, "agent", 0.0, "segment has no point");
    for (std::size_t i = 0; i < segment.agent_path.size(); ++i)
      if (!plausible(segment.agent_path[i]))
        return violation(Location{s, static_cast<int>(i)}, violation_kind::kBadCoordinate, "agent",
                         0.0, "agent position is NaN/Inf or absurdly far");
    if (segment.kind == Segment::Kind::Transfer && !plausible(segment.offset))
      return violation(start, violation_kind::kBadCoordinate, segment.object, 0.0,
                       "offset is NaN/Inf or absurdly far");

    // Continuity: one motion, no teleport (from the start position for segment 0).
    const double jump = (segment.agent_path.front() - previous_end).norm();
    if (jump > tol_.continuity) {
      const std::string from =
          s == 0 ? "the start position" : "the end of segment " + std::to_string(s - 1);
      return violation(start, violation_kind::kDiscontinuity, "agent", jump,
                       "agent jumps " + metres(jump) + " from " + from + " " +
                           point(previous_end) + " to " + point(segment.agent_path.front()));
    }

    int carried = -1;
    if (segment.kind == Segment::Kind::Transfer) {
      carried = scene_.body_index(segment.object);
      if (auto v = check_grasp(start, segment, carried)) return v;
    }
    if (auto v = check_motion(s, segment, carried)) return v;
    if (carried < 0) return std::nullopt;
    const Location end{s, static_cast<int>(segment.agent_path.size()) - 1};
    return check_release(end, segment, carried);
    return std::nullopt;
  }

  /// The grasp at the first point of a transfer: a movable body, picked up where it lies, touched.
  std::optional<Violation> check_grasp(const Location& at, const Segment& segment, int body) {
    if (body < 0)
      return violation(at, violation_kind::kUnknownObject, segment.object, 0.0,
                       "transfer of unknown object " + quote(segment.object));
    if (!may_move(body))
      return violation(at, violation_kind::kNotMovable, segment.object, 0.0,
                       "transfer of " + quote(segment.object) +
                           ", which is neither the goal object nor a listed movable obstacle");

    const Vec2& agent = segment.agent_path.front();
    const Vec2 claimed = agent + segment.offset;
    const double mismatch = (claimed - config_.bodies[body]).norm();
    if (mismatch > tol_.offset)
      return violation(at, violation_kind::kObjectMoved, segment.object, mismatch,
                       "transfer picks " + quote(segment.object) + " up at " + point(claimed) +
                           " (agent + offset) but it lies at " + point(config_.bodies[body]) +
                           ": a body that is not carried cannot move");

    // touch: the agent disc is in contact with the object (the paper's grasp model).
    const double distance = world_.disc_body_distance(agent, scene_.agent.radius, body).distance;
    const std::string bodies = "agent, body " + quote(segment.object);
    if (distance > tol_.touch)
      return violation(at, violation_kind::kNoTouch, bodies, distance,
                       "agent does not touch " + quote(segment.object) + " at the grasp: gap " +
                           metres(distance));
    if (distance < -tol_.penetration)
      return violation(at, violation_kind::kPenetration, bodies, -distance,
                       "agent penetrates body " + quote(segment.object) + " at the grasp by " +
                           metres(-distance));
    return std::nullopt;
  }

  /// The motion of a segment, edge by edge: the points at most interpolation_step apart
  /// (vertices included) are checked as they always were, and every stretch between two of them
  /// where a penetration beyond the tolerance cannot be ruled out is checked again at its middle,
  /// recursively (refine), so that no point in between penetrates deeper either.
  std::optional<Violation> check_motion(int s, const Segment& segment, int carried) {
    const std::vector<Vec2>& path = segment.agent_path;
    const int last = static_cast<int>(path.size()) - 1;
    // Four probes reused along the path: the stretch (a, b) is refined knowing its neighbours l
    // and r on the same edge, and b's own violation counts after any found before it.
    Probe* l = &window_[0];
    Probe* a = &window_[1];
    Probe* b = &window_[2];
    Probe* r = &window_[3];
    probe(*a, Location{s, 0}, path.front(), segment, carried, 0.0);
    if (a->violation) return a->violation;
    for (int i = 0; i < last; ++i) {
      const Vec2 delta = path[i + 1] - path[i];
      const double length = delta.norm();
      // Coordinates are plausible (checked above) but may lie far outside the arena: the loop
      // still ends early, the points leaving the arena within (arena diagonal / step) steps.
      const auto steps = static_cast<std::int64_t>(std::max(1.0, std::ceil(length / tol_.interpolation_step)));
      // Sample k of the edge; the next vertex is described as that vertex, as it always was.
      const auto sample = [&](Probe& into, std::int64_t k) {
        if (k == steps) return probe(into, Location{s, i + 1}, path[i + 1], segment, carried, length);
        const double t = static_cast<double>(k) / static_cast<double>(steps);
        probe(into, Location{s, i, t * length}, path[i] + t * delta, segment, carried, t * length);
      };
      a->s = 0.0;
      bool have_l = false;
      sample(*b, 1);
      bool have_r = steps >= 2;
      if (have_r) sample(*r, 2);
      for (std::int64_t k = 1;; ++k) {
        if (auto v = refine(segment, carried, have_l ? l : nullptr, *a, *b, have_r ? r : nullptr, 0)) return v;
        if (b->violation) return b->violation;
        if (k == steps) break;
        Probe* free = l;
        l = a;
        a = b;
        b = r;
        r = free;
        have_l = true;
        have_r = k + 2 <= steps;
        if (have_r) sample(*r, k + 2);
      }
      std::swap(a, b);  // the edge's last probe, its end vertex, starts the next edge
    }
    return std::nullopt;
  }

  /// The first violation strictly between probes a and b (same edge, a before b), looked for
  /// where pair_bound() cannot rule one out: the middle is probed and both halves refined, the
  /// left one first. Stops at tol_.between_samples: a stretch that short can hide a penetration
  /// at most half as much deeper than the tolerance.
  std::optional<Violation> refine(const Segment& segment, int carried, const Probe* l, const Probe& a,
                                  const Probe& b, const Probe* r, std::size_t depth) {
    const double h = b.s - a.s;
    if (h <= tol_.between_samples || safe(l, a, b, r)) return std::nullopt;
    if (depth == middles_.size()) middles_.emplace_back();  // a deque: the others stay put
    Probe& m = middles_[depth];
    const Location at{a.at.segment, a.at.waypoint, a.at.along + 0.5 * h};
    ++points_refined_;
    probe(m, at, 0.5 * (a.agent + b.agent), segment, carried, 0.5 * (a.s + b.s));
    if (auto v = refine(segment, carried, l, a, m, &b, depth + 1)) return v;
    if (m.violation) return m.violation;
    return refine(segment, carried, &a, m, b, r, depth + 1);
  }

  /// Whether no pair can come closer than -penetration between a and b. Every pair distance is a
  /// convex function of the translation along the edge (the signed distance between two convex
  /// shapes, one of them translating) and changes at most as fast as the shapes move.
  bool safe(const Probe* l, const Probe& a, const Probe& b, const Probe* r) const {
    std::size_t i = 0, j = 0;
    while (i < a.pairs.size() || j < b.pairs.size()) {
      const bool from_a = j == b.pairs.size() || (i < a.pairs.size() && a.pairs[i].key <= b.pairs[j].key);
      const bool from_b = i == a.pairs.size() || (j < b.pairs.size() && b.pairs[j].key <= a.pairs[i].key);
      const PairKey& key = from_a ? a.pairs[i].key : b.pairs[j].key;
      const std::optional<double> fa = from_a ? std::optional(a.pairs[i].distance) : std::nullopt;
      const std::optional<double> fb = from_b ? std::optional(b.pairs[j].distance) : std::nullopt;
      if (pair_bound(key, l, a, fa, b, fb, r) < -tol_.penetration) return false;
      i += from_a;
      j += from_b;
    }
    return true;
  }

  /// The lowest pair `key` can be between a and b: the largest of the lines below its convex,
  /// 1-Lipschitz distance there (cones from both ends, and the secants through l, a and through
  /// b, r extended), minimised over the stretch. A pair absent from a probe is beyond margin_.
  double pair_bound(const PairKey& key, const Probe* l, const Probe& a, std::optional<double> fa, const Probe& b,
                    std::optional<double> fb, const Probe* r) const {
    const double h = b.s - a.s;
    const double ya = fa.value_or(margin_), yb = fb.value_or(margin_);
    struct Line {
      double y0, slope;  // value at a, and per metre towards b
    };
    Line lines[4] = {{ya, -1.0}, {yb - h, 1.0}};
    int n = 2;
    if (l && fa)
      if (const auto fl = l->distance(key)) lines[n++] = {ya, (ya - *fl) / (a.s - l->s)};
    if (r && fb)
      if (const auto fr = r->distance(key)) {
        const double slope = (*fr - yb) / (r->s - b.s);
        lines[n++] = {yb - slope * h, slope};
      }
    const auto envelope = [&](double x) {
      double y = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < n; ++k) y = std::max(y, lines[k].y0 + lines[k].slope * x);
      return y;
    };
    double lowest = std::min(envelope(0.0), envelope(h));
    for (int p = 0; p < n; ++p)
      for (int q = p + 1; q < n; ++q) {
        const double ds = lines[p].slope - lines[q].slope;
        if (ds == 0.0) continue;
        const double x = (lines[q].y0 - lines[p].y0) / ds;
        if (x > 0.0 && x < h) lowest = std::min(lowest, envelope(x));
      }
    return lowest;
  }

  /// collisions/stableOn at one point: agent (held object exempt) and carried body at
  /// agent + offset against walls and the other bodies at their tracked positions, and both
  /// inside the arena; with every pair's signed distance up to margin_, for refine().
  void probe(Probe& result, const Location& at, const Vec2& agent, const Segment& segment, int carried, double s) {
    ++points_checked_;
    result.pairs.clear();
    result.at = at;
    result.s = s;
    result.agent = agent;
    const double r = scene_.agent.radius;
    proximities_.clear();
    world_.disc_proximities(agent, r, carried >= 0 ? body_bit(carried) : BodyMask{0}, margin_, proximities_);
    const std::size_t agent_pairs = proximities_.size();
    Vec2 position = Vec2::Zero();
    if (carried >= 0) {
      position = agent + segment.offset;
      world_.body_proximities(carried, position, BodyMask{0}, margin_, proximities_);
    }
    for (std::size_t k = 0; k < proximities_.size(); ++k) {
      const Proximity& p = proximities_[k];
      const int moving = k < agent_pairs ? -1 : p.query_part;
      result.pairs.push_back({PairKey{moving, static_cast<int>(p.other.kind), p.other.index, p.other.part}, p.distance});
    }
    std::sort(result.pairs.begin(), result.pairs.end(),
              [](const PairDistance& x, const PairDistance& y) { return x.key < y.key; });
    result.violation = point_violation(at, agent, position, carried, agent_pairs);
  }

  /// The first rule broken at a probed point, in the order agent in the arena, agent
  /// penetration, carried body in the arena, carried body penetration (proximities_ holds the
  /// agent's first `agent_pairs` entries, then the body's).
  std::optional<Violation> point_violation(const Location& at, const Vec2& agent, const Vec2& position, int carried,
                                           std::size_t agent_pairs) const {
    const double r = scene_.agent.radius;
    const double agent_out = arena_overshoot(scene_, agent - Vec2(r, r), agent + Vec2(r, r));
    if (agent_out > tol_.penetration)
      return violation(at, violation_kind::kOutOfArena, "agent", agent_out,
                       "agent leaves the arena by " + metres(agent_out) + " at " + point(agent));
    const auto agent_end = proximities_.begin() + static_cast<std::ptrdiff_t>(agent_pairs);
    if (const Proximity* deepest = deepest_penetration(proximities_.begin(), agent_end)) {
      const std::string other = shape_name(deepest->other);
      return violation(at, violation_kind::kPenetration, "agent, " + other, -deepest->distance,
                       "agent penetrates " + other + " by " + metres(-deepest->distance) + " at " +
                           point(agent));
    }
    if (carried < 0) return std::nullopt;

    const Body& body = scene_.bodies[carried];
    for (const NamedBox& part : body.parts) {
      // The exact extents of the (possibly turned) part: the arena is an axis-aligned box.
      const Bounds bounds = shape_bounds(part_at(part, position));
      const double out = arena_overshoot(scene_, bounds.lower, bounds.upper);
      if (out > tol_.penetration)
        return violation(at, violation_kind::kOutOfArena, body.name, out,
                         "carried body " + quote(body.name) + " leaves the arena by " +
                             metres(out) + " at " + point(position));
    }
    if (const Proximity* deepest = deepest_penetration(agent_end, proximities_.end())) {
      const std::string other = shape_name(deepest->other);
      return violation(at, violation_kind::kPenetration, body.name + ", " + other,
                       -deepest->distance,
                       "carried body " + quote(body.name) + " penetrates " + other + " by " +
                           metres(-deepest->distance) + " at " + point(position));
    }
    return std::nullopt;
  }

  /// stableOn at a release: the body stays where the agent put it, and nothing gets pushed.
  std::optional<Violation> check_release(const Location& at, const Segment& segment, int body) {
    const Vec2& agent = segment.agent_path.back();
    config_.bodies[body] = agent + segment.offset;
    world_.set_body_position(body, config_.bodies[body]);
    config_.agent = agent;
    if (world_.is_stable(config_, tol_.stability_max_motion)) return std::nullopt;
    return violation(at, violation_kind::kUnstable, segment.object, 0.0,
                     "release of " + quote(segment.object) + " at " + point(config_.bodies[body]) +
                         " is not stable: a physics step moves a body more than " +
                         metres(tol_.stability_max_motion));
  }

  bool may_move(int body) const {
    for (const ObjectGoal& g : scene_.object_goals())
      if (body == scene_.body_index(g.object)) return true;
    const std::vector<int> movable = scene_.movable_obstacle_indices();
    return std::find(movable.begin(), movable.end(), body) != movable.end();
  }

  /// The deepest entry of [begin, end) if it penetrates beyond the tolerance, else null.
  const Proximity* deepest_penetration(std::vector<Proximity>::const_iterator begin,
                                       std::vector<Proximity>::const_iterator end) const {
    const auto it = std::min_element(begin, end, [](const Proximity& a, const Proximity& b) {
      return a.distance < b.distance;
    });
    return it != end && it->distance < -tol_.penetration ? &*it : nullptr;
  }

  std::string shape_name(const ShapeRef& shape) const {
    if (shape.kind == ShapeRef::Kind::Wall) return "wall " + quote(scene_.walls[shape.index].name);
    const Body& body = scene_.bodies[shape.index];
    std::string name = "body " + quote(body.name);
    if (body.parts.size() > 1) name += " (part " + quote(body.parts[shape.part].name) + ")";
    return name;
  }

  const Scene& scene_;
  const ValidatorTolerances& tol_;
  /// How far from each other probe() measures pairs: between two samples at most
  /// interpolation_step apart, a pair farther than half of it at both cannot touch.
  double margin_;
  World world_;
  Configuration config_;  ///< tracked positions; config_.agent is set at releases only
  std::vector<Proximity> proximities_;  ///< reused query buffer
  Probe window_[4];          ///< check_motion's probes, reused
  std::deque<Probe> middles_;  ///< refine()'s, one per depth
  std::int64_t points_checked_ = 0;  ///< every probe()
  std::int64_t points_refined_ = 0;  ///< the probes of refine()

 public:
  std::int64_t points_checked() const { return points_checked_; }
  std::int64_t points_refined() const { return points_refined_; }
};

void check_tolerances(const ValidatorTolerances& t) {
  for (double x : {t.interpolation_step, t.penetration, t.touch, t.continuity, t.offset, t.goal,
                   t.stability_max_motion, t.between_samples, t.grazing})
    if (!(x > 0.0) || !std::isfinite(x))
      throw std::invalid_argument("validate: every tolerance must be positive and finite");
}

/// Runs the replay of `segments` from `start`; the goal is checked only when `check_goal`.
ValidationResult validate_segments(const Scene& scene, const Configuration& start,
                                   const std::vector<Segment>& segments, bool check_goal,
                                   const ValidatorTolerances& tolerances) {
  check_tolerances(tolerances);
  if (start.bodies.size() != scene.bodies.size())
    throw std::invalid_argument("validate: the start configuration does not match the scene");
  ValidationResult result;
  for (const Segment& segment : segments) {
    result.pnp_count += segment.kind == Segment::Kind::Transfer ? 1 : 0;
    result.path_length += polyline_length(segment.agent_path);
  }

  PlanReplay replay(scene, tolerances, start);
  result.first_violation = replay.replay(segments);
  if (!result.first_violation && check_goal) result.first_violation = replay.check_goal(segments);
  result.valid = !result.first_violation.has_value();
  result.points_checked = replay.points_checked();
  result.points_refined = replay.points_refined();
  if (!result.valid) {
    result.summary = result.first_violation->message;
    return result;
  }
  result.summary = std::to_string(segments.size()) + " segments, " +
                   std::to_string(result.pnp_count) + " PnP, agent path " +
                   metres(result.path_length);
  if (check_goal && scene.more_goals.empty())
    result.summary += ", goal object " + metres(replay.goal_distance()) + " from the goal centre";
  else if (check_goal)
    result.summary += ", " + std::to_string(1 + scene.more_goals.size()) +
                      " goal objects placed, the farthest " + metres(replay.goal_distance()) +
                      " from its goal centre";
  return result;
}

/// How close a plan comes, in words: "; clearance: walls 3.2 mm, bodies 1.05 mm, 2 contacts",
/// with "grazing" or "penetrating within tolerance" and where, for walls and for bodies each
/// (walls first), when it is so.
std::string clearance_summary(const PlanClearance& c, double grazing) {
  const auto millimetres = [](double x) {
    if (!std::isfinite(x)) return std::string("none near");
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g mm", x * 1e3);
    return std::string(buffer);
  };
  std::string text = "; clearance: walls " + millimetres(c.walls_m) + ", bodies " + millimetres(c.bodies_m) +
                     ", " + std::to_string(c.contacts) + (c.contacts == 1 ? " contact" : " contacts");
  const auto verdict = [&](double closest, int segment, const std::string& pair) {
    const std::string where = "segment " + std::to_string(segment) + ", " + pair;
    if (closest < 0.0) text += "; penetrating within tolerance (" + where + ")";
    else if (closest < grazing) text += "; grazing (" + where + ")";
  };
  verdict(c.walls_m, c.walls_segment, c.walls_pair);
  verdict(c.bodies_m, c.bodies_segment, c.bodies_pair);
  return text;
}

}  // namespace

ValidationResult validate_plan(const Scene& scene, const Plan& plan,
                               const ValidatorTolerances& tolerances) {
  ValidationResult result =
      validate_segments(scene, scene.initial_configuration(), plan.segments, true, tolerances);
  if (result.valid) {
    result.clearance = plan_clearance(scene, plan);
    result.summary += clearance_summary(*result.clearance, tolerances.grazing);
  }
  return result;
}


std::optional<std::string> task_mismatch(const Scene& scene, const Plan& plan) {
  if (plan.task == scene.task) return std::nullopt;
  return "the plan is for task " + quote(plan.task) + ", the scene is " + quote(scene.task);
}

ValidationResult validate_continuation(const Scene& scene, const Configuration& start,
                                       const std::vector<Segment>& segments,
                                       const ValidatorTolerances& tolerances) {
  return validate_segments(scene, start, segments, false, tolerances);
}

}  // namespace segman
