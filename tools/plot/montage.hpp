// All tasks of a run in one picture, like the paper's Fig. 6 ("The upper rows show the initial
// configuration of the scene, while the lower rows show the final motion plan trajectories"):
// tasks in bands of MontageStyle::columns; per band the task names, a row of initial
// configurations, a row of plans (the first solved plan of each task) and under each plan a
// caption (planner, seed, time, PnP). A task without a solved plan shows its initial
// configuration veiled, captioned "no solved run".
#pragma once

#include "manipulation_plan/plan.hpp"
#include "plot/drawing.hpp"
#include "plot/fonts.hpp"
#include "plot/plot_parameters.hpp"
#include "plot/run_folder.hpp"
#include "scene/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace segman::plot {

struct MontageCell {
  Scene scene;
  std::optional<Plan> plan;
  std::string caption;  ///< one or more lines, separated by '\n'
};

/// The cell of `task`: its scene, its first solved plan (of `planner`, "" for any) and a caption
/// (PnP, time, seed; planner, solved count).
MontageCell montage_cell(const RunFolder& folder, const RunTask& task, const std::string& planner);
/// One cell per task of the folder.
std::vector<MontageCell> montage_cells(const RunFolder& folder, const std::string& planner = "");

/// The montage of `cells` under `title`.
Drawing montage_picture(const std::vector<MontageCell>& cells, const std::string& title,
                        const PlotParameters& parameters, const Fonts& fonts);

}  // namespace segman::plot
