// External planners: any program, in any language, run by the protocol under the same rules as the
// built-in planners (docs/external-planners.md is the contract as a user reads it).
//
// Definition: a name (what runs.csv, the tables and the file names say), a shell command, a
// description, a working folder and extra environment variables. Given on the command line as
// `--planner exec:NAME=COMMAND` or in a planners file (`--planners FILE.json`):
//   {"planners": [{"name": "lattice", "command": "python3 lattice.py",
//                  "description": "...", "working_dir": ".", "environment": {"K": "V"},
//                  "scene_format": "json"}]}
// (only `name` and `command` are required; a relative working_dir is relative to the file's
// folder, and the file's folder is the default). scene_format "rai" hands the planner the scene
// as a rai .g file written by export-rai (scene/rai_export.hpp) where the scene can be written so,
// else its JSON file.
//
// Per run the runner executes, in the working folder, with the runner's environment plus the
// planner's,
//   /bin/sh -c 'COMMAND "$@"' sh --scene SCENE.json --seed S --timeout T --plan-out PLAN.json
// so COMMAND may hold arguments of its own. Its exit says what it claims: 0 a plan (in PLAN.json,
// validated like a built-in planner's), 1 not solved (the last line it printed is the reason),
// anything else or a signal a crash (run_judgement.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace segman::benchmark {

struct ExternalPlannerParameters {
  /// Largest file an external planner's process may write (RLIMIT_FSIZE, bytes; its log
  /// included): a runaway writer gets SIGXFSZ (a crash) instead of filling the disk. This
  /// project's choice: 4x the plan reader's bound (SceneLimits::max_input_bytes, 16 MiB), far
  /// above any plan (the largest committed ones are a few hundred KiB).
  std::uint64_t max_file_bytes = std::uint64_t{64} << 20;
  /// Longest planner name: it is part of every run's file names.
  std::size_t max_name_length = 64;
  /// The shell that runs COMMAND (POSIX, present on every Debian system).
  const char* shell = "/bin/sh";
};

/// The scene file an external planner is given.
enum class SceneFormat {
  Json,  ///< the task's scene file (formats.md, "Scenes")
  Rai,   ///< a rai .g file written by export-rai; the JSON file where the scene cannot be exported
};

/// "json" / "rai".
std::string to_string(SceneFormat format);
/// "json" or "rai"; InputError(where, field, ...) otherwise.
SceneFormat parse_scene_format(const std::string& text, const std::string& where, const std::string& field);

struct ExternalPlanner {
  std::string name;
  std::string command;
  std::string description;
  std::filesystem::path working_dir;               ///< absolute
  std::map<std::string, std::string> environment;  ///< added to the runner's environment
  SceneFormat scene_format = SceneFormat::Json;

  /// As recorded in manifest.json (and read back by a resume).
  nlohmann::ordered_json to_json() const;
  /// InputError(file, "external_planners[i]...", ...) on a malformed entry.
  static ExternalPlanner from_json(const nlohmann::json& json, const std::string& file,
                                   const std::string& field);
  bool operator==(const ExternalPlanner&) const = default;
};

/// Whether `text` is an `exec:NAME=COMMAND` item of --planner.
bool is_exec_planner(const std::string& text);
/// Parses `exec:NAME=COMMAND`; the working folder is the current one. InputError("--planner",
/// ...) on an empty or ill-formed name or an empty command.
ExternalPlanner parse_exec_planner(const std::string& text);
/// Reads a planners file. InputError(file, field, ...) on any violation (unknown key, missing
/// name or command, a name twice, a working folder that does not exist).
std::vector<ExternalPlanner> load_planners_file(const std::filesystem::path& file);

/// Checks a planner name: 1 to max_name_length characters of [A-Za-z0-9_.-], not starting with
/// '.' or '-', and not `all`. InputError(where, field, ...) otherwise.
void check_planner_name(const std::string& name, const std::string& where, const std::string& field);

/// The argv of one run (absolute paths, so the working folder does not matter).
std::vector<std::string> external_command(const ExternalPlanner& planner,
                                          const std::filesystem::path& scene_file,
                                          std::uint64_t seed, double timeout_s,
                                          const std::filesystem::path& plan_out);

}  // namespace segman::benchmark
