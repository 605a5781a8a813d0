#include "optimization/augmented_lagrangian.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>

namespace segman {

namespace {

/// Everything the solver knows about one point: the terms' values and gradient rows.
struct Point {
  std::vector<Vec2> x;
  double cost = 0.0;
  std::vector<Vec2> cost_gradient;  ///< d f / d x_t
  std::vector<double> h;            ///< equalities
  std::vector<SparseRow> h_rows;
  std::vector<double> g;  ///< inequalities, feasible where g <= 0
  std::vector<SparseRow> g_rows;
  double lagrangian = 0.0;
};

/// How one inner minimisation ended: as a run ends, or with its Newton steps used up (the
/// multipliers are updated then too, but the point is not yet a solution).
enum class Inner { Converged, StepsUsed, Stalled, Budget, Failed };

class AugmentedLagrangian {
 public:
  AugmentedLagrangian(KOrderEvaluation& terms, const KomoParameters& params)
      : terms_(terms), params_(params), n_(2 * terms.variables()) {
    lambda_.assign(static_cast<std::size_t>(terms.equality_count()), 0.0);
    kappa_.assign(static_cast<std::size_t>(terms.inequality_count()), 0.0);
    mu_ = params.al_initial_penalty;
    // H_f is constant: its lower triangle, the same for both coordinates, once per run.
    for (const Eigen::Triplet<double>& e : terms.cost_hessian_entries()) {
      if (e.row() < e.col()) continue;
      cost_triplets_.emplace_back(2 * e.row(), 2 * e.col(), e.value());
      cost_triplets_.emplace_back(2 * e.row() + 1, 2 * e.col() + 1, e.value());
    }
  }

  /// Starts lambda and kappa from a previous run of the same program (see Multipliers). The
  /// penalty starts afresh: the last run may have raised it up to 10^4-fold, and carrying that
  /// over gave worse plans (measured: docs/CHANGELOG.md).
  void warm_start(const KOrderProgram::Multipliers& previous) {
    if (previous.equality.size() == lambda_.size()) lambda_ = previous.equality;
    for (std::size_t j = 0; j < kappa_.size(); ++j) {
      const auto c = static_cast<std::size_t>(terms_.inequality_checkpoint(static_cast<int>(j)));
      kappa_[j] = c < previous.checkpoint.size() ? previous.checkpoint[c] : 0.0;
    }
  }

  /// The multipliers now, per checkpoint of the program.
  KOrderProgram::Multipliers multipliers() const {
    KOrderProgram::Multipliers m;
    m.equality = lambda_;
    m.checkpoint.assign(static_cast<std::size_t>(terms_.checkpoint_count()), 0.0);
    for (std::size_t j = 0; j < kappa_.size(); ++j) {
      m.checkpoint[static_cast<std::size_t>(terms_.inequality_checkpoint(static_cast<int>(j)))] =
          kappa_[j];
    }
    return m;
  }

  KOrderProgram::Outcome run(std::vector<Vec2>& trajectory) {
    KOrderProgram::Outcome outcome;
    Point current;
    current.x = trajectory;
    evaluate(current);
    analyze_pattern(current);
    double previous_violation = violation(current);
    outcome.status = SolverStatus::Budget;
    for (int outer = 0; outer < params_.al_outer_iterations; ++outer) {
      const Inner inner = minimise(current, outcome.iterations);
      const double violation_now = violation(current);
      if (inner == Inner::Failed || inner == Inner::Budget) {
        outcome.status = inner == Inner::Failed ? SolverStatus::Failed : SolverStatus::Budget;
        break;
      }
      if (inner == Inner::Converged && violation_now <= params_.equality_tolerance &&
          violation_now <= params_.inequality_tolerance) {
        outcome.status = SolverStatus::Converged;
        break;
      }
      // Far from feasibility and no longer getting closer: an infeasible problem, most often;
      // the caller gives such a run up anyway (abandon_violation), so stop paying for it.
      if (outer >= 1 && violation_now > params_.abandon_violation &&
          violation_now > params_.al_abandon_ratio * previous_violation) {
        outcome.status = SolverStatus::Stalled;
        break;
      }
      if (inner == Inner::Stalled && mu_ >= params_.al_max_penalty) {
        outcome.status = SolverStatus::Stalled;
        break;
      }
      update_multipliers(current);
      if (violation_now > params_.al_stall_ratio * previous_violation) {
        mu_ = std::min(params_.al_max_penalty, mu_ * params_.al_penalty_growth);
      }
      previous_violation = violation_now;
      current.lagrangian = lagrangian(current);
    }
    outcome.evaluations = evaluations_;
    outcome.cost = current.cost;
    outcome.violation = violation(current);
    trajectory = current.x;
    return outcome;
  }

