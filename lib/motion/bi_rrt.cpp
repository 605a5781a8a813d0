#include "motion/bi_rrt.hpp"

#include "motion/lattice_path.hpp"
#include "motion/plane_nearest_neighbors.hpp"
#include "manipulation_plan/polyline.hpp"
#include "time_breakdown/time_breakdown.hpp"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace segman {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

/// OMPL logs every solve at INFO level; a benchmark runs thousands of queries. Raised once, and
/// only if nobody asked for a quieter level: warnings and errors still show (they mean a bug).
void quiet_ompl_console() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (ompl::msg::getLogLevel() < ompl::msg::LOG_WARN) ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  });
}

/// Streams of derive_seed within a try: state samplers take 0, 1, ... in allocation order.
constexpr std::uint64_t kPlannerStream = ~std::uint64_t{0} - 1;
constexpr std::uint64_t kSimplifierStream = ~std::uint64_t{0};

/// splitmix64: decorrelated 32-bit seeds for the generators of one call (try t, generator k).
std::uint32_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return static_cast<std::uint32_t>(z ^ (z >> 31));
}

/// A uniform sampler with its own generator seeded by the query (OMPL's default samplers draw
/// their seeds from a process-wide generator, so results would depend on every earlier query).
/// It counts the samples: RRTConnect draws one per iteration, the deterministic budget.
class SeededStateSampler final : public ob::RealVectorStateSampler {
 public:
  SeededStateSampler(const ob::StateSpace* space, std::uint32_t seed, long& drawn)
      : RealVectorStateSampler(space), drawn_(drawn) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    ++drawn_;
    RealVectorStateSampler::sampleUniform(state);
  }

 private:
  long& drawn_;
};

/// RRTConnect whose own generator is seeded by the query too. OMPL 1.5's RRTConnect draws every
/// random number through sampler_, but its rng_ member exists: seeding it keeps the call
/// deterministic should a version use it. Its trees are plane k-d trees instead of OMPL's
/// default GNAT: the same exact nearest neighbours (GNAT's unseeded pivots could only change
/// exact ties), without a std::function and a virtual call per distance.
class SeededRRTConnect final : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint32_t seed) : RRTConnect(si) {
    rng_.setLocalSeed(seed);
    // setup() keeps trees that are already there; setNearestNeighbors() would set up twice.
    tStart_ = std::make_shared<PlaneNearestNeighbors<Motion*>>();
    tGoal_ = std::make_shared<PlaneNearestNeighbors<Motion*>>();
  }
};

/// OMPL's shortcutting with a generator seeded by the query.
class SeededPathSimplifier final : public og::PathSimplifier {
 public:
  SeededPathSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed)
      : PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

/// Validity of a state: the true shape at the endpoint tolerance for the start and the goal, the
/// shape grown by half the motion resolution elsewhere (see RrtParameters::motion_resolution).
class FreeSpaceValidityChecker final : public ob::StateValidityChecker {
 public:
  FreeSpaceValidityChecker(const ob::SpaceInformationPtr& si, const FreeSpace& space,
                           const Vec2& start, const Vec2& goal, const RrtParameters& parameters)
      : StateValidityChecker(si),
        space_(space),
        start_(start),
        goal_(goal),
        margin_(parameters.interior_margin()),
        endpoint_tolerance_(parameters.endpoint_tolerance) {}

  bool isValid(const ob::State* state) const override {
    const Vec2 q = plane_point(state);
    if (q == start_ || q == goal_) return space_.is_free(q, 0.0, endpoint_tolerance_);
    return space_.is_free(q, margin_, 0.0);
  }

 private:
  const FreeSpace& space_;
  Vec2 start_, goal_;
  double margin_;
  double endpoint_tolerance_;
};

