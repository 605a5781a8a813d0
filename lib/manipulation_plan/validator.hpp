// The independent plan validator: the source of truth for "solved" (docs/design.md, "The validator").
//
// It shares no code with any planner: it replays the plan against the scene using only the World
// queries (signed distances, stability) and decides by the paper's logical constraints:
//   - continuity: the plan starts where the agent is and consecutive segments meet;
//   - collisions (stableOn/collisions): at every point of each segment, between the interpolated
//     points too, the agent disc and the carried body penetrate no wall and no other body deeper
//     than the tolerance (agent vs the held object is exempt), and both stay inside the arena;
//   - touch: a transfer starts with the agent touching the object it carries;
//   - stable (grasp): the carried body keeps its offset to the agent; bodies not carried never
//     move, so a transfer must pick its object up where the previous transfers left it;
//   - stableOn at release: after every transfer nothing overlaps enough to be pushed;
//   - positionDiff(goal): every goal object's centre ends at the centre of its own goal (one
//     goal object in most scenes, several in a multi-object scene).
// The checks run in plan order and the first failure is reported.
#pragma once

#include "manipulation_plan/clearance.hpp"
#include "manipulation_plan/plan.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace segman {

/// Every tolerance of the validator, in metres. The defaults are the benchmark's stated
/// tolerances (docs/design.md): a plan is "solved" only if it passes with these.
class ParameterVisitor;

struct ValidatorTolerances {
  /// Segments are checked at points at most this far apart along the agent polyline (the carried
  /// body moves rigidly with it), and again between two of them wherever the distances measured
  /// there cannot rule out a penetration beyond `penetration` in between (docs/design.md,
  /// "The validator"). 1 cm.
  double interpolation_step = 0.01;
  /// The refinement between two checked points stops at stretches this short, which can hide a
  /// penetration at most half of this deeper than `penetration`: the tolerance holds along the
  /// whole motion to 0.5 um, the order of Box2D's float accuracy. 1 um.
  double between_samples = 1e-6;
  /// Largest accepted penetration between the agent or the carried body and a wall or another
  /// body. Covers Box2D's float geometry (~1e-6 m) and optimizer constraint residuals. 1 mm.
  double penetration = 1e-3;
  /// touch (grasp): the agent-object signed distance at the first point of a transfer must be at
  /// most this (and not below -penetration). 1 mm.
  double touch = 1e-3;
  /// Largest gap between the end of a segment and the start of the next one (and between the
  /// plan's start and the agent's initial position): the plan is one continuous motion.
  double continuity = 1e-6;
  /// A transfer's offset must equal (object position - first agent point) to this: the object is
  /// picked up where it lies, not somewhere else.
  double offset = 1e-6;
  /// Every goal object's centre must end this close to its goal's centre. 2 cm.
  double goal = 0.02;
  /// At a release, one physics step may move no body further than this (World::is_stable). 1 mm.
  double stability_max_motion = 1e-3;
  /// Reporting only, no rule: a valid plan whose clearance (manipulation_plan/clearance.hpp) is
  /// between 0 and this is reported "grazing" (below zero: "penetrating within tolerance"). A
  /// tenth of a millimetre: below what a robot's position control holds. This project's.
  double grazing = 1e-4;
};
/// The field table (parameter_table/parameter_table.hpp).
void visit_parameters(ValidatorTolerances& p, ParameterVisitor& v);

/// Names of the violation kinds (Violation::kind), one per check.
namespace violation_kind {
inline constexpr std::string_view kEmptySegment = "empty_segment";    ///< a segment has no point
inline constexpr std::string_view kBadCoordinate = "bad_coordinate";  ///< NaN/Inf, > kMaxCoordinate
inline constexpr std::string_view kDiscontinuity = "discontinuity";   ///< the agent jumps
inline constexpr std::string_view kUnknownObject = "unknown_object";
inline constexpr std::string_view kNotMovable = "not_movable";  ///< neither goal object nor listed
inline constexpr std::string_view kObjectMoved = "object_moved";  ///< picked up where it is not
inline constexpr std::string_view kNoTouch = "no_touch";          ///< grasp without contact
inline constexpr std::string_view kPenetration = "penetration";
inline constexpr std::string_view kOutOfArena = "out_of_arena";
inline constexpr std::string_view kUnstable = "unstable";        ///< release that gets pushed
inline constexpr std::string_view kGoalMissed = "goal_missed";
}  // namespace violation_kind

/// The first constraint a plan breaks.
struct Violation {
  int segment = -1;   ///< index into Plan::segments (-1: the plan as a whole)
  int waypoint = -1;  ///< index into that segment's agent_path (start of the interpolated step)
  std::string kind;   ///< one of violation_kind
  std::string bodies;  ///< the bodies involved, e.g. "agent, wall 'wall2_h'"
  double depth = 0.0;  ///< metres: penetration depth, gap, jump, goal distance (0: not geometric)
  std::string message;  ///< "segment 3 waypoint 17: agent penetrates wall 'wall2_h' by 0.0123 m"
};

struct ValidationResult {
  bool valid = false;
  std::optional<Violation> first_violation;  ///< set iff !valid
  /// One line without a verdict prefix (the caller prints valid/invalid): the plan's figures when
  /// valid ("3 segments, 2 PnP, agent path 7.12 m, ..."), else the first violation's message.
  std::string summary;
  /// The plan's exact continuous clearance (validate_plan of a valid plan only; the verdict does
  /// not depend on it).
  std::optional<PlanClearance> clearance;
  int pnp_count = 0;    ///< number of transfers
  double path_length = 0.0;  ///< length of the agent's polyline over all segments, metres
  std::int64_t points_checked = 0;  ///< points of the motion checked, the refined ones included
  std::int64_t points_refined = 0;  ///< points checked between two interpolation steps
};

/// Replays `plan` on `scene` and checks every constraint above. Never throws on a bad plan (that
/// is a violation); throws std::invalid_argument only for non-positive tolerances.
ValidationResult validate_plan(const Scene& scene, const Plan& plan,
                               const ValidatorTolerances& tolerances = {});

/// Whether `plan` was made for `scene`: nothing when its task is the scene's task name, else the
/// reason ("the plan is for task 'wall', the scene is 'wall-easy'"). The geometry never says it:
/// a plan for one task can pass on another that happens to share its free space, so callers
/// refuse such a pair unless the user asks for it.
std::optional<std::string> task_mismatch(const Scene& scene, const Plan& plan);

/// The same checks for a piece of plan that continues from `start` (agent and body positions,
/// e.g. a planner's current state), without the final goal check: a planner can vet a motion
/// with the validator's own rules before appending it. Segment indices in violations count from
/// the first of `segments`. Throws std::invalid_argument if `start` does not fit the scene.
ValidationResult validate_continuation(const Scene& scene, const Configuration& start,
                                       const std::vector<Segment>& segments,
                                       const ValidatorTolerances& tolerances = {});

}  // namespace segman
