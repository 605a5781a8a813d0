// A generated suite on disk: one scene file per scene (<task>.json) and the folder's task index
// (index.json, scene/task_index.hpp), so that the protocol runs it like the 15 tasks
// (`segman_bench --suite DIR`). Several families go into one folder by calling write_suite once
// per family: each call appends its scenes to the index.
#pragma once

#include "generator/generator_parameters.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace segman::generator {

struct SuiteOutcome {
  std::vector<std::string> written;  ///< task names, in index order
  int failed_index = -1;             ///< the scene that could not be certified, or -1
  std::string why;                   ///< ... and why
  bool complete() const { return failed_index < 0; }
};

/// The folder of a suite that holds the witness plans of its clutter scenes (the certificate:
/// `segman_bench validate --scene DIR/T.json --plan DIR/witnesses/T.json`).
inline constexpr const char* kWitnessFolder = "witnesses";
/// Where the witness of scene `task` of the suite `dir` is written.
std::filesystem::path witness_file(const std::filesystem::path& dir, const std::string& task);

/// Generates and writes every scene of `p` into `dir` (created if missing). Before anything is
/// written: InputError when a scene name would clash with one in the index or a file in `dir`.
/// A scene with a witness (the clutter family) gets it written to witness_file(dir, task).
/// The index is rewritten after each scene, so a stopped run keeps what it made. A scene that
/// cannot be certified within its attempts stops the suite there (nothing weaker is written).
/// `progress(index, task)` is called after each scene. `jobs` scenes are made at once (threads);
/// the files and the index are the same whatever `jobs` is.
SuiteOutcome write_suite(const std::filesystem::path& dir, const GenerationParameters& p,
                         const std::function<void(int, const std::string&)>& progress = {}, int jobs = 1);

}  // namespace segman::generator
