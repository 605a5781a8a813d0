// The check both scene harnesses make of an accepted scene: it saves to text that loads back to
// the same text (scene_json.hpp promises save/load/save is byte-identical). Aborts otherwise, which
// libFuzzer reports as a crash with the input.
#pragma once

#include "scene/input_file.hpp"
#include "scene/scene_json.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace segman::fuzz {

inline void check_scene_round_trip(const Scene& scene, const char* harness) {
  const std::string saved = scene_to_text(scene);
  const Scene reloaded = parse_scene(parse_json_text(saved, "saved.json"), "saved.json");
  if (scene_to_text(reloaded) != saved) {
    std::fprintf(stderr, "%s: save/load/save differs for\n%s\n", harness, saved.c_str());
    std::abort();
  }
}

}  // namespace segman::fuzz
