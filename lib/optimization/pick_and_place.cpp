#include "optimization/pick_and_place.hpp"

#include "optimization/clearance.hpp"
#include "optimization/dense_refinement.hpp"
#include "optimization/grasp.hpp"
#include "optimization/k_order_program.hpp"
#include "manipulation_plan/polyline.hpp"
#include "time_breakdown/time_breakdown.hpp"
#include "optimization/reach_guess.hpp"
#include "scene/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>
#include <tuple>

namespace segman {

namespace {

void check_problem(const World& world, const PickAndPlaceProblem& problem) {
  const std::string file = "pick-and-place problem";
  if (problem.body < 0 || problem.body >= world.body_count()) {
    throw InputError(file, "body", "no body with index " + std::to_string(problem.body));
  }
  if (problem.slices < 1) throw InputError(file, "slices", "must be at least 1");
  if (!problem.agent_start.allFinite()) throw InputError(file, "agent_start", "not finite");
  if (!problem.subgoal.allFinite()) throw InputError(file, "subgoal", "not finite");
  if (problem.grasp_guess && !problem.grasp_guess->allFinite()) {
    throw InputError(file, "grasp_guess", "not finite");
  }
  for (const Vec2& p : problem.object_path_guess) {
    if (!p.allFinite()) throw InputError(file, "object_path_guess", "a point is not finite");
  }
  if (problem.placement == Placement::Soft && !(problem.placement_weight > 0.0)) {
    throw InputError(file, "placement_weight", "must be positive for a soft placement");
  }
}

/// One pick-and-place: builds the k-order program once per attempt and judges its result.
class PickAndPlaceSolver {
 public:
  PickAndPlaceSolver(const World& world, const PickAndPlaceProblem& problem,
                     const KomoParameters& params)
      : world_(world),
        problem_(problem),
        params_(params),
        radius_(world.scene().agent.radius),
        slices_(problem.slices),
        body_start_(world.body_position(problem.body)),
        starts_touching_(std::abs(world.disc_body_distance(problem.agent_start, radius_,
                                                           problem.body)
                                      .distance) <= params.touch_tolerance) {
    std::vector<Vec2> path = problem.object_path_guess;
    if (path.size() < 2) path.assign(2, Vec2::Zero());
    path.front() = body_start_;
    path.back() = problem.subgoal;
    object_path_ = resample_polyline(path, slices_);
    if (problem.placement == Placement::Soft) stop_object_path_before_collision();
  }

  /// Grasps to start the attempts from, best first: the caller's guess; then the candidate sides
  /// ranked by how many of their initial reach and carry positions collide, pushes before pulls
  /// among equals (see is_pull), then by the length of the reach. An agent that already holds the object with a
  /// push grasp keeps it, first of all (following a path, Algorithm 1, keeping the grasp needs no
  /// regrasp motion, and a carry that only looks blocked in the straight initial guess is usually
  /// bent free by the solver).
  std::vector<Vec2> ranked_grasps() const {
    std::vector<Vec2> candidates = grasp_candidates(world_, problem_.body, radius_,
                                                    problem_.agent_start,
                                                    params_.penetration_tolerance,
                                                    params_.wall_clearance);
    if (problem_.placement == Placement::Hard &&
        std::none_of(candidates.begin(), candidates.end(),
                     [&](const Vec2& g) { return fits_both_ends(g); })) {
      // No side candidate keeps the carried agent out of the walls at both ends. The solver may
      // still slide the grasp along a side, so they stay, after the touch points that do fit;
      // when none fits anywhere, no rigid carry can make the placement (solve() stops there).
      std::vector<Vec2> fitting = end_fitting_touch_points();
      if (fitting.empty()) return {};
      fitting.insert(fitting.end(), candidates.begin(), candidates.end());
      candidates = std::move(fitting);
    }
    const double start_distance =
        world_.disc_body_distance(problem_.agent_start, radius_, problem_.body).distance;
    const bool holding = std::abs(start_distance) <= params_.holding_distance;
    std::vector<std::tuple<int, int, double>> score;
    for (const Vec2& g : candidates) {
      const double reach = (g - problem_.agent_start).norm();
      const bool pull = is_pull(g);
      const bool current = holding && reach <= params_.holding_distance && !pull;
      score.emplace_back(current ? -1 : initial_collisions(g), pull ? 1 : 0, reach);
    }
    std::vector<std::size_t> order(candidates.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return score[a] < score[b]; });
    std::vector<Vec2> ranked;
    if (problem_.grasp_guess) ranked.push_back(*problem_.grasp_guess);
    for (std::size_t i : order) ranked.push_back(candidates[i]);
    return ranked;
  }

