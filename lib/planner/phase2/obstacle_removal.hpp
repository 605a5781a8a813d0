// SeGMan Phase II: guided forward search for obstacle removal (paper IV-B, Fig. 2; docs/design.md
// "Phase II"). Phase I hands over when it is blocked (type 0: the agent cannot reach the goal
// object; type 1: the goal object has no path to the goal) and movable obstacles exist.
//
// The search runs over a forest, one tree per obstacle subset o_set (IV-B.1); a node is
// n = (x, o_set), x being a ManipulationState (configuration and the plan that reached it):
//   1. trees: subsets smallest first, preliminary elimination, y per batch, clustered by DTW of
//      their removal paths, weighted by S_o (IV-B.2; ObjectSetSelection); the next batch joins
//      once every tree reached Phase2Parameters::tree_depth_threshold or has no open node;
//   2. selection: the best node score over the whole forest (IV-B.4, node_score.hpp; the
//      reference variant by default), S_x from the LOGs around the initial positions of the
//      subset's objects (IV-B.3), S_r from pick plans; each expansion discounts the subset (0.8);
//   3. termination: a node's configuration has the blocked path (BlockedPathQuery), tested when
//      it is selected (and, with Phase2Parameters::check_new_children, as soon as it is made);
//   4. expansion (IV-B.5): every object of o_set the agent can reach (a pick plan in x, whose
//      transit is committed) is relocated by a pick-and-place with a soft positionDiff to
//      Phase2Parameters::relocation_candidates subgoals drawn from the green region of the LOG
//      around its current position; every feasible one is committed through the validator
//      (commit_pick_and_place) on a copy of the node's state, scored, and the best
//      children_kept per object join the tree; a node none of whose objects is reachable is
//      dropped; at most max_expansions expansions.
// The World is shared with Phase I: every step puts it in the configuration it works on, and
// run() leaves it in the returned state's configuration.
#pragma once

#include "planner/manipulation_state.hpp"
#include "planner/phase2/blocked_path.hpp"
#include "planner/phase2/search_dump.hpp"
#include "planner/planner.hpp"
#include "planner/segman_parameters.hpp"
#include "world/world.hpp"

#include <random>
#include <string>

namespace segman {

struct ObstacleRemovalOutcome {
  enum class Status {
    Cleared,  ///< a node's configuration has the blocked path: `state` is that node's
    Failed,   ///< no subset survives, every node was dropped, or the expansion limit
    Timeout,  ///< the deadline expired
  };
  Status status = Status::Failed;
  /// Cleared: the solution node's state, i.e. `start` extended by its relocations (transits and
  /// pick-and-places, each accepted by the validator).
  ManipulationState state;
  std::string reason;  ///< why not cleared
  int expansions = 0;
  int relocations = 0;  ///< pick-and-places added to `start` (Cleared only)
  /// Cleared by making room at the blockage's stuck places rather than by opening a route
  /// around them (PathClearance::RoomAtStuckPlaces): Phase I need not avoid them any more.
  bool room_at_stuck_places = false;
};

class ObstacleRemoval {
 public:
  ObstacleRemoval(const Scene& scene, World& world, const SegmanParameters& params,
                  std::mt19937_64& rng, const Deadline& deadline);

  /// Record the LOG polygons of every expanded object (for the search dump; off by default:
  /// converting the regions costs time the search does not need).
  void set_record_pictures(bool on) { record_pictures_ = on; }

  /// Searches for a configuration reachable from `start` (the World must be in its
  /// configuration) in which `blocked` exists, moving only the scene's movable obstacles.
  ObstacleRemovalOutcome run(const ManipulationState& start, const Blockage& blocked);

  /// What the last run() did: trees, clusters, every node with its scores and LOG areas.
  const SearchRoundRecord& record() const { return record_; }

 private:
  const Scene& scene_;
  World& world_;
  const SegmanParameters& params_;
  std::mt19937_64& rng_;
  const Deadline& deadline_;
  bool record_pictures_ = false;
  SearchRoundRecord record_;
};

const char* to_string(ObstacleRemovalOutcome::Status status);

}  // namespace segman
