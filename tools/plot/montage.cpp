#include "plot/montage.hpp"

#include "plot/scene_picture.hpp"
#include "plot/text_format.hpp"

#include <algorithm>

namespace segman::plot {

namespace {

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines(1);
  for (char c : text) {
    if (c == '\n')
      lines.emplace_back();
    else
      lines.back().push_back(c);
  }
  return lines;
}

}  // namespace

MontageCell montage_cell(const RunFolder& folder, const RunTask& task, const std::string& planner) {
  MontageCell cell{folder.load_scene(task), std::nullopt, ""};
  const auto [runs, solved] = folder.solved_count(task.task, planner);
  if (const RunRow* run = folder.first_solved(task.task, planner)) {
    cell.plan = folder.load_plan(*run);
    cell.caption = std::to_string(cell.plan->pnp_count()) + " PnP \u00B7 " +
                   format_seconds(run->time_s.value_or(cell.plan->planning_time_s)) +
                   " \u00B7 seed " + std::to_string(run->seed) + "\n" + run->planner +
                   " \u00B7 " + std::to_string(solved) + "/" + std::to_string(runs) + " solved";
  } else {
    cell.caption = solved > 0 ? "no plan file (" + std::to_string(solved) + "/" +
                                    std::to_string(runs) + " solved)"
                              : "no solved run (0/" + std::to_string(runs) + ")";
  }
  return cell;
}

std::vector<MontageCell> montage_cells(const RunFolder& folder, const std::string& planner) {
  std::vector<MontageCell> cells;
  for (const RunTask& task : folder.tasks()) cells.push_back(montage_cell(folder, task, planner));
  return cells;
}

Drawing montage_picture(const std::vector<MontageCell>& cells, const std::string& title,
                        const PlotParameters& parameters, const Fonts& fonts) {
  const MontageStyle& style = parameters.montage;
  PlotParameters panel_parameters = parameters;
  panel_parameters.scene.pixels_per_metre = style.pixels_per_metre;
  ScenePictureOptions untitled;
  untitled.title = false;

  // Every panel gets the size of the largest arena (all 15 tasks share 4.1 m x 4.1 m).
  int panel_w = 1, panel_h = 1;
  for (const MontageCell& cell : cells) {
    const SceneFrame frame = scene_picture_frame(cell.scene, panel_parameters.scene, untitled);
    panel_w = std::max(panel_w, frame.width());
    panel_h = std::max(panel_h, frame.height());
  }
  const int columns = std::max(1, std::min<int>(style.columns, std::max<int>(1, cells.size())));
  const int bands = (static_cast<int>(cells.size()) + columns - 1) / columns;
  const int pair_gap = style.gap_px / 2;  // between a task's initial and plan panels
  const int band_h = style.label_band_px + panel_h + pair_gap + panel_h + style.caption_band_px;
  const int left = style.margin_px + style.row_label_px;
  const int width = left + columns * panel_w + (columns - 1) * style.gap_px + style.margin_px;
  const int height = style.margin_px + style.title_band_px + bands * band_h +
                     (bands - 1) * style.gap_px + style.margin_px;
  Drawing d(width, height, style.background);
  const Rgba ink = parameters.text.colour;
  d.text(title, Vec2(0.5 * width, style.margin_px + 0.5 * style.title_band_px),
         style.title_font_px, ink, HAlign::Centre, VAlign::Middle, true);

  for (int band = 0; band < bands; ++band) {
    const double top = style.margin_px + style.title_band_px + band * (band_h + style.gap_px);
    const double initial_y = top + style.label_band_px;
    const double plan_y = initial_y + panel_h + pair_gap;
    const double label_x = style.margin_px + 0.5 * style.row_label_px;
    for (const auto& [text, y] : {std::pair<const char*, double>{"initial", initial_y},
                                  std::pair<const char*, double>{"plan", plan_y}})
      d.add(Label{text, Vec2(label_x, y + 0.5 * panel_h), style.task_font_px, ink,
                  HAlign::Centre, VAlign::Middle, true, /*vertical=*/true});
    for (int column = 0; column < columns; ++column) {
      const std::size_t index = static_cast<std::size_t>(band * columns + column);
      if (index >= cells.size()) break;
      const MontageCell& cell = cells[index];
      const double x = left + column * (panel_w + style.gap_px);
      const std::string name = cell.scene.paper_name.empty() ? cell.scene.task
                                                             : cell.scene.paper_name;
      d.text(name, Vec2(x + 0.5 * panel_w, top + 0.5 * style.label_band_px), style.task_font_px,
             ink, HAlign::Centre, VAlign::Middle, true);
      d.append(scene_picture(cell.scene, nullptr, panel_parameters, fonts, untitled),
               Vec2(x, initial_y));
      const Plan* plan = cell.plan ? &*cell.plan : nullptr;
      d.append(scene_picture(cell.scene, plan, panel_parameters, fonts, untitled),
               Vec2(x, plan_y));
      if (!plan) {
        d.fill_convex(rectangle(Vec2(x, plan_y), Vec2(x + panel_w, plan_y + panel_h)),
                      style.unsolved_veil);
        d.text("not solved", Vec2(x + 0.5 * panel_w, plan_y + 0.5 * panel_h), style.task_font_px,
               ink, HAlign::Centre, VAlign::Middle, true);
      }
      // Each caption line shrinks to the panel's width rather than overlap its neighbour.
      const std::vector<std::string> lines = split_lines(cell.caption);
      const double line_h = static_cast<double>(style.caption_band_px) / lines.size();
      for (std::size_t i = 0; i < lines.size(); ++i) {
        double size = style.caption_font_px;
        while (size > 7.0 && fonts.width(lines[i], size) > panel_w + 0.5 * style.gap_px)
          size -= 0.5;
        d.text(lines[i], Vec2(x + 0.5 * panel_w, plan_y + panel_h + (i + 0.5) * line_h), size,
               ink, HAlign::Centre, VAlign::Middle);
      }
    }
  }
  return d;
}

}  // namespace segman::plot