 private:
  int index(int step) const { return 2 * terms_.variable(step); }

  void evaluate(Point& p) {
    ++evaluations_;
    p.cost = terms_.cost(p.x, &p.cost_gradient);
    p.h.resize(lambda_.size());
    p.h_rows.resize(lambda_.size());
    terms_.equalities(p.x, p.h.data(), p.h_rows.data());
    p.g.resize(kappa_.size());
    p.g_rows.resize(kappa_.size());
    terms_.inequalities(p.x, p.g.data(), p.g_rows.data());
    p.lagrangian = lagrangian(p);
  }

  bool active(const Point& p, std::size_t j) const { return p.g[j] > 0.0 || kappa_[j] > 0.0; }

  /// dL/dh_i and, for an active row, dL/dg_j: the weights of the rows' gradients in grad L, and
  /// the multipliers' next values (before kappa's clamp at 0).
  double equality_weight(const Point& p, std::size_t i) const {
    return lambda_[i] + 2.0 * mu_ * p.h[i];
  }
  double inequality_weight(const Point& p, std::size_t j) const {
    return kappa_[j] + 2.0 * mu_ * p.g[j];
  }

  std::vector<char> active_rows(const Point& p) const {
    std::vector<char> rows(p.g.size());
    for (std::size_t j = 0; j < rows.size(); ++j) rows[j] = active(p, j) ? 1 : 0;
    return rows;
  }

  double lagrangian(const Point& p) const {
    double l = p.cost;
    for (std::size_t i = 0; i < p.h.size(); ++i) l += lambda_[i] * p.h[i] + mu_ * p.h[i] * p.h[i];
    for (std::size_t j = 0; j < p.g.size(); ++j) {
      if (active(p, j)) l += kappa_[j] * p.g[j] + mu_ * p.g[j] * p.g[j];
    }
    return l;
  }

  double violation(const Point& p) const { return largest_violation(p.h, p.g); }

  void update_multipliers(const Point& p) {
    for (std::size_t i = 0; i < p.h.size(); ++i) lambda_[i] = equality_weight(p, i);
    for (std::size_t j = 0; j < p.g.size(); ++j) kappa_[j] = std::max(0.0, inequality_weight(p, j));
  }

  /// Visits the entries (row, column, value) of H = H_f + damping + 2 mu J^T J over the rows in
  /// the model, lower triangle, in one fixed order: H_f, the damping, then w J_r^T J_r of each
  /// equality row and each inequality row (w = 0 for a row out of the model, so that its entries
  /// stay in the pattern and the symbolic factorisation is done once per run).
  template <class Visit>
  void for_each_entry(const Point& p, Visit&& visit) const {
    for (const Eigen::Triplet<double>& e : cost_triplets_) visit(e.row(), e.col(), e.value());
    for (int i = 0; i < n_; ++i) visit(i, i, damping_);
    const auto row_outer_product = [&](const SparseRow& r, double w) {
      for (int a = 0; a < r.count; ++a) {
        if (terms_.variable(r.step[a]) < 0) continue;
        for (int b = 0; b < r.count; ++b) {
          if (terms_.variable(r.step[b]) < 0) continue;
          for (int ca = 0; ca < 2; ++ca) {
            for (int cb = 0; cb < 2; ++cb) {
              const int i = index(r.step[a]) + ca;
              const int j = index(r.step[b]) + cb;
              if (i >= j) visit(i, j, w * r.gradient[a][ca] * r.gradient[b][cb]);
            }
          }
        }
      }
    };
    for (const SparseRow& r : p.h_rows) row_outer_product(r, 2.0 * mu_);
    for (std::size_t j = 0; j < p.g_rows.size(); ++j) {
      row_outer_product(p.g_rows[j], model_active_[j] ? 2.0 * mu_ : 0.0);
    }
  }

  /// Writes H's values into the pattern analyze_pattern made: each entry added into its slot in
  /// the order for_each_entry visits them, which is the order setFromTriplets sums duplicates in,
  /// so the matrix is the same to the bit, without sorting a triplet list per Newton model round
  /// (that was a quarter of a pick-and-place's time).
  void assemble(const Point& p) {
    double* values = hessian_.valuePtr();
    std::fill(values, values + hessian_.nonZeros(), 0.0);
    std::size_t k = 0;
    for_each_entry(p, [&](int, int, double v) { values[slots_[k++]] += v; });
  }

