// The field tables of the motion primitives' parameter structs (parameter_table/parameter_table.hpp).
#include "motion/bottlenecks.hpp"
#include "motion/rrt_parameters.hpp"
#include "motion/shortest_path.hpp"
#include "parameter_table/parameter_table.hpp"

namespace segman {

void visit_parameters(RrtParameters& p, ParameterVisitor& v) {
  using S = ParameterSource;
  const ParameterRange nonneg = at_least(0.0), pos = greater_than(0.0);
  // seed and stop are set per query by the caller, not parameters.
  v.field("range", p.range, {"m", S::Reference, pos, "RRTConnect range: longest motion added to a tree in one extension"});
  v.field("motion_resolution", p.motion_resolution, {"m", S::Project, pos, "validity resolution: interior states grown by half of it, checked along a motion at most motion_resolution - 2 clearance apart"});
  v.field("clearance", p.clearance, {"m", S::Project, nonneg, "smallest distance every interior state and motion keeps from every obstacle (by denser checks along a motion, not by growing the states)"});
  v.field("tries", p.tries, {"count", S::Reference, at_least(1), "independent restarts, each with its own seed and budget (N = 1-3)"});
  v.field("max_samples_per_try", p.max_samples_per_try, {"count", S::Project, at_least(1), "deterministic budget of one try (99th percentile of successful queries <= 11000)"});
  v.field("time_budget_per_try", p.time_budget_per_try, {"s", S::Project, pos, "wall-clock safety net of one try"});
  v.field("endpoint_tolerance", p.endpoint_tolerance, {"m", S::Project, nonneg, "start and goal may penetrate this deep (the validator's penetration tolerance)"});
  v.field("object_min_side_in_agent_diameters", p.object_min_side_in_agent_diameters, {"agent diameters", S::Reference, nonneg, "object-as-agent footprint: each side raised to this (room for the agent)"});
  v.field("object_own_footprint_zone_in_agent_diameters", p.object_own_footprint_zone_in_agent_diameters, {"agent diameters", S::Project, nonneg, "near start and goal the object's own footprint is used where the inflated one does not fit"});
  v.field("lattice_fallback", p.lattice_fallback, {"bool", S::Project, any_value(), "when every try fails, an A* over a lattice of the free space decides"});
  v.field("lattice_first", p.lattice_first, {"bool", S::Project, any_value(), "the lattice search runs before the tries (for a yes/no query: same answer, cheaper)"});
  v.field("lattice_cell", p.lattice_cell, {"m", S::Project, pos, "lattice spacing: below the narrowest band it must thread"});
  v.field("disproof_first", p.disproof_first, {"bool", S::Project, any_value(), "a coarse lattice test may prove first that no path exists (same results, cheaper)"});
  v.field("disproof_cell", p.disproof_cell, {"m", S::Project, pos, "spacing of the disproof lattice, at most"});
  v.field("lattice_max_points", p.lattice_max_points, {"count", S::Project, at_least(1), "expansions of one lattice search at most"});
  v.field("contact_exit_length", p.contact_exit_length, {"m", S::Project, nonneg, "a wedged endpoint starts from an exit point at most this far"});
  v.field("contact_exit_directions", p.contact_exit_directions, {"count", S::Project, at_least(1), "directions tried for that exit"});
  v.field("contact_exit_check_step", p.contact_exit_check_step, {"m", S::Project, pos, "check spacing of the exit segment"});
  v.field("contact_exit_search_radius", p.contact_exit_search_radius, {"m", S::Project, nonneg, "lattice exit search radius of a wedged start (0: off)"});
  v.field("simplify", p.simplify, {"bool", S::Project, any_value(), "shorten the path with OMPL's PathSimplifier::shortcutPath"});
  v.field("interpolate_max_step", p.interpolate_max_step, {"m", S::Project, nonneg, "densify the path to at most this spacing (0: off)"});
}

void visit_parameters(ShortestPathParameters& p, ParameterVisitor& v) {
  using S = ParameterSource;
  v.field("shrink", p.shrink, {"m", S::Project, at_least(0.0), "each configuration-space box is shrunk by this before it is approximated"});
  v.field("sag", p.sag, {"m", S::Project, greater_than(0.0), "largest sagitta of the chords that replace a corner arc"});
  choice_field(v, "inside", p.inside, {{"ignore", InsideEndpoint::Ignore}, {"leave", InsideEndpoint::Leave}}, {"", S::Project, any_value(), "an endpoint inside an obstacle: leave the obstacle out, or leave it first"});
  v.field("arena_slack", p.arena_slack, {"m", S::Project, any_value(), "the arena box of the reference point is widened by this"});
}

void visit_parameters(BottleneckParameters& p, ParameterVisitor& v) {
  using S = ParameterSource;
  v.field("cell", p.cell, {"m", S::Project, greater_than(0.0), "grid cell of the clearance field"});
  v.field("max_clearance", p.max_clearance, {"m", S::Project, at_least(0.0), "widest passage (half width) that counts"});
  v.field("min_clearance", p.min_clearance, {"m", S::Project, at_least(0.0), "narrowest passage (half width) that counts: above cracks between abutting walls"});
  v.field("flat_tolerance_in_cells", p.flat_tolerance_in_cells, {"cells", S::Project, at_least(0.0), "clearances this close are equal when looking for extrema"});
  v.field("max_flat_length_in_widths", p.max_flat_length_in_widths, {"passage widths", S::Project, at_least(0.0), "a longer flat stretch is a corridor: only its mouths are bottlenecks"});
}

}  // namespace segman
