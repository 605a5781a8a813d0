// libFuzzer harness: the rai .g importer (parser, frame tree, scene checks). The input is written
// to a file of its own in a private temporary folder (the importer reads files: Include
// directives resolve next to it) and imported with the default options; it either imports or is
// an InputError, and an imported scene passes the scene JSON save/load round trip. Anything else
// is a crash.
#include "scene/input_error.hpp"
#include "scene/input_file.hpp"
#include "scene/rai_import.hpp"
#include "scene/scene_json.hpp"
#include "scene_round_trip.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

/// This process's folder: created once, removed at exit (a crash leaves it, with the input).
/// Never destroyed, so that the exit handler can still name it.
const std::filesystem::path& input_dir() {
  static const auto* dir = [] {
    const auto* d = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                              ("segman-fuzz-rai-" + std::to_string(getpid())));
    std::filesystem::create_directories(*d);
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(input_dir(), ignored);
    });
    return d;
  }();
  return *dir;
}

std::filesystem::path input_file() { return input_dir() / "input.g"; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = input_file();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  segman::RaiImportOptions options;
  options.task = "fuzz";
  segman::Scene scene;
  try {
    scene = segman::import_rai(file, options);
  } catch (const segman::InputError&) {
    return 0;
  }
  segman::fuzz::check_scene_round_trip(scene, "fuzz_rai");
  return 0;
}
