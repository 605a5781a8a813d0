// Narrow passages of the static geometry, for the baseline planners (Levit et al., ICRA 2024)
// that place subgoals in them or ask whether an object blocks one.
//
// A passage is a saddle of the clearance field c(p) = distance from p to the nearest obstacle:
// going through it, c dips to a minimum (the narrowest point); across it, c peaks (the middle).
// c is sampled exactly at the centres of a grid, and a cell is a saddle cell when, along one
// axis (across), c has a maximum at it and, along the other (the direction of travel), the
// ridge height, the highest c of the next row within one cell across, has a minimum at it. The
// ridge height rather than c on the straight line: where one side of a passage is a face parallel
// to the direction of travel and the other a wall's end, the ridge (the points equidistant from
// both) bends around the end, and on the straight line c keeps the face's constant distance.
// Only the two axes are tested, which suits scenes where every wall is axis-aligned; a saddle
// between two corners offset diagonally is still found (the ridge window catches it), with
// `through` the axis nearer to its direction.
//
// Flat stretches. Between two parallel faces c is constant, so a cell there is no strict
// extremum. Values within flat_tolerance_in_cells of the cell's own c count as equal, and a flat
// stretch counts as one extremum when c leaves it upwards on both sides (a minimum) or downwards
// on both sides (a maximum). Along the direction of travel, a flat stretch no longer than
// max_flat_length_in_widths x the passage width is a gap in a wall (through a wall of thickness
// t the stretch is t minus two corner radii) and all of it is bottleneck; a longer one is a
// corridor, and only its cells within one cell of either end are: a uniform corridor reports one
// bottleneck at each mouth, within a cell or two of where its walls' flat faces end (~0.3 x
// clearance beyond a wall's end when the other side is a face running on), and none along its
// length. A corridor that is a dead end (c falls towards its closed end) or opens into a
// narrower passage at one end has no bottleneck at either mouth: along the ridge it is no
// minimum, a room on the way (the narrower passage has the saddle).
//
// Noise. The grid places a ridge that runs obliquely only to within a cell, so c sampled along
// it wobbles and one passage can show several nearby saddle groups; a candidate closer to a
// narrower one than its own clearance is the same passage and dropped. Passages narrower than
// min_clearance (cracks between abutting walls) are ignored. On the reference scenes (goal object
// and movable obstacles ignored) every bottleneck left is a gap or a corridor mouth.
#pragma once

#include "world/world.hpp"

#include <vector>

namespace segman {

class ParameterVisitor;

/// A narrow passage: its narrowest point, how narrow, and which way one crosses it.
struct Bottleneck {
  Vec2 position = Vec2::Zero();  ///< a grid cell centre, the passage's narrowest cell
  double clearance = 0.0;        ///< c at `position`: half the passage's width there
  Vec2 through = Vec2::UnitX();  ///< +x or +y: the axis of travel through the passage
};

/// How finely and how far the clearance field is looked at.
struct BottleneckParameters {
  /// Grid cell side (metres). The clearance is exact at cell centres; a bottleneck's position is
  /// a cell centre, within half a cell of the true saddle.
  double cell = 0.02;
  /// Widest passage (half width, metres) that counts. 0.5 m, i.e. passages up to 1 m wide: the
  /// agents are 0.36-0.4 m across and the objects 0.3-0.4 m, so anything one of them, or an
  /// object with the agent beside it (~0.8 m), has to squeeze through is included, while open
  /// floor, where an agent and an object can pass each other, is not.
  double max_clearance = 0.5;
  /// Narrowest passage (half width, metres) that counts: 5 cm, far below anything that moves in
  /// the scenes, but above the cracks between walls that abut or nearly do (PCG blocks touching
  /// at rounded corners leave c ~ 4 mm, O-Room's walls a 2.5 cm slit).
  double min_clearance = 0.05;
  /// Clearances closer than this (in cells) are equal when looking for extrema: 0.1 cell = 2 mm.
  /// Far above Box2D's float noise (~1e-7 m), and above the sub-millimetre bumps that rounded
  /// corners put on a ridge (two PCG blocks meeting corner to corner: 0.2 mm; O-Room's slit
  /// under a corridor: 1.5 mm), which would split one passage in two; still below the rise of c
  /// within a few cells past a passage's end (2.5 mm two cells past a 0.6 m corridor's end).
  double flat_tolerance_in_cells = 0.1;
  /// A flat stretch of c along the direction of travel longer than this many passage widths
  /// (2 x clearance) is a corridor, not a gap: only its two mouths are bottlenecks (see above).
  /// 1.5: a PCG block 0.4 m long beside a 0.35 m gap makes one gap, Maze Hard's 0.9 m long
  /// corridors (0.35 and 0.4 m wide) have a bottleneck at each mouth.
  double max_flat_length_in_widths = 1.5;
};
/// The field table (parameter_table/parameter_table.hpp).
void visit_parameters(BottleneckParameters& p, ParameterVisitor& v);

/// The bottlenecks of the World as it is now: obstacles are the walls and every body not in
/// `ignore` (pass the bodies a planner moves, e.g. the goal object; in some scenes, e.g. Wall
/// Easy, the inner walls are bodies), and the arena's edge bounds the free space too. One
/// candidate per 8-connected group of saddle cells with min_clearance <= c <= max_clearance: the
/// group's cell of least clearance (within the flatness tolerance) nearest to the group's
/// centroid; candidates nearer to a narrower one than their own clearance are dropped (see
/// above). Sorted by clearance, then x, then y. Throws std::invalid_argument for a non-positive
/// cell or max_clearance, or a flat_tolerance_in_cells outside [0, 1).
std::vector<Bottleneck> find_bottlenecks(const World& world, BodyMask ignore,
                                         const BottleneckParameters& parameters = {});

}  // namespace segman
