#include "optimization/dense_refinement.hpp"

#include "optimization/profiled_optimize.hpp"
#include "time_breakdown/time_breakdown.hpp"

#include <algorithm>

namespace segman {

namespace {

/// True when every point of the trajectory keeps the agent inside the arena. A diverged SQP
/// iterate can leave it by kilometres; it is rejected before the dense check would sample it.
bool inside_arena(const World& world, const std::vector<Vec2>& trajectory) {
  const Scene& scene = world.scene();
  const Vec2 radius = Vec2::Constant(scene.agent.radius);
  const Vec2 lo = scene.arena_min + radius;
  const Vec2 hi = scene.arena_max - radius;
  return std::all_of(trajectory.begin(), trajectory.end(), [&](const Vec2& p) {
    return p.allFinite() && (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  });
}

}  // namespace

std::string last_run_summary(const RefinementOutcome& outcome) {
  if (outcome.last_nlopt_code != 0) return "NLopt code " + std::to_string(outcome.last_nlopt_code);
  return std::string("solver ") + to_string(outcome.last_status);
}

std::vector<PenetrationSite> motion_penetrations(const KOrderProgram& program,
                                                 const std::vector<Vec2>& trajectory,
                                                 const TrajectoryMotion& motion,
                                                 const World& world, const KomoParameters& params) {
  const ScopedTimer timer(&TimeBreakdown::validation_s);
  const int id = motion.check_shape >= 0 ? motion.check_shape : motion.shape;
  MovingShape shape = program.shape(id);
  shape.body_offset = program.shape_offset(id, trajectory);
  return find_penetrations(world, shape, trajectory, motion.first_edge, motion.last_edge,
                           params.check_step, params.penetration_tolerance,
                           params.wall_clearance);
}

RefinementOutcome optimize_with_refinement(KOrderProgram& program, std::vector<Vec2>& trajectory,
                                           const std::vector<TrajectoryMotion>& motions,
                                           const World& world, const KomoParameters& params) {
  RefinementOutcome outcome;
  const std::vector<Vec2> initial = trajectory;
  // A run from the last one's solution with checkpoints added starts from its multipliers too
  // (a warm start): the constraints it met hold at once, where fresh multipliers let the first
  // steps drift off them and pull them back over the next outer iterations.
  KOrderProgram::Multipliers multipliers;
  const auto restart = [&] {
    trajectory = initial;
    multipliers = KOrderProgram::Multipliers{};
  };
  for (int round = 0;; ++round) {
    const KOrderProgram::Outcome run = profiled_optimize(program, trajectory, params, &multipliers);
    ++outcome.solver_runs;
    outcome.evaluations += run.evaluations;
    outcome.last_nlopt_code = run.nlopt_code;
    outcome.last_status = run.status;
    outcome.last_violation = run.violation;
    if (run.violation > params.abandon_violation) {
      outcome.abandoned = true;
      outcome.left_arena = !inside_arena(world, trajectory);
      return outcome;
    }
    // The solver stopped short of feasibility at its own constraints: run it again from there
    // with fresh multipliers (SLSQP with a fresh quasi-Newton matrix): a fresh start alone often
    // finishes the job.
    if (run.violation > params.resolve_violation && round < params.refinement_rounds) {
      multipliers = KOrderProgram::Multipliers{};
      continue;
    }
    outcome.left_arena = !inside_arena(world, trajectory);
    if (outcome.left_arena) {
      // Diverged where no checkpoint was active (pruned): retry from the initial guess with all
      // of them; with all of them active already there is nothing left to try.
      outcome.collision_free = false;
      if (round >= params.refinement_rounds || program.activate_edges(0, program.steps()) == 0) {
        return outcome;
      }
      restart();
      continue;
    }

    int activated = 0;
    int added = 0;
    bool penetrates = false;
    bool shortfalls = false;  // some site keeps too little from a wall (and penetrates nothing)
    for (const TrajectoryMotion& motion : motions) {
      for (const PenetrationSite& site :
           motion_penetrations(program, trajectory, motion, world, params)) {
        penetrates = true;
        shortfalls = shortfalls || site.shortfall;
        // The checkpoints pruned near the penetration come back (the solver may have moved the
        // trajectory there), and the penetrating sample itself becomes one unless a checkpoint
        // is already there: then the solver could not satisfy it, and a copy would only make the
        // SQP degenerate.
        activated += program.activate_edges(site.edge - 1, site.edge + 1);
        // s = 0 only occurs on a motion's first edge: the motion's given start, not a variable.
        const int relieved = site.edge == motion.relieved_edge ? motion.relieved_body : -1;
        const auto add = [&](double s) {
          if (s > 0.0 && !program.has_checkpoint(site.edge, s, motion.shape)) {
            program.add_checkpoint(site.edge, s, motion.shape, relieved);
            ++added;
          }
        };
        add(site.s);
        for (int k = 1; k < params.refinement_subdivision; ++k) {
          add(static_cast<double>(k) / params.refinement_subdivision);
        }
      }
    }
    outcome.collision_free = !penetrates;
    const int rounds = params.refinement_rounds + (shortfalls ? params.wall_clearance_rounds : 0);
    if (!penetrates || activated + added == 0 || round >= rounds) return outcome;
    // Pruned checkpoints came back: the solver went where its constraints did not reach (e.g. it
    // switched to another grasp), so its solution is no better a start than the initial guess.
    // Only new checkpoints between steps: the solution is nearly right, start from it (and, above,
    // from its multipliers).
    if (activated > 0) restart();
  }
}

}  // namespace segman
