// The augmented-Lagrangian solver of a KOrderProgram, as KOMO solves its problems (Toussaint's
// "aula"): minimise, for fixed multipliers lambda, kappa and penalty mu,
//
//   L(v) = f(v) + sum_eq (lambda_i h_i + mu h_i^2)
//               + sum_ineq [g_j > 0 or kappa_j > 0] (kappa_j g_j + mu g_j^2)
//
// by Gauss-Newton steps (H = H_f + 2 mu J^T J over the active rows, plus a small damping) with a
// backtracking line search on L, then update lambda += 2 mu h, kappa = max(0, kappa + 2 mu g),
// and grow mu when the violation stalls. The variables are the free trajectory points themselves,
// x and y interleaved per step: the cost Hessian is banded (residuals span 3 consecutive steps) and
// the only far couplings, through the grasp step and a positionDiff's reference step, stay sparse,
// so one Newton system costs O(T) where SLSQP's dense QP costs O(T^3).
#pragma once

#include "optimization/k_order_evaluation.hpp"

#include <vector>

namespace segman {

/// Runs the augmented Lagrangian from `trajectory` (T + 1 points; fixed steps kept) and writes
/// its last iterate back. Stops early, with SolverStatus::Stalled, when the violation stays above
/// params.abandon_violation without shrinking (an infeasible problem, the common case).
/// With `multipliers` (not empty), lambda and kappa start from them instead of 0 (mu from
/// params.al_initial_penalty either way); the last ones are written back there.
KOrderProgram::Outcome solve_augmented_lagrangian(
    KOrderEvaluation& terms, const KomoParameters& params, std::vector<Vec2>& trajectory,
    KOrderProgram::Multipliers* multipliers = nullptr);

}  // namespace segman
