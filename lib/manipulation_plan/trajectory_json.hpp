// The timed-trajectory file: the addition to the plan format that carries a plan's timed
// trajectory (manipulation_plan/trajectory.hpp). It is a file of its own beside the plan,
// PLAN.trajectory.json for PLAN.json, so that every reader of the plan format (which rejects
// unknown keys) reads the plan unchanged and ignores the trajectory.
//
//   {
//     "format": "segman-timed-trajectory", "format_version": 1,
//     "task": "corner", "duration_s": 31.4,
//     "limits": {"agent_speed_mps": 0.5, "agent_acceleration_mps2": 0.5,
//                "carrying_speed_mps": 0.25, "carrying_acceleration_mps2": 0.25,
//                "bend_deviation_m": 0.001},
//     "segments": [
//       {"duration_s": 6.1, "samples": [[0, 0, 0], [0.1, 0.0025, 0], ...]},            // transit: t, x, y
//       {"duration_s": 9.0, "samples": [[0, 1.6, -1.25, 1.6, -1.6], ...]}             // transfer: t, x, y, body x, body y
//     ]
//   }
//
// Times in seconds from the start of each segment (every segment starts and ends at rest),
// positions in metres, world frame; one entry per plan segment, in plan order.
#pragma once

#include "manipulation_plan/trajectory.hpp"

#include <filesystem>
#include <string>

namespace segman {

/// Where the trajectory of the plan file `plan` goes: its name with ".json" replaced by
/// ".trajectory.json" (or that appended).
std::filesystem::path trajectory_file_for(const std::filesystem::path& plan);

/// Writes the timed trajectory of `plan` (for `task`) under `parameters`. InputError if the file
/// cannot be written.
void save_trajectory(const TimedPlan& timed, const std::string& task, const TrajectoryParameters& parameters,
                     const std::filesystem::path& file);

/// What a trajectory file holds.
struct TrajectoryFile {
  std::string task;
  TrajectoryParameters parameters;  ///< the limits it was made under (sample_period_s not stored)
  TimedPlan timed;
};
/// Reads a trajectory file; InputError("FILE: FIELD: problem") on malformed input (wrong format
/// or version, missing or mistyped fields, a sample that is not 3 or 5 finite numbers).
TrajectoryFile load_trajectory(const std::filesystem::path& file);

}  // namespace segman
