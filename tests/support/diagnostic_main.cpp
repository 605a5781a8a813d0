// segman_bench_diagnostics: the shipped command line plus the diagnostic planners, for the tests
// of the runner's isolation, resume and error handling (tests/benchmark). Its child processes
// are itself (/proc/self/exe), so they know the diagnostics too.
#include "commands.hpp"
#include "planner/planner.hpp"
#include "support/diagnostic_planners.hpp"

int main(int argc, char** argv) {
  segman::register_diagnostic_planners(segman::PlannerRegistry::instance());
  return segman::app::run_command_line(argc, argv);
}
