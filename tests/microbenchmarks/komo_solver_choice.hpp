// The solver of the k-order programs in a micro-benchmark run, from the environment variable
// SEGMAN_KOMO_SOLVER ("slsqp" or "al"; unset: KomoParameters' default), read through the
// parameter table like `segman_bench --set komo.solver=...` (the application's way to choose it).
#pragma once

#include "optimization/komo_parameters.hpp"
#include "parameter_table/parameter_table.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace segman::bench {

/// `params` with the solver SEGMAN_KOMO_SOLVER names; exits on an unknown name.
inline KomoParameters with_solver_from_environment(KomoParameters params) {
  const char* name = std::getenv("SEGMAN_KOMO_SOLVER");
  if (name == nullptr || *name == '\0') return params;
  try {
    apply_parameters(params, nlohmann::json{{"solver", name}});
  } catch (const ParameterError& e) {
    std::fprintf(stderr, "SEGMAN_KOMO_SOLVER: %s\n", e.what());
    std::exit(2);
  }
  return params;
}

inline std::string solver_name(const KomoParameters& params) {
  return parameters_to_json(params).at("solver").get<std::string>();
}

}  // namespace segman::bench
