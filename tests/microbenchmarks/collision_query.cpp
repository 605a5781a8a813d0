// Micro-benchmark of the collision world's hot queries (target: "the median cost of a single
// agent-position collision query on the Maze Hard scene; target <= 2 us").
//
//   build/bench_collision_query [repetitions=25] [scene=scenes/maze.json] [queries=100000]
//
// (run from the project root, or pass the scene path).
// `queries` agent positions are drawn uniformly in the arena (fixed seed), free and colliding
// alike. Each repetition times one pass over all of them; the figure is the median over the
// repetitions of (pass time / queries), so the timer's own cost is spread over 1e5 queries.
// Printed per query kind: median, min and max of those per-query costs, and the hit rate.
#include "world/scene_check.hpp"
#include "world/world.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

using namespace segman;

namespace {

struct Figure {
  double median_ns = 0.0;
  double min_ns = 0.0;
  double max_ns = 0.0;
  double hit_rate = 0.0;
};

/// Times `query(position) -> count` over all positions, `repetitions` times.
template <class Query>
Figure measure(const std::vector<Vec2>& positions, int repetitions, Query&& query) {
  std::vector<double> per_query_ns;
  long hits = 0;
  for (int r = 0; r < repetitions; ++r) {
    hits = 0;
    const auto start = std::chrono::steady_clock::now();
    for (const Vec2& p : positions) hits += query(p);
    const auto stop = std::chrono::steady_clock::now();
    per_query_ns.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / positions.size());
  }
  std::sort(per_query_ns.begin(), per_query_ns.end());
  return Figure{per_query_ns[per_query_ns.size() / 2], per_query_ns.front(), per_query_ns.back(),
                static_cast<double>(hits) / positions.size()};
}

void print(const char* name, const Figure& f, const char* hit_label) {
  std::printf("%-44s median %7.1f ns/query  (min %7.1f, max %7.1f; %s %.3f)\n", name, f.median_ns, f.min_ns,
              f.max_ns, hit_label, f.hit_rate);
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 25;
  const std::string file = argc > 2 ? argv[2] : std::string("scenes/maze.json");
  const int count = argc > 3 ? std::max(1, std::atoi(argv[3])) : 100000;

  const Scene scene = load_task_scene(file);
  const World world(scene);
  const double radius = scene.agent.radius;
  std::mt19937_64 rng(20250);
  std::uniform_real_distribution<double> x(scene.arena_min.x(), scene.arena_max.x());
  std::uniform_real_distribution<double> y(scene.arena_min.y(), scene.arena_max.y());
  std::vector<Vec2> positions(count);
  for (Vec2& p : positions) p = Vec2(x(rng), y(rng));

  std::printf("scene %s (%zu walls, %zu bodies), agent radius %.2f m, %d positions x %d repetitions\n",
              scene.task.c_str(), scene.walls.size(), scene.bodies.size(), radius, count, repetitions);

  print("disc_collides (agent)", measure(positions, repetitions, [&](const Vec2& p) {
          return static_cast<long>(world.disc_collides(p, radius));
        }), "colliding");

  std::vector<Proximity> found;
  for (double margin : {0.0, 0.1}) {
    const std::string name = "disc_proximities (agent, margin " + std::to_string(margin).substr(0, 3) + " m)";
    print(name.c_str(), measure(positions, repetitions, [&](const Vec2& p) {
            found.clear();
            world.disc_proximities(p, radius, 0, margin, found);
            return static_cast<long>(found.size());
          }), "shapes/query");
  }

  if (scene.goal_object_index() >= 0) {
    const int obj = scene.goal_object_index();
    print("body_collides (goal object)", measure(positions, repetitions, [&](const Vec2& p) {
            return static_cast<long>(world.body_collides(obj, p));
          }), "colliding");
    print("body_proximities (goal object, margin 0.1 m)", measure(positions, repetitions, [&](const Vec2& p) {
            found.clear();
            world.body_proximities(obj, p, 0, 0.1, found);
            return static_cast<long>(found.size());
          }), "shapes/query");
  }
  return 0;
}
