// The single run: `--scene NAME_OR_FILE [--seed S] [--timeout SECONDS] [--planner NAME]
// [--no-shortening] [--plan-out FILE]`. Plans once, validates the plan before calling it solved, prints one line.
// It is also what the protocol runs in a child process per run (with the hidden --result-json).
#include "benchmark/external_planner.hpp"
#include "benchmark/protocol_parameters.hpp"
#include "benchmark/single_run.hpp"
#include "commands.hpp"
#include "plot/plot.hpp"
#include "planner/segman_planner.hpp"
#include "manipulation_plan/plan_json.hpp"
#include "manipulation_plan/trajectory_json.hpp"
#include "scene/input_error.hpp"
#include "world/scene_check.hpp"

#include <iostream>
#include <stdexcept>

namespace segman::app {

std::shared_ptr<PlanningOptions> add_planning_options(CLI::App& app) {
  const benchmark::ProtocolParameters defaults;
  auto opts = std::make_shared<PlanningOptions>();
  opts->seed = defaults.base_seed;
  opts->timeout_s = defaults.timeout_s;
  opts->planner = defaults.planner;
  opts->seed_option =
      app.add_option("--seed", opts->seed,
                     "seed of a single run; for the protocol the base seed (run seed = seed + "
                     "repeat, repeat = 0..repeats-1)")
          // An unsigned seed: "-3" must not wrap silently to 2^64-3.
          ->check(CLI::Validator(
              [](std::string& value) {
                return value.find('-') == std::string::npos ? std::string()
                                                            : "must be a non-negative integer";
              },
              "UINT"))
          ->capture_default_str();
  opts->timeout_option = app.add_option("--timeout", opts->timeout_s,
                                        "seconds after which a run stops and counts as a timeout")
                             ->check(CLI::PositiveNumber)
                             ->capture_default_str();
  opts->planner_option =
      app.add_option("--planner", opts->planner,
                     "planner name; for the protocol also a comma-separated list or 'all'")
          ->capture_default_str();
  opts->no_shortening_option = app.add_flag(
      "--no-shortening", opts->no_shortening,
      "keep a solved plan's paths as the planner made them (by default every transit and carry "
      "is replaced by its shortest path where the validator accepts it)");
  opts->clearance_option =
      app.add_option("--clearance", opts->clearance_m,
                     "clearance margin in metres: a shortened path keeps at least this from every wall and "
                     "body it does not hold, or the planner's own clearance where that was smaller; the "
                     "path bound uses the same margin (docs/clearance.md)")
          ->check(CLI::NonNegativeNumber)
          ->capture_default_str();
  return opts;
}

namespace {

struct RunOptions {
  std::string scene, plan_out, result_json, plot, dump_search;
};

int run_once(const RunOptions& opts, const PlanningOptions& planning) {
  if (planning.planner == "all" || planning.planner.find(',') != std::string::npos)
    throw InputError("--planner", "", "a single run (--scene) takes one planner name");
  if (benchmark::is_exec_planner(planning.planner))
    throw InputError("--planner", "", "an external planner (exec:) runs in the protocol (--tasks, "
                                      "--all, --suite); alone, run its command yourself");
  auto planner = benchmark::make_planner(planning.planner);
  if (!opts.dump_search.empty()) {
    auto* segman = dynamic_cast<SegmanPlanner*>(planner.get());
    if (!segman) throw InputError("--dump-search", "", "only the segman planner has a search to dump");
    segman->set_search_dump(opts.dump_search);
  }
  const Scene scene = load_task_scene(resolve_scene(opts.scene));
  PlanShorteningParameters shortening;
  shortening.enabled = !planning.no_shortening;
  shortening.clearance_m = planning.clearance_m;
  const benchmark::SingleRunResult result = benchmark::plan_once(
      scene, *planner, planning.planner, planning.seed, planning.timeout_s, shortening);
  if (!opts.plan_out.empty() && result.plan) {
    try {
      save_plan(*result.plan, opts.plan_out);
      // The timed trajectory beside it (manipulation_plan/trajectory_json.hpp).
      const TrajectoryParameters timing;
      save_trajectory(time_plan(*result.plan, timing), result.plan->task, timing,
                      trajectory_file_for(opts.plan_out));
    } catch (const std::invalid_argument& e) {  // NaN in an (invalid) plan: JSON cannot hold it
      std::cerr << "segman_bench: plan not written: " << e.what() << "\n";
    }
  }
  if (!opts.plot.empty()) {
    // A picture is a by-product: failing to draw it never changes the run's verdict.
    try {
      plot::PlotOptions options;
      options.paths.scenes_dir = scenes_directory();
      plot::render_scene_png(scene, result.plan, opts.plot, options);
    } catch (const std::exception& e) {
      std::cerr << "segman_bench: plot not written: " << e.what() << "\n";
    }
  }
  if (!opts.result_json.empty()) benchmark::save_run_report(result, opts.result_json);
  std::cout << benchmark::single_run_line(scene.task, planning.seed, planning.planner, result)
            << std::endl;
  return result.status == benchmark::RunStatus::Solved ? kExitOk : kExitNegative;
}

}  // namespace

void add_run_option(CLI::App& app, Action& action, std::shared_ptr<const PlanningOptions> planning) {
  auto opts = std::make_shared<RunOptions>();
  CLI::Option* scene = app.add_option_function<std::string>(
      "--scene",
      [&action, opts, planning](const std::string& value) {
        opts->scene = value;
        action = [opts, planning] { return run_once(*opts, *planning); };
      },
      "plan once on this task (name or scene file): exit 0 solved and valid, 1 not solved, 2 bad "
      "input");
  app.add_option("--plan-out", opts->plan_out, "write the plan of --scene to this JSON file")
      ->needs(scene);
  app.add_option("--plot", opts->plot,
                 "draw the scene and the plan of --scene (paper Fig. 6 style) into this PNG")
      ->needs(scene);
  app.add_option("--dump-search", opts->dump_search,
                 "write SeGMan's Phase II forest (nodes, scores, LOG areas and polygons) as JSON")
      ->needs(scene);
  // The protocol runner's channel from a child run back to it (benchmark/single_run.hpp).
  app.add_option("--result-json", opts->result_json, "write the run report to this file")
      ->needs(scene)
      ->group("");
}

}  // namespace segman::app
