// A run folder's manifest names every task's scene file as it was given, often an absolute path
// of the clone it was made in: locate_moved_file finds the file again in another clone.
#include "scene/input_file.hpp"

#include <catch2/catch.hpp>

#include <fstream>

namespace fs = std::filesystem;
using segman::locate_moved_file;

namespace {

/// A fresh, empty folder under the system's temporary directory.
fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void touch(const fs::path& file) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "{}\n";
}

}  // namespace

TEST_CASE("moved file: a scene file of another clone is found by the end of its path",
          "[scene]") {
  const fs::path clone = fresh_folder("segman-manifest-test");
  const fs::path run_dir = clone / "results" / "a-run";
  fs::create_directories(run_dir);
  touch(clone / "scenes" / "generated" / "grid-000.json");
  // The same folder and name nearer the run folder: a shorter tail, so not taken.
  touch(clone / "results" / "generated" / "grid-000.json");

  const fs::path recorded = "/nonexistent-clone/work/scenes/generated/grid-000.json";
  CHECK(locate_moved_file(recorded, run_dir) == clone / "scenes" / "generated" / "grid-000.json");
  // A file that is where the manifest says is taken as it is.
  CHECK(locate_moved_file(clone / "results" / "generated" / "grid-000.json", run_dir) ==
        clone / "results" / "generated" / "grid-000.json");
  // Nothing with the same folder and name: the recorded path comes back (the caller reports it).
  const fs::path gone = "/nonexistent-clone/work/scenes/generated/grid-999.json";
  CHECK(locate_moved_file(gone, run_dir) == gone);
  fs::remove_all(clone);
}
