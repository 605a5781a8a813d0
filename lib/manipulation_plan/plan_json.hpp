// The JSON plan format (format_version 1): how planners hand plans to the validator and to users.
//
//   {
//     "format_version": 1,
//     "task": "corner", "planner": "segman", "seed": 7, "planning_time_s": 0.62,
//     "pnp_count": 2,                                  // written for readers; checked on load
//     "segments": [
//       {"kind": "transit",  "agent_path": [[0, 0], [1.6, -1.0], [1.6, -1.25]]},
//       {"kind": "transfer", "object": "obj", "offset": [0, -0.35],
//        "agent_path": [[1.6, -1.25], [0, 0.35]]}
//     ]
//   }
//
// Units are metres, world frame. A transit has only `kind` and `agent_path`; a transfer also names
// the carried `object` and its `offset` (object origin minus agent position, constant while
// carried). Every `agent_path` has at least one point. Whether a plan is valid is never stored:
// it is recomputed by plan/validator.hpp from the scene. Unknown keys are rejected so that a typo
// ("agent_pth") is an error rather than a silently empty plan.
//
// Doubles are written in the shortest form that parses back to the same bits, so
// load(save(plan)) == plan exactly.
#pragma once

#include "manipulation_plan/plan.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace segman {

/// Reads a plan from parsed JSON. Throws InputError("FILE: FIELD: problem") on malformed input,
/// FIELD being a JSON path such as `segments[2].agent_path[5][1]`: missing or mistyped fields,
/// unsupported format_version, unknown keys, NaN/Inf or absurd magnitudes (beyond
/// Plan::kMaxCoordinate), an empty agent_path, an unknown segment kind, a transfer without
/// object/offset, a transit with one,
/// or a pnp_count that disagrees with the segments.
Plan parse_plan(const nlohmann::json& json, const std::string& file);

/// Reads and parses a plan file; also throws InputError when the file cannot be read, is not
/// JSON (truncated, empty, ...) or nests deeper than SceneLimits::max_json_depth.
Plan load_plan(const std::filesystem::path& file);

/// The JSON form of `plan` (pnp_count included). Throws std::invalid_argument if the plan holds a
/// NaN/Inf coordinate: JSON cannot represent it and the file could not be read back.
nlohmann::json plan_to_json(const Plan& plan);

/// Writes plan_to_json(plan) as compact one-line JSON. Throws InputError if the file cannot be
/// written.
void save_plan(const Plan& plan, const std::filesystem::path& file);

}  // namespace segman