  /// The sparsity pattern of H (every row in it), its fill-reducing ordering, and the slot of
  /// each entry for_each_entry visits. H is stored permuted by the ordering (AMD, as
  /// SimplicialLDLT would choose), upper triangle: the factorisation then reads it in place,
  /// where a lower triangle in the variables' own order is copied and permuted at every
  /// factorisation (a sixth of a pick-and-place's time).
  void analyze_pattern(const Point& p) {
    damping_ = params_.al_initial_damping;
    model_active_.assign(p.g.size(), 0);
    std::vector<Eigen::Triplet<double>> triplets;
    for_each_entry(p, [&](int i, int j, double v) { triplets.emplace_back(i, j, v); });
    Eigen::SparseMatrix<double> lower(n_, n_);
    lower.setFromTriplets(triplets.begin(), triplets.end());
    {
      const Eigen::SparseMatrix<double> full = lower.selfadjointView<Eigen::Lower>();
      Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
      Eigen::AMDOrdering<int>()(full, inverse);
      using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;
      const Permutation forward = inverse.inverse();
      position_ = forward.indices();  // variable i is row position_[i] of H
    }
    for (Eigen::Triplet<double>& e : triplets) {
      const int a = position_[e.row()];
      const int b = position_[e.col()];
      e = Eigen::Triplet<double>(std::min(a, b), std::max(a, b), e.value());
    }
    hessian_.resize(n_, n_);
    hessian_.setFromTriplets(triplets.begin(), triplets.end());
    ldlt_.analyzePattern(hessian_);
    const int* outer = hessian_.outerIndexPtr();
    const int* inner = hessian_.innerIndexPtr();
    slots_.clear();
    slots_.reserve(triplets.size());
    for (const Eigen::Triplet<double>& e : triplets) {
      const int* slot =
          std::lower_bound(inner + outer[e.col()], inner + outer[e.col() + 1], e.row());
      slots_.push_back(static_cast<int>(slot - inner));
    }
    permuted_.resize(n_);
  }

  /// Solves H d = rhs (both in the variables' order) with the factorisation of the permuted H.
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) {
    for (int i = 0; i < n_; ++i) permuted_[position_[i]] = rhs[i];
    const Eigen::VectorXd solution = ldlt_.solve(permuted_);
    Eigen::VectorXd d(n_);
    for (int i = 0; i < n_; ++i) d[i] = solution[position_[i]];
    return d;
  }

  /// grad L = grad f + sum_eq (lambda + 2 mu h) grad h + sum_active (kappa + 2 mu g) grad g,
  /// with the inequalities `rows` marks active.
  Eigen::VectorXd gradient(const Point& p, const std::vector<char>& rows) const {
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(n_);
    const auto add = [&](const SparseRow& r, double w) {
      for (int e = 0; e < r.count; ++e) {
        if (terms_.variable(r.step[e]) < 0) continue;
        gradient.segment<2>(index(r.step[e])) += w * r.gradient[e];
      }
    };
    for (int t = 1; t <= terms_.variables(); ++t) {
      gradient.segment<2>(index(t)) = p.cost_gradient[t];
    }
    for (std::size_t i = 0; i < p.h.size(); ++i) add(p.h_rows[i], equality_weight(p, i));
    for (std::size_t j = 0; j < p.g.size(); ++j) {
      if (rows[j]) add(p.g_rows[j], inequality_weight(p, j));
    }
    return gradient;
  }

  /// How precisely L is known at p: al_value_resolution times the sum of |dL/dc| over the
  /// constraint rows in L.
  double lagrangian_resolution(const Point& p) const {
    double weights = 0.0;
    for (std::size_t i = 0; i < p.h.size(); ++i) weights += std::abs(equality_weight(p, i));
    for (std::size_t j = 0; j < p.g.size(); ++j) {
      if (active(p, j)) weights += std::abs(inequality_weight(p, j));
    }
    return params_.al_value_resolution * weights;
  }

  /// The linearised value g_j + J_j d of inequality j.
  double predicted(const Point& p, std::size_t j, const Eigen::VectorXd& d) const {
    const SparseRow& r = p.g_rows[j];
    double value = p.g[j];
    for (int e = 0; e < r.count; ++e) {
      if (terms_.variable(r.step[e]) < 0) continue;
      value += r.gradient[e].dot(d.segment<2>(index(r.step[e])));
    }
    return value;
  }

