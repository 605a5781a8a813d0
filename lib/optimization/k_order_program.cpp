#include "optimization/k_order_program.hpp"

#include "optimization/augmented_lagrangian.hpp"
#include "optimization/k_order_evaluation.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace segman {

/// SLSQP's view of one optimize() call: the preconditioned variables and the NLopt callbacks
/// over the shared KOrderEvaluation. Variables are z = (z_x, z_y), z_c = L^T (v_c - v0_c) with
/// v_c the free steps' coordinates and H = L L^T the cost Hessian (the same for x and y).
class SlsqpEvaluation {
 public:
  SlsqpEvaluation(KOrderEvaluation& terms, const std::vector<Vec2>& initial)
      : terms_(terms), trajectory_(initial), initial_(initial) {
    variables_ = terms.variables();
    build_preconditioner();
    cached_z_.assign(static_cast<std::size_t>(dimension()), 0.0);
    rows_.resize(static_cast<std::size_t>(
        std::max(terms.equality_count(), terms.inequality_count())));
  }

  int dimension() const { return 2 * variables_; }
  const std::vector<Vec2>& trajectory_at(const double* z) {
    update(z);
    return trajectory_;
  }

  // ---- NLopt callbacks (C signatures; `data` is the evaluation). ----
  static double cost_callback(unsigned, const double* z, double* grad, void* data) {
    return static_cast<SlsqpEvaluation*>(data)->cost(z, grad);
  }
  static void equality_callback(unsigned m, double* result, unsigned, const double* z,
                                double* grad, void* data) {
    auto* self = static_cast<SlsqpEvaluation*>(data);
    self->update(z);
    self->terms_.equalities(self->trajectory_, result,
                            grad != nullptr ? self->rows_.data() : nullptr);
    if (grad != nullptr) self->rows_to_gradient(m, grad);
  }
  static void inequality_callback(unsigned m, double* result, unsigned, const double* z,
                                  double* grad, void* data) {
    auto* self = static_cast<SlsqpEvaluation*>(data);
    self->update(z);
    self->terms_.inequalities(self->trajectory_, result,
                              grad != nullptr ? self->rows_.data() : nullptr);
    if (grad != nullptr) self->rows_to_gradient(m, grad);
  }

 private:
  void build_preconditioner() {
    const int n = variables_;
    // H is positive definite: the velocity residuals alone form a chain anchored at the fixed x_0.
    const Eigen::LLT<Eigen::MatrixXd> llt(terms_.cost_hessian());
    if (llt.info() != Eigen::Success) throw std::logic_error("KOrderProgram: cost Hessian not PD");
    const Eigen::MatrixXd inverse_l =
        llt.matrixL().solve(Eigen::MatrixXd::Identity(n, n));  // N = L^{-1}, lower
    transform_ = inverse_l.transpose();                         // M = N^T = L^{-T}, upper
  }

  /// Trajectory from z: v_c[k] = v0_c[k] + sum_{j >= k} M[k][j] z_c[j].
  void update(const double* z) {
    const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(dimension());
    if (valid_ && std::memcmp(z, cached_z_.data(), bytes) == 0) return;
    std::memcpy(cached_z_.data(), z, bytes);
    valid_ = true;
    const int n = variables_;
    for (int k = 0; k < n; ++k) {
      Vec2 delta = Vec2::Zero();
      const double* row = transform_.data() + static_cast<std::ptrdiff_t>(k) * n;
      for (int j = k; j < n; ++j) delta += row[j] * Vec2(z[j], z[n + j]);
      trajectory_[k + 1] = initial_[k + 1] + delta;
    }
  }

  /// Adds the chain rule of d/d x_step = g to a gradient row over z: d/dz_c[j] = M[k][j] g_c.
  void add_gradient(double* row, int step, const Vec2& g) const {
    const int k = terms_.variable(step);
    if (k < 0) return;
    const int n = variables_;
    const double* m = transform_.data() + static_cast<std::ptrdiff_t>(k) * n;
    for (int j = k; j < n; ++j) {
      row[j] += m[j] * g.x();
      row[n + j] += m[j] * g.y();
    }
  }

