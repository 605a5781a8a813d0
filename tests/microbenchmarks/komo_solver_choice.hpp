// The solver of the k-order programs in a benchmark run, from the environment variable
// SEGMAN_KOMO_SOLVER ("slsqp" or "al"; unset: KomoParameters' default). Only the benchmark
// binaries read it: solvers are compared build against build without a user-facing flag.
#pragma once

#include "optimization/komo_parameters.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace segman::bench {

/// `params` with the solver SEGMAN_KOMO_SOLVER names; exits on an unknown name.
inline KomoParameters with_solver_from_environment(KomoParameters params) {
  const char* name = std::getenv("SEGMAN_KOMO_SOLVER");
  if (name == nullptr || *name == '\0') return params;
  const std::string value = name;
  if (value == "slsqp") {
    params.solver = KomoParameters::Solver::Slsqp;
  } else if (value == "al") {
    params.solver = KomoParameters::Solver::AugmentedLagrangian;
  } else {
    std::fprintf(stderr, "SEGMAN_KOMO_SOLVER must be slsqp or al, not %s\n", name);
    std::exit(2);
  }
  return params;
}

inline const char* solver_name(const KomoParameters& params) {
  return params.solver == KomoParameters::Solver::Slsqp ? "slsqp" : "al";
}

}  // namespace segman::bench
