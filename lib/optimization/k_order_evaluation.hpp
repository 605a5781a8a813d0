// The terms of one KOrderProgram (k_order_program.hpp) evaluated on a trajectory: the cost, its
// constant Hessian, the equalities and the inequalities with their sparse gradient rows, all in
// the trajectory points x_t. Both solvers share it: SLSQP maps the rows into its preconditioned
// variables, the augmented Lagrangian uses them as they are.
#pragma once

#include "optimization/k_order_program.hpp"

#include <Eigen/SparseCore>

#include <vector>

namespace segman {

/// The gradient of one constraint with respect to the trajectory points: every constraint here
/// depends on at most 3 of them (a checkpoint's edge ends and the grasp step of a carried shape).
/// Entries may name the same step twice and may name fixed steps; users sum them and skip those.
struct SparseRow {
  int count = 0;
  int step[3] = {0, 0, 0};
  Vec2 gradient[3] = {Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};

  void add(int at, const Vec2& g) {
    step[count] = at;
    gradient[count] = g;
    ++count;
  }
};

/// One residual r = sum_i coef_i x_{step_i} + constant of the cost |weight r|^2.
struct Residual {
  int step[3] = {0, 0, 0};
  double coef[3] = {0.0, 0.0, 0.0};
  int count = 0;
  Vec2 constant = Vec2::Zero();
  double weight = 0.0;

  void add(int step_index, double coefficient);
};

/// Largest violation of equality values h and inequality values c (feasible where c <= 0):
/// max |h|, max(c, 0).
double largest_violation(const std::vector<double>& h, const std::vector<double>& c);

/// Not thread-safe (it owns a ClearanceModel). The program must outlive it.
class KOrderEvaluation {
 public:
  explicit KOrderEvaluation(const KOrderProgram& program);

  /// The free steps are x_1..x_variables() (x_0 is fixed, and x_T too when the end is fixed).
  int variables() const { return variables_; }
  /// The free-step index of x_step (0-based), or -1 for a fixed step.
  int variable(int step) const { return step >= 1 && step <= variables_ ? step - 1 : -1; }
  int equality_count() const { return equality_count_; }
  int inequality_count() const { return static_cast<int>(active_.size()); }
  /// The program's index of the checkpoint behind inequality j (in the order they were added).
  int inequality_checkpoint(int j) const {
    return static_cast<int>(active_[static_cast<std::size_t>(j)] - program_.checkpoints_.data());
  }
  int checkpoint_count() const { return static_cast<int>(program_.checkpoints_.size()); }

  /// The cost at `x`; with `step_gradient`, also d cost / d x_t for every t (size T + 1).
  double cost(const std::vector<Vec2>& x, std::vector<Vec2>* step_gradient) const;
  /// The constant cost Hessian over the free steps, the same for the x and the y coordinates
  /// (the residuals are linear and act on both alike): variables() x variables(), dense.
  Eigen::MatrixXd cost_hessian() const;
  /// Its entries (free-step row, free-step column, value) residual by residual, both triangles;
  /// entries of one pair are to be summed.
  std::vector<Eigen::Triplet<double>> cost_hessian_entries() const;

  /// Touches (signed distance), then the hard positionDiffs (x, y): equality_count() values.
  void equalities(const std::vector<Vec2>& x, double* values, SparseRow* rows);
  /// c = -slack of every active checkpoint, feasible where c <= 0: inequality_count() values.
  void inequalities(const std::vector<Vec2>& x, double* values, SparseRow* rows);
  /// Largest violation at x: |h| of the equalities, max(c, 0) of the inequalities.
  double violation(const std::vector<Vec2>& x);

 private:
  void build_residuals();

  const KOrderProgram& program_;
  ClearanceModel clearance_;
  std::vector<Residual> residuals_;
  std::vector<const KOrderProgram::Checkpoint*> active_;
  int variables_ = 0;
  int equality_count_ = 0;
};

}  // namespace segman