  /// The Gauss-Newton step on L. L's own active set only knows the rows violated now, so its
  /// model would run into every obstacle the step approaches; the rows the step itself would
  /// violate join the model (their hinge mu max(0, g + J d)^2 is convex), and the step is solved
  /// again, a few rounds: a semi-smooth Newton step on the model, at no extra world query.
  /// Returns false when the matrix cannot be factorised.
  bool newton_direction(const Point& p, Eigen::VectorXd& direction) {
    model_active_ = active_rows(p);
    for (int round = 0; round < params_.al_model_rounds; ++round) {
      assemble(p);
      ldlt_.factorize(hessian_);
      if (ldlt_.info() != Eigen::Success) return false;
      direction = solve(-gradient(p, model_active_));
      if (!direction.allFinite()) return false;
      bool added = false;
      for (std::size_t j = 0; j < p.g.size(); ++j) {
        if (!model_active_[j] && predicted(p, j, direction) > 0.0) {
          model_active_[j] = 1;
          added = true;
        }
      }
      if (!added) break;
    }
    return true;
  }

  /// Damped Gauss-Newton (Levenberg-Marquardt) on L for the current multipliers, at most
  /// al_newton_steps, until the step or the decrease it promises is negligible. A rejected step
  /// raises the damping and tries the shorter, more gradient-like step it gives, an accepted one
  /// lowers it: the linearised touch and clearances hold only locally (the grasp slides along
  /// the object's side in the model) and the cost is flat along the trajectory, so the undamped
  /// step can be metres long.
  Inner minimise(Point& current, int& iterations) {
    for (int step = 0; step < params_.al_newton_steps; ++step) {
      const Eigen::VectorXd grad = gradient(current, active_rows(current));
      const double resolution = lagrangian_resolution(current);
      bool accepted = false;
      for (int trial = 0; trial < params_.al_line_search_steps; ++trial) {
        Eigen::VectorXd direction;
        if (!newton_direction(current, direction)) return Inner::Failed;
        ++iterations;
        if (direction.lpNorm<Eigen::Infinity>() < params_.al_step_tolerance) {
          return Inner::Converged;
        }
        // The model promises less than al_decrease_tolerance of L: the multipliers are due. A damped
        // step promises too little along the flat directions, so only the undamped one decides.
        const double slope = grad.dot(direction);
        if (-slope < params_.al_decrease_tolerance * std::abs(current.lagrangian)) {
          if (damping_ <= params_.al_damping) return Inner::Converged;
          damping_ = params_.al_damping;
          --trial;
          continue;
        }
        if (evaluations_ >= params_.al_max_evaluations) return Inner::Budget;
        trial_.x = current.x;
        for (int t = 1; t <= terms_.variables(); ++t) {
          trial_.x[t] += direction.segment<2>(index(t));
        }
        evaluate(trial_);
        if (trial_.lagrangian <= current.lagrangian + params_.al_armijo * slope) {
          accepted = true;
          damping_ = std::max(params_.al_damping, damping_ * params_.al_damping_decrease);
          break;
        }
        // Refused by less than L's resolution: rounding decides, not the model, and a shorter
        // step cannot do better.
        if (std::abs(trial_.lagrangian - current.lagrangian) < resolution && -slope < resolution) {
          return Inner::Converged;
        }
        damping_ *= params_.al_damping_increase;
      }
      if (!accepted) return Inner::Stalled;
      std::swap(current, trial_);
    }
    return Inner::StepsUsed;
  }

  KOrderEvaluation& terms_;
  const KomoParameters& params_;
  int n_;
  std::vector<double> lambda_;
  std::vector<double> kappa_;
  double mu_ = 0.0;
  double damping_ = 0.0;
  int evaluations_ = 0;
  Point trial_;
  std::vector<char> model_active_;  ///< the inequalities in the Newton model
  std::vector<Eigen::Triplet<double>> cost_triplets_;  ///< H_f, lower triangle
  std::vector<int> slots_;  ///< per entry of for_each_entry: its index in hessian_'s values
  Eigen::VectorXi position_;  ///< per variable: its row in the permuted H
  Eigen::VectorXd permuted_;
  Eigen::SparseMatrix<double> hessian_;  ///< H permuted by position_, upper triangle
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>>
      ldlt_;
};

}  // namespace

KOrderProgram::Outcome solve_augmented_lagrangian(KOrderEvaluation& terms,
                                                  const KomoParameters& params,
                                                  std::vector<Vec2>& trajectory,
                                                  KOrderProgram::Multipliers* multipliers) {
  AugmentedLagrangian solver(terms, params);
  if (multipliers != nullptr && !multipliers->empty()) solver.warm_start(*multipliers);
  const KOrderProgram::Outcome outcome = solver.run(trajectory);
  if (multipliers != nullptr) *multipliers = solver.multipliers();
  return outcome;
}

}  // namespace segman
