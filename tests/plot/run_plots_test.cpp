// A run folder's pictures: which plan each task shows, the montage's layout, and everything
// render_run_plots writes, on a hand-made folder with Corner solved and Two Blocks not.
#include "manipulation_plan/corner_plans.hpp"
#include "manipulation_plan/plan_json.hpp"
#include "plot/montage.hpp"
#include "plot/plot.hpp"
#include "plot/run_folder.hpp"
#include "plot_test_support.hpp"
#include "scene/input_error.hpp"

#include <catch2/catch.hpp>

using namespace segman;
using namespace segman::plot;
namespace fs = std::filesystem;

namespace {

constexpr const char* kRuns =
    "task,paper_name,category,planner,repeat,seed,status,time_s,wall_s,pnp,peak_rss_mib,"
    "plan_file,reason\n"
    "corner,Corner,no-obstacle,segman,0,1,failed,0.9,1.0,,20,,no grasp\n"
    "corner,Corner,no-obstacle,segman,1,2,solved,0.53,0.7,2,20,plans/corner-r1.json,\n"
    "two-blocks,Two Blocks,with-obstacle,segman,0,1,timeout,1000,1002,,20,,timeout\n";

constexpr const char* kTable =
    "task,paper_name,category,planner,mean_s,std_s,solved_pct,pnp_count\n"
    "corner,Corner,no-obstacle,segman,0.53,0,50,2\n"
    "two-blocks,Two Blocks,with-obstacle,segman,,,0,\n";

/// A run folder: manifest naming Corner and Two Blocks, runs.csv, table.csv, Corner's plan.
void write_run(const segman::plot_test::ScratchDir& dir) {
  dir.write("manifest.json", std::string(R"({"tasks": [)") + R"({"task": "corner", "scene_file": ")" +
                                 SEGMAN_SCENES_DIR + R"(/corner.json"},)" +
                                 R"({"task": "two-blocks", "scene_file": "/moved/away.json"}]})");
  dir.write("runs.csv", kRuns);
  dir.write("table.csv", kTable);
  fs::create_directories(dir.path / "plans");
  save_plan(segman::test::valid_corner_plan(), dir.path / "plans" / "corner-r1.json");
}

PlotOptions test_options() {
  PlotOptions options;
  options.paths.scenes_dir = SEGMAN_SCENES_DIR;
  options.paths.paper_table.clear();
  return options;
}

}  // namespace

TEST_CASE("run folder: tasks from the manifest, a missing scene file found in the scenes "
          "folder, the first solved run's plan") {
  segman::plot_test::ScratchDir dir("run_folder");
  write_run(dir);
  const RunFolder folder = RunFolder::open(dir.path, SEGMAN_SCENES_DIR);
  REQUIRE(folder.tasks().size() == 2);
  CHECK(folder.tasks()[1].scene_file == fs::path(SEGMAN_SCENES_DIR) / "two-blocks.json");
  const RunRow* run = folder.first_solved("corner");
  REQUIRE(run != nullptr);
  CHECK(run->seed == 2);
  CHECK(folder.first_solved("two-blocks") == nullptr);
  CHECK(folder.first_solved("corner", "other-planner") == nullptr);
  CHECK(folder.solved_count("corner") == std::pair{2, 1});

  const auto cells = montage_cells(folder);
  REQUIRE(cells.size() == 2);
  REQUIRE(cells[0].plan.has_value());
  CHECK(cells[0].plan->pnp_count() == 2);
  CHECK(cells[0].caption == "2 PnP \u00B7 0.53 s \u00B7 seed 2\nsegman \u00B7 1/2 solved");
  CHECK_FALSE(cells[1].plan.has_value());
  CHECK(cells[1].caption == "no solved run (0/1)");

  CHECK_THROWS_AS(RunFolder::open(dir.path / "plans", SEGMAN_SCENES_DIR), InputError);
}

