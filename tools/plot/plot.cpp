#include "plot/plot.hpp"

#include "plot/montage.hpp"
#include "plot/renderer.hpp"
#include "plot/result_charts.hpp"
#include "plot/run_folder.hpp"
#include "plot/scene_picture.hpp"
#include "plot/search_trace_reader.hpp"
#include "scene/input_error.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace segman::plot {

namespace fs = std::filesystem;

PlotPaths PlotPaths::defaults() {
  PlotPaths paths;
  const char* env = std::getenv("SEGMAN_SCENES_DIR");
  paths.scenes_dir = env && *env ? fs::path(env) : fs::path(SEGMAN_SCENES_DIR);
  if (fs::is_regular_file(SEGMAN_PAPER_TABLE)) paths.paper_table = SEGMAN_PAPER_TABLE;
  return paths;
}

namespace {

void create_folder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError(dir.string(), "", "cannot create the folder");
}

std::string folder_name(const fs::path& run_dir) {
  return fs::absolute(run_dir).lexically_normal().filename().string();
}

/// The planners' chart of `runs` (read from run_dir/runs.csv).
Drawing planners_picture(const Renderer& renderer, const std::vector<RunRow>& runs,
                         const fs::path& run_dir, const PlotOptions& options) {
  std::vector<std::string> tasks;
  for (const RunRow& run : runs)
    if (std::find(tasks.begin(), tasks.end(), run.task) == tasks.end()) tasks.push_back(run.task);
  const std::vector<PlannerSummary> summaries = planner_summaries(runs);
  const std::string title = "Run " + folder_name(run_dir) + ": " +
                            std::to_string(summaries.size()) + " planners, " +
                            std::to_string(tasks.size()) + " tasks, " +
                            std::to_string(runs.size()) + " runs";
  const ChartStyle& style = options.parameters.chart;
  return chart_grid(planner_charts(summaries, style), 2, title, style, options.parameters.text,
                    renderer.fonts());
}

std::vector<fs::path> write_charts(Renderer& renderer, const fs::path& run_dir,
                                   const fs::path& out_dir, const PlotOptions& options) {
  ResultData data;
  data.ours = read_result_table(run_dir / "table.csv");
  if (data.ours.empty()) throw InputError((run_dir / "table.csv").string(), "", "no rows");
  data.runs = read_runs(run_dir / "runs.csv");
  if (!options.paths.paper_table.empty()) data.paper = read_result_table(options.paths.paper_table);
  create_folder(out_dir);
  const ChartStyle& style = options.parameters.chart;
  std::vector<std::pair<std::string, BarChart>> charts{{"time.png", time_chart(data, style)},
                                                       {"solved.png", solved_chart(data, style)},
                                                       {"pnp.png", pnp_chart(data, style)}};
  // A folder older than the path columns has no path lengths to draw.
  if (std::any_of(data.ours.begin(), data.ours.end(),
                  [](const ResultRow& row) { return row.agent_path_m.has_value(); }))
    charts.emplace_back("path.png", path_chart(data, style));
  if (std::any_of(data.ours.begin(), data.ours.end(),
                  [](const ResultRow& row) { return row.wall_clearance_mm.has_value(); }))
    charts.emplace_back("clearance.png", clearance_chart(data, style));
  if (std::any_of(data.ours.begin(), data.ours.end(),
                  [](const ResultRow& row) { return row.duration_s.has_value(); }))
    charts.emplace_back("duration.png", duration_chart(data, style));
  // A generated suite's summary, where it has a numeric grouping with two values or more.
  const std::vector<SuiteRow> suite = read_suite_summary(run_dir / "suite.csv");
  for (const std::string& grouping : scaling_groupings(suite)) {
    charts.emplace_back("scaling-" + grouping + ".png", scaling_time_chart(suite, grouping, style));
    charts.emplace_back("scaling-" + grouping + "-solved.png",
                        scaling_solved_chart(suite, grouping, style));
  }
  std::vector<fs::path> written;
  for (const auto& [name, chart] : charts) {
    renderer.render_png(bar_chart_picture(chart, style, options.parameters.text, renderer.fonts()),
                        out_dir / name);
    written.push_back(out_dir / name);
  }
  if (planner_summaries(data.runs).size() >= 2) {
    renderer.render_png(planners_picture(renderer, data.runs, run_dir, options),
                        out_dir / "planners.png");
    written.push_back(out_dir / "planners.png");
  }
  return written;
}

std::string montage_title(const fs::path& run_dir, const std::string& planner) {
  return "Run " + folder_name(run_dir) + (planner.empty() ? "" : " \u00B7 " + planner) +
         ": initial configurations and first solved plans (green: goal object moves, "
         "turquoise: obstacle relocations)";
}

}  // namespace

