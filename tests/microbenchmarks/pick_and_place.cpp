// Micro-benchmark of the pick-and-place primitive: wall time of one k-order pick-and-place (the
// default solver, or SEGMAN_KOMO_SOLVER's) on Corner, the process's peak memory, and how reliably
// it follows Bi-RRT object paths subgoal by subgoal as Phase I (Algorithm 1) does.
//
//   build/bench_pick_and_place [runs=25] [scenes-dir=scenes] [slices=20] [path-seeds=2]
//   SEGMAN_KOMO_SOLVER=slsqp|al build/bench_pick_and_place ...   (the solver; see
//                                                             komo_solver_choice.hpp)
//
// 1. Timing on Corner (goal object `obj` 0.3 x 0.3 at (1.6, -1.6) in the arena's corner, agent
//    r = 0.2 at (0, 0)), hard placement, the deterministic solver, `runs` runs of each problem
//    (the same problem every run: the spread is the machine's noise):
//      from-start : the agent at its start (0, 0) reaches the object (~1.7 m) and carries it to
//                   the free subgoal (1.1, -1.6), 0.5 m along the bottom wall: the target case.
//      holding    : the agent already touches the object's left side (1.25, -1.6), as after a
//                   previous pick-and-place, and carries it 0.5 m diagonally to (1.25, -1.25).
//                   That grasp would pull (it leads the carry), so the attempt regrasps from
//                   the lower end of the same side, and the reach slides the grasp back.
//      pushing on : the object where from-start leaves it, (1.1, -1.6), the agent against its
//                   right side (1.45, -1.6) as that carry leaves it, pushed 0.5 m further along
//                   the wall to (0.6, -1.6): the next subgoal of a path followed (Algorithm 1),
//                   from the grasp the agent holds.
//    Target: median <= 20 ms for from-start.
// 2. Path following on Corner and Maze Hard: the object-as-agent Bi-RRT path of the goal object
//    to the goal (RrtParameters::object_path(0), seeds 1..path-seeds, waypoints ~3 cm apart) is
//    followed with subgoals `stride` waypoints apart (stride 3, 8 and the whole path), each
//    pick-and-place starting where the previous one left agent and object (hard placement, the
//    randomised retry of seed 0). After a failure the object is put on the subgoal and picked
//    again (pick problem), so every stride sees every part of the path. Reported: successes,
//    median and max wall time; every feasible result is also checked by validate_plan. Last,
//    the median and 90th percentile of all of section 2's pick-and-places together.
#include "microbenchmarks/komo_solver_choice.hpp"
#include "motion/bi_rrt.hpp"
#include "optimization/pick.hpp"
#include "optimization/pick_and_place.hpp"
#include "manipulation_plan/validator.hpp"
#include "scene/scene_json.hpp"
#include "world/world.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

using namespace segman;

namespace {

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double index = q * static_cast<double>(values.size() - 1);
  const auto low = static_cast<std::size_t>(index);
  const std::size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (index - static_cast<double>(low)) * (values[high] - values[low]);
}

long peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

double elapsed_ms(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

void time_problem(const char* name, const World& world, const PickAndPlaceProblem& problem,
                  int runs) {
  const KomoParameters params = bench::with_solver_from_environment({});
  std::vector<double> ms;
  PickAndPlaceResult result;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    result = solve_pick_and_place(world, problem, params);
    ms.push_back(elapsed_ms(start));
  }
  std::printf("%-11s %s  ms median %7.3f  min %7.3f  max %7.3f  | attempts %d  evaluations %d"
              "  placement error %.1e m  object moved %.3f m  | peak RSS %ld kB\n",
              name, result.feasible ? "feasible  " : "INFEASIBLE", percentile(ms, 0.5),
              percentile(ms, 0.0), percentile(ms, 1.0), result.attempts, result.evaluations,
              result.placement_error,
              (result.object_final - world.body_position(problem.body)).norm(), peak_rss_kb());
  if (!result.feasible) std::printf("            reason: %s\n", result.reason.c_str());
}

