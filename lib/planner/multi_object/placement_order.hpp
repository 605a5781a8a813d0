// The placement order of a multi-object scene (MO-SeGMan's first step): which goal object must be
// placed before which (a precedence graph), its cycles broken explicitly, and then the order that
// minimises the agent's travel among the orders that respect the precedences.
//
// This part is pure: it works on the facts placement_facts.hpp measures in a scene (routes,
// travel distances) and knows nothing of worlds or planners, so it is tested on hand-made graphs.
#pragma once

#include <optional>
#include <vector>

namespace segman {

/// Goal object `before` is to be placed before `after` (indices into Scene::object_goals()).
struct Precedence {
  enum class Why {
    GoalOnRoute,    ///< after's goal lies on before's route: placed first, it would block it
    ObjectOnRoute,  ///< before lies on after's route: placing it first clears the way
  };
  int before = 0, after = 0;
  Why why = Why::GoalOnRoute;
  bool operator==(const Precedence&) const = default;
};

/// What the order is chosen from. Distances in metres, along agent paths and object routes.
struct PlacementProblem {
  int objects = 0;
  std::vector<Precedence> precedences;
  std::vector<double> reach_from_start;          ///< the agent's start to object i
  std::vector<std::vector<double>> reach_after;  ///< [i][j]: from goal i to object j
  std::vector<double> carry;                     ///< object i along its route to goal i
};

struct PlacementOrder {
  std::vector<int> order;          ///< object indices, first placed first
  double travel = 0.0;             ///< order_travel of `order`
  std::vector<Precedence> kept;     ///< the precedences the order respects (an acyclic set)
  std::vector<Precedence> dropped;  ///< those removed to break cycles
  bool exact = true;                ///< the least travel over every order respecting `kept`
};

/// The orders of up to this many objects are chosen exactly (dynamic programming over subsets,
/// O(2^n n^2)); beyond it greedily (this project's choice: 2^12 x 144 steps stay below a
/// millisecond).
inline constexpr int kExactPlacementLimit = 12;

/// `edges` without cycles: while a cycle remains, the edge of that cycle least worth keeping is
/// dropped (an ObjectOnRoute edge before a GoalOnRoute one, since the planner can move an object
/// aside but not a placed one; among equals the one listed last). Dropped edges go to `dropped`.
std::vector<Precedence> break_cycles(int objects, std::vector<Precedence> edges,
                                     std::vector<Precedence>* dropped = nullptr);

/// Whether every object appears once in `order` and every precedence holds in it.
bool respects(int objects, const std::vector<Precedence>& precedences, const std::vector<int>& order);

/// The agent's travel for `order`: start to the first object, its carry, then from each goal to
/// the next object and its carry.
double order_travel(const PlacementProblem& problem, const std::vector<int>& order);

/// The least travel over every order respecting `precedences`, by enumerating all n! orders, and
/// how many respect them: the check of choose_order's optimality (at most 9 objects, else
/// nothing).
struct EnumeratedBest {
  double travel = 0.0;
  long orders = 0;  ///< orders that respect the precedences
};
std::optional<EnumeratedBest> best_order_by_enumeration(const PlacementProblem& problem,
                                                        const std::vector<Precedence>& precedences);

/// The order of least travel among those respecting the acyclic part of the precedences.
/// Exact up to kExactPlacementLimit objects; beyond, the nearest available object next.
PlacementOrder choose_order(const PlacementProblem& problem);

}  // namespace segman
