// What a multi-object scene's placement order is chosen from (placement_order.hpp), measured in
// the scene as it stands: each goal object's relaxed route (its object-as-agent path to its goal
// with the other movable bodies removed, on the lattice of motion/lattice_path.hpp), which goal
// objects and goals those routes cross (the precedences), and the agent's travel between them
// (agent lattice paths with every body removed).
#pragma once

#include "motion/rrt_parameters.hpp"
#include "planner/multi_object/multi_object_parameters.hpp"
#include "planner/multi_object/placement_order.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace segman {

struct PlacementFacts {
  PlacementProblem problem;            ///< indexed like `objects` below
  std::vector<int> objects;            ///< indices into Scene::object_goals()
  std::vector<std::vector<Vec2>> routes;  ///< per object; empty when no relaxed route exists
};

/// The facts for the goal objects `objects` (indices into scene.object_goals()) of `scene`, whose
/// bodies and agent stand where they are to be planned from. Goal objects not in `objects` are
/// placed: routes avoid them where they can, and go through them where nothing else is left.
PlacementFacts placement_facts(const Scene& scene, const std::vector<int>& objects,
                               const MultiObjectParameters& parameters = {});

}  // namespace segman