/// One RRTConnect try with its own seed and budget; `drawn` accumulates the samples.
std::vector<Vec2> run_try(const FreeSpace& space, const Vec2& start, const Vec2& goal,
                          const RrtParameters& parameters, int try_index, long& drawn) {
  auto state_space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  for (int axis = 0; axis < 2; ++axis) {
    bounds.setLow(axis, space.lower()[axis]);
    bounds.setHigh(axis, space.upper()[axis]);
  }
  state_space->setBounds(bounds);
  const std::uint64_t try_seed =
      derive_seed(parameters.seed, static_cast<std::uint64_t>(try_index));
  std::uint64_t samplers = 0;
  state_space->setStateSamplerAllocator([&](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededStateSampler>(s, derive_seed(try_seed, samplers++), drawn);
  });

  auto si = std::make_shared<ob::SpaceInformation>(state_space);
  si->setStateValidityChecker(
      std::make_shared<FreeSpaceValidityChecker>(si, space, start, goal, parameters));
  // OMPL's resolution is a fraction of the maximum extent; this makes the discrete motion
  // validator check states at most check_step() metres apart.
  si->setStateValidityCheckingResolution(parameters.check_step() /
                                         state_space->getMaximumExtent());
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start_state(state_space), goal_state(state_space);
  start_state[0] = start.x();
  start_state[1] = start.y();
  goal_state[0] = goal.x();
  goal_state[1] = goal.y();
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(start_state, goal_state);

  SeededRRTConnect planner(si, derive_seed(try_seed, kPlannerStream));
  planner.setRange(parameters.range);
  planner.setProblemDefinition(problem);
  planner.setup();

  const long cap = drawn + parameters.max_samples_per_try;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(parameters.time_budget_per_try));
  const ob::PlannerTerminationCondition budget([&] {
    return drawn >= cap || Clock::now() >= deadline || (parameters.stop && parameters.stop());
  });
  if (planner.solve(budget) != ob::PlannerStatus::EXACT_SOLUTION) return {};

  auto& path = *problem->getSolutionPath()->as<og::PathGeometric>();
  if (parameters.simplify) {
    SeededPathSimplifier simplifier(si, derive_seed(try_seed, kSimplifierStream));
    simplifier.shortcutPath(path);
  }
  std::vector<Vec2> waypoints;
  waypoints.reserve(path.getStateCount());
  for (const ob::State* state : path.getStates()) waypoints.push_back(plane_point(state));
  return waypoints;
}

/// Parameters are set by code, not read from user input: a bad value is a programming error.
void check_parameters(const RrtParameters& p) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("RrtParameters: ") + what);
  };
  require(p.range > 0, "range must be positive");
  require(p.motion_resolution > 0, "motion_resolution must be positive");
  require(p.clearance >= 0 && p.clearance < p.motion_resolution / 2,
          "clearance must be at least 0 and below half the motion_resolution");
  require(p.tries >= 1, "tries must be at least 1");
  require(p.max_samples_per_try >= 1, "max_samples_per_try must be at least 1");
  require(p.time_budget_per_try > 0, "time_budget_per_try must be positive");
  require(p.endpoint_tolerance >= 0, "endpoint_tolerance must not be negative");
  require(!p.lattice_fallback || (p.lattice_cell > 0 && p.lattice_max_points >= 1),
          "lattice_cell and lattice_max_points must be positive");
  require(!p.disproof_first || p.disproof_cell > 0, "disproof_cell must be positive");
  require(p.contact_exit_length <= 0 ||
              (p.contact_exit_directions >= 1 && p.contact_exit_check_step > 0),
          "contact exits need at least one direction and a positive check step");
  require(p.contact_exit_search_radius <= 0 || p.contact_exit_check_step > 0,
          "a lattice contact exit needs a positive check step");
}

/// True when q lies in the box the space ranges over (OMPL's state bounds).
bool in_bounds(const FreeSpace& space, const Vec2& q) {
  return (q.array() >= space.lower().array()).all() && (q.array() <= space.upper().array()).all();
}

/// Direction k of n about `toward`, in the order 0, +1, -1, +2, -2, ... steps of 2 pi / n: the
/// exits nearest to the other end of the query come first.
Vec2 exit_direction(const Vec2& toward, int k, int n) {
  const double base = std::atan2(toward.y(), toward.x());
  const int step = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
  const double angle = base + 2.0 * M_PI * step / n;
  return {std::cos(angle), std::sin(angle)};
}

/// True when no tree can leave q: the grown check of interior states fails at q and at every
/// state one motion_resolution away in the exit directions (RrtParameters::contact_exit_length).
bool wedged(const FreeSpace& space, const Vec2& q, const RrtParameters& p) {
  const double margin = p.interior_margin();
  if (space.is_free(q, margin, 0.0)) return false;
  for (int k = 0; k < p.contact_exit_directions; ++k) {
    const Vec2 step = exit_direction(Vec2::UnitX(), k, p.contact_exit_directions);
    if (space.is_free(q + p.motion_resolution * step, margin, 0.0)) return false;
  }
  return true;
}

/// The rule an exit from the endpoint `from` keeps: the true shape at every point within the
/// endpoint tolerance (states at most contact_exit_check_step apart, both ends included, each
/// grown by half of it); `strict`, also no wall entered farther than a motion_resolution from
/// the endpoint (leaves_without_entering_walls), which an exit is asked first so that it does
/// not ride the tolerance into a wall where it need not (grid-080 seed 1, H-MaP: a lattice exit
/// cut a corridor's corner 0.72 mm deep).
struct ExitRule {
  const FreeSpace& space;
  const RrtParameters& p;
  Vec2 from;
  bool strict = false;

