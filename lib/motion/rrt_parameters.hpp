// Every constant of the Bi-RRT primitive (paper ref. [26]; docs/design.md) in one place.
#pragma once

#include <cstdint>
#include <functional>

namespace segman {

class ParameterVisitor;

/// Parameters of one Bi-RRT (OMPL RRTConnect) query. Defaults are the reference values for a pick
/// path; `object_path(level)` gives the reference values for the object-as-agent path.
struct RrtParameters {
  // ---- Reference constants (*ref*, docs/design.md). ----
  /// RRTConnect range of pick paths (agent space): 0.03 m.
  static constexpr double kPickPathRange = 0.03;
  /// RRTConnect range of object paths on granularity level 0: 0.03 m ...
  static constexpr double kObjectPathRangeCoarse = 0.03;
  /// ... and on the finer levels: 0.02 m.
  static constexpr double kObjectPathRangeFine = 0.02;

  /// RRTConnect range: the longest motion added to a tree in one extension, metres. The raw
  /// waypoints of a path are therefore at most this far apart.
  double range = kPickPathRange;

  /// The validity resolution of a motion, metres (0.5 cm): every state between the endpoints is
  /// checked with the moving shape grown by half of it (interior_margin()), and the states along
  /// a motion are checked at most check_step() = motion_resolution - 2 clearance apart. OMPL
  /// takes that spacing as a fraction of the state space's maximum extent (its L2 diagonal): the
  /// planner passes check_step() / getMaximumExtent() to setStateValidityCheckingResolution (for
  /// the 4.1 m x 4.1 m arena, extent 5.80 m, 3 mm give 5.2e-4). Any point of a checked motion
  /// lies within check_step() / 2 of a checked state, so it keeps motion_resolution / 2 -
  /// check_step() / 2 = clearance from the true shape.
  double motion_resolution = 0.005;
  /// Smallest distance every interior state and motion keeps from every obstacle, metres (a zero
  /// or negative distance is a collision, whatever the validator's tolerance allows). Bought by
  /// checking the states along a motion more densely (check_step()), not by growing them more:
  /// a passage is exactly as wide for the Bi-RRT and the lattice as without it, so the clearance
  /// never refuses a passage the agent fits through (growing the states by it instead narrowed
  /// every band by 2 mm: a regrasp sliding along the face of the body it touches, in a corridor
  /// a centimetre wider than agent and body, went from a 6 mm band to 4 mm, and its transits ran
  /// to their sample caps; the multi-object suite took 2.4 times as long). The start and the goal
  /// (a grasp touches its object) keep endpoint_tolerance only, and so do their contact exits.
  /// Below motion_resolution / 2. 0.5 mm, half the optimizer's wall clearance
  /// (KomoParameters::wall_clearance), measured against 1 mm (docs/clearance.md): the denser the
  /// checks, the nearer to a contact the first checked state of a motion leaving it (4 mm away
  /// must keep 2.5 mm from the face: within 51 degrees of its normal; 3 mm: 34 degrees; 5 mm:
  /// 60), and with 1 mm the multi-object suite took a median 1.16 times as long as without and
  /// the large family lost 2 of 20 runs at 60 s; with 0.5 mm 1.0-1.1 times. This project's
  /// choice.
  double clearance = 5e-4;
  /// The growth of the moving shape in the check of interior states.
  double interior_margin() const { return motion_resolution / 2; }
  /// The largest spacing of the states checked along a motion.
  double check_step() const { return motion_resolution - 2 * clearance; }

  /// Independent restarts, each with its own seed and budget (*ref* N = 1-3 tries per call).
  int tries = 3;

  /// Deterministic budget of one try: RRTConnect draws one uniform sample per iteration, so this
  /// caps the iterations. The cap (not the clock) ends a failing try on any machine, which keeps
  /// the result a function of the seed alone. Sized from the sample counts of successful queries
  /// on the 15 tasks (agent and object-as-agent paths, median 1-3500, 99th percentile <= 11000:
  /// Maze Hard's object path has a heavy tail through its 4.5 cm-wide slot of object positions).
  /// A restart beats waiting in such a tail, and a failing query costs tries x this.
  int max_samples_per_try = 10000;