  /// One attempt from `grasp` (noise on the interior of the initial path when `noise` is set).
  PickAndPlaceResult attempt(const Vec2& grasp, std::mt19937_64* noise) const {
    const int S = slices_;
    const int T = 2 * S;
    std::vector<Vec2> trajectory = initial_trajectory(grasp);
    const double carry_clearance = initial_carry_clearance(trajectory);
    if (carry_clearance < -params_.max_initial_penetration) {
      ++time_breakdown().refused_penetrating_carries;
      PickAndPlaceResult skipped;
      skipped.body = problem_.body;
      std::ostringstream reason;
      reason << "the initial carry penetrates by " << -carry_clearance << " m";
      skipped.reason = reason.str();
      return skipped;
    }
    if (noise != nullptr) {
      std::normal_distribution<double> jitter(0.0, params_.random_initialisation_noise);
      for (int t = 1; t < T; ++t) {
        if (t != S) trajectory[t] += Vec2(jitter(*noise), jitter(*noise));
      }
    }

    KOrderProgram program(world_, params_, T);
    const int body = problem_.body;
    // touch at the phase boundary; positionDiff of the carried origin x_T + body_start - x_S.
    program.add_touch(S, body, radius_);
    program.add_relative_target(T, S, problem_.subgoal - body_start_,
                                problem_.placement == Placement::Hard, problem_.placement_weight);
    // Phase 1: the object is an obstacle, except that the last approach may touch it (relieved)
    // and the grasp step leaves it to the touch equality. An agent that starts touching it (it
    // holds the object, as the last carry left it) may touch it all along the reach: its reach
    // slides the grasp along the side. Kept collision_margin away instead, every reach step of
    // the initial guess would start violated, and the solver would spend most of its evaluations
    // moving them off the object and back (Phase I follows a path holding the object: this is
    // its common case).
    const int reach = program.add_shape(MovingShape::agent(radius_));
    const int grasp_pose = program.add_shape(MovingShape::agent(radius_, body_bit(body)));
    program.add_step_and_midpoint_checkpoints(1, S - 1, reach, starts_touching_ ? body : -1);
    program.add_checkpoint(S - 1, 0.5, reach, body);
    program.add_checkpoint(S - 1, 1.0, grasp_pose);
    // Phase 2: agent and carried object (its offset a function of x_S) against everything else.
    const int carry = program.add_carried_shape(
        MovingShape::carrying(radius_, body, Vec2::Zero()), S, body_start_);
    program.add_step_and_midpoint_checkpoints(S + 1, T, carry);

    program.prune_checkpoints(trajectory, params_.checkpoint_activation);
    const std::vector<TrajectoryMotion> motions = {
        {0, S, reach, -1, S - 1, body},
        {S, T, carry, -1, -1, -1},
    };
    const RefinementOutcome refinement =
        optimize_with_refinement(program, trajectory, motions, world_, params_);

    PickAndPlaceResult result;
    result.body = body;
    result.trajectory = trajectory;
    result.grasp_step = S;
    result.offset = body_start_ - trajectory[S];
    result.object_final = trajectory[T] + result.offset;
    result.placement_error = (result.object_final - problem_.subgoal).norm();
    result.evaluations = refinement.evaluations;
    result.reason = verdict(result, refinement);
    result.feasible = result.reason.empty();
    return result;
  }

 private:
  /// Initial guess: the reach x_0 -> grasp (straight, or around the object, see reach_guess.hpp),
  /// then the object path carried at the offset of that grasp (both evenly spaced, as the
  /// velocity cost prefers).
  std::vector<Vec2> initial_trajectory(const Vec2& grasp) const {
    const int S = slices_;
    std::vector<Vec2> trajectory = resample_polyline(
        reach_path_guess(world_, problem_.body, radius_, params_.reach_detour_clearance,
                         problem_.agent_start, grasp),
        S);
    trajectory.resize(static_cast<std::size_t>(2 * S + 1));
    const Vec2 offset = body_start_ - grasp;
    for (int k = 1; k <= S; ++k) trajectory[S + k] = object_path_[k] - offset;
    return trajectory;
  }

  /// A soft subgoal may be unreachable (inside a wall, paper IV-B.5): the initial object path
  /// then stops at its last collision-free point instead of starting the solver inside the wall;
  /// the positionDiff cost pulls the object on from there as far as the world allows.
  void stop_object_path_before_collision() {
    const MovingShape object = MovingShape::object(problem_.body);
    for (std::size_t k = 1; k < object_path_.size(); ++k) {
      if (!is_free(world_, object, object_path_[k], 0.0)) {
        std::fill(object_path_.begin() + static_cast<std::ptrdiff_t>(k), object_path_.end(),
                  object_path_[k - 1]);
        return;
      }
    }
  }

