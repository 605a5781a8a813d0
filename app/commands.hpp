// The subcommands of segman_bench. Each add_* registers its options on `app` and, when the
// subcommand is given, sets `action` to the code that runs it. An action returns the process exit
// code: 0 success, 1 a negative but valid answer (plan invalid, not solved), 2 bad input.
#pragma once

#include "planner/plan_shortening.hpp"
#include "benchmark/planner_variant.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace segman::app {

using Action = std::function<int()>;

/// The whole command line: parses argv, runs the subcommand, returns the exit code. main() of
/// segman_bench is only this; the tests' diagnostic build registers its test planners first.
int run_command_line(int argc, char** argv);

/// Exit codes shared by every command.
enum ExitCode : int { kExitOk = 0, kExitNegative = 1, kExitBadInput = 2 };

/// Where `--scene NAME` looks: $SEGMAN_SCENES_DIR, else <exe>/../scenes, else the source tree's.
std::filesystem::path scenes_directory();
/// A catalogue of tasks: the folder of their scene files and their names in order.
struct Catalogue {
  std::filesystem::path dir;
  std::vector<std::string> tasks;
};
/// `suite` empty: the 15 tasks of Table I (scenes_directory()); otherwise a generated suite, its
/// folder or its index.json. InputError when there is no index.
Catalogue load_catalogue(const std::string& suite = "");
/// A scene argument is a file path (it exists, or it names a .json) or a task name in the
/// catalogue (default: the 15 tasks). Throws InputError for an unknown task, listing known ones.
std::filesystem::path resolve_scene(const std::string& name_or_file,
                                    const std::string& option = "--scene",
                                    const Catalogue* catalogue = nullptr);
/// The task files in Table I order (scenes/index.json).
std::vector<std::string> task_names();

void add_list_option(CLI::App& app, Action& action);
void add_import_rai_command(CLI::App& app, Action& action);
/// `export-rai SCENE --out FILE.g` (cmd_scene.cpp).
void add_export_rai_command(CLI::App& app, Action& action);
void add_inspect_command(CLI::App& app, Action& action);
/// `transform --scene S --rotate DEG [--mirror] [--shift DX,DY] --out S2` (cmd_scene.cpp).
void add_transform_command(CLI::App& app, Action& action);
void add_validate_command(CLI::App& app, Action& action);
/// `generate --family F --count N --seed S --out DIR ...`: a procedural suite (cmd_generate.cpp).
void add_generate_command(CLI::App& app, Action& action);

/// --seed, --timeout, --planner, --no-shortening: shared by the single run (--scene) and the
/// protocol (--all ...).
/// Registered once on the top-level app by add_planning_options (cmd_run.cpp); the option
/// pointers let the protocol tell given flags from defaults.
struct PlanningOptions {
  std::uint64_t seed = 0;
  double timeout_s = 0.0;
  std::string planner;
  bool no_shortening = false;  ///< solved plans keep their paths (= --set shortening.enabled=false)
  std::vector<std::string> sets;  ///< --set KEY=VALUE, for every planner
  std::string params_file;        ///< --params FILE.json, for every planner
  std::string variants_file;      ///< --variants FILE.json, more planners
  /// The clearance margin, metres (PlanShorteningParameters::clearance_m; --clearance).
  double clearance_m = PlanShorteningParameters{}.clearance_m;
  CLI::Option* seed_option = nullptr;
  CLI::Option* timeout_option = nullptr;
  CLI::Option* planner_option = nullptr;
  CLI::Option* no_shortening_option = nullptr;
  CLI::Option* clearance_option = nullptr;
  CLI::Option* set_option = nullptr;
  CLI::Option* params_option = nullptr;
  CLI::Option* variants_option = nullptr;
};
std::shared_ptr<PlanningOptions> add_planning_options(CLI::App& app);
/// The planner variants of --planner and --variants, each with the --params, --set and
/// --no-shortening overrides under its own (InputError naming the key and its source).
std::vector<benchmark::PlannerVariant> planning_variants(const PlanningOptions& planning);
/// `params [--planner NAME] [--describe]`: the effective parameters as JSON (cmd_run.cpp).
void add_params_command(CLI::App& app, Action& action,
                        std::shared_ptr<const PlanningOptions> planning);
/// `--scene NAME_OR_FILE [--plan-out FILE]`: one planning run (cmd_run.cpp).
void add_run_option(CLI::App& app, Action& action, std::shared_ptr<const PlanningOptions> planning);
/// `--all | --suite | --tasks | --filter | --resume` with --repeats, --jobs, --out, --shard: the benchmark
/// protocol (cmd_protocol.cpp). Register after add_run_option (it excludes --scene).
void add_protocol_options(CLI::App& app, Action& action,
                          std::shared_ptr<const PlanningOptions> planning);
/// `table DIR... [--out DIR]`: rebuild or merge the tables of run folders (cmd_protocol.cpp).
void add_table_command(CLI::App& app, Action& action);

}  // namespace segman::app
