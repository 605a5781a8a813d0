// One k-order (k = 2) trajectory optimization problem in the spirit of KOMO (paper eq. 1):
//
//   min_{x_1..x_T}  sum_t |w_2 (x_t - 2 x_{t-1} + x_{t-2})|^2 + |w_1 (x_t - x_{t-1})|^2
//                   + sum_soft |w_p (x_a - x_b - delta)|^2
//   s.t.            touch:        d(agent at x_g, body) = 0
//                   positionDiff: x_a - x_b - delta = 0            (hard targets)
//                   collisions:   slack(checkpoint) >= 0           (one per checkpoint)
//
// over the agent positions x_t in R^2 (x_0 fixed, x_{-1} = x_0; optionally x_T fixed). A carried
// body's origin is x_t + (body_start - x_g) with g the grasp step, so the grasp offset is a
// function of x_g (stable) rather than a separate variable: this keeps the offset exactly
// consistent with the touch at x_g, with no extra equality to satisfy. The positionDiff of the
// carried body's origin o_T = x_T + body_start - x_g to a subgoal is then the linear target
// x_T - x_g = subgoal - body_start.
//
// Solver: NLopt LD_SLSQP. The problem is small (2T <= 200 variables) and its equalities (touch,
// hard positionDiff) must hold to ~1e-6 m: SQP treats equalities natively and converges
// superlinearly, whereas AUGLAG + LBFGS reaches such equality accuracy only through a sequence of
// growing penalties (hundreds of evaluations, each costing ~100 world queries). SLSQP's weakness,
// a quasi-Newton matrix that starts at the identity, is removed by preconditioning: the cost is
// an exact quadratic 1/2 v^T H v + ... in the variables v, so with H = L L^T the solver works on
// z = L^T (v - v_0), where the cost Hessian IS the identity and only the constraint curvature has
// to be learned: feasible pick-and-places converge in a median of 4 evaluations. (A diagonal
// scaling, which would have allowed box bounds on the arena, needed ~10x the time for the same
// success rate on the reference scenes.) The price of the global metric is that SQP steps can be
// long; a run that diverges is caught by the dense check (dense_refinement.hpp). SLSQP's dense QP
// subproblem dominates the run time (~90 %), which is why far-away checkpoints are pruned.
// Alternative solver (KomoParameters::solver): the augmented Lagrangian KOMO itself uses, with
// sparse Gauss-Newton steps in v (augmented_lagrangian.hpp); both share KOrderEvaluation
// (k_order_evaluation.hpp), the evaluation of the terms and their sparse gradient rows.
// The gradients are analytic: the cost's exactly, the constraints' from the World's
// signed-distance normals (d distance / d position = normal). The program keeps references to
// the World and the KomoParameters: both must outlive it.
#pragma once

#include "optimization/clearance.hpp"
#include "optimization/komo_parameters.hpp"
#include "world/world.hpp"

#include <vector>

namespace segman {

class KOrderEvaluation;

/// Why a solver run stopped. The verdict never rests on it (the dense check decides); it tells
/// the run reports apart.
enum class SolverStatus {
  Converged,  ///< the solver's own tolerances were met
  Budget,     ///< the evaluation budget ran out
  Stalled,    ///< no more progress: SLSQP's line search, or an augmented Lagrangian given up early
  Failed,     ///< the solver failed (NLopt's generic failure, a singular Newton system)
};
const char* to_string(SolverStatus status);

class KOrderProgram {
 public:
  /// A trajectory x_0..x_T (T = `steps` >= 1) whose x_0 is fixed.
  KOrderProgram(const World& world, const KomoParameters& params, int steps);

  int steps() const { return steps_; }

  /// Keeps x_T at its initial value too (path smoothing between fixed endpoints).
  void fix_end() { end_fixed_ = true; }

  /// touch (equality): the agent disc of `radius` at x_step has signed distance 0 to `body`.
  void add_touch(int step, int body, double radius);

  /// positionDiff: x_step - x_reference = difference, as an equality (hard) or as the cost term
  /// |weight (x_step - x_reference - difference)|^2 (soft; `weight` is ignored when hard).
  /// reference may be 0 (x_0).
  void add_relative_target(int step, int reference, const Vec2& difference, bool hard,
                           double weight = 0.0);

