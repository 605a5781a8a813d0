// Shortest paths of a translating shape among axis-aligned rounded boxes, exactly enough to bound
// a plan's length from below and to shorten it (docs/design.md, "Plan quality").
//
// Every shape of a scene is an axis-aligned rounded box and nothing rotates, so the
// configuration-space obstacle of a moving rounded box (relative to its reference point, the
// agent's centre) against a fixed one is their Minkowski sum fixed + (-moving): again an
// axis-aligned rounded box, centres subtracted, sizes and corner radii added. A disc is the
// rounded box whose corner radius is half its side. The agent alone, or the agent with the body it
// carries, is a union of such boxes, and its configuration-space obstacles are the union of every
// (fixed, moving) pair's sum.
//
// Turned boxes and convex polygons (scene format 4) make the configuration-space obstacle the
// Minkowski sum of the two convex cores (the convex hull of their vertex differences, CGAL's
// convex_hull_2) grown by both skins: a convex polygon with a skin, exact too; its inscribed
// polygon moves the core inwards by what the shrink takes beyond the skin and replaces each
// vertex's arc by chords. Where that inward move would swallow an edge the obstacle is left out,
// which keeps a lower bound a lower bound.
//
// Each of those boxes is replaced by an inscribed convex polygon (every corner arc by chords of a
// bounded sagitta), and the shortest path among the polygons is found on their visibility graph
// (Dijkstra's search, A* with the Euclidean distance to the goal). Among obstacles inside the true
// ones a path can only get shorter: with the boxes first shrunk by the validator's penetration
// tolerance, the length is a lower bound of every path the validator accepts. Shrunk by less,
// the path enters a true obstacle at most by the shrink and the sagitta: a candidate for the
// validator.
#pragma once

#include "manipulation_plan/clearance.hpp"
#include "manipulation_plan/plan.hpp"
#include "scene/scene.hpp"

#include <limits>
#include <optional>
#include <vector>

namespace segman {

class ParameterVisitor;

/// A convex polygon (vertices counter-clockwise, no two equal in a row) and its bounding box.
struct ConvexPolygon {
  std::vector<Vec2> vertices;
  Vec2 lower = Vec2::Zero();
  Vec2 upper = Vec2::Zero();
};

/// A convex polygon inside `box` shrunk by `shrink` (the box's points at least that deep): the
/// shrunk core rectangle's corners, each quarter arc replaced by chords of sagitta at most `sag`
/// (vertices on the arc). Nothing when the shrunk box is empty. Requires sag > 0.
std::optional<ConvexPolygon> inscribed_polygon(const RoundedBox& box, double shrink, double sag);

/// A convex polygon that contains `box` and lies within `sag` of it: the core rectangle's corners,
/// each quarter arc replaced by tangents to it (the sides' lines are tangents too), so a path that
/// avoids the polygon keeps at least the box's distance to anything the box was grown from.
/// Requires sag > 0. Nothing for a degenerate box (fewer than three distinct vertices).
std::optional<ConvexPolygon> enclosing_polygon(const RoundedBox& box, double sag);

/// `box` grown by `by` metres on every side (a negative `by` shrinks it: the corner radius gives
/// way first, then the core); nothing when it shrinks to nothing.
std::optional<RoundedBox> grown_box(const RoundedBox& box, double by);

/// What a path search does with an endpoint inside an obstacle.
enum class InsideEndpoint {
  /// The obstacle is left out of the search: for a lower bound, leaving out an obstacle only
  /// makes the path shorter (an endpoint the validator accepted lies at most its tolerance deep).
  Ignore,
  /// The path leaves it first, straight out through the nearest side: for a candidate path, whose
  /// first stretch then gets no deeper than the endpoint already is.
  Leave,
};

/// The parameters of one kind of search. This project's choices.
struct ShortestPathParameters {
  /// How much each configuration-space box is shrunk before it is approximated, metres.
  double shrink = 0.0;
  /// Largest sagitta of the chords that replace a corner arc, metres.
  double sag = 5e-4;
  InsideEndpoint inside = InsideEndpoint::Leave;
  /// The reference point's box (where the moving shape stays inside the arena) is widened by this.
  double arena_slack = 0.0;
  /// The boxes are replaced by enclosing polygons (enclosing_polygon) instead of inscribed ones:
  /// a path that avoids them keeps every box's clearance exactly (the shortening with a margin).
  bool enclose = false;