  /// NLopt's m x dimension() constraint Jacobian from the first m sparse rows.
  void rows_to_gradient(unsigned m, double* grad) const {
    const int n = dimension();
    std::fill(grad, grad + static_cast<std::ptrdiff_t>(m) * n, 0.0);
    for (unsigned i = 0; i < m; ++i) {
      const SparseRow& r = rows_[i];
      for (int e = 0; e < r.count; ++e) {
        add_gradient(grad + static_cast<std::ptrdiff_t>(i) * n, r.step[e], r.gradient[e]);
      }
    }
  }

  double cost(const double* z, double* grad) {
    update(z);
    const double total = terms_.cost(trajectory_, grad != nullptr ? &step_gradient_ : nullptr);
    if (grad != nullptr) {
      std::fill(grad, grad + dimension(), 0.0);
      for (int t = 1; t <= variables_; ++t) add_gradient(grad, t, step_gradient_[t]);
    }
    return total;
  }

  KOrderEvaluation& terms_;
  std::vector<Vec2> trajectory_;
  std::vector<Vec2> initial_;
  std::vector<SparseRow> rows_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> transform_;
  std::vector<Vec2> step_gradient_;
  std::vector<double> cached_z_;
  bool valid_ = false;
  int variables_ = 0;
};

const char* to_string(SolverStatus status) {
  switch (status) {
    case SolverStatus::Converged:
      return "converged";
    case SolverStatus::Budget:
      return "evaluation budget used up";
    case SolverStatus::Stalled:
      return "stalled";
    case SolverStatus::Failed:
      return "failed";
  }
  return "unknown";
}

KOrderProgram::KOrderProgram(const World& world, const KomoParameters& params, int steps)
    : world_(world), params_(params), steps_(steps) {
  if (steps < 1) throw std::invalid_argument("KOrderProgram: at least one step");
}

void KOrderProgram::add_touch(int step, int body, double radius) {
  touches_.push_back({step, body, radius});
}

void KOrderProgram::add_relative_target(int step, int reference, const Vec2& difference,
                                        bool hard, double weight) {
  targets_.push_back({step, reference, difference, hard, weight});
}

int KOrderProgram::add_shape(const MovingShape& shape) {
  shapes_.push_back({shape, -1, Vec2::Zero()});
  return static_cast<int>(shapes_.size()) - 1;
}

int KOrderProgram::add_carried_shape(const MovingShape& shape, int grasp_step,
                                     const Vec2& body_start) {
  shapes_.push_back({shape, grasp_step, body_start});
  return static_cast<int>(shapes_.size()) - 1;
}

void KOrderProgram::add_checkpoint(int edge, double s, int shape, int relieved_body) {
  checkpoints_.push_back({edge, s, shape, relieved_body, true});
}

int KOrderProgram::prune_checkpoints(const std::vector<Vec2>& trajectory, double activation) {
  ClearanceModel clearance(world_, params_);
  int active = 0;
  for (Checkpoint& c : checkpoints_) {
    const Vec2 point = (1.0 - c.s) * trajectory[c.edge] + c.s * trajectory[c.edge + 1];
    c.active = clearance.evaluate(shapes_[c.shape].shape, point, shape_offset(c.shape, trajectory),
                                  c.relieved_body, nullptr) < activation;
    active += c.active ? 1 : 0;
  }
  return active;
}

int KOrderProgram::activate_edges(int first, int last) {
  int activated = 0;
  for (Checkpoint& c : checkpoints_) {
    if (c.edge >= first && c.edge <= last && !c.active) {
      c.active = true;
      ++activated;
    }
  }
  return activated;
}

