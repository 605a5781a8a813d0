// The single run: `--scene NAME_OR_FILE [--seed S] [--timeout SECONDS] [--planner NAME]
// [--no-shortening] [--plan-out FILE]`. Plans once, validates the plan before calling it solved, prints one line.
// It is also what the protocol runs in a child process per run (with the hidden --result-json).
#include "benchmark/external_planner.hpp"
#include "benchmark/protocol_parameters.hpp"
#include "benchmark/single_run.hpp"
#include "commands.hpp"
#include "parameter_table/parameter_table.hpp"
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
      "is replaced by its shortest path where the validator accepts it); the same as --set "
      "shortening.enabled=false");
  opts->set_option = app.add_option(
      "--set", opts->sets,
      "KEY=VALUE: set a parameter of every planner (dotted key, e.g. komo.solver=slsqp; "
      "`segman_bench params --describe` lists them); repeatable");
  opts->params_option = app.add_option(
      "--params", opts->params_file,
      "a JSON file of parameter overrides for every planner (dotted keys or nested objects)");
  opts->variants_option = app.add_option(
      "--variants", opts->variants_file,
      "a JSON file of planner variants: {\"variants\": [{\"name\", \"planner\", \"parameters\"}]}");
  opts->clearance_option =
      app.add_option("--clearance", opts->clearance_m,
                     "clearance margin in metres: a shortened path keeps at least this from every wall and "
                     "body it does not hold, or the planner's own clearance where that was smaller; the "
                     "path bound uses the same margin (docs/clearance.md); the same as --set "
                     "shortening.clearance_m=M")
          ->check(CLI::NonNegativeNumber)
          ->capture_default_str();
  return opts;
}

std::vector<benchmark::PlannerVariant> planning_variants(const PlanningOptions& planning) {
  std::vector<benchmark::PlannerVariant> variants;
  const bool planner_given = planning.planner_option && planning.planner_option->count() > 0;
  if (planning.variants_file.empty() || planner_given)
    variants = benchmark::parse_planner_list(planning.planner);
  if (!planning.variants_file.empty())
    for (auto& v : benchmark::load_variants_file(planning.variants_file)) {
      for (const auto& known : variants)
        if (known.name == v.name)
          throw InputError(planning.variants_file, "", quote(v.name) + " is also in --planner");
      variants.push_back(std::move(v));
    }
  std::vector<benchmark::OverrideLayer> global;
  if (!planning.params_file.empty())
    global.push_back({planning.params_file, benchmark::load_parameters_file(planning.params_file)});
  if (!planning.sets.empty()) global.push_back({"--set", benchmark::parse_set_options(planning.sets)});
  if (planning.no_shortening)
    global.push_back({"--no-shortening", {{"shortening", {{"enabled", false}}}}});
  if (planning.clearance_option && planning.clearance_option->count() > 0)
    global.push_back({"--clearance", {{"shortening", {{"clearance_m", planning.clearance_m}}}}});
  for (auto& v : variants) {
    std::vector<benchmark::OverrideLayer> layers = global;
    layers.push_back({"--planner " + quote(v.name), v.overrides});
    benchmark::configure_planner(v.base, layers);  // InputError naming the key and its source
    nlohmann::json merged = nlohmann::json::object();
    for (const auto& layer : layers) merged = segman::merge_overrides(merged, layer.overrides);
    v.overrides = merged;
  }
  return variants;
}

void add_params_command(CLI::App& app, Action& action,
                        std::shared_ptr<const PlanningOptions> planning) {
  auto describe = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand(
      "params", "print the effective parameters of --planner (with --set, --params) as JSON");
  sub->add_flag("--describe", *describe, "with each parameter's unit, source, range and description");
  sub->fallthrough();  // --planner, --set, --params after `params` are the top level's
  sub->callback([&action, describe, planning] {
    action = [describe, planning] {
      const auto variants = planning_variants(*planning);
      nlohmann::ordered_json out = nlohmann::ordered_json::object();
      for (const auto& v : variants)
        out[v.name] = *describe ? benchmark::describe_parameters(v.base, v.overrides)
                                : benchmark::configure_planner(v).parameters;
      std::cout << (variants.size() == 1 ? out.begin().value() : out).dump(2) << std::endl;
      return kExitOk;
    };
  });
}

namespace {

struct RunOptions {
  std::string scene, plan_out, result_json, plot, dump_search;
};

int run_once(const RunOptions& opts, const PlanningOptions& planning) {
  if (benchmark::is_exec_planner(planning.planner))
    throw InputError("--planner", "", "an external planner (exec:) runs in the protocol (--tasks, "
                                      "--all, --suite); alone, run its command yourself");
  const auto variants = planning_variants(planning);
  if (variants.size() != 1)
    throw InputError("--planner", "", "a single run (--scene) takes one planner");
  const benchmark::PlannerVariant& variant = variants.front();
  benchmark::ConfiguredPlanner configured = benchmark::configure_planner(variant);
  auto& planner = configured.planner;
  if (!opts.dump_search.empty()) {
    auto* segman = dynamic_cast<SegmanPlanner*>(planner.get());
    if (!segman) throw InputError("--dump-search", "", "only the segman planner has a search to dump");
    segman->set_search_dump(opts.dump_search);
  }
  const Scene scene = load_task_scene(resolve_scene(opts.scene));
  const benchmark::SingleRunResult result = benchmark::plan_once(
      scene, *planner, variant.name, planning.seed, planning.timeout_s, configured.shortening);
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
  std::cout << benchmark::single_run_line(scene.task, planning.seed, variant.name, result)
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