  /// A cheap first test of a lattice exit's point; segment_free checks it again, grown, under the
  /// rule.
  bool point_free(const Vec2& b) const { return space.is_free(b, 0.0, p.endpoint_tolerance); }
  bool segment_free(const Vec2& a, const Vec2& b) const {
    if (strict)
      return leaves_without_entering_walls(space, from, a, b, p.contact_exit_check_step,
                                           p.endpoint_tolerance, p.motion_resolution);
    return path_is_free(space, {a, b}, p.contact_exit_check_step, p.contact_exit_check_step / 2,
                        p.endpoint_tolerance);
  }
};

/// The lattice exit of RrtParameters::contact_exit_search_radius: breadth-first over the
/// 8-connected lattice q + motion_resolution (i, j), so the path found has the fewest steps.
std::vector<Vec2> lattice_exit(const Vec2& q, const ExitRule& rule) {
  const FreeSpace& space = rule.space;
  const RrtParameters& p = rule.p;
  const double cell = p.motion_resolution;
  const int reach = static_cast<int>(std::floor(p.contact_exit_search_radius / cell));
  const int side = 2 * reach + 1;
  const auto at = [&](int i, int j) { return Vec2(q + cell * Vec2(i - reach, j - reach)); };
  std::vector<int> parent(static_cast<std::size_t>(side) * side, -1);  // -1: not reached
  std::vector<int> queue = {reach * side + reach};
  parent[queue.front()] = queue.front();
  for (std::size_t next = 0; next < queue.size(); ++next) {
    const int index = queue[next];
    const int i = index / side;
    const int j = index % side;
    const Vec2 a = at(i, j);
    if (next > 0 && space.is_free(a, p.interior_margin(), 0.0)) {
      std::vector<Vec2> path;
      for (int k = index; k != parent[k]; k = parent[k]) path.push_back(at(k / side, k % side));
      path.push_back(q);
      std::reverse(path.begin(), path.end());
      return path;
    }
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        const int ni = i + di;
        const int nj = j + dj;
        if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= side || nj >= side) continue;
        const int neighbour = ni * side + nj;
        if (parent[neighbour] >= 0) continue;
        const Vec2 b = at(ni, nj);
        if ((b - q).norm() > p.contact_exit_search_radius || !in_bounds(space, b)) continue;
        if (!rule.point_free(b) || !rule.segment_free(a, b)) continue;
        parent[neighbour] = index;
        queue.push_back(neighbour);
      }
    }
  }
  return {};
}

/// The way out of a wedged endpoint q, from q to its exit point: a straight segment
/// (RrtParameters::contact_exit_length), else, for a start (`lattice`), a lattice path
/// (contact_exit_search_radius); empty when there is none, and the query then fails as it would
/// have.
std::vector<Vec2> contact_exit(const FreeSpace& space, const Vec2& q, const Vec2& other,
                               const RrtParameters& p, bool lattice) {
  const double margin = p.interior_margin();
  const Vec2 toward = other == q ? Vec2::UnitX() : Vec2(other - q);
  // First by the strict rule, then within the endpoint tolerance.
  for (const bool strict : {true, false}) {
    const ExitRule rule{space, p, q, strict};
    for (double d = 2 * p.motion_resolution; d <= p.contact_exit_length + 1e-12;
         d += p.motion_resolution) {
      for (int k = 0; k < p.contact_exit_directions; ++k) {
        const Vec2 c = q + d * exit_direction(toward, k, p.contact_exit_directions);
        if (in_bounds(space, c) && space.is_free(c, margin, 0.0) && rule.segment_free(q, c))
          return {q, c};
      }
    }
    if (lattice && p.contact_exit_search_radius > 0)
      if (std::vector<Vec2> path = lattice_exit(q, rule); !path.empty()) return path;
  }
  return {};
}

PathResult make_result(PathResult::Status status, std::vector<Vec2> waypoints,
                       Clock::time_point begin) {
  PathResult result;
  result.status = status;
  result.found = status == PathResult::Status::Found;
  if (!result.found) result.failure = to_string(status);
  result.waypoints = std::move(waypoints);
  result.seconds = std::chrono::duration<double>(Clock::now() - begin).count();
  return result;
}

}  // namespace

