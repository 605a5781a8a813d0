// validate: the independent plan validator on a plan file.
#include "commands.hpp"
#include "plan/plan_json.hpp"
#include "plan/validator.hpp"
#include "world/scene_check.hpp"

#include <iostream>
#include <memory>

namespace segman::app {

void add_validate_command(CLI::App& app, Action& action) {
  struct Options {
    std::string scene, plan;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "validate", "check a plan against a scene: exit 0 valid, 1 invalid, 2 malformed input");
  sub->add_option("--scene", opts->scene, "task name or scene file")->required();
  sub->add_option("--plan", opts->plan, "plan JSON file")->required();
  sub->callback([&action, opts] {
    action = [opts] {
      const Scene scene = load_task_scene(resolve_scene(opts->scene));
      const Plan plan = load_plan(opts->plan);
      const ValidationResult result = validate_plan(scene, plan);
      std::cout << (result.valid ? "valid: " : "invalid: ") << result.summary << "\n";
      return result.valid ? kExitOk : kExitNegative;
    };
  });
}

}  // namespace segman::app
