// Reading user-supplied files and writing output files, with every failure reported as an InputError naming the file (so a
// bad path or a broken JSON document gives exit code 2, never an escaped library exception).
#pragma once

#include "scene/scene_limits.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <string_view>

namespace segman {

/// The whole content of a regular file. InputError(file, "", problem) when it does not exist, is
/// not a regular file (a directory, ...), is larger than limits.max_input_bytes or cannot be
/// opened.
std::string read_text_file(const std::filesystem::path& path, const SceneLimits& limits = {});

/// `text` parsed as JSON, `file` naming it in errors (the rules of read_json_file).
nlohmann::json parse_json_text(std::string_view text, const std::string& file,
                               const SceneLimits& limits = {});

/// read_text_file() parsed as JSON. Every nlohmann error (syntax, truncation, and the
/// out_of_range "number overflow" of literals like 1e999, which is not a parse_error) becomes
/// InputError(file, "", "not valid JSON: <nlohmann's message without its exception id>"); arrays
/// and objects nested deeper than limits.max_json_depth are InputError(file, "", ...) too.
nlohmann::json read_json_file(const std::filesystem::path& path, const SceneLimits& limits = {});

/// Writes `text` to `path` (replacing it). InputError(file, "", problem) when the file cannot be
/// opened for writing (an unwritable folder, ...) or the write fails.
void write_text_file(const std::filesystem::path& path, const std::string& text);

/// Where the file `recorded` (a path written into a results file by another clone, or before
/// a folder moved) is now: `recorded` itself when it exists, else the first existing file named
/// by the longest trailing part of it (at least the folder and the file name, e.g.
/// scenes/generated/grid-000.json) under `near` or one of the few folders above it; `recorded`
/// unchanged when there is none (the caller reports it).
std::filesystem::path locate_moved_file(const std::filesystem::path& recorded,
                                        const std::filesystem::path& near);

}  // namespace segman
