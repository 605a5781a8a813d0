// The two variants of Levit, Ortiz-Haro and Toussaint, "Solving sequential manipulation puzzles
// by finding easier subproblems" (ICRA 2024, paper ref. [1]; docs/design.md) that Table I
// compares with: a forward search over sequences of pick-and-place subproblems. No code of [1]
// is public (the SeGMan paper re-implemented two variations); this is a third re-implementation
// on this project's primitives, with every choice where the papers are silent stated here and in
// the README ("Baselines").
//
// The search (best-first over configurations, LevitPlanner::solve):
//   node      a ManipulationState (configuration + the plan that reached it) and its depth, the
//             number of subproblems solved on the way;
//   subgoals  for every object the agent can reach in the node (the goal object and each movable
//             obstacle; a pick plan, whose transit is committed): the goal itself for the goal
//             object, then LevitParameters::subgoals_per_object positions from the variant's
//             generator: `random` (uniform free positions of the object within subgoal_radius,
//             or its own bounding diagonal when larger) or
//             `bottleneck` (positions at and on both sides of the narrow passages of the static
//             free space, motion/bottlenecks.hpp, nearest first, for bottleneck_share of them;
//             the rest random, and all random where there is no passage, as in Corner);
//   subproblem one pick-and-place of the object to the subgoal, its carry seeded with an
//             object-as-agent Bi-RRT path (a subgoal without one is dropped): hard positionDiff
//             for the goal object (it must get there), soft for an obstacle (as near as the world
//             allows, as SeGMan's relocations), committed through the validator;
//   score     f = h + depth_weight * depth (+ reexpansion_weight per earlier expansion of the
//             node: a node is expanded up to expansions_per_node times), h the free-space distance of the goal object to the
//             goal over the static geometry (motion/goal_distance_field.hpp). It does not see the
//             obstacles at all: the subgoal score of [1] "does not differentiate configurations
//             with varying obstacle placements" (paper V); obstacle moves only add depth;
//   done      when a subproblem puts the goal object at the goal (the direct pick-and-place);
//   limits    max_expansions nodes expanded, the deadline; children whose configuration repeats
//             a known node's (every body within duplicate_distance) are dropped.
#pragma once

#include "motion/bottlenecks.hpp"
#include "planner/planner.hpp"
#include "planner/segman_parameters.hpp"

namespace segman {

class ParameterVisitor;

struct LevitParameters {
  /// The primitives (pick plans, Bi-RRT, pick-and-place) with SeGMan's values: the comparison
  /// is between the searches, not the primitives.
  SegmanParameters primitives;
  /// Subgoals generated per reachable object and expansion, besides the goal for the goal object.
  int subgoals_per_object = 6;
  /// Random variant: subgoals are drawn uniformly from the disc of this radius around the object
  /// (metres). Drawn over the whole arena, almost every subgoal asks for a carry round several
  /// corners, which one pick-and-place cannot make (our subproblem solver is one pick-and-place,
  /// where [1]'s TAMP solver plans whole mode sequences); a local disc keeps the subproblems
  /// "easier", which is the point of [1]. A body larger than that draws from the disc of its own
  /// bounding diagonal: Lock's 1.4 x 1.5 m lock must move about its own width to let the agent
  /// out, and a 1 m disc round it holds hardly a free position of a body that size.
  double subgoal_radius = 1.0;
  /// Nodes expanded before the search gives up. Lock needs three obstacle moves before the goal
  /// object can move at all, and the score cannot tell those configurations apart (a plateau
  /// searched breadth-first): seeds 1-4 found the goal after 220, 124, 171 and 200 expansions
  /// (73-119 s); with the 1 m disc alone, seeds 1 and 2 did not within 300.
  int max_expansions = 300;
  /// Times a node may be expanded: each expansion draws new subgoals (random variant) and new
  /// solver seeds; each one adds reexpansion_weight (metres) to the node's f, so a node is
  /// expanded again only after the nodes as good as it was.
  int expansions_per_node = 3;
  double reexpansion_weight = 0.5;
  /// Metres of h one solved subproblem is worth: with 0.5, a subproblem that brings the goal
  /// object 0.5 m nearer ties with its parent; obstacle moves rank behind every node as near.
  double depth_weight = 0.5;
  /// Cell of the goal distance field (metres).
  double distance_cell = 0.04;
  /// Two configurations whose bodies are all within this distance are the same node (metres).
  double duplicate_distance = 0.05;
  /// Steps per phase of a subproblem: one per carry_step of the carry's object path (metres),
  /// clamped to [min_slices, max_slices]; a long carry needs more steps than a relocation.
  double carry_step = 0.05;
  int min_slices = 20;
  int max_slices = 50;
  /// Bottleneck variant: the detector's settings, and how far beyond a passage's centre (along
  /// its direction) the positions on both sides are put, in agent diameters plus half the
  /// object's extent along the passage.
  BottleneckParameters bottlenecks;
  double bottleneck_side_offset = 1.0;
  /// Share of the subgoals per object taken from the bottlenecks, the rest random. With only
  /// bottleneck subgoals the search starves where the few passages give no feasible subproblem
  /// (Wall: every node expanded after 31 s, seed 2); [1] does not say how the two mix.
  double bottleneck_share = 0.5;
};
/// The field table (parameter_table/parameter_table.hpp).
void visit_parameters(LevitParameters& p, ParameterVisitor& v);

class LevitPlanner final : public Planner {
 public:
  enum class Subgoals { Random, Bottleneck };
  explicit LevitPlanner(Subgoals subgoals, LevitParameters params = {})
      : subgoals_(subgoals), params_(std::move(params)) {}
  std::string name() const override {
    return subgoals_ == Subgoals::Random ? "levit-random" : "levit-bottleneck";
  }
  PlanningOutcome solve(const Scene& scene, std::uint64_t seed, const Deadline& deadline) override;
  nlohmann::ordered_json parameters_json(bool describe = false) const override;
  MultiObjectParameters multi_object_parameters() const override {
    return params_.primitives.multi_object;
  }

  /// Nodes expanded and subproblems tried / solved in the last solve().
  struct Effort {
    int expansions = 0;
    int subproblems = 0;
    int solved_subproblems = 0;
  };
  const Effort& effort() const { return effort_; }

 private:
  Subgoals subgoals_;
  LevitParameters params_;
  Effort effort_;
};

}  // namespace segman
