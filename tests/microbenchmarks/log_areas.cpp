// Micro-benchmark of the local occupancy grid (paper IV-B.3) on the Four Blocks scene: how long
// one LOG takes, since the forward search builds one per object of o_set for every node.
//
//   build/bench_log_areas [repetitions=200]
//
// Scene: scenes/four-blocks.json (the agent at (-1.3, -1.3) is boxed in by obj1..obj4). Tree:
// o_set = {obj1, obj4}, type 0; the removal path is a polyline from the agent up past both
// obstacles to the goal object, one point every 3 cm (the reference RRT step), 96 points.
// Reported: medians over the repetitions of the thread's CPU time, in milliseconds:
//   blue   : building the tree's blue region (once per tree);
//   score  : one scoring LOG around an object's initial position, blue clipped once (per node
//            and object of o_set);
//   window : one LOG around an object's current position with the unclipped blue region (per
//            relocated object, for candidates);
//   sample : drawing the reference number of candidates from that LOG.
// for the defaults (32-gon discs, rectangles for rounded boxes) and two variations.
#include "planner/phase2/local_occupancy_grid.hpp"
#include "scene/scene_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace segman;

namespace {

/// The committed Four Blocks scene (scenes/four-blocks.json, next to this source tree).
Scene four_blocks() {
  return load_scene(std::filesystem::path(__FILE__).parent_path() / "../../scenes/four-blocks.json");
}

std::vector<Vec2> polyline(const std::vector<Vec2>& corners, double step) {
  std::vector<Vec2> points{corners.front()};
  for (std::size_t i = 1; i < corners.size(); ++i) {
    const Vec2 d = corners[i] - corners[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step)));
    for (int k = 1; k <= n; ++k) points.push_back(corners[i - 1] + d * (static_cast<double>(k) / n));
  }
  return points;
}

/// CPU time of this thread in milliseconds: on a shared machine, wall time mostly measures the
/// other processes.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double median_ms(int repetitions, const std::function<void(int)>& run) {
  std::vector<double> ms;
  ms.reserve(repetitions);
  for (int i = 0; i < repetitions; ++i) {
    const double start = thread_cpu_ms();
    run(i);
    ms.push_back(thread_cpu_ms() - start);
  }
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  return ms[ms.size() / 2];
}

void run(const char* label, const Phase2Parameters& params, int repetitions) {
  const Scene scene = four_blocks();
  const int obj1 = scene.body_index("obj1"), obj4 = scene.body_index("obj4");
  const Configuration start = scene.initial_configuration();
  LogBlueSources sources;
  for (int o : {obj1, obj4}) sources.initial_footprints.push_back(part_at(scene.bodies[o].parts[0], start.bodies[o]));
  sources.agent_start = scene.agent.position;
  sources.removal_path = polyline({{-1.3, -1.3}, {-1.3, 1.1}, {-1.5, 1.5}}, 0.03);
  sources.path_disc_radius = scene.agent.radius;

  const double blue_ms =
      median_ms(repetitions, [&](int) { LogBlueRegion blue(sources, params); (void)blue.area(); });
  const LogBlueRegion blue(sources, params);
  const Vec2 initial = start.bodies[obj1];
  const LogWindow scoring_window =
      LogWindow::around(initial, params.log_window_side(), scene.arena_min, scene.arena_max);
  const LogBlueRegion scoring_blue = blue.clipped_to(scoring_window);

  // Nodes: obj1 relocated to points on a ring around its start (different red sets each time).
  auto node = [&](int i) {
    Configuration x = start;
    const double a = 0.7 * i;
    x.bodies[obj1] = initial + Vec2(0.3 + 0.6 * std::cos(a), 0.8 * std::sin(a));
    return x;
  };
  double checksum = 0.0;
  const double score_ms = median_ms(repetitions, [&](int i) {
    checksum += LocalOccupancyGrid(scoring_window, occupied_footprints(scene, node(i)), scoring_blue,
                                   params)
                    .configuration_score();
  });
  const double window_ms = median_ms(repetitions, [&](int i) {
    const Configuration x = node(i);
    checksum += make_local_occupancy_grid(scene, x, x.bodies[obj1], blue, params).area(LogColour::Green);
  });
  const Configuration x = node(0);
  const LocalOccupancyGrid log = make_local_occupancy_grid(scene, x, x.bodies[obj1], blue, params);
  const int count = reference_candidate_count(log.area(LogColour::Green), params);
  std::mt19937_64 rng(1);
  const double sample_ms =
      median_ms(repetitions, [&](int) { checksum += log.sample_green(count, rng).size(); });

  std::printf("%-34s blue %7.3f  score %7.3f  window %7.3f  sample(%d) %7.3f   [%.3g]\n", label,
              blue_ms, score_ms, window_ms, count, sample_ms, checksum);
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  std::printf("Four Blocks, o_set = {obj1, obj4}, 96-point removal path; median ms over %d\n",
              repetitions);
  Phase2Parameters defaults;
  run("defaults (32-gon, rectangles)", defaults, repetitions);
  Phase2Parameters coarse = defaults;
  coarse.disc_segments = 16;
  run("16-gon discs", coarse, repetitions);
  Phase2Parameters rounded = defaults;
  rounded.corner_segments_per_quarter = 4;
  run("rounded corners, 4 per quarter", rounded, repetitions);
  return 0;
}