  /// Whether the agent grasping at `grasp` and carrying the object rigidly is collision-free at
  /// both ends of a hard placement: at the grasp, and with the object at the subgoal. The carry
  /// between may bend, but a rigid carry cannot change its ends.
  bool fits_both_ends(const Vec2& grasp) const {
    const MovingShape compound = MovingShape::carrying(radius_, problem_.body, body_start_ - grasp);
    return is_free(world_, compound, grasp, params_.penetration_tolerance) &&
           is_free(world_, compound, grasp + (problem_.subgoal - body_start_),
                   params_.penetration_tolerance);
  }

  /// Touch points all around the object (params.touch_samples directions from its centre,
  /// projected onto the touch curve) that pass fits_both_ends, nearest the agent first. Empty:
  /// no rigid carry can make the hard placement, whatever the grasp.
  std::vector<Vec2> end_fitting_touch_points() const {
    const BodyBounds bounds = body_bounds(world_, problem_.body);
    const double distance = bounds.half_size.norm() + radius_;
    std::vector<Vec2> fitting;
    for (int k = 0; k < params_.touch_samples; ++k) {
      const double a = 2.0 * std::numbers::pi * k / params_.touch_samples;
      const Vec2 g = slid_off_walls_or_kept(
          world_, problem_.body, radius_,
          project_to_touch(world_, problem_.body, radius_,
                           bounds.center + distance * Vec2(std::cos(a), std::sin(a))),
          params_.wall_clearance, params_.penetration_tolerance);
      if (fits_both_ends(g)) fitting.push_back(g);
    }
    std::stable_sort(fitting.begin(), fitting.end(), [&](const Vec2& a, const Vec2& b) {
      return (a - problem_.agent_start).norm() < (b - problem_.agent_start).norm();
    });
    return fitting;
  }

  /// A pull leads with the agent: its grasp is ahead of the object in the direction of the carry
  /// (the first stretch of the object path). Pulled into a corridor, the object closes the way
  /// back behind the agent, which is then shut in on the far side; a push keeps the agent on the
  /// side it came from, connected to the rest of the world.
  bool is_pull(const Vec2& grasp) const {
    const Vec2 ahead = object_path_[std::min<std::size_t>(object_path_.size() - 1,
                                                          static_cast<std::size_t>(slices_ / 2))] -
                       body_start_;
    const Vec2 toward = grasp - body_start_;
    if (ahead.norm() < 1e-9 || toward.norm() < 1e-9) return false;
    return ahead.normalized().dot(toward.normalized()) > params_.pull_cosine;
  }

  /// Smallest clearance of the agent carrying the object along the carry phase of `trajectory`
  /// (negative: the deepest penetration), from the optimizer's own clearance model.
  double initial_carry_clearance(const std::vector<Vec2>& trajectory) const {
    const int S = slices_;
    const Vec2 offset = body_start_ - trajectory[S];
    const MovingShape carry = MovingShape::carrying(radius_, problem_.body, offset);
    ClearanceModel clearance(world_, params_);
    double smallest = params_.proximity_range;
    for (int t = S + 1; t <= 2 * S; ++t) {
      smallest = std::min(smallest, clearance.evaluate(carry, trajectory[t], offset, -1, nullptr));
    }
    return smallest;
  }

  /// Number of initial reach and carry positions of `grasp` where the agent collides.
  int initial_collisions(const Vec2& grasp) const {
    const std::vector<Vec2> trajectory = initial_trajectory(grasp);
    const int S = slices_;
    const MovingShape reach = MovingShape::agent(radius_);
    const MovingShape carry = MovingShape::agent(radius_, body_bit(problem_.body));
    int collisions = 0;
    for (int t = 1; t < S; ++t) {
      collisions += is_free(world_, reach, trajectory[t], params_.penetration_tolerance) ? 0 : 1;
    }
    for (int t = S + 1; t <= 2 * S; ++t) {
      collisions += is_free(world_, carry, trajectory[t], params_.penetration_tolerance) ? 0 : 1;
    }
    return collisions;
  }

