// bench_plot: how long the pictures take (target: "rendering a picture costs well under a
// second"). For each kind of picture: the median and the worst of `repeats` renders, each from
// data to PNG file (layout, OSMesa rasterisation with supersampling, text, PNG encoding), with
// one Renderer reused as segman_bench's plots/ does; plus the cost of creating the Renderer.
//
//   build/bench_plot [repeats=7]
//
// The pictures: Corner's initial scene and a plan on it at 100 px/m, the 15-task montage, the
// three result charts of the paper's Table I, and a LOG and a forest from a synthetic dump.
#include "manipulation_plan/plan.hpp"
#include "plot/bar_chart.hpp"
#include "plot/montage.hpp"
#include "plot/plot.hpp"
#include "plot/renderer.hpp"
#include "plot/result_charts.hpp"
#include "plot/scene_picture.hpp"
#include "plot/search_pictures.hpp"
#include "scene/scene_json.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace segman;
using namespace segman::plot;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void report(const char* name, int repeats, const std::function<void()>& once) {
  std::vector<double> times;
  for (int i = 0; i < repeats; ++i) {
    const auto start = Clock::now();
    once();
    times.push_back(milliseconds_since(start));
  }
  std::sort(times.begin(), times.end());
  std::printf("%-28s median %7.1f ms   max %7.1f ms\n", name, times[times.size() / 2],
              times.back());
}

/// Corner's two-transfer plan (tests/plan/corner_plans.hpp).
Plan corner_plan() {
  Plan plan;
  plan.task = "corner";
  plan.planner = "segman";
  plan.seed = 1;
  plan.planning_time_s = 0.53;
  using K = Segment::Kind;
  plan.segments = {
      {K::Transit, "", Vec2::Zero(), {{0.0, 0.0}, {1.6, -1.0}, {1.6, -1.25}}},
      {K::Transfer, "obj", {0.0, -0.35}, {{1.6, -1.25}, {0.0, 0.35}}},
      {K::Transit, "", Vec2::Zero(), {{0.0, 0.35}, {0.0, 0.45}, {0.45, 0.45}, {0.45, 0.0}, {0.35, 0.0}}},
      {K::Transfer, "obj", {-0.35, 0.0}, {{0.35, 0.0}, {-1.25, 1.6}}},
  };
  return plan;
}

