// The pick problem (docs/design.md, "Primitives"): a grasp configuration of an object, i.e. one agent
// position that touches the object (touch) and penetrates nothing (collisions). One phase of
// the k-order program with a single step, restarted from random initial states.
#pragma once

#include "optimization/komo_parameters.hpp"
#include "world/world.hpp"

#include <random>
#include <string>

namespace segman {

struct PickProblem {
  int body = -1;                       ///< the object to grasp (index into Scene::bodies)
  Vec2 initial_guess = Vec2::Zero();   ///< agent position the first try starts from
};

struct PickResult {
  bool feasible = false;
  std::string reason;              ///< why not feasible (empty when feasible)
  int body = -1;
  Vec2 grasp = Vec2::Zero();       ///< agent position touching the body
  Vec2 offset = Vec2::Zero();      ///< body origin - grasp: the carry offset of this grasp
  double touch_distance = 0.0;     ///< agent-body signed distance at the grasp
  int tries = 0;                   ///< tries used (1 = the initial guess was enough)
};

/// One try from `initial_guess`: minimises |w (x - initial_guess)|^2 (the control cost of one
/// step from the guess) subject to touch(agent, body) and collisions. The verdict is the dense
/// one: |touch distance| <= touch_tolerance, no penetration beyond penetration_tolerance and at
/// least wall_clearance from every wall.
PickResult solve_pick(const World& world, int body, const Vec2& initial_guess,
                      const KomoParameters& params);

/// Up to params.pick_tries tries (*ref* K = 3-4): the first from problem.initial_guess, the others
/// from random touch points around the body drawn from `rng`. Deterministic for a seeded rng.
PickResult solve_pick(const World& world, const PickProblem& problem, std::mt19937_64& rng,
                      const KomoParameters& params);

}  // namespace segman