  /// Wall-clock safety net of one try, seconds. It only bites when the sample cap would take
  /// longer than this; then results depend on machine speed (documented trade-off: a slow machine
  /// may report "no path within budget" where a fast one finds one).
  double time_budget_per_try = 1.0;

  /// Seed of the query. Every random number of the call (state sampler, path simplifier) comes
  /// from generators seeded from it; OMPL's global seed is not used.
  std::uint64_t seed = 0;

  /// Start and goal may penetrate obstacles by at most this, metres: a grasp computed by the
  /// trajectory optimization touches its object only to the optimizer's tolerance. Equal to the
  /// validator's penetration tolerance (plan/validator.hpp, ValidatorTolerances::penetration).
  double endpoint_tolerance = 1e-3;

  /// Object-as-agent footprint (*ref* make_agent): each side of the goal object's footprint is
  /// raised to at least this many agent diameters, so that the path keeps room for the agent
  /// that carries the object (in line behind it, the narrowest cross-section of the two). The
  /// reference only inflates objects whose largest side is below its agent size value (0.2 m),
  /// i.e. none of the 15 tasks' goal objects. 0.9, not 1: a passage exactly one agent diameter
  /// wide (Wall's left end, 0.4 m for a 0.4 m agent) is one the object passes through, pushed in
  /// and pulled out; with a full diameter the path takes a 9 m detour to a dead end instead.
  double object_min_side_in_agent_diameters = 0.9;
  /// ... except within this many agent diameters of the start and of the goal, where the object's
  /// own footprint is used when the inflated one does not fit there: the task puts the object
  /// there whatever room it leaves (PCG 1/2 put the goal 0.15 m from a wall, less than an inflated
  /// half side), and the agent reaches it from the open side. The inflation is a heuristic for the agent's room; collision-freedom of the
  /// object itself holds everywhere, since its own footprint is inside the inflated one.
  double object_own_footprint_zone_in_agent_diameters = 1.0;

  /// When every Bi-RRT try fails, an A* search over a lattice of the same free space decides
  /// (lattice_path.hpp). This project's choice: the sample cap ends the Bi-RRT in passages whose
  /// free band is a few centimetres wide and metres long (one-cell corridors of generated scenes:
  /// a 0.27 m agent in 0.3 m), where the lattice finds the path or proves there is none at its
  /// resolution.
  bool lattice_fallback = true;
  /// With lattice_fallback, the lattice search runs before the tries, which run only when it
  /// fails. For a caller that asks only whether a path exists (Phase I's way-back check): the
  /// answer, found by the tries or by the lattice, is the same either way, but in the one-cell
  /// corridors where a try runs to its sample cap (~20 ms) the lattice decides first in a few
  /// ms. The path found is the lattice's. This project's choice: off for paths that are followed.
  bool lattice_first = false;
  /// Lattice spacing, metres: below the narrowest band it must thread (3 cm for the agent in a
  /// one-cell corridor, less the validity margin), coarse enough that exhausting a 4 m arena
  /// costs ~40 000 state checks, about one failing Bi-RRT try.
  double lattice_cell = 0.02;
  /// Before the first Bi-RRT try, a coarse lattice test may prove that no path exists
  /// (lattice_disproves_path); then no try and no fallback lattice runs. This project's choice:
  /// the proof never rejects a path the tries or the fallback could find, so the results are
  /// the same as without it, and a query without a path (Phase II asks many: terminations,
  /// reachability, eliminations) costs the test (~0.1 ms: a flood fill of ~10 000 points at
  /// most) instead of a try to its sample cap (40-100 ms) and then the test.
  bool disproof_first = true;
  /// Spacing of the disproof lattice, metres, at most. Its points are tested with half a cell
  /// diagonal (2.8 cm) of extra tolerance, so it proves a passage closed only when the shape is
  /// wider than the passage by more than twice that; a 4 m arena has ~10 000 points.
  double disproof_cell = 0.04;
  /// Expansions of one lattice search at most (a 7.7 m arena has ~150 000 lattice points).
  long lattice_max_points = 400000;

