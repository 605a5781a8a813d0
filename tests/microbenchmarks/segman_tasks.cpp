// Benchmark of the SeGMan planner (Phase I + Phase II) on the tasks of Table I: solved runs,
// median planning time and mean PnP count per task, every plan checked by the validator.
//
//   build/bench_segman_tasks [--tasks a,b,...] [--seeds FIRST-LAST] [--timeout S] [--debug]
//                            [--dump-search FILE]   (FILE: with a single task and seed)
//                            [--no-merge]   (the plans as Phase I/II made them, see
//                                            SegmanParameters::merge_pick_and_places)
//   SEGMAN_KOMO_SOLVER=slsqp|al: the k-order programs' solver (komo_solver_choice.hpp)
//
// Default: the 7 with-obstacle tasks, seeds 1-10, 120 s per run. Wall time, one run
// at a time; the shared 2-core machine makes the absolute figures noisy.
#include "microbenchmarks/komo_solver_choice.hpp"
#include "manipulation_plan/validator.hpp"
#include "planner/segman_planner.hpp"
#include "scene/scene_json.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace segman;

namespace {

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> tasks = {"two-blocks", "four-blocks", "wall-hard", "slot",
                                    "multi-block", "pcg-1-hard", "lock"};
  int first_seed = 1, last_seed = 10;
  double timeout = 120.0;
  std::string dump;
  SegmanParameters params;
  params.komo = bench::with_solver_from_environment(params.komo);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--tasks") {
      tasks = split(value());
    } else if (arg == "--seeds") {
      const std::string range = value();
      const std::size_t dash = range.find('-');
      first_seed = std::stoi(range.substr(0, dash));
      last_seed = dash == std::string::npos ? first_seed : std::stoi(range.substr(dash + 1));
    } else if (arg == "--timeout") {
      timeout = std::stod(value());
    } else if (arg == "--debug") {
      spdlog::set_level(spdlog::level::debug);
    } else if (arg == "--no-merge") {
      params.merge_pick_and_places = false;
    } else if (arg == "--dump-search") {
      dump = value();
    } else {
      std::fprintf(stderr, "unknown argument %s\n", arg.c_str());
      return 2;
    }
  }
  const std::filesystem::path scenes = std::filesystem::path(__FILE__).parent_path() / "../../scenes";

  std::printf("%-12s %8s %9s %9s %8s %7s\n", "task", "solved", "median_s", "mean_s", "mean_pnp",
              "rounds");
  for (const std::string& task : tasks) {
    const Scene scene = load_scene(scenes / (task + ".json"));
    std::vector<double> times;
    double pnp_sum = 0.0, rounds_sum = 0.0;
    int solved = 0, runs = 0;
    for (int seed = first_seed; seed <= last_seed; ++seed) {
      SegmanPlanner planner(params);
      if (!dump.empty()) planner.set_search_dump(dump);
      const Deadline deadline(timeout);
      const auto start = std::chrono::steady_clock::now();
      const PlanningOutcome outcome = planner.solve(scene, static_cast<std::uint64_t>(seed), deadline);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ++runs;
      const int rounds = static_cast<int>(planner.search_trace().rounds.size());
      std::string verdict = to_string(outcome.status);
      if (outcome.status == PlanningOutcome::Status::Solved) {
        const ValidationResult check = validate_plan(scene, outcome.plan);
        if (check.valid) {
          ++solved;
          times.push_back(seconds);
          pnp_sum += check.pnp_count;
          rounds_sum += rounds;
          verdict = "valid, " + std::to_string(check.pnp_count) + " PnP";
        } else {
          verdict = "INVALID: " + check.summary;
        }
      } else {
        verdict += ": " + outcome.reason;
      }
      // Where Phase II's time went, summed over its rounds (the rest is Phase I).
      SearchEffort e;
      double phase_two = 0.0;
      int expansions = 0;
      for (const SearchRoundRecord& r : planner.search_trace().rounds) {
        phase_two += r.seconds;
        expansions += r.expansions;
        e.elimination_s += r.effort.elimination_s;
        e.pick_plans += r.effort.pick_plans;
        e.pick_plan_s += r.effort.pick_plan_s;
        e.relocations += r.effort.relocations;
        e.relocation_s += r.effort.relocation_s;
        e.termination_checks += r.effort.termination_checks;
        e.termination_s += r.effort.termination_s;
        e.log_s += r.effort.log_s;
      }
      std::fprintf(stderr,
                   "  %s seed %d: %.2f s (phase II %.2f s: %d expansions, elimination %.2f s, "
                   "%d pick plans %.2f s, %d relocations %.2f s, %d checks %.2f s, LOG %.2f s), "
                   "%d rounds, %s\n",
                   task.c_str(), seed, seconds, phase_two, expansions, e.elimination_s,
                   e.pick_plans, e.pick_plan_s, e.relocations, e.relocation_s,
                   e.termination_checks, e.termination_s, e.log_s, rounds, verdict.c_str());
    }
    double mean = 0.0;
    for (double t : times) mean += t;
    if (!times.empty()) mean /= static_cast<double>(times.size());
    std::printf("%-12s %5d/%-2d %9.2f %9.2f %8.1f %7.1f\n", task.c_str(), solved, runs,
                median(times), mean, solved ? pnp_sum / solved : 0.0,
                solved ? rounds_sum / solved : 0.0);
    std::fflush(stdout);
  }
  return 0;
}
