// manifest.json of a run folder: what was run (the protocol, enough to resume or reproduce it),
// how (command line, build, machine) and when. The first session's fields are at the top level;
// each `--resume` appends its own session to "resumes".
//
//   {"format_version": 2, "command_line": "segman_bench --all --repeats 10",
//    "seed": 1, "seed_rule": "...", "repeats": 10, "timeout_s": 1000, "shard": "1/1",
//    "plan_shortening": true,                      (every variant shortens: a summary)
//    "planners": ["segman", "segman-slsqp"],
//    "planner_variants": [{"name": "segman-slsqp", "planner": "segman",
//                          "overrides": {"komo": {"solver": "slsqp"}},
//                          "parameters": {... every value ...}}],
//    "tasks": [{"task": "corner", "scene_file": "scenes/corner.json", "scene_root": "checkout",
//               "sha256": "..."}],
//    "rules": {"validator_tolerances": {...}, "world": {...}},
//    "runs": 150, "jobs": 2, "git_commit": "...", "git_dirty": false, "compiler": "GNU 12.2.0",
//    "build_type": "Release", "build": {"cxx_flags": "...", "libraries": {"ompl": "1.5.2", ...}},
//    "machine": {"hostname": "...", "cores": 2, "cpu_model": "..."},
//    "start_time": "2025-01-01T12:00:00+0100", "end_time": "...", "interrupted": false,
//    "resumes": []}
//
// No absolute path of the machine: a scene inside the checkout is recorded relative to it
// ("scene_root": "checkout"), any other relative to the run folder ("run_folder"). Format 1
// manifests (absolute scene paths, no variants, no hashes) are still read.
#pragma once

#include "benchmark/external_planner.hpp"
#include "benchmark/planner_variant.hpp"
#include "benchmark/protocol_parameters.hpp"
#include "benchmark/run_list.hpp"
#include "planner/plan_shortening.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace segman::benchmark {

/// What defines the protocol's run list; a resume reads it back.
struct ProtocolConfig {
  struct Task {
    std::string task;
    std::filesystem::path scene_file;
    /// SHA-256 of the scene file's content (sha256.hpp) when the protocol started; empty in a
    /// format 1 manifest.
    std::string sha256;
  };
  std::vector<Task> tasks;
  /// The planners, each a variant (planner_variant.hpp); runs.csv names them by variant name.
  std::vector<PlannerVariant> variants;
  int repeats = ProtocolParameters{}.repeats;
  std::uint64_t base_seed = ProtocolParameters{}.base_seed;
  double timeout_s = ProtocolParameters{}.timeout_s;
  Shard shard;
  /// The definitions of the external planners (external_planner.hpp), run after the variants;
  /// in the manifest as "external_planners" (absent when there is none).
  std::vector<ExternalPlanner> external_planners;
  /// The clearance margin of the shortening and of the path bound, metres (`--clearance`;
  /// PlanShorteningParameters::clearance_m). A manifest written before the margin existed says
  /// nothing: its plans kept none, and it reads as 0.
  double clearance_m = PlanShorteningParameters{}.clearance_m;

  std::vector<std::string> task_names() const;
  std::vector<std::string> planner_names() const;
  std::vector<RunSpec> run_list() const;
};

/// One invocation of the runner: its command line, the build and machine it ran on, its times.
struct Session {
  std::vector<std::string> argv;
  int jobs = 1;
  std::string git_commit = "unknown";
  bool git_dirty = false;
  std::string compiler, build_type;
  std::string hostname, cpu_model;
  int cores = 0;
  std::string start_time, end_time;
  bool interrupted = false;

  /// A session starting now: build facts from compile definitions, git from `git rev-parse`
  /// on the source tree at run time ("unknown" when that fails), machine from /proc/cpuinfo.
  static Session starting_now(std::vector<std::string> argv, int jobs);
};

/// The local time now through strftime `format`.
std::string local_time_now(const char* format);
/// Local time as ISO 8601 with offset, e.g. "2025-01-01T12:00:00+0100".
inline std::string iso_time_now() { return local_time_now("%Y-%m-%dT%H:%M:%S%z"); }

class Manifest {
 public:
  /// A new manifest for `protocol`, first session `session`, of the run folder `run_dir`
  /// (scene paths are written relative to the checkout or to it). Every variant is configured
  /// (configure_planner) for its effective parameters: InputError on a bad override.
  Manifest(const ProtocolConfig& protocol, const Session& session,
           const std::filesystem::path& run_dir);
  /// Reads `path`; InputError when missing or malformed. A task's scene file that is not where
  /// the manifest says (a run folder in another clone or moved) is looked up by the end of its
  /// path under the folders above the manifest (locate_moved_file).
  static Manifest load(const std::filesystem::path& path);
  /// The same from `json`, already read from `path` (named in errors).
  static Manifest from_json(nlohmann::ordered_json json, const std::filesystem::path& path);

  const ProtocolConfig& protocol() const { return protocol_; }
  /// InputError naming the manifest and the task when a scene file's content no longer has the
  /// recorded SHA-256 (a resume would mix runs of two scenes). Tasks without a hash pass.
  void check_scene_hashes(const std::filesystem::path& path) const;
  /// Appends a resume session.
  void add_resume(const Session& session);
  /// Sets end_time and interrupted on the latest session.
  void end_session(const std::string& end_time, bool interrupted);
  /// Writes atomically.
  void save(const std::filesystem::path& path) const;
  const nlohmann::ordered_json& json() const { return json_; }

 private:
  Manifest() = default;
  ProtocolConfig protocol_;
  nlohmann::ordered_json json_;
};

}  // namespace segman::benchmark