  /// A moving shape at a fixed offset from the trajectory point; returns its id.
  int add_shape(const MovingShape& shape);
  /// A shape carrying shape.body from its grasp at x_grasp on: the body origin is at
  /// x_t + body_start - x_grasp (stable). Returns its id.
  int add_carried_shape(const MovingShape& shape, int grasp_step, const Vec2& body_start);

  /// A collision constraint: shape `shape` at (1 - s) x_edge + s x_{edge+1} keeps its clearance
  /// (ClearanceModel). `relieved_body` may be touched there (the final approach of a reach).
  void add_checkpoint(int edge, double s, int shape, int relieved_body = -1);
  /// Checkpoints at the steps first..last (s = 1 of the edge before each) and at the midpoints of
  /// the edges before them: the midpoints halve the distance that goes unchecked between steps.
  /// They may touch `relieved_body` (see add_checkpoint).
  void add_step_and_midpoint_checkpoints(int first, int last, int shape, int relieved_body = -1);

  /// Lazy collision constraints: leaves active only the checkpoints whose clearance slack along
  /// `trajectory` is below `activation` (metres), i.e. those near an obstacle. Checkpoints in open
  /// space cost SLSQP as much as active ones (its QP subproblem is dense) and constrain nothing;
  /// should an iterate move one of them into an obstacle, the dense check finds it and
  /// activate_edges brings it back. Returns the number of active checkpoints.
  int prune_checkpoints(const std::vector<Vec2>& trajectory, double activation);
  /// Activates every checkpoint on the edges first..last; returns how many were inactive.
  int activate_edges(int first, int last);
  /// True when a checkpoint of `shape` sits at (edge, s), active or not.
  bool has_checkpoint(int edge, double s, int shape) const;

  /// The body offset a shape has along `trajectory` (fixed or from its grasp step).
  Vec2 shape_offset(int shape, const std::vector<Vec2>& trajectory) const;
  const MovingShape& shape(int id) const { return shapes_[id].shape; }

  struct Outcome {
    SolverStatus status = SolverStatus::Converged;  ///< why the solver stopped (informative only)
    int nlopt_code = 0;  ///< SLSQP: NLopt's result code; the augmented Lagrangian: 0
    /// Constraint evaluations (each: every equality and inequality at one point, with gradients).
    int evaluations = 0;
    /// Newton steps of the augmented Lagrangian (SLSQP: 0; NLopt does not report its iterations).
    int iterations = 0;
    double cost = 0.0;
    /// Largest constraint violation at the result (metres): NLopt 2.7's SLSQP can report
    /// convergence (FTOL_REACHED) at a point that violates its constraints.
    double violation = 0.0;
  };
  /// The augmented Lagrangian's multipliers at the end of a run, kept to start the next run of
  /// the same program from them (a warm start): lambda per equality, kappa per checkpoint in the
  /// order they were added (0 where one was inactive or has been added since).
  struct Multipliers {
    std::vector<double> equality;
    std::vector<double> checkpoint;
    bool empty() const { return equality.empty() && checkpoint.empty(); }
  };
  /// Runs the solver chosen by KomoParameters::solver from `trajectory` (T + 1 points, x_0 and a
  /// fixed x_T kept) and writes the best point the solver found back into it. With
  /// `multipliers`, the augmented Lagrangian starts from them unless they are empty, and leaves
  /// its last ones there; SLSQP ignores them.
  Outcome optimize(std::vector<Vec2>& trajectory, Multipliers* multipliers = nullptr) const;

 private:
  Outcome optimize_slsqp(KOrderEvaluation& terms, std::vector<Vec2>& trajectory) const;

  struct Shape {
    MovingShape shape;
    int grasp_step = -1;  ///< >= 0: offset = body_start - x_grasp
    Vec2 body_start = Vec2::Zero();
  };
  struct Touch {
    int step;
    int body;
    double radius;
  };
  struct Target {
    int step;
    int reference;
    Vec2 difference;
    bool hard;
    double weight;
  };
  struct Checkpoint {
    int edge;
    double s;
    int shape;
    int relieved_body;
    bool active = true;
  };
  friend class KOrderEvaluation;

  const World& world_;
  const KomoParameters& params_;
  int steps_;
  bool end_fixed_ = false;
  std::vector<Shape> shapes_;
  std::vector<Touch> touches_;
  std::vector<Target> targets_;
  std::vector<Checkpoint> checkpoints_;
};

}  // namespace segman
