// libFuzzer harness: the scene JSON loader, and the save/load round trip of what it accepts.
// Every input either loads or is an InputError; a loaded scene saves to text that loads back to
// the same text (docs/testing.md, "Fuzzing"). Anything else (another exception, a sanitizer
// report, a round trip that differs) is a crash.
#include "scene/input_error.hpp"
#include "scene/input_file.hpp"
#include "scene/scene_json.hpp"
#include "scene_round_trip.hpp"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  segman::Scene scene;
  try {
    scene = segman::parse_scene(segman::parse_json_text(text, "fuzz.json"), "fuzz.json");
  } catch (const segman::InputError&) {
    return 0;
  }
  segman::fuzz::check_scene_round_trip(scene, "fuzz_scene");
  return 0;
}
