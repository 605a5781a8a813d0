// segman_plot: the off-screen pictures of segman-bench from the command line. Parsing
// and dispatch only; the pictures are tools/plot/plot.hpp. Exit codes: 0 written, 2 bad input
// (one line on stderr naming the file and the field), 1 rendering failed (OSMesa, fonts).
#include "manipulation_plan/plan_json.hpp"
#include "plot/plot.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_json.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <iostream>

namespace {

namespace fs = std::filesystem;
using namespace segman;
using namespace segman::plot;

constexpr int kExitRenderFailure = 1;
constexpr int kExitBadInput = 2;

/// `--scene NAME_OR_FILE`: an existing file, else <scenes dir>/<NAME>.json.
Scene load_scene_argument(const std::string& name_or_file, const PlotPaths& paths) {
  const fs::path as_path(name_or_file);
  if (fs::is_regular_file(as_path)) return load_scene(as_path);
  if (as_path.extension() == ".json" || name_or_file.find('/') != std::string::npos)
    throw InputError(name_or_file, "", "no such scene file");
  const fs::path in_catalogue = paths.scenes_dir / (name_or_file + ".json");
  if (!fs::is_regular_file(in_catalogue))
    throw InputError("--scene", "",
                     "unknown task " + quote(name_or_file) + " (no " + in_catalogue.string() + ")");
  return load_scene(in_catalogue);
}

struct Arguments {
  std::string scene, plan, out, run, out_dir, search, object, planner, paper;
  double pixels_per_metre = 0.0;
  int supersampling = 0, search_index = 0, frames = 60, node = -1;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "segman_plot: pictures of segman-bench scenes, plans, searches and results, rendered "
      "off-screen with OSMesa (no display needed) and written as PNG.",
      "segman_plot"};
  app.require_subcommand(1);
  Arguments a;
  PlotOptions options;
  std::function<void()> action;

  app.add_option("--ppm", a.pixels_per_metre,
                 "pixels per metre of scene pictures (default " +
                     std::to_string(static_cast<int>(options.parameters.scene.pixels_per_metre)) +
                     ")")
      ->check(CLI::Range(5.0, 2000.0));
  app.add_option("--supersampling", a.supersampling,
                 "anti-aliasing samples per pixel along each axis (default " +
                     std::to_string(options.parameters.render.supersampling) + ")")
      ->check(CLI::Range(1, 8));

  auto* scene = app.add_subcommand("scene", "a scene's initial configuration, or a plan on it "
                                            "(paper Fig. 6: green arrows move the goal object, "
                                            "turquoise arrows relocate obstacles)");
  scene->add_option("--scene", a.scene, "task name (scenes/NAME.json) or scene file")->required();
  scene->add_option("--plan", a.plan, "plan file (JSON, the format of segman_bench validate)");
  scene->add_option("--out", a.out, "PNG file to write")->required();
  scene->callback([&] {
    action = [&] {
      const Scene s = load_scene_argument(a.scene, options.paths);
      std::optional<Plan> plan;
      if (!a.plan.empty()) plan = load_plan(a.plan);
      render_scene_png(s, plan, a.out, options);
    };
  });

  auto* animate = app.add_subcommand("animate", "frames of a plan being executed "
                                                "(frame_0000.png ...)");
  animate->add_option("--scene", a.scene, "task name or scene file")->required();
  animate->add_option("--plan", a.plan, "plan file")->required();
  animate->add_option("--out-dir", a.out_dir, "folder for the frames")->required();
  animate->add_option("--frames", a.frames, "number of frames (default 60)")
      ->check(CLI::Range(2, 100000));
  animate->callback([&] {
    action = [&] {
      const Scene s = load_scene_argument(a.scene, options.paths);
      render_plan_animation(s, load_plan(a.plan), a.out_dir, a.frames, options);
    };
  });

  auto* montage = app.add_subcommand("montage", "all tasks of a run folder: initial "
                                                "configurations above first solved plans");
  montage->add_option("--run", a.run, "run folder (segman_bench --all --out DIR)")->required();
  montage->add_option("--out", a.out, "PNG file to write")->required();
  montage->add_option("--planner", a.planner, "only this planner's runs (default: any)");
  montage->callback([&] { action = [&] { render_montage(a.run, a.out, options); }; });

