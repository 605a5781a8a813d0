// validate: the independent plan validator on a plan file.
#include "commands.hpp"
#include "manipulation_plan/plan_json.hpp"
#include "manipulation_plan/validator.hpp"
#include "scene/input_error.hpp"
#include "world/scene_check.hpp"

#include <iostream>
#include <memory>

namespace segman::app {

void add_validate_command(CLI::App& app, Action& action) {
  struct Options {
    std::string scene, plan;
    bool allow_task_mismatch = false;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "validate", "check a plan against a scene: exit 0 valid, 1 invalid, 2 malformed input");
  sub->add_option("--scene", opts->scene, "task name or scene file")->required();
  sub->add_option("--plan", opts->plan, "plan JSON file")->required();
  sub->add_flag("--allow-task-mismatch", opts->allow_task_mismatch,
                "validate a plan whose task is not the scene's task name (else exit 2)");
  sub->callback([&action, opts] {
    action = [opts] {
      const Scene scene = load_task_scene(resolve_scene(opts->scene));
      const Plan plan = load_plan(opts->plan);
      if (const auto mismatch = task_mismatch(scene, plan); mismatch && !opts->allow_task_mismatch)
        throw InputError(opts->plan, "task", *mismatch + " (--allow-task-mismatch validates it anyway)");
      const ValidationResult result = validate_plan(scene, plan);
      std::cout << (result.valid ? "valid: " : "invalid: ") << result.summary << "\n";
      return result.valid ? kExitOk : kExitNegative;
    };
  });
}

}  // namespace segman::app
