// validate: the independent plan validator on a plan file.
#include "commands.hpp"
#include "manipulation_plan/plan_json.hpp"
#include "manipulation_plan/trajectory_json.hpp"
#include "manipulation_plan/validator.hpp"
#include "scene/input_error.hpp"
#include "world/scene_check.hpp"

#include <iostream>
#include <memory>

namespace segman::app {

void add_validate_command(CLI::App& app, Action& action) {
  struct Options {
    std::string scene, plan, trajectory;
    bool allow_task_mismatch = false;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "validate", "check a plan against a scene: exit 0 valid, 1 invalid, 2 malformed input");
  sub->add_option("--scene", opts->scene, "task name or scene file")->required();
  sub->add_option("--plan", opts->plan, "plan JSON file")->required();
  sub->add_option("--trajectory", opts->trajectory,
                  "timed-trajectory file to check against the plan (default: PLAN.trajectory.json beside "
                  "the plan, when there is one; docs/clearance.md)");
  sub->add_flag("--allow-task-mismatch", opts->allow_task_mismatch,
                "validate a plan whose task is not the scene's task name (else exit 2)");
  sub->callback([&action, opts] {
    action = [opts] {
      const Scene scene = load_task_scene(resolve_scene(opts->scene));
      const Plan plan = load_plan(opts->plan);
      if (const auto mismatch = task_mismatch(scene, plan); mismatch && !opts->allow_task_mismatch)
        throw InputError(opts->plan, "task", *mismatch + " (--allow-task-mismatch validates it anyway)");
      const ValidationResult result = validate_plan(scene, plan);
      std::filesystem::path trajectory = opts->trajectory;
      if (trajectory.empty() && std::filesystem::exists(trajectory_file_for(opts->plan)))
        trajectory = trajectory_file_for(opts->plan);
      std::string timing;
      bool consistent = true;
      if (!trajectory.empty()) {
        const TrajectoryFile file = load_trajectory(trajectory);
        if (file.task != plan.task)
          throw InputError(trajectory.string(), "task", "the trajectory is for task " + quote(file.task) +
                                                            ", the plan for " + quote(plan.task));
        if (const auto mismatch = trajectory_mismatch(plan, file.timed, file.parameters)) {
          consistent = false;
          timing = "; the timed trajectory does not follow the plan: " + *mismatch;
        } else {
          timing = "; timed trajectory consistent, " + std::to_string(file.timed.duration_s) + " s";
        }
      }
      const bool valid = result.valid && consistent;
      std::cout << (valid ? "valid: " : "invalid: ") << result.summary << timing << "\n";
      return valid ? kExitOk : kExitNegative;
    };
  });
}

}  // namespace segman::app
