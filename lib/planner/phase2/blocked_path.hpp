// The path that Phase II (obstacle removal, paper IV-B) has to clear, and the two questions the
// forward search asks about it:
//   preliminary elimination (IV-B.2): would the path exist if the objects of o_set were deleted?
//   termination (IV-B.1): does a node's configuration x have the path?
// The path is the one Phase I found blocked (paper IV-A.1, IV-A.2; docs/design.md):
//   type 0: the agent cannot reach the goal object (no pick plan), or cannot reach the side of
//           it from which the carry Phase I got stuck on must be made (a push from behind or a
//           pull from ahead, round a turn of a one-cell corridor, say);
//   type 1: the goal object has no path to the goal in the object-as-agent space.
#pragma once

#include "motion/bi_rrt.hpp"
#include "planner/phase1/pick_plan.hpp"
#include "planner/phase2/object_subsets.hpp"
#include "planner/planner.hpp"
#include "planner/segman_parameters.hpp"
#include "world/world.hpp"

#include <random>
#include <vector>

namespace segman {

enum class BlockedPath {
  AgentToGoalObject,  ///< type 0: no pick plan for the goal object
  AgentToCarrySide,   ///< type 0: no agent path to a side of the goal object a carry needs
  GoalObjectToGoal,   ///< type 1: no object path from the goal object to the goal
};

/// A blocked path as Phase I hands it over. For type 1, `avoid` holds the places where Phase I
/// got the goal object stuck following every object path it found (its stuck blockers, paper
/// IV-A step 4): an object path exists, but not one Phase I can follow, so Phase II must open one
/// that avoids them ("a new pick, possibly with obstacles removed").
/// For AgentToCarrySide, `sides` are the agent positions (touching the goal object) from which
/// the carry can be made; the path is clear once the agent can reach one of them.
struct Blockage {
  Blockage(BlockedPath path, std::vector<RoundedBox> avoid = {},  // NOLINT: a plain blocked path
           std::vector<Vec2> sides = {})
      : path(path), avoid(std::move(avoid)), sides(std::move(sides)) {}
  BlockedPath path;
  std::vector<RoundedBox> avoid;  ///< object-as-agent blockers (GoalObjectToGoal)
  std::vector<Vec2> sides;        ///< agent positions to reach (AgentToCarrySide)
  /// A stuck carry Phase I handed over while it could still go on alone: the search gets
  /// Phase2Parameters::stuck_carry_expansions, not max_expansions.
  bool phase_one_could_go_on = false;
};

/// How a configuration has the blocked path (BlockedPathQuery::clearance).
enum class PathClearance {
  Blocked,
  Clear,  ///< the path exists (type 1: avoiding the stuck places)
  /// Type 1 only: no object path avoids the stuck places, but no movable obstacle crowds them any
  /// more, and an object path through them exists: the obstacles that kept the agent from
  /// following the object there have been moved away (Phase2Parameters::stuck_room_diameters).
  RoomAtStuckPlaces,
};

/// "type 0: agent cannot reach the goal object" / "type 1: ...", for logs and dumps.
const char* to_string(BlockedPath path);
/// The paper's number of the blockage: 0 or 1.
int blockage_type(BlockedPath path);

/// Queries about one blocked path in the World's current configuration (the caller puts the
/// World in the configuration asked about). Every random choice comes from the caller's rng.
class BlockedPathQuery {
 public:
  /// The World must be in the configuration Phase I handed over (the crowding of the stuck
  /// places is taken from it).
  BlockedPathQuery(const World& world, const Blockage& blockage, const SegmanParameters& params);

  BlockedPath path() const { return path_; }
  /// The stuck places every object path (type 1) avoids.
  const std::vector<RoundedBox>& avoid() const { return avoid_; }

