// The constants of placing several goal objects one at a time (goal_object_sequence.hpp), with
// any single-object planner: each planner's parameters hold one (Planner::multi_object_parameters).
#pragma once

namespace segman {

class ParameterVisitor;

/// The constants of multi-object planning, all this project's choices.
struct MultiObjectParameters {
  /// Lattice spacing of the relaxed routes and the agent's travel, metres: the lattice
  /// fallback's 0.02 m, fine enough for a 0.27 m agent in a 0.3 m corridor.
  double lattice_cell = 0.02;
  /// A route is tested against the other objects and goals at most this far apart, metres.
  double route_check_step = 0.02;
  /// Placements tried in all (re-placements after a placed object was moved included), per goal
  /// object, before the planner gives up.
  int placements_per_object = 3;
  /// A goal object the planner fails to place from a state is tried again only after the other
  /// objects still to place; when every one of them fails from that state, the placement that
  /// led there is undone and the next object tried in its stead (project: a depth-first search
  /// over orders, bounded by placements_per_object). The placement order is an estimate: a
  /// placement it puts first may cut off a later object's way, or an object parked on another's
  /// way must go first. false: the first failure ends the run.
  bool backtrack = true;
  /// Share of the remaining time a placement gets while the search has somewhere else to go
  /// (another object untried from the state, or a placement to undo), 1: all of it (project). A
  /// placement the planner cannot make is given up only at its planner's own limits, which a
  /// hard puzzle's placements reach after most of a 120 s cutoff; the last alternative gets all
  /// that is left.
  double placement_time_share = 1.0 / 3.0;
};

/// The field table (parameter_table/parameter_table.hpp).
void visit_parameters(MultiObjectParameters& p, ParameterVisitor& v);

}  // namespace segman
