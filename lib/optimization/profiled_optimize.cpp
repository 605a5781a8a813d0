#include "optimization/profiled_optimize.hpp"

#include "time_breakdown/time_breakdown.hpp"

namespace segman {

KOrderProgram::Outcome profiled_optimize(const KOrderProgram& program,
                                         std::vector<Vec2>& trajectory,
                                         const KomoParameters& params,
                                         KOrderProgram::Multipliers* multipliers) {
  KOrderProgram::Outcome outcome;
  {
    const ScopedTimer timer(&TimeBreakdown::optimizer_s);
    outcome = program.optimize(trajectory, multipliers);
  }
  TimeBreakdown& profile = time_breakdown();
  ++profile.solver_runs;
  if (outcome.violation <= params.resolve_violation) ++profile.feasible_solver_runs;
  return outcome;
}

}  // namespace segman