  /// Empty when the result is feasible, else why not (checked densely, not the solver's flag).
  std::string verdict(const PickAndPlaceResult& result, const RefinementOutcome& refinement) const {
    std::ostringstream reason;
    const double touch =
        world_.disc_body_distance(result.trajectory[slices_], radius_, problem_.body).distance;
    if (refinement.left_arena) {
      reason << "the optimizer diverged out of the arena (" << last_run_summary(refinement) << ")";
    } else if (refinement.abandoned) {
      reason << "the solver stopped " << refinement.last_violation
             << " m from feasibility (" << last_run_summary(refinement) << ")";
    } else if (std::abs(touch) > params_.touch_tolerance) {
      reason << "no touch at the grasp: agent-object distance " << touch << " m";
    } else if (!refinement.collision_free) {
      reason << "penetration between steps after " << refinement.solver_runs
             << " solver runs (" << last_run_summary(refinement) << ")";
    } else if (problem_.placement == Placement::Hard &&
               result.placement_error > params_.placement_tolerance) {
      reason << "object ends " << result.placement_error << " m from the subgoal";
    }
    return reason.str();
  }

  const World& world_;
  const PickAndPlaceProblem& problem_;
  const KomoParameters& params_;
  double radius_;
  int slices_;
  Vec2 body_start_;
  bool starts_touching_;  ///< agent_start touches the object (within touch_tolerance)
  std::vector<Vec2> object_path_;  ///< S + 1 evenly spaced points from body_start_ to subgoal
};

PickAndPlaceResult solve(const World& world, const PickAndPlaceProblem& problem,
                         std::mt19937_64* rng, const KomoParameters& params) {
  check_problem(world, problem);
  const PickAndPlaceSolver solver(world, problem, params);
  const std::vector<Vec2> grasps = solver.ranked_grasps();
  if (problem.placement == Placement::Hard && grasps.empty()) {
    ++time_breakdown().refused_without_free_grasp;
    PickAndPlaceResult none;
    none.body = problem.body;
    none.reason = "no grasp leaves the agent free at both ends of the carry";
    return none;
  }
  const int from_sides = std::min(1 + std::max(0, params.pick_and_place_retries),
                                  static_cast<int>(grasps.size()));
  const int attempts = from_sides + (rng != nullptr && params.random_restart ? 1 : 0);
  PickAndPlaceResult result;
  result.reason = "no grasp of the object is free";
  int evaluations = 0;
  for (int attempt = 0; attempt < attempts; ++attempt) {
    const bool random = attempt >= from_sides;
    const Vec2 grasp = random ? random_grasp(world, problem.body, world.scene().agent.radius, *rng,
                                             params.penetration_tolerance,
                                             params.random_grasp_draws)
                              : grasps[attempt];
    // An agent at its grasp already (holding the object, or brought there by a transit) needs
    // no screen, and a screen may cost a grid of the World's configuration.
    const bool at_grasp = (grasp - problem.agent_start).norm() <= params.holding_distance;
    if (problem.reach_screen && !at_grasp && !problem.reach_screen(problem.agent_start, grasp)) {
      ++time_breakdown().refused_unreachable_grasps;
      result = PickAndPlaceResult{};
      result.body = problem.body;
      std::ostringstream reason;
      reason << "the agent cannot get to the grasp at (" << grasp.x() << ", " << grasp.y() << ")";
      result.reason = reason.str();
    } else {
      result = solver.attempt(grasp, random ? rng : nullptr);
    }
    evaluations += result.evaluations;
    result.evaluations = evaluations;
    result.attempts = attempt + 1;
    if (result.feasible) break;
  }
  return result;
}

}  // namespace

std::vector<Vec2> ranked_grasps(const World& world, const PickAndPlaceProblem& problem,
                                const KomoParameters& params) {
  check_problem(world, problem);
  return PickAndPlaceSolver(world, problem, params).ranked_grasps();
}

PickAndPlaceResult solve_pick_and_place(const World& world, const PickAndPlaceProblem& problem,
                                        const KomoParameters& params) {
  return solve(world, problem, nullptr, params);
}

PickAndPlaceResult solve_pick_and_place(const World& world, const PickAndPlaceProblem& problem,
                                        std::mt19937_64& rng, const KomoParameters& params) {
  return solve(world, problem, &rng, params);
}

std::vector<Segment> to_plan_segments(const PickAndPlaceResult& result, const Scene& scene) {
  if (!result.feasible) {
    throw std::invalid_argument("to_plan_segments: the pick-and-place result is not feasible");
  }
  const auto begin = result.trajectory.begin();
  const auto grasp = begin + result.grasp_step;
  Segment reach;
  reach.kind = Segment::Kind::Transit;
  reach.agent_path.assign(begin, grasp + 1);
  Segment carry;
  carry.kind = Segment::Kind::Transfer;
  carry.object = scene.bodies[result.body].name;
  carry.offset = result.offset;
  carry.agent_path.assign(grasp, result.trajectory.end());
  return {reach, carry};
}

}  // namespace segman
