#include "plan/validator.hpp"

#include "scene/input_error.hpp"
#include "world/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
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

/// Replays a plan on its own World, tracking where every body is. Bodies change position only at
/// the release of a transfer that carries them, which is what makes "objects not carried never
/// move" checkable: a transfer must pick its object up from the tracked position.
class PlanReplay {
 public:
  /// Replays from `start` (agent and body positions), e.g. the scene's initial configuration.
  PlanReplay(const Scene& scene, const ValidatorTolerances& tolerances, const Configuration& start)
      : scene_(scene), tol_(tolerances), world_(scene), config_(start) {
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

  /// positionDiff(goal object, goal) at the end of `segments` (already replayed).
  std::optional<Violation> check_goal(const std::vector<Segment>& segments) const {
    const int last = static_cast<int>(segments.size()) - 1;
    const Location at{last, last < 0 ? -1 : static_cast<int>(segments[last].agent_path.size()) - 1};
    const double distance = goal_distance();
    if (distance <= tol_.goal) return std::nullopt;
    const std::string object = scene_.goal_object;
    return violation(at, violation_kind::kGoalMissed, object + ", goal", distance,
                     "goal object " + quote(object) + " ends at " +
                         point(config_.bodies[scene_.goal_object_index()]) + ", " +
                         metres(distance) + " from the goal centre " + point(scene_.goal.center) +
                         " (tolerance " + metres(tol_.goal) + ")");
  }

  double goal_distance() const {
    return (config_.bodies[scene_.goal_object_index()] - scene_.goal.center).norm();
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

    // touch: the agent disc is in contact with the object (SPEC.md, grasp model).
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

  /// Every point at most interpolation_step apart along the polyline, vertices included.
  std::optional<Violation> check_motion(int s, const Segment& segment, int carried) {
    const std::vector<Vec2>& path = segment.agent_path;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const Vec2 delta = path[i + 1] - path[i];
      const double length = delta.norm();
      // Coordinates are plausible (checked above) but may lie far outside the arena: the loop
      // still ends early, the points leaving the arena within (arena diagonal / step) steps.
      const double steps = std::max(1.0, std::ceil(length / tol_.interpolation_step));
      for (std::int64_t k = 0; k < steps; ++k) {
        const double t = static_cast<double>(k) / steps;
        const Location at{s, static_cast<int>(i), t * length};
        if (auto v = check_point(at, path[i] + t * delta, segment, carried)) return v;
      }
    }
    return check_point(Location{s, static_cast<int>(path.size()) - 1}, path.back(), segment,
                       carried);
  }

  /// collisions/stableOn at one point: agent (held object exempt) and carried body at
  /// agent + offset against walls and the other bodies at their tracked positions, and both
  /// inside the arena.
  std::optional<Violation> check_point(const Location& at, const Vec2& agent,
                                       const Segment& segment, int carried) {
    const double r = scene_.agent.radius;
    const double agent_out = arena_overshoot(scene_, agent - Vec2(r, r), agent + Vec2(r, r));
    if (agent_out > tol_.penetration)
      return violation(at, violation_kind::kOutOfArena, "agent", agent_out,
                       "agent leaves the arena by " + metres(agent_out) + " at " + point(agent));

    proximities_.clear();
    world_.disc_proximities(agent, r, carried >= 0 ? body_bit(carried) : BodyMask{0}, 0.0,
                            proximities_);
    if (const Proximity* deepest = deepest_penetration()) {
      const std::string other = shape_name(deepest->other);
      return violation(at, violation_kind::kPenetration, "agent, " + other, -deepest->distance,
                       "agent penetrates " + other + " by " + metres(-deepest->distance) + " at " +
                           point(agent));
    }
    if (carried < 0) return std::nullopt;

    const Body& body = scene_.bodies[carried];
    const Vec2 position = agent + segment.offset;
    for (const NamedBox& part : body.parts) {
      const RoundedBox box = part_at(part, position);
      const Vec2 half = box.size / 2;
      const double out = arena_overshoot(scene_, box.center - half, box.center + half);
      if (out > tol_.penetration)
        return violation(at, violation_kind::kOutOfArena, body.name, out,
                         "carried body " + quote(body.name) + " leaves the arena by " +
                             metres(out) + " at " + point(position));
    }
    proximities_.clear();
    world_.body_proximities(carried, position, BodyMask{0}, 0.0, proximities_);
    if (const Proximity* deepest = deepest_penetration()) {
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
    if (body == scene_.goal_object_index()) return true;
    const std::vector<int> movable = scene_.movable_obstacle_indices();
    return std::find(movable.begin(), movable.end(), body) != movable.end();
  }

  /// The deepest entry of proximities_ if it penetrates beyond the tolerance, else null.
  const Proximity* deepest_penetration() const {
    const auto it = std::min_element(
        proximities_.begin(), proximities_.end(),
        [](const Proximity& a, const Proximity& b) { return a.distance < b.distance; });
    return it != proximities_.end() && it->distance < -tol_.penetration ? &*it : nullptr;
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
  World world_;
  Configuration config_;  ///< tracked positions; config_.agent is set at releases only
  std::vector<Proximity> proximities_;  ///< reused query buffer
};

void check_tolerances(const ValidatorTolerances& t) {
  for (double x : {t.interpolation_step, t.penetration, t.touch, t.continuity, t.offset, t.goal,
                   t.stability_max_motion})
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
  if (!result.valid) {
    result.summary = result.first_violation->message;
    return result;
  }
  result.summary = std::to_string(segments.size()) + " segments, " +
                   std::to_string(result.pnp_count) + " PnP, agent path " +
                   metres(result.path_length);
  if (check_goal)
    result.summary += ", goal object " + metres(replay.goal_distance()) + " from the goal centre";
  return result;
}

}  // namespace

ValidationResult validate_plan(const Scene& scene, const Plan& plan,
                               const ValidatorTolerances& tolerances) {
  return validate_segments(scene, scene.initial_configuration(), plan.segments, true, tolerances);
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