  /// For a lower bound of validated plans: the boxes shrunk, and the arena widened, by the
  /// validator's penetration tolerance (1 mm, ValidatorTolerances::penetration), so a path the
  /// validator accepts avoids the polygons; a sagitta of 1 mm loses less than 0.2 % of the
  /// length around a corner of the agent's radius (0.2 m), for 9 chords per quarter arc.
  static ShortestPathParameters lower_bound() {
    return ShortestPathParameters{1e-3, 1e-3, InsideEndpoint::Ignore, 1e-3, false};
  }
  /// For a shortened path: the boxes, and the arena, 0.25 mm smaller, and chords of 0.5 mm
  /// sagitta (12 per quarter arc of the agent's radius), so that the path penetrates at most
  /// 0.75 mm, a quarter below the validator's tolerance. The 0.25 mm open the passages exactly as
  /// wide as the moving shape, where touching on both sides is free but float geometry puts the
  /// two sides a hair into each other (Lock at seed 1: without them a transit stayed 0.79 m
  /// longer).
  static ShortestPathParameters candidate() {
    return ShortestPathParameters{2.5e-4, 5e-4, InsideEndpoint::Leave, 2.5e-4, false};
  }
  /// For a shortened path that keeps a clearance: the boxes (already grown by the clearance each
  /// must keep) enclosed by polygons of 0.5 mm sagitta, so the path keeps that clearance exactly;
  /// endpoints inside a polygon's corner (within the sagitta) leave it first.
  static ShortestPathParameters clearance_keeping() {
    return ShortestPathParameters{0.0, 5e-4, InsideEndpoint::Leave, 0.0, true};
  }
};
/// The field table (parameter_table/parameter_table.hpp).
void visit_parameters(ShortestPathParameters& p, ParameterVisitor& v);

/// A path among polygons.
struct PolygonPath {
  bool found = false;
  double length = 0.0;
  std::vector<Vec2> points;  ///< start ... goal when found
};

/// The shortest path from `start` to `goal` that enters no polygon's interior and whose bends lie
/// in the box [lower, upper] (the reference point's room in the arena; start and goal may lie
/// outside it by a tolerance: a straight line between points of a box stays in it). A path no
/// longer than `max_length` stays within the ellipse of points whose distances to start and goal
/// add up to at most that, so polygons outside it are left out of the search: given the length
/// of a path known to be free, the result is the same and the work local. (A smaller one only
/// leaves out more, which can make the result shorter, never longer.)
PolygonPath shortest_path_among(const std::vector<ConvexPolygon>& obstacles, const Vec2& lower,
                                const Vec2& upper, const Vec2& start, const Vec2& goal,
                                InsideEndpoint inside,
                                double max_length = std::numeric_limits<double>::infinity());

/// Where a segment's moving shape may go: its configuration-space obstacles and the box its
/// reference point (the agent's centre) keeps inside the arena.
struct SegmentSpace {
  std::vector<RoundedBox> obstacles;  ///< in segment_obstacles() order (manipulation_plan/clearance.hpp)
  Vec2 lower = Vec2::Zero();
  Vec2 upper = Vec2::Zero();
};

/// The space `segment` moves in when it starts in `before`: the agent's disc, and for a transfer
/// the carried body's parts at the segment's offset, against the walls and every other body at
/// its position in `before` (the validator's collision rules). A transfer of a body the scene does
/// not have moves the agent alone.
SegmentSpace segment_space(const Scene& scene, const Configuration& before, const Segment& segment);

/// The shortest path between `start` and `goal` in `space` under `parameters`; `max_length` as
/// for shortest_path_among (obstacles beyond its ellipse are not even approximated).
PolygonPath shortest_path_in(const SegmentSpace& space, const Vec2& start, const Vec2& goal,
                             const ShortestPathParameters& parameters,
                             double max_length = std::numeric_limits<double>::infinity());

/// The shortest path from `start` to `goal` in `space` that keeps `clearance` from every
/// obstacle (each box grown by it, enclosed: ShortestPathParameters::clearance_keeping()). Where
/// the passage is narrower than the moving shape and twice the clearance, the one that keeps no
/// clearance (enclosed, touching allowed), and where not even that is found (a passage exactly as
/// wide as the moving shape, closed by rounding), ShortestPathParameters::candidate()'s, which
/// may enter an obstacle by 0.75 mm. So a clearance never refuses a passage the moving shape fits
/// through.
PolygonPath shortest_path_keeping(const SegmentSpace& space, const Vec2& start, const Vec2& goal,
                                  double clearance);

/// A lower bound of the agent's path length of `plan` (valid for `scene`): for every segment, the
/// shortest path of its moving shape between its endpoints in the configuration it starts in,
/// added up. With `margin_m` = 0, of every path the validator accepts
/// (ShortestPathParameters::lower_bound()); with a margin, of every path that keeps it, or the
/// plan's own clearance to an obstacle where that is smaller (obstacle_clearances capped at the
/// margin: each obstacle
/// grown by that much, inscribed polygons of 1 mm sagitta). A segment whose search finds nothing
/// (which only rounding can cause) counts its endpoints' distance, itself a lower bound.
double agent_path_lower_bound(const Scene& scene, const Plan& plan, double margin_m = 0.0);

}  // namespace segman
