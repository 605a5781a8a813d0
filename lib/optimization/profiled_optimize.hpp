// KOrderProgram::optimize as the planners call it: timed and counted in the run's profile
// (time_breakdown/time_breakdown.hpp), so that a run's report says how much of its time the optimizer took
// and how many of its runs ended feasible. Kept outside k_order_program.cpp so the solver itself
// carries no bookkeeping.
#pragma once

#include "optimization/k_order_program.hpp"
#include "optimization/komo_parameters.hpp"

#include <vector>

namespace segman {

/// program.optimize(trajectory, multipliers), its whole wall time added to
/// TimeBreakdown::optimizer_s; counts a solver run, and a feasible one when its violation is at most
/// params.resolve_violation.
KOrderProgram::Outcome profiled_optimize(const KOrderProgram& program,
                                         std::vector<Vec2>& trajectory,
                                         const KomoParameters& params,
                                         KOrderProgram::Multipliers* multipliers = nullptr);

}  // namespace segman
