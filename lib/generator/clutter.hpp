// The clutter family (`segman_bench generate --family clutter`): continuous scenes, not drawn on
// a lattice, certified solvable by a witness plan that the validator accepts.
//
// A scene is built in this order (docs/planar-geometry.md, "The clutter family"):
//   1. the lines of 1 to 3 barriers across the arena (turned, never crossing inside it), which cut
//      it into a chain of rooms, and one gate on each;
//   2. the bodies: the goal object in the first room, its goal in the last, the agent beside the
//      goal object, the movables in the gates (up to 3 in a row in one gate), each a turned box, a
//      disc or a convex polygon at any angle;
//   3. the witness: for each movable, nearest gate first, the agent walks to it, pulls it out of
//      its gate and parks it beside the gate's mouth; then it carries the goal object through
//      every gate to the goal. Its transits and transfers are straight polylines;
//   4. the walls, only now and only off the witness: each barrier's two halves, their jambs at the
//      gate pushed towards the witness until they leave it a drawn gap of a few millimetres (the
//      narrow passages), then free clutter (turned boxes, discs, polygons) wherever it leaves the
//      witness its own drawn gap, some of it pushed against the route the same way;
//   5. the checks: the validator accepts the witness on the finished scene, the scene loads as a
//      task, and every movable is critical: with it fixed (and the other movables removed), the
//      goal object alone cannot translate from its start to its goal, which a conservative grid
//      search over its translations proves (translation_blocked).
// A candidate that fails any step is dropped and another drawn. A scene is a pure function of
// the parameters and its index.
#pragma once

#include "generator/generator_parameters.hpp"
#include "manipulation_plan/plan.hpp"
#include "scene/scene.hpp"

#include <optional>
#include <string>

namespace segman::generator {

struct ClutterScene {
  Scene scene;
  Plan witness;      ///< a plan the validator accepts on `scene` (its certificate)
  int attempts = 0;  ///< candidates drawn until one passed
};

/// Scene `index` of the clutter suite `p`; std::nullopt when p.attempts candidates all failed
/// (`why` then says which check failed most often).
std::optional<ClutterScene> generate_clutter_scene(const GenerationParameters& p, int index, std::string* why);

/// Whether body `object` of `scene` provably cannot translate from `from` to `to` without
/// penetrating a wall or a body not in `ignore` deeper than `tolerance` (metres). The proof is a
/// flood fill over square cells of side `cell` (8-neighbours): a cell is closed only when the
/// object's signed distance at its centre is below -(tolerance + cell / sqrt 2), which, the
/// signed distance being 1-Lipschitz in the translation, means it penetrates that deep everywhere
/// in the cell; every continuous motion passes only through open cells, each next to the last.
/// So `true` is a proof; `false` means only that the grid could not prove it.
bool translation_blocked(const Scene& scene, int object, const Vec2& from, const Vec2& to, double cell,
                         double tolerance, std::uint64_t ignore = 0);

}  // namespace segman::generator