TEST_CASE("montage: initial panel above the plan panel, at the montage's scale") {
  segman::plot_test::ScratchDir dir("montage");
  write_run(dir);
  Renderer& renderer = segman::plot_test::shared_renderer();
  PlotParameters p = renderer.parameters();
  p.montage.pixels_per_metre = 50.0;  // 4.1 m -> 205 px panels
  const auto cells = montage_cells(RunFolder::open(dir.path, SEGMAN_SCENES_DIR));
  const Drawing d = montage_picture(cells, "test", p, renderer.fonts());
  const MontageStyle& m = p.montage;
  // Two columns: margin + row labels + 2 panels + 1 gap + margin.
  CHECK(d.width() == m.margin_px + m.row_label_px + 2 * 205 + m.gap_px + m.margin_px);
  CHECK(d.height() == m.margin_px + m.title_band_px + m.label_band_px + 205 + m.gap_px / 2 + 205 +
                          m.caption_band_px + m.margin_px);
  const Image image = renderer.render(d);
  const double x0 = m.margin_px + m.row_label_px;
  const double initial_y = m.margin_px + m.title_band_px + m.label_band_px;
  const double plan_y = initial_y + 205 + m.gap_px / 2;
  const auto at = [&](double top, double x, double y) {  // Corner's world point in a panel
    return image.pixel(static_cast<int>(x0 + 50.0 * (x + 2.05)),
                       static_cast<int>(top + 50.0 * (2.05 - y)));
  };
  CHECK(segman::plot_test::near_colour(at(initial_y, 0.0, 0.0), p.scene.agent));
  CHECK(segman::plot_test::near_colour(at(initial_y, 1.6, -1.6), p.scene.goal_object));
  CHECK(segman::plot_test::near_colour(at(plan_y, -1.5, 1.7), p.scene.goal_object));
  CHECK(segman::plot_test::near_colour(at(plan_y, -1.25, 1.6), p.scene.agent));
}

TEST_CASE("run plots: charts, montage and one plan picture per solved task, and an unreadable plan "
          "is skipped with a note") {
  segman::plot_test::ScratchDir dir("run_plots");
  write_run(dir);
  const RunPlots plots = render_run_plots(dir.path, dir.path / "plots", test_options());
  std::vector<std::string> names;
  for (const auto& f : plots.written) {
    CHECK(fs::file_size(f) > 1000);
    names.push_back(f.filename().string());
  }
  CHECK(names == std::vector<std::string>{"time.png", "solved.png", "pnp.png", "plan-corner.png",
                                          "montage.png"});
  CHECK(plots.skipped.empty());
  const Image plan = read_png(dir.path / "plots" / "plan-corner.png");
  CHECK(plan.width() == 410);

  fs::remove(dir.path / "plans" / "corner-r1.json");
  const RunPlots without_plan = render_run_plots(dir.path, dir.path / "plots2", test_options());
  REQUIRE(without_plan.skipped.size() == 1);
  CHECK_THAT(without_plan.skipped[0], Catch::StartsWith("corner: "));
  // The montage still shows the other task.
  CHECK(fs::exists(dir.path / "plots2" / "montage.png"));
}

TEST_CASE("run plots: a generated suite's summary adds the scaling charts of its numeric groupings") {
  segman::plot_test::ScratchDir dir("run_plots_suite");
  write_run(dir);
  dir.write("suite.csv",
            "grouping,group,planner,tasks,runs,solved,solved_pct,median_s,p90_s,median_solved_s,"
            "mean_pnp\n"
            "movables,0,segman,1,1,1,100.0,0.100,0.100,0.100,1.00\n"
            "movables,4,segman,1,1,1,100.0,2.000,5.000,2.000,6.00\n");
  const auto written = render_charts(dir.path, dir.path / "plots", test_options());
  std::vector<std::string> names;
  for (const auto& f : written) names.push_back(f.filename().string());
  CHECK(names == std::vector<std::string>{"time.png", "solved.png", "pnp.png",
                                          "scaling-movables.png", "scaling-movables-solved.png"});
  CHECK(fs::file_size(dir.path / "plots" / "scaling-movables.png") > 1000);
}

TEST_CASE("run plots: two planners or more add the planners' chart") {
  segman::plot_test::ScratchDir dir("run_plots_planners");
  write_run(dir);
  std::string runs = kRuns;
  runs += "corner,Corner,no-obstacle,segman-slsqp,0,1,solved,0.8,1.0,3,20,,\n";
  dir.write("runs.csv", runs);
  const auto written = render_charts(dir.path, dir.path / "plots", test_options());
  REQUIRE_FALSE(written.empty());
  CHECK(written.back().filename() == "planners.png");
  const ChartStyle style;
  const Image chart = read_png(dir.path / "plots" / "planners.png");
  CHECK(chart.width() == 2 * style.min_width_px);  // two planners: panels of the minimum width
  CHECK(chart.height() == style.grid_title_band_px + 2 * style.height_px);

  // The same picture on its own; a folder without runs.csv is an input error naming it.
  render_planners_png(dir.path, dir.path / "alone.png", test_options());
  CHECK(read_png(dir.path / "alone.png").width() == chart.width());
  CHECK_THROWS_WITH(render_planners_png(dir.path / "plots", dir.path / "x.png", test_options()),
                    Catch::Contains("runs.csv"));
}
