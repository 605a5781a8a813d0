#include "optimization/k_order_evaluation.hpp"

#include <algorithm>
#include <cmath>

namespace segman {

void Residual::add(int step_index, double coefficient) {
  for (int i = 0; i < count; ++i) {
    if (step[i] == step_index) {
      coef[i] += coefficient;
      return;
    }
  }
  step[count] = step_index;
  coef[count] = coefficient;
  ++count;
}

KOrderEvaluation::KOrderEvaluation(const KOrderProgram& program)
    : program_(program), clearance_(program.world_, program.params_) {
  variables_ = program.end_fixed_ ? program.steps_ - 1 : program.steps_;
  build_residuals();
  for (const auto& checkpoint : program.checkpoints_) {
    if (checkpoint.active) active_.push_back(&checkpoint);
  }
  equality_count_ = static_cast<int>(program.touches_.size());
  for (const auto& target : program.targets_) equality_count_ += target.hard ? 2 : 0;
}

void KOrderEvaluation::build_residuals() {
  const KomoParameters& p = program_.params_;
  for (int t = 1; t <= program_.steps_; ++t) {
    Residual acceleration;  // x_t - 2 x_{t-1} + x_{t-2}, with x_{-1} = x_0 (start at rest)
    acceleration.weight = p.acceleration_weight;
    acceleration.add(t, 1.0);
    acceleration.add(t - 1, -2.0);
    acceleration.add(std::max(t - 2, 0), 1.0);
    residuals_.push_back(acceleration);
    Residual velocity;  // x_t - x_{t-1}
    velocity.weight = p.velocity_weight;
    velocity.add(t, 1.0);
    velocity.add(t - 1, -1.0);
    residuals_.push_back(velocity);
  }
  for (const auto& target : program_.targets_) {
    if (target.hard) continue;
    Residual placement;  // x_step - x_reference - difference (soft positionDiff)
    placement.weight = target.weight;
    placement.add(target.step, 1.0);
    placement.add(target.reference, -1.0);
    placement.constant = -target.difference;
    residuals_.push_back(placement);
  }
}

double KOrderEvaluation::cost(const std::vector<Vec2>& x, std::vector<Vec2>* step_gradient) const {
  double total = 0.0;
  if (step_gradient != nullptr) step_gradient->assign(x.size(), Vec2::Zero());
  for (const Residual& r : residuals_) {
    Vec2 value = r.constant;
    for (int i = 0; i < r.count; ++i) value += r.coef[i] * x[r.step[i]];
    const double w2 = r.weight * r.weight;
    total += w2 * value.squaredNorm();
    if (step_gradient == nullptr) continue;
    for (int i = 0; i < r.count; ++i) (*step_gradient)[r.step[i]] += 2.0 * w2 * r.coef[i] * value;
  }
  return total;
}

std::vector<Eigen::Triplet<double>> KOrderEvaluation::cost_hessian_entries() const {
  std::vector<Eigen::Triplet<double>> entries;
  for (const Residual& r : residuals_) {
    const double w2 = 2.0 * r.weight * r.weight;
    for (int i = 0; i < r.count; ++i) {
      const int vi = variable(r.step[i]);
      if (vi < 0) continue;
      for (int j = 0; j < r.count; ++j) {
        const int vj = variable(r.step[j]);
        if (vj >= 0) entries.emplace_back(vi, vj, w2 * r.coef[i] * r.coef[j]);
      }
    }
  }
  return entries;
}

Eigen::MatrixXd KOrderEvaluation::cost_hessian() const {
  Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(variables_, variables_);
  for (const Eigen::Triplet<double>& e : cost_hessian_entries()) hessian(e.row(), e.col()) += e.value();
  return hessian;
}

void KOrderEvaluation::equalities(const std::vector<Vec2>& x, double* values, SparseRow* rows) {
  int row = 0;
  for (const auto& touch : program_.touches_) {
    const Proximity p = program_.world_.disc_body_distance(x[touch.step], touch.radius, touch.body);
    values[row] = p.distance;
    if (rows != nullptr) {
      rows[row] = SparseRow();
      rows[row].add(touch.step, p.normal);
    }
    ++row;
  }
  for (const auto& target : program_.targets_) {
    if (!target.hard) continue;
    const Vec2 value = x[target.step] - x[target.reference] - target.difference;
    for (int c = 0; c < 2; ++c, ++row) {
      values[row] = value[c];
      if (rows == nullptr) continue;
      const Vec2 unit = c == 0 ? Vec2::UnitX() : Vec2::UnitY();
      rows[row] = SparseRow();
      rows[row].add(target.step, unit);
      rows[row].add(target.reference, -unit);
    }
  }
}

void KOrderEvaluation::inequalities(const std::vector<Vec2>& x, double* values, SparseRow* rows) {
  for (std::size_t i = 0; i < active_.size(); ++i) {
    const auto& checkpoint = *active_[i];
    const auto& shape = program_.shapes_[checkpoint.shape];
    const int a = checkpoint.edge;
    const int b = a + 1;
    const double s = checkpoint.s;
    const Vec2 point = (1.0 - s) * x[a] + s * x[b];
    const Vec2 offset = program_.shape_offset(checkpoint.shape, x);
    ClearanceModel::Gradient g;
    values[i] = -clearance_.evaluate(shape.shape, point, offset, checkpoint.relieved_body,
                                     rows != nullptr ? &g : nullptr);
    if (rows == nullptr) continue;
    SparseRow& r = rows[i];
    r = SparseRow();
    if (s < 1.0) r.add(a, -(1.0 - s) * g.point);
    if (s > 0.0) r.add(b, -s * g.point);
    // offset = body_start - x_grasp: d offset / d x_grasp = -I.
    if (shape.grasp_step >= 0) r.add(shape.grasp_step, g.offset);
  }
}

double largest_violation(const std::vector<double>& h, const std::vector<double>& c) {
  double worst = 0.0;
  for (double value : h) worst = std::max(worst, std::abs(value));
  for (double value : c) worst = std::max(worst, value);
  return worst;
}

double KOrderEvaluation::violation(const std::vector<Vec2>& x) {
  std::vector<double> h(static_cast<std::size_t>(equality_count()));
  equalities(x, h.data(), nullptr);
  std::vector<double> c(static_cast<std::size_t>(inequality_count()));
  inequalities(x, c.data(), nullptr);
  return largest_violation(h, c);
}

}  // namespace segman