/// A trace in segman_bench's layout (search_dump.hpp) with one LOG of 60 path discs and 40
/// candidates, and a forest of 3 trees x 40 nodes.
fs::path write_dump(const fs::path& dir) {
  using nlohmann::json;
  json blue = json::array();
  for (int k = 0; k < 60; ++k) {
    json ring = json::array();
    for (int i = 0; i < 24; ++i) {
      const double a = 2.0 * std::numbers::pi * i / 24;
      ring.push_back({-1.3 + 0.2 * std::cos(a), -1.3 + 0.04 * k + 0.2 * std::sin(a)});
    }
    blue.push_back({{"outer", ring}, {"holes", json::array()}});
  }
  json candidates = json::array();
  for (int k = 0; k < 40; ++k)
    candidates.push_back({{"subgoal", {-1.9 + 0.05 * k, 0.5}}, {"feasible", k % 3 != 0},
                          {"child", -1}});
  const json window = {{"min", {-2.05, -2.05}}, {"max", {0.15, 0.8}}};
  const json red = json::array(
      {{{"outer", {{-2.05, -2.05}, {0.15, -2.05}, {0.15, -1.95}, {-2.05, -1.95}}},
        {"holes", json::array()}}});
  const json relocation = {{"expansion", 0}, {"object", "obj4"}, {"reachable", true},
                           {"window", window}, {"red", 0.22}, {"green", 4.0}, {"blue", 2.0},
                           {"score", 1.0},
                           {"polygons", {{"red", red}, {"green", json::array()}, {"blue", blue}}},
                           {"candidates", candidates}};
  json trees = json::array(), nodes = json::array();
  for (int t = 0; t < 3; ++t) {
    trees.push_back({{"id", t}, {"subset", {"obj4"}}, {"initial_positions", {{-1.3, -1.3}}}});
    for (int k = 0; k < 40; ++k) {
      const int id = t * 40 + k;
      json node = {{"id", id},
                   {"tree", t},
                   {"parent", k == 0 ? -1 : t * 40 + (k - 1) / 3},
                   {"score", 0.01 * (id % 97)},
                   {"status", "open"},
                   {"agent", {0.0, 0.0}},
                   {"positions", {{-1.3 + 0.01 * k, -1.3}}},
                   {"moved_object", k == 0 ? "" : "obj4"},
                   {"logs", json::array()},
                   {"relocations", json::array()}};
      if (id == 5) node["relocations"] = {relocation};
      nodes.push_back(node);
    }
  }
  const json round = {{"round", 0}, {"solution_node", -1}, {"trees", trees}, {"nodes", nodes}};
  const fs::path file = dir / "dump.json";
  std::ofstream(file) << json{{"format", "segman-search-trace"},
                              {"format_version", 1},
                              {"task", "four-blocks"},
                              {"rounds", {round}}}
                             .dump();
  return file;
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  const fs::path scenes = SEGMAN_BENCH_SCENES_DIR;
  const fs::path dir = fs::temp_directory_path() / "segman_bench_plot";
  fs::create_directories(dir);

  const auto start = Clock::now();
  Renderer renderer;
  std::printf("%-28s %7.1f ms\n", "Renderer (context, fonts)", milliseconds_since(start));
  const PlotParameters& p = renderer.parameters();

  const Scene corner = load_scene(scenes / "corner.json");
  const Plan plan = corner_plan();
  report("scene (Corner, 100 px/m)", repeats, [&] {
    renderer.render_png(scene_picture(corner, nullptr, p, renderer.fonts()), dir / "scene.png");
  });
  report("plan (Corner, 100 px/m)", repeats, [&] {
    renderer.render_png(scene_picture(corner, &plan, p, renderer.fonts()), dir / "plan.png");
  });

  std::vector<MontageCell> cells;
  for (const char* task : {"maze-easy", "maze", "wall-easy", "wall", "o-room", "corner", "pcg-1",
                           "pcg-2", "two-blocks", "four-blocks", "wall-hard", "slot",
                           "multi-block", "pcg-1-hard", "lock"}) {
    MontageCell cell{load_scene(scenes / (std::string(task) + ".json")), std::nullopt, "caption"};
    if (cell.scene.task == "corner") cell.plan = plan;
    cells.push_back(std::move(cell));
  }
  report("montage (15 tasks)", repeats, [&] {
    renderer.render_png(montage_picture(cells, "bench", p, renderer.fonts()), dir / "montage.png");
  });

  ResultData data;
  data.paper = read_result_table(PlotPaths::defaults().paper_table);
  for (const ResultRow& row : data.paper)
    if (row.planner == "SeGMan") data.ours.push_back(row);
  report("time chart (15 tasks)", repeats, [&] {
    renderer.render_png(bar_chart_picture(time_chart(data, p.chart), p.chart, p.text,
                                          renderer.fonts()),
                        dir / "time.png");
  });

  const fs::path dump_file = write_dump(dir);
  const SearchDump dump = read_search_dump(dump_file);
  const Scene four_blocks = load_scene(scenes / "four-blocks.json");
  report("LOG (60 discs, scene panel)", repeats, [&] {
    renderer.render_png(log_picture(dump, select_log(dump, {}, "dump"), &four_blocks, p,
                                    renderer.fonts()),
                        dir / "log.png");
  });
  report("forest (120 nodes)", repeats, [&] {
    renderer.render_png(forest_picture(dump, 0, p, renderer.fonts(), "dump"), dir / "forest.png");
  });
  fs::remove_all(dir);
  return 0;
}