void render_scene_png(const Scene& scene, const std::optional<Plan>& plan, const fs::path& out,
                      const PlotOptions& options) {
  Renderer renderer(options.parameters);
  renderer.render_png(
      scene_picture(scene, plan ? &*plan : nullptr, options.parameters, renderer.fonts()), out);
}

void render_montage(const fs::path& run_dir, const fs::path& out, const PlotOptions& options) {
  const RunFolder folder = RunFolder::open(run_dir, options.paths.scenes_dir);
  Renderer renderer(options.parameters);
  renderer.render_png(montage_picture(montage_cells(folder, options.planner),
                                      montage_title(run_dir, options.planner), options.parameters,
                                      renderer.fonts()),
                      out);
}

std::vector<fs::path> render_charts(const fs::path& run_dir, const fs::path& out_dir,
                                    const PlotOptions& options) {
  Renderer renderer(options.parameters);
  return write_charts(renderer, run_dir, out_dir, options);
}

void render_planners_png(const fs::path& run_dir, const fs::path& out, const PlotOptions& options) {
  const std::vector<RunRow> runs = read_runs(run_dir / "runs.csv");
  if (runs.empty()) throw InputError((run_dir / "runs.csv").string(), "", "no runs");
  Renderer renderer(options.parameters);
  renderer.render_png(planners_picture(renderer, runs, run_dir, options), out);
}

RunPlots render_run_plots(const fs::path& run_dir, const fs::path& out_dir,
                          const PlotOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RunPlots result;
  const RunFolder folder = RunFolder::open(run_dir, options.paths.scenes_dir);
  create_folder(out_dir);
  Renderer renderer(options.parameters);
  if (fs::exists(folder.table_csv())) {
    try {
      const auto charts = write_charts(renderer, run_dir, out_dir, options);
      result.written.insert(result.written.end(), charts.begin(), charts.end());
    } catch (const InputError& e) {
      result.skipped.push_back(std::string("charts: ") + e.what());
    }
  } else {
    result.skipped.push_back("charts: " + folder.table_csv().string() + " does not exist");
  }
  // Cells one by one, so that one unreadable scene or plan costs only its own pictures.
  std::vector<MontageCell> cells;
  for (const RunTask& task : folder.tasks()) {
    try {
      MontageCell cell = montage_cell(folder, task, options.planner);
      if (cell.plan) {
        const fs::path file = out_dir / ("plan-" + task.task + ".png");
        renderer.render_png(
            scene_picture(cell.scene, &*cell.plan, options.parameters, renderer.fonts()), file);
        result.written.push_back(file);
      }
      cells.push_back(std::move(cell));
    } catch (const InputError& e) {
      result.skipped.push_back(task.task + ": " + e.what());
    }
  }
  if (!cells.empty()) {
    const fs::path file = out_dir / "montage.png";
    renderer.render_png(montage_picture(cells, montage_title(run_dir, options.planner),
                                        options.parameters, renderer.fonts()),
                        file);
    result.written.push_back(file);
  }
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void render_log_png(const fs::path& search_dump, const fs::path& out,
                    const LogSelection& selection, const std::optional<Scene>& scene,
                    const PlotOptions& options) {
  const SearchDump dump = read_search_dump(search_dump);
  const SelectedLog selected = select_log(dump, selection, search_dump.string());
  Renderer renderer(options.parameters);
  renderer.render_png(log_picture(dump, selected, scene ? &*scene : nullptr, options.parameters,
                                  renderer.fonts()),
                      out);
}

void render_forest_png(const fs::path& search_dump, const fs::path& out, int search_index,
                       const PlotOptions& options) {
  const SearchDump dump = read_search_dump(search_dump);
  Renderer renderer(options.parameters);
  renderer.render_png(forest_picture(dump, search_index, options.parameters, renderer.fonts(),
                                     search_dump.string()),
                      out);
}

std::vector<fs::path> render_plan_animation(const Scene& scene, const Plan& plan,
                                            const fs::path& out_dir, int frames,
                                            const PlotOptions& options) {
  if (frames < 2) throw InputError("--frames", "", "needs at least 2 frames");
  create_folder(out_dir);
  Renderer renderer(options.parameters);
  std::vector<fs::path> written;
  for (int k = 0; k < frames; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", k);
    renderer.render_png(plan_frame_picture(scene, plan, static_cast<double>(k) / (frames - 1),
                                           options.parameters, renderer.fonts()),
                        out_dir / name);
    written.push_back(out_dir / name);
  }
  return written;
}

}  // namespace segman::plot
