// Micro-benchmark of the Bi-RRT primitive: wall time of one query over many seeds in
// Maze Hard, and the peak memory of the process running it.
//
//   build/bench_rrt_paths [runs=25] [scene=scenes/maze.json]
//
// Queries (reference parameters, RrtParameters::pick_path() / object_path(0), seeds 1..runs):
//   agent-across-maze : agent disc from its start (0, 0) to the goal centre (-1.5, 1.5) in the
//                       maze room: the longest agent query of the task (through the 0.45 m gap).
//   agent-to-object   : agent from (0, 0) to beside the goal object (its top face + radius),
//                       the connection a pick plan makes.
//   object-to-goal    : object-as-agent path of the goal object from (1.5, -0.5) to the goal.
// Each query runs in a forked child so that its peak RSS (getrusage ru_maxrss) is its own.
// Targets: median <= 10 ms for agent-across-maze and object-to-goal.
#include "motion/bi_rrt.hpp"
#include "manipulation_plan/polyline.hpp"
#include "scene/scene_json.hpp"
#include "world/world.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

using namespace segman;

namespace {

struct Query {
  std::string name;
  std::function<PathResult(const World&, const RrtParameters&)> plan;
  RrtParameters parameters;
};

/// CPU time of this thread, seconds: unlike the wall time it does not count the time the shared
/// machine gives to other processes.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double index = q * (values.size() - 1);
  const auto low = static_cast<std::size_t>(index);
  const std::size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (index - low) * (values[high] - values[low]);
}

void run(const Query& query, const World& world, int runs) {
  std::vector<double> ms, cpu_ms, samples, waypoints, lengths;
  int found = 0;
  for (int seed = 1; seed <= runs; ++seed) {
    RrtParameters parameters = query.parameters;
    parameters.seed = static_cast<std::uint64_t>(seed);
    const double cpu_begin = thread_cpu_seconds();
    const PathResult result = query.plan(world, parameters);
    cpu_ms.push_back((thread_cpu_seconds() - cpu_begin) * 1e3);
    ms.push_back(result.seconds * 1e3);
    samples.push_back(static_cast<double>(result.samples));
    if (!result.found) continue;
    ++found;
    waypoints.push_back(static_cast<double>(result.waypoints.size()));
    lengths.push_back(path_length(result.waypoints));
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("%-17s found %3d/%d | wall ms median %6.3f min %6.3f p90 %6.3f max %7.3f"
              " | cpu ms median %6.3f max %7.3f | samples median %5.0f max %6.0f"
              " | waypoints median %4.0f, length median %4.2f m | peak RSS %ld kB\n",
              query.name.c_str(), found, runs, percentile(ms, 0.5), percentile(ms, 0.0),
              percentile(ms, 0.9), percentile(ms, 1.0), percentile(cpu_ms, 0.5),
              percentile(cpu_ms, 1.0), percentile(samples, 0.5), percentile(samples, 1.0),
              waypoints.empty() ? 0.0 : percentile(waypoints, 0.5),
              lengths.empty() ? 0.0 : percentile(lengths, 0.5), usage.ru_maxrss);
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 25;
  const std::filesystem::path scene_path =
      argc > 2 ? std::filesystem::path(argv[2])
               : std::filesystem::path(__FILE__).parent_path() / "../../scenes/maze.json";
  if (runs < 1) {
    std::fprintf(stderr, "usage: %s [runs >= 1] [scene.json]\n", argv[0]);
    return 2;
  }
  const Scene scene = load_scene(scene_path);
  const World world(scene);
  const int obj = scene.goal_object_index();
  const Vec2 agent_start = scene.agent.position;
  const RoundedBox& object_part = scene.bodies[obj].parts.front().box;
  const Vec2 beside_object =
      scene.bodies[obj].position + object_part.center +
      Vec2(0.0, object_part.size.y() / 2 + scene.agent.radius);

  const std::vector<Query> queries{
      {"agent-across-maze",
       [&](const World& w, const RrtParameters& p) {
         return plan_agent_path(w, agent_start, scene.goal.center, 0, p);
       },
       RrtParameters::pick_path()},
      {"agent-to-object",
       [&](const World& w, const RrtParameters& p) {
         return plan_agent_path(w, agent_start, beside_object, 0, p);
       },
       RrtParameters::pick_path()},
      {"object-to-goal",
       [&](const World& w, const RrtParameters& p) {
         return plan_object_path(w, obj, scene.goal.center, {}, p);
       },
       RrtParameters::object_path(0)},
  };
  std::printf("%s: %d runs per query (seeds 1..%d), range %.3f / %.3f m, resolution %.4f m\n",
              scene.task.c_str(), runs, runs, queries[0].parameters.range,
              queries[2].parameters.range, queries[0].parameters.motion_resolution);
  for (const Query& query : queries) {
    std::fflush(stdout);
    const pid_t child = fork();
    if (child == 0) {
      run(query, world, runs);
      std::fflush(stdout);
      _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::fprintf(stderr, "%s: child failed\n", query.name.c_str());
      return 1;
    }
  }
  return 0;
}