  /// Preliminary elimination: the blocked path with the objects of `removed` deleted (passable).
  ///   type 0: an agent path from `agent` into the grasp neighbourhood of the goal object,
  ///           ending at its centre (*ref* find_collision_pairs sets the goal object's contact
  ///           off and plans to its centre; here the disc may also not fit at the centre);
  ///           for a carry side, an agent path to one of the sides.
  ///   type 1: an object-as-agent path of the goal object to the goal, avoiding avoid(); or,
  ///           when `removed` holds every movable obstacle that crowded a stuck place at the
  ///           start, one through the stuck places (room made there, see PathClearance).
  /// Bi-RRT with Phase2Parameters::elimination_rrt_tries restarts, stopped (no path) when
  /// `deadline` expires.
  PathResult path_with_removed(const Vec2& agent, const ObjectSet& removed, std::mt19937_64& rng,
                               const Deadline& deadline) const;

  /// The first agent path found from `agent` to one of the carry sides, `passable` deleted.
  PathResult path_to_a_side(const Vec2& agent, BodyMask passable, int tries,
                            std::mt19937_64& rng, const Deadline& deadline) const;

  /// Termination: whether the blocked path exists in the current configuration.
  ///   type 0: a pick plan for the goal object (find_pick_plan_if_approachable with
  ///           reach_grasp_trials grasps of reach_rrt_tries Bi-RRT restarts); for a carry side,
  ///           an agent path to one of the sides (termination_rrt_tries restarts);
  ///   type 1: an object path to the goal avoiding avoid() (termination_rrt_tries restarts);
  ///           failing that, RoomAtStuckPlaces if stuck places were crowded at the start, none
  ///           is now, and an object path through them exists.
  PathClearance clearance(const Vec2& agent, std::mt19937_64& rng, const Deadline& deadline) const;
  bool is_clear(const Vec2& agent, std::mt19937_64& rng, const Deadline& deadline) const {
    return clearance(agent, rng, deadline) != PathClearance::Blocked;
  }

  /// The movable obstacles closer to a stuck place than Phase2Parameters::stuck_room_diameters
  /// agent diameters, in the World's current configuration (the place taken as the disc
  /// inscribed in its blocker): between such an obstacle and the goal object stuck there, the
  /// agent cannot pass to get round the object.
  BodyMask bodies_crowding_stuck_places() const;
  /// Those of the configuration the query was made in.
  BodyMask initially_crowding() const { return initially_crowding_; }

 private:
  /// A Bi-RRT object path of the goal object to the goal with `passable` deleted, avoiding the
  /// stuck places or not, with `tries` restarts (one seed drawn from rng).
  PathResult object_path(BodyMask passable, bool avoiding_stuck_places, int tries,
                         std::mt19937_64& rng, const Deadline& deadline) const;

  const World& world_;
  BlockedPath path_;
  std::vector<RoundedBox> avoid_;
  std::vector<Vec2> sides_;
  const SegmanParameters& params_;
  BodyMask initially_crowding_ = 0;
  SegmanParameters reach_params_;  ///< reachability_parameters(params_)
  int goal_object_;
};

/// A pick plan of `body` (find_pick_plan), tried only when a cheaper necessary condition holds:
/// a Bi-RRT of the agent into the body's grasp neighbourhood (grasp_neighbourhood.hpp). An
/// unreachable object then costs one failing Bi-RRT instead of one per grasp tried (Phase II
/// asks this for every object of o_set in every child it scores). `params` are the
/// reachability parameters.
PickPlan find_pick_plan_if_approachable(const World& world, const Vec2& agent, int body,
                                        const SegmanParameters& params, std::mt19937_64& rng,
                                        const Deadline& deadline);

/// The parameters of a reachability pick plan in Phase II (*ref*
/// is_reachable): the planner's, with Phase2Parameters::reach_grasp_trials grasps of
/// reach_rrt_tries Bi-RRT restarts each.
SegmanParameters reachability_parameters(const SegmanParameters& params);

}  // namespace segman