  /// A start or goal that touches an obstacle (a grasp, an agent left against the object it just
  /// placed) can be wedged: every state one motion_resolution away fails the grown check of the
  /// interior states, so no tree ever leaves it although the true shape could move. Then the
  /// query starts from an exit point instead: the first of contact_exit_directions directions
  /// (nearest to the other end first) at 2, 3, ... motion_resolution, up to this far, whose state
  /// passes the grown check and whose straight segment from the endpoint keeps the true shape
  /// within endpoint_tolerance (checked every contact_exit_check_step, grown by half of it). The
  /// segment penetrates no deeper than an endpoint may; the validator judges the plan as always.
  /// This project's choice: 5 cm, 16 directions; with 2 cm the agent left 0.5 mm into a placed
  /// box and 2.5 mm from a wall beside it (tests/planner/goal_object_sequence_test.cpp) stayed
  /// wedged, since its first free state is 2.5 cm away. An exit is first asked to enter no wall
  /// beyond one motion_resolution of its endpoint (leaves_without_entering_walls, free_space.hpp),
  /// and only where none does held to the tolerance alone. The lattice fallback's edges from the
  /// start and to the goal may keep that first rule (lattice_path.hpp); 0 turns both off.
  double contact_exit_length = 0.05;
  int contact_exit_directions = 16;
  double contact_exit_check_step = 5e-4;
  /// When a wedged start has no straight exit (the agent left in a passage exactly its width,
  /// touching both sides), its exit is the shortest path on a lattice of motion_resolution
  /// spacing, within this distance of the start, whose states and edges keep the true shape
  /// within endpoint_tolerance, to the first state that passes the grown check. A goal gets none:
  /// it is a grasp or place the caller chose and may replace. This project's choice: 0.3 m; the
  /// agent left in Wall's 0.4 m passage at the lower wall's end (Wall at seed 16) has its first
  /// free state 9 cm down the passage and 5 mm to the side. 0 turns it off (Phase I's way-back
  /// check does: a way out that squeezes along such a passage is no way back).
  double contact_exit_search_radius = 0.3;

  /// The caller's deadline (a planning run's --timeout), polled with the sample cap and the time
  /// budget by every try, before each try, and by the lattice search at every expansion: once it
  /// returns true the query ends without a path. Empty: never. It changes nothing before it
  /// fires, so a path found in time is the same with or without it.
  std::function<bool()> stop;

  /// Post-processing (off by default: the raw RRTConnect waypoints are reported). When true, the
  /// path is shortened with OMPL's PathSimplifier::shortcutPath (seeded, motion-checked).
  bool simplify = false;
  /// When > 0, the path is densified so that no two consecutive waypoints are farther apart than
  /// this, metres. Inserted points lie on checked motions, so the path stays valid.
  double interpolate_max_step = 0.0;

  /// Reference parameters of a pick path (agent space).
  static RrtParameters pick_path() { return RrtParameters{}; }
  /// Reference parameters of the object path on granularity level `level` (0 = coarsest).
  /// No clearance: an object path only guides the subgoals, the carries along it are the
  /// optimizer's, which keep KomoParameters::wall_clearance; with one, every check along the
  /// long object paths of the generated scenes would be 5/3 as dense for nothing.
  static RrtParameters object_path(int level) {
    RrtParameters p;
    p.range = level <= 0 ? kObjectPathRangeCoarse : kObjectPathRangeFine;
    p.clearance = 0.0;
    return p;
  }
};

/// The field table (parameter_table/parameter_table.hpp).
void visit_parameters(RrtParameters& p, ParameterVisitor& v);

}  // namespace segman