  const std::string paper_help = "the paper's table (default " +
                                 (options.paths.paper_table.empty()
                                      ? std::string("none")
                                      : options.paths.paper_table.string()) +
                                 "; 'none': leave the paper's series out)";
  auto* charts = app.add_subcommand("charts", "time (log scale), solved % and PnP charts of a "
                                              "run's table.csv beside the paper's figures");
  charts->add_option("--run", a.run, "run folder holding table.csv (and runs.csv)")->required();
  charts->add_option("--out-dir", a.out_dir,
                     "folder for time.png, solved.png, pnp.png, path.png, for two planners or "
                     "more planners.png, and for a generated suite (suite.csv) "
                     "scaling-movables.png, scaling-cells.png and their -solved.png")
      ->required();
  charts->add_option("--paper", a.paper, paper_help);
  charts->callback([&] { action = [&] { render_charts(a.run, a.out_dir, options); }; });

  auto* planners = app.add_subcommand(
      "planners", "one bar per planner (variant) of a run's runs.csv, four panels: solved runs, "
                  "median planning time (every run and solved runs, log scale), mean PnP and "
                  "median agent path over the solved runs; an ablation study's chart");
  planners->add_option("--run", a.run, "run folder holding runs.csv")->required();
  planners->add_option("--out", a.out, "PNG file to write")->required();
  planners->callback([&] { action = [&] { render_planners_png(a.run, a.out, options); }; });

  auto* run = app.add_subcommand("run", "every picture of a run folder (charts, montage, "
                                        "plan-TASK.png), as segman_bench writes into plots/");
  run->add_option("--run", a.run, "run folder")->required();
  run->add_option("--out-dir", a.out_dir, "folder to write (default RUN/plots)");
  run->add_option("--planner", a.planner, "only this planner's runs (default: any)");
  run->add_option("--paper", a.paper, paper_help);
  run->callback([&] {
    action = [&] {
      const fs::path out = a.out_dir.empty() ? fs::path(a.run) / "plots" : fs::path(a.out_dir);
      const RunPlots plots = render_run_plots(a.run, out, options);
      for (const auto& note : plots.skipped) std::cerr << "segman_plot: skipped " << note << "\n";
      std::cout << plots.written.size() << " pictures in " << out.string() << " ("
                << plots.seconds << " s)\n";
    };
  });

  auto* log = app.add_subcommand("log", "a local occupancy grid of an expanded node from a "
                                        "search dump (paper Fig. 5: red objects, green free "
                                        "space, blue o_set path and initial positions, dots "
                                        "subgoal candidates, grey if infeasible)");
  log->add_option("--search", a.search, "search dump (segman_bench --dump-search FILE)")
      ->required();
  log->add_option("--out", a.out, "PNG file to write")->required();
  log->add_option("--node", a.node,
                  "node id in the round (default: the last node with a LOG with polygons)");
  log->add_option("--object", a.object,
                  "the LOG around this object (default: the node's first)");
  log->add_option("--search-index", a.search_index,
                  "which Phase II round of the dump (its \"rounds\" index, default 0)");
  log->add_option("--scene", a.scene,
                  "task name or scene file for the scene panel (default: the dump's task)");
  log->callback([&] {
    action = [&] {
      LogSelection selection{a.search_index, std::nullopt, a.object};
      if (a.node >= 0) selection.node_id = a.node;
      std::optional<Scene> s;
      if (!a.scene.empty()) {
        s = load_scene_argument(a.scene, options.paths);
      } else {
        // The dump's own task, if it names one this tree has.
        const std::string task = read_search_dump(a.search).task;
        if (!task.empty() && fs::is_regular_file(options.paths.scenes_dir / (task + ".json")))
          s = load_scene_argument(task, options.paths);
      }
      render_log_png(a.search, a.out, selection, s, options);
    };
  });

  auto* forest = app.add_subcommand("forest", "the forest of o_set trees of one Phase II round "
                                              "of a search dump, with node scores (paper Fig. 2)");
  forest->add_option("--search", a.search, "search dump (segman_bench --dump-search FILE)")
      ->required();
  forest->add_option("--out", a.out, "PNG file to write")->required();
  forest->add_option("--search-index", a.search_index,
                     "which Phase II round of the dump (its \"rounds\" index, default 0)");
  forest->callback([&] {
    action = [&] { render_forest_png(a.search, a.out, a.search_index, options); };
  });

  try {
    app.parse(argc, argv);
  } catch (const CLI::Error& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "segman_plot: " << one_line(e.what()) << " (see --help)\n";
    return kExitBadInput;
  }
  if (a.pixels_per_metre > 0.0) options.parameters.scene.pixels_per_metre = a.pixels_per_metre;
  if (a.supersampling > 0) options.parameters.render.supersampling = a.supersampling;
  options.planner = a.planner;
  if (a.paper == "none")
    options.paths.paper_table.clear();
  else if (!a.paper.empty())
    options.paths.paper_table = a.paper;
  try {
    action();
  } catch (const InputError& e) {
    std::cerr << "segman_plot: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "segman_plot: " << e.what() << "\n";
    return kExitRenderFailure;
  }
  return 0;
}