/// Section 2 for one scene, one RRT seed and one stride; every pick-and-place's wall time is
/// also appended to `all_ms`.
void follow_path(const Scene& scene, const std::vector<Vec2>& path, int stride, int slices,
                 std::uint64_t seed, std::vector<double>& all_ms) {
  const KomoParameters params = bench::with_solver_from_environment({});
  World world(scene);
  const int obj = scene.goal_object_index();
  const int last = static_cast<int>(path.size()) - 1;
  std::mt19937_64 rng(seed);
  std::vector<double> ms;
  int successes = 0;
  int invalid = 0;
  bool holding = false;
  Vec2 agent = scene.agent.position;
  for (int i = 0; i < last; i += std::min(stride, last)) {
    const int j = std::min(i + stride, last);
    world.set_body_position(obj, path[i]);
    if (!holding) {
      // Pick the object from behind its direction of travel, as a pick plan would.
      const Vec2 behind = path[i] - 0.6 * (path[j] - path[i]).normalized();
      const PickResult pick = solve_pick(world, PickProblem{obj, behind}, rng, params);
      if (!pick.feasible) continue;
      agent = pick.grasp;
    }
    PickAndPlaceProblem problem;
    problem.agent_start = agent;
    problem.body = obj;
    problem.subgoal = path[j];
    problem.slices = slices;
    problem.object_path_guess.assign(path.begin() + i, path.begin() + j + 1);
    const auto start = std::chrono::steady_clock::now();
    const PickAndPlaceResult result = solve_pick_and_place(world, problem, rng, params);
    ms.push_back(elapsed_ms(start));
    all_ms.push_back(ms.back());
    holding = result.feasible;
    if (!result.feasible) continue;
    ++successes;
    agent = result.trajectory.back();
    Scene replay = scene;
    replay.agent.position = problem.agent_start;
    replay.bodies[obj].position = path[i];
    replay.goal.center = path[j];
    Plan plan;
    for (Segment& segment : to_plan_segments(result, replay)) plan.append(std::move(segment));
    invalid += validate_plan(replay, plan).valid ? 0 : 1;
  }
  std::printf("  %-10s seed %llu stride %4d: %3d/%3d feasible (%d fail validation)  ms median "
              "%6.2f  max %7.2f\n",
              scene.task.c_str(), static_cast<unsigned long long>(seed), stride, successes,
              static_cast<int>(ms.size()), invalid, percentile(ms, 0.5), percentile(ms, 1.0));
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 25;
  const std::filesystem::path scenes =
      argc > 2 ? std::filesystem::path(argv[2])
               : std::filesystem::path(__FILE__).parent_path() / "../../scenes";
  const int slices = argc > 3 ? std::atoi(argv[3]) : KomoParameters::kReferenceSlices;
  const int path_seeds = argc > 4 ? std::atoi(argv[4]) : 2;
  if (runs < 1 || slices < 1 || path_seeds < 0) {
    std::fprintf(stderr, "usage: %s [runs >= 1] [scenes-dir] [slices >= 1] [path-seeds >= 0]\n",
                 argv[0]);
    return 2;
  }

  const Scene corner = load_scene(scenes / "corner.json");
  const World world(corner);
  const int body = corner.goal_object_index();
  PickAndPlaceProblem from_start;
  from_start.agent_start = corner.agent.position;
  from_start.body = body;
  from_start.subgoal = world.body_position(body) + Vec2(-0.5, 0.0);
  from_start.slices = slices;
  PickAndPlaceProblem holding = from_start;
  holding.agent_start = world.body_position(body) + Vec2(-0.35, 0.0);
  holding.subgoal = world.body_position(body) + Vec2(-0.35, 0.35);

  std::printf("1. pick-and-place on Corner, %d slices per phase, %d runs each, solver %s\n",
              slices, runs, bench::solver_name(bench::with_solver_from_environment({})).c_str());
  time_problem("from-start", world, from_start, runs);
  time_problem("holding", world, holding, runs);
  Scene pushed = corner;
  pushed.bodies[body].position = from_start.subgoal;
  const World pushed_world(pushed);
  PickAndPlaceProblem pushing_on = from_start;
  pushing_on.agent_start = from_start.subgoal + Vec2(0.35, 0.0);
  pushing_on.subgoal = from_start.subgoal + Vec2(-0.5, 0.0);
  time_problem("pushing on", pushed_world, pushing_on, runs);

  std::printf("2. following object-as-agent RRT paths, %d slices per phase\n", slices);
  std::vector<double> all_ms;
  for (const char* task : {"corner", "maze"}) {
    const Scene scene = load_scene(scenes / (std::string(task) + ".json"));
    const World rrt_world(scene);
    for (int seed = 1; seed <= path_seeds; ++seed) {
      RrtParameters rrt = RrtParameters::object_path(0);
      rrt.seed = static_cast<std::uint64_t>(seed);
      const PathResult path =
          plan_object_path(rrt_world, scene.goal_object_index(), scene.goal.center, {}, rrt);
      if (!path.found) {
        std::printf("  %-10s seed %d: no object path (%s)\n", task, seed, path.failure.c_str());
        continue;
      }
      std::printf("  %-10s seed %d: %zu waypoints\n", task, seed, path.waypoints.size());
      for (int stride : {3, 8, static_cast<int>(path.waypoints.size())}) {
        follow_path(scene, path.waypoints, stride, slices, static_cast<std::uint64_t>(seed),
                    all_ms);
      }
    }
  }
  std::printf("  all %zu pick-and-places: ms median %6.3f  90th percentile %6.3f\n",
              all_ms.size(), percentile(all_ms, 0.5), percentile(all_ms, 0.9));
  std::printf("peak RSS %ld kB\n", peak_rss_kb());
  return 0;
}
