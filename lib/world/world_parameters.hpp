// The numerical settings of the collision world, in one place. None of them comes from the paper:
// they are tolerances of the float geometry of Box2D and the settings of the one-step stability
// test of docs/design.md, "The world model" ("a Box2D step with the objects dynamic moves nothing by > 1 mm").
#pragma once

namespace segman {

class ParameterVisitor;

struct WorldParameters {
  /// Core rectangles thinner than this (half extent, metres) are widened to it, the corner radius
  /// shrinking by as much, so the outer extents stay exact. A rounded box with r = min(size)/2 (a
  /// stadium) would otherwise have a zero-length core face, whose normal Box2D's polygon clipping
  /// cannot compute. The shape changes by at most (sqrt(2) - 1) * 1e-5 m at its corners.
  double min_core_half_extent = 1e-5;

  /// Below this gap (metres) between two polygon cores, the GJK witness points (b2Distance) are
  /// too close for their direction to be a usable normal: the cores are treated as overlapping and
  /// the signed distance comes from the contact manifold (b2CollidePolygons) instead. Float GJK in
  /// the query's local frame is accurate to ~1e-7 m, so 1e-5 m keeps the normal within ~1 %;
  /// the two formulas differ there by at most (1 - 1/sqrt(2)) * 1e-5 m (corner against corner).
  double core_contact_gap = 1e-5;

  /// How deep (metres) shapes may overlap in a scene's initial state before world/scene_check.hpp
  /// rejects it: bodies may touch walls and each other, and float geometry puts touching shapes
  /// within ~1e-7 m of each other, either side.
  double initial_overlap_tolerance = 1e-6;

  // ---- The stability test (World::is_stable): one step of a dynamic copy of the world. ----
  /// Box2D's customary fixed step (the testbed's 60 Hz).
  double stability_time_step = 1.0 / 60.0;
  /// Solver iterations: the values the Box2D manual recommends (8 velocity, 3 position).
  int stability_velocity_iterations = 8;
  int stability_position_iterations = 3;
  /// The dynamic copy is built this many times larger than the scene. Box2D leaves overlaps
  /// shallower than b2_linearSlop (5 mm, compiled into the library) uncorrected, and its position
  /// solver removes only b2_baumgarte = 20 % of the rest per iteration, so at scale 1 a step would
  /// push nothing by 1 mm until a body overlaps a wall by ~9 mm. At scale 10 the slop is 0.5 mm of
  /// scene length and a 1 mm push results from ~2.1 mm of overlap with a wall or the agent, ~3.2 mm
  /// between two bodies (each takes half the push); measured in tests/world/stability.cpp. Box2D's
  /// "0.1 to 10 m" sweet spot still holds for the scaled objects (0.1 m boxes become 1 m).
  double stability_length_scale = 10.0;
};

/// The field table (parameter_table/parameter_table.hpp).
void visit_parameters(WorldParameters& p, ParameterVisitor& v);

}  // namespace segman
