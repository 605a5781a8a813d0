// The procedural scene families: a layout of wall cells, the agent, goal object and goal on free
// cells, and the boxes on the route a relaxed solution takes, kept only when the cell puzzle
// certifies the scene (cell_puzzle.hpp):
//   1. solvable with the boxes removed (the relaxed task);
//   2. with boxes: not solvable with them as walls (they are critical), and solvable with them
//      movable, each within the search budget;
//   3. with several goal objects (--goals), each further object and its goal solvable on its own
//      with every other body removed, placed where one object's route crosses another object or
//      its goal (a precedence) if any of the draws allows it.
// A scene is a pure function of the parameters and its index, so a suite is made again exactly.
#pragma once

#include "generator/cell_puzzle.hpp"
#include "generator/generator_parameters.hpp"
#include "manipulation_plan/plan.hpp"
#include "scene/scene.hpp"

#include <optional>
#include <string>

namespace segman::generator {

struct GeneratedScene {
  Scene scene;
  CellPuzzle puzzle;      ///< the lattice families' certificate (in lattice cells, never turned)
  CellSolution solution;  ///< with the boxes movable (the relaxed one when there are none)
  int attempts = 0;       ///< candidate scenes drawn until one was certified
  /// The clutter family's certificate: a plan the validator accepts on `scene` (turned with it).
  std::optional<Plan> witness;
};

/// Scene number `index` of the suite `p`; std::nullopt when `p.attempts` candidates all failed
/// the certificate (`why` then says which check failed most often). With p.rotate_degrees the
/// scene (and its witness) is turned about the arena's centre by transform_scene, keeping its
/// name; the turned witness is validated again.
std::optional<GeneratedScene> generate_scene(const GenerationParameters& p, int index,
                                             std::string* why = nullptr);

/// The movable-box count of scene `index`: p.movables spread evenly over the suite.
int movables_for(const GenerationParameters& p, int index);
/// The goal-object count of scene `index`: p.goals spread evenly over the suite, each count
/// meeting every movable count (the index divided by the movables' span picks it).
int goals_for(const GenerationParameters& p, int index);

/// The scene of a certified puzzle: wall cells merged into maximal boxes, the outer fence, the
/// bodies and the goal at cell centres.
Scene scene_from_puzzle(const CellPuzzle& puzzle, const LatticeParameters& lattice);

}  // namespace segman::generator
