// The plotting API segman_bench and segman_plot call: every function renders off-screen (OSMesa,
// no display needed) and writes PNG files. Bad input (unreadable or malformed files, an unknown
// node) is an InputError; a failure of OSMesa or a missing font a std::runtime_error.
//
// Each call creates one Renderer (an OpenGL context and the fonts, ~20 ms) and reuses it for all
// the pictures it writes; render_run_plots() writes everything a run folder's plots/ holds.
#pragma once

#include "manipulation_plan/plan.hpp"
#include "plot/plot_parameters.hpp"
#include "plot/search_pictures.hpp"
#include "scene/scene.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace segman::plot {

/// Where the pictures find what a run folder does not hold itself.
struct PlotPaths {
  /// A task's scene file when the run's manifest does not name an existing one:
  /// scenes_dir/<task>.json.
  std::filesystem::path scenes_dir;
  /// The paper's Table I (scenes/paper/table1.csv); empty: charts without the paper's series.
  std::filesystem::path paper_table;
  /// scenes_dir: $SEGMAN_SCENES_DIR if set, else the source tree's scenes/; paper_table: the
  /// source tree's scenes/paper/table1.csv if it exists.
  static PlotPaths defaults();
};

struct PlotOptions {
  PlotParameters parameters;
  PlotPaths paths = PlotPaths::defaults();
  /// Montage and per-task plan pictures use the runs of this planner ("": the first solved run
  /// of any planner).
  std::string planner;
};

/// The scene's initial configuration, or `plan` drawn on it (paper Fig. 6), titled.
void render_scene_png(const Scene& scene, const std::optional<Plan>& plan,
                      const std::filesystem::path& out, const PlotOptions& options = {});

/// All tasks of a run folder, initial configurations above their first solved plans.
void render_montage(const std::filesystem::path& run_dir, const std::filesystem::path& out,
                    const PlotOptions& options = {});

/// time.png, solved.png, pnp.png and, when the table has path lengths, path.png from
/// run_dir/table.csv (+ runs.csv, + the paper's table) into out_dir (created if needed), and
/// planners.png (render_planners_png) when runs.csv holds two planners or more. Returns the
/// files written.
std::vector<std::filesystem::path> render_charts(const std::filesystem::path& run_dir,
                                                 const std::filesystem::path& out_dir,
                                                 const PlotOptions& options = {});

/// One bar per planner of run_dir/runs.csv (e.g. the variants of an ablation study) in four
/// panels: solved runs, median planning time, mean PnP, median agent path (planner_charts).
void render_planners_png(const std::filesystem::path& run_dir, const std::filesystem::path& out,
                         const PlotOptions& options = {});

struct RunPlots {
  std::vector<std::filesystem::path> written;
  std::vector<std::string> skipped;  ///< what could not be drawn, and why (one line each)
  double seconds = 0.0;              ///< wall time spent
};
/// Everything for a run folder's plots/: the charts (if table.csv exists), montage.png and
/// plan-<task>.png for every task with a solved run. A task whose scene or plan cannot be read
/// is skipped with a note instead of stopping the rest.
RunPlots render_run_plots(const std::filesystem::path& run_dir,
                          const std::filesystem::path& out_dir, const PlotOptions& options = {});

/// The LOG picture of a search dump (Fig. 5); `scene` adds the scene panel.
void render_log_png(const std::filesystem::path& search_dump, const std::filesystem::path& out,
                    const LogSelection& selection, const std::optional<Scene>& scene,
                    const PlotOptions& options = {});
/// The forest picture of a search dump (Fig. 2).
void render_forest_png(const std::filesystem::path& search_dump, const std::filesystem::path& out,
                       int search_index = 0, const PlotOptions& options = {});

/// `frames` (>= 2) pictures of the plan being executed, frame_0000.png ... into out_dir, equally
/// spaced along the agent's path (first: the start, last: the end). Returns the files written.
std::vector<std::filesystem::path> render_plan_animation(const Scene& scene, const Plan& plan,
                                                         const std::filesystem::path& out_dir,
                                                         int frames,
                                                         const PlotOptions& options = {});

}  // namespace segman::plot
