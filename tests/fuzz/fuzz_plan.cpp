// libFuzzer harness: the plan JSON loader, and the save/load round trip of what it accepts.
// Every input either loads or is an InputError; a loaded plan written as JSON loads back to the
// same JSON. Anything else (another exception, a sanitizer report, a differing round trip) is a
// crash.
#include "manipulation_plan/plan_json.hpp"
#include "scene/input_error.hpp"
#include "scene/input_file.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  segman::Plan plan;
  try {
    plan = segman::parse_plan(segman::parse_json_text(text, "fuzz.json"), "fuzz.json");
  } catch (const segman::InputError&) {
    return 0;
  }
  const std::string saved = segman::plan_to_json(plan).dump();
  const segman::Plan reloaded =
      segman::parse_plan(segman::parse_json_text(saved, "saved.json"), "saved.json");
  if (segman::plan_to_json(reloaded).dump() != saved) {
    std::fprintf(stderr, "fuzz_plan: save/load/save differs for\n%s\n", saved.c_str());
    std::abort();
  }
  return 0;
}