const char* to_string(PathResult::Status status) {
  switch (status) {
    case PathResult::Status::Found: return "found";
    case PathResult::Status::StartInvalid: return "start invalid";
    case PathResult::Status::GoalInvalid: return "goal invalid";
    case PathResult::Status::NoPathWithinBudget: return "no path within budget";
  }
  return "unknown";
}

PathResult plan_path(const FreeSpace& space, const Vec2& start, const Vec2& goal,
                     const RrtParameters& parameters) {
  const ScopedTimer timer(&TimeBreakdown::rrt_s);
  const auto begin = Clock::now();
  check_parameters(parameters);
  quiet_ompl_console();
  // Checked here rather than left to OMPL, which would log an error and report it less plainly.
  if (!in_bounds(space, start) || !space.is_free(start, 0.0, parameters.endpoint_tolerance))
    return make_result(PathResult::Status::StartInvalid, {}, begin);
  if (!in_bounds(space, goal) || !space.is_free(goal, 0.0, parameters.endpoint_tolerance))
    return make_result(PathResult::Status::GoalInvalid, {}, begin);
  if (start == goal) return make_result(PathResult::Status::Found, {start}, begin);

  // A wedged endpoint is left along a checked exit path; the search runs between the exits. Only
  // a start takes a lattice exit: it is where the agent is, while a goal is one of the grasps or
  // places the caller may choose, and one that is reached only by squeezing along a passage of the
  // agent's own width is better replaced by another.
  const std::vector<Vec2> start_exit =
      wedged(space, start, parameters) ? contact_exit(space, start, goal, parameters, true)
                                       : std::vector<Vec2>{};
  const Vec2 from = start_exit.empty() ? start : start_exit.back();
  const std::vector<Vec2> goal_exit =
      wedged(space, goal, parameters) ? contact_exit(space, goal, from, parameters, false)
                                      : std::vector<Vec2>{};
  const Vec2 to = goal_exit.empty() ? goal : goal_exit.back();
  const int exits = (start_exit.empty() ? 0 : 1) + (goal_exit.empty() ? 0 : 1);
  time_breakdown().contact_exits += exits;

  long drawn = 0;
  int tries = 0;
  std::vector<Vec2> waypoints;
  const auto stopped = [&] { return parameters.stop && parameters.stop(); };
  // The disproof is about the query as asked, from its own endpoints.
  const bool disproved =
      parameters.disproof_first && lattice_disproves_path(space, start, goal, parameters).disproved;
  long lattice_expanded = 0;
  bool lattice = false;
  const auto run_lattice = [&] {
    if (!waypoints.empty() || !parameters.lattice_fallback || stopped() || disproved) return;
    LatticePath fallback = plan_lattice_path(space, from, to, parameters);
    lattice_expanded = fallback.expanded;
    lattice = fallback.found;
    waypoints = std::move(fallback.waypoints);
  };
  if (parameters.lattice_first) run_lattice();
  while (waypoints.empty() && tries < parameters.tries && !stopped() && !disproved) {
    waypoints = from == to ? std::vector<Vec2>{from}
                           : run_try(space, from, to, parameters, tries++, drawn);
  }
  if (!parameters.lattice_first) run_lattice();
  if (!waypoints.empty()) {
    // The exits' points up to the search's own ends (their last points), the goal's reversed.
    if (!start_exit.empty())
      waypoints.insert(waypoints.begin(), start_exit.begin(), start_exit.end() - 1);
    if (!goal_exit.empty())
      waypoints.insert(waypoints.end(), goal_exit.rbegin() + 1, goal_exit.rend());
  }
  const auto status =
      waypoints.empty() ? PathResult::Status::NoPathWithinBudget : PathResult::Status::Found;
  PathResult result =
      make_result(status, densify(waypoints, parameters.interpolate_max_step), begin);
  result.tries = tries;
  result.samples = drawn;
  result.lattice = lattice;
  result.lattice_expanded = lattice_expanded;
  result.disproved = disproved;
  result.contact_exits = exits;
  return result;
}

PathResult plan_agent_path(const World& world, const Vec2& start, const Vec2& goal,
                           BodyMask passable, const RrtParameters& parameters) {
  // Timed here as well: the free space is built before plan_path opens its timer.
  const ScopedTimer timer(&TimeBreakdown::rrt_s);
  return plan_path(AgentFreeSpace(world, passable), start, goal, parameters);
}

PathResult plan_object_path(const World& world, int body, const Vec2& goal,
                            const ObjectSpaceOptions& options, const RrtParameters& parameters) {
  const ScopedTimer timer(&TimeBreakdown::rrt_s);
  return plan_path(ObjectFreeSpace(world, body, goal, options, parameters),
                   world.body_position(body), goal, parameters);
}

}  // namespace segman