bool KOrderProgram::has_checkpoint(int edge, double s, int shape) const {
  return std::any_of(checkpoints_.begin(), checkpoints_.end(), [&](const Checkpoint& c) {
    return c.edge == edge && c.s == s && c.shape == shape;
  });
}

void KOrderProgram::add_step_and_midpoint_checkpoints(int first, int last, int shape,
                                                     int relieved_body) {
  for (int t = first; t <= last; ++t) {
    add_checkpoint(t - 1, 0.5, shape, relieved_body);
    add_checkpoint(t - 1, 1.0, shape, relieved_body);
  }
}

Vec2 KOrderProgram::shape_offset(int shape, const std::vector<Vec2>& trajectory) const {
  const Shape& s = shapes_[shape];
  return s.grasp_step >= 0 ? Vec2(s.body_start - trajectory[s.grasp_step]) : s.shape.body_offset;
}

KOrderProgram::Outcome KOrderProgram::optimize(std::vector<Vec2>& trajectory,
                                               Multipliers* multipliers) const {
  if (static_cast<int>(trajectory.size()) != steps_ + 1) {
    throw std::invalid_argument("KOrderProgram::optimize: trajectory must have steps + 1 points");
  }
  KOrderEvaluation terms(*this);
  if (terms.variables() == 0) return Outcome{};
  if (params_.solver == KomoParameters::Solver::AugmentedLagrangian) {
    return solve_augmented_lagrangian(terms, params_, trajectory, multipliers);
  }
  return optimize_slsqp(terms, trajectory);
}

KOrderProgram::Outcome KOrderProgram::optimize_slsqp(KOrderEvaluation& terms,
                                                     std::vector<Vec2>& trajectory) const {
  SlsqpEvaluation evaluation(terms, trajectory);
  const int n = evaluation.dimension();
  Outcome outcome;

  nlopt::opt solver(nlopt::LD_SLSQP, static_cast<unsigned>(n));
  solver.set_min_objective(&SlsqpEvaluation::cost_callback, &evaluation);
  if (const int m = terms.equality_count(); m > 0) {
    solver.add_equality_mconstraint(&SlsqpEvaluation::equality_callback, &evaluation,
                                    std::vector<double>(static_cast<std::size_t>(m),
                                                        params_.equality_tolerance));
  }
  if (const int m = terms.inequality_count(); m > 0) {
    solver.add_inequality_mconstraint(&SlsqpEvaluation::inequality_callback, &evaluation,
                                      std::vector<double>(static_cast<std::size_t>(m),
                                                          params_.inequality_tolerance));
  }
  solver.set_ftol_rel(params_.cost_tolerance);
  solver.set_maxeval(params_.evaluation_budget(steps_));

  std::vector<double> z(static_cast<std::size_t>(n), 0.0);  // z = 0 is the initial trajectory
  double cost = 0.0;
  try {
    outcome.nlopt_code = static_cast<int>(solver.optimize(z, cost));
    outcome.status = outcome.nlopt_code == nlopt::MAXEVAL_REACHED ? SolverStatus::Budget
                                                                  : SolverStatus::Converged;
  } catch (const nlopt::roundoff_limited&) {
    // SLSQP's line search stalled (often at a solution already); z holds its best point.
    outcome.nlopt_code = static_cast<int>(nlopt::ROUNDOFF_LIMITED);
    outcome.status = SolverStatus::Stalled;
  } catch (const std::runtime_error&) {
    // Generic NLopt failure (e.g. incompatible linearized constraints): z holds its best point,
    // which the caller's dense check judges like any other.
    outcome.nlopt_code = static_cast<int>(nlopt::FAILURE);
    outcome.status = SolverStatus::Failed;
  }
  outcome.evaluations = solver.get_numevals();
  outcome.cost = cost;
  trajectory = evaluation.trajectory_at(z.data());
  outcome.violation = terms.violation(trajectory);
  return outcome;
}

}  // namespace segman
