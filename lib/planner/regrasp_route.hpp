// A regrasp-aware route of the goal object (this project's addition to Phase I; docs/design.md):
// the object's way to its goal searched over (object place, agent side) rather than over the
// object's places alone. A carry keeps the side (the grasp is rigid); a regrasp keeps the place
// and changes the side, and is possible only where the agent can get round the object placed
// there. A route the agent cannot push or pull along, or a corner where it cannot change sides,
// is never returned: in a one-cell corridor the Bi-RRT's object path often is such a route.
#pragma once

#include "world/world.hpp"

#include <functional>
#include <string>
#include <vector>

namespace segman {

class ParameterVisitor;

struct RegraspRouteParameters {
  /// Search a regrasp-aware route where Phase I got stuck at the finest level (project).
  bool enabled = true;
  /// Phase II's termination test also asks that a node's relocations leave the goal object a
  /// regrasp-aware route (the obstacles it did not move left out), where Phase I could not
  /// follow a path it had (a stuck carry, or stuck places to avoid) and the route exists with
  /// every movable obstacle left out at the start of the search (project): a box parked in the
  /// agent's only way round the goal object clears the object's path but not the task.
  bool phase2_termination = true;
  /// Pitch of the lattice of object places, from the object's position, metres; also the cell of
  /// the agent's reachability around the object (project). At most the slack the agent has
  /// across the narrowest passage it must push through (a 0.27 m agent in a 0.3 m corridor has
  /// 0.03 m), so that some lattice place puts the agent inside it.
  double lattice_step = 0.025;
  /// Carry length one regrasp is worth, metres (project): a route with fewer pick-and-places is
  /// preferred to one a little shorter.
  double regrasp_cost = 0.5;
  /// States (place, side) expanded before the search gives up (project; a 4 m arena has about
  /// 27 000 places of 0.025 m and a box 13 sides).
  long max_expansions = 400000;
  /// Weight of the heuristic where Phase II only asks whether a route exists (project): weighted
  /// A* (f = g + w h) finds a route costing at most w times the cheapest, and where the cheapest
  /// needs a few regrasps the plain A* expands every (place, side) within their cost first (Slot:
  /// 58 000 states, most of the planning time). 1: the cheapest route, as Phase I's.
  double existence_heuristic_weight = 4.0;
  /// Phase II relocations along routes: where the termination test asks for a route (above),
  /// each relocated obstacle also gets up to this many children carried along a route of its own
  /// to the nearest places that leave the goal object a route (project; 0: none). A box in a
  /// one-cell corridor has no such place within its LOG: it must be pulled out or pushed on.
  int relocation_routes = 2;
  /// ... places at most this far along the obstacle's route, metres (project) ...
  double relocation_max_cost = 4.0;
  /// ... tested (a route search of the goal object each) at most this many per child, at least
  /// relocation_test_spacing apart (project).
  int relocation_tests = 24;
  double relocation_test_spacing = 0.15;
};
void visit_parameters(RegraspRouteParameters& p, ParameterVisitor& v);

/// One carry of a route: the object moved with the agent at one grasp.
struct RouteLeg {
  Vec2 grasp_offset = Vec2::Zero();  ///< agent - object origin while carried
  std::vector<Vec2> object_path;     ///< object origin, from the leg's start to its end
};

struct RegraspRoute {
  bool found = false;
  /// Not found because the agent, where it starts, reaches no side of the object: a question of
  /// the agent's way to the object (a pick plan), not of the object's way to the goal.
  bool no_side_reached = false;
  std::string failure;          ///< why not found
  std::vector<RouteLeg> legs;   ///< in order; between two legs the agent regrasps
  long expansions = 0;          ///< states expanded
  int places_flooded = 0;       ///< places whose agent reachability was computed
};

/// The route of `object` from where the World has it to `goal` (its origin), the agent starting
/// at `agent` and every other body fixed where the World has it but those of `passable`. The sides are the object's grasp
/// candidates (grasp_candidates). Carries move the object to one of its 8 lattice neighbours with
/// the object and the agent free at both ends and halfway (cost: the distance); regrasps move the
/// agent between two sides the agent's reachability grid connects with the object at that place
/// (cost: regrasp_cost). A* with the object's wall-and-body geodesic distance to the goal as the
/// heuristic (admissible: every carry moves the object at most its length).
RegraspRoute plan_regrasp_route(const World& world, int object, const Vec2& agent,
                                const Vec2& goal, const RegraspRouteParameters& params,
                                const std::function<bool()>& should_stop, BodyMask passable = 0);

/// Whether `object` has a route to `goal` (the moves of plan_regrasp_route): weighted A* with
/// params.existence_heuristic_weight, so the route found, if any, is not the cheapest but costs
/// at most that many times as much.
RegraspRoute find_any_regrasp_route(const World& world, int object, const Vec2& agent,
                                    const Vec2& goal, const RegraspRouteParameters& params,
                                    const std::function<bool()>& should_stop,
                                    BodyMask passable = 0);

/// Whether a route may end with the object at `place`, the agent at `agent` (route_to_a_place).
using PlaceTest = std::function<bool(const Vec2& place, const Vec2& agent)>;

/// The cheapest route (the same moves and costs as plan_regrasp_route, no heuristic) of `object`
/// to a place `accept` takes; `accept` is asked at each state the search expands, in order of
/// cost, so it decides itself which places are worth a costly test.
RegraspRoute route_to_a_place(const World& world, int object, const Vec2& agent,
                              const PlaceTest& accept, const RegraspRouteParameters& params,
                              const std::function<bool()>& should_stop, BodyMask passable = 0);

}  // namespace segman
