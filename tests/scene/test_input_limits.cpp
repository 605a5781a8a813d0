// The size caps of SceneLimits and the work they bound: long rai parent chains are resolved
// without recursion, each cap is an InputError naming it, and a scene at a cap still loads.
#include "scene/input_error.hpp"
#include "scene/input_file.hpp"
#include "scene/rai_frames.hpp"
#include "scene/rai_graph.hpp"
#include "scene/scene_json.hpp"
#include "scene/scene_validation.hpp"
#include "scene_test_support.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace segman;
using Catch::Matchers::Contains;

namespace {

/// `n` frames c0 .. c(n-1), each the child of the one before, each 0.0625 m (exact in binary)
/// along x from its parent; `closing` makes c0 the child of the last one.
std::string chain(int n, bool closing = false) {
  const auto frame = [](int i, int parent) {
    std::string line = "c";
    line += std::to_string(i);
    if (parent >= 0) line.append(" (c").append(std::to_string(parent)).append(")");
    return line.append(" { Q:[0.0625 0 0] }\n");
  };
  std::string text = frame(0, closing ? n - 1 : -1);
  for (int i = 1; i < n; ++i) text += frame(i, i - 1);
  return text;
}

}  // namespace

TEST_CASE("a parent chain of 40,000 frames resolves without recursion", "[scene][limits][rai]") {
  const rai::FrameTree tree(rai::parse_graph(chain(40000), "chain.g"));
  // 40,000 x 0.0625 m = 2500 m, every partial sum exact.
  CHECK(tree.world_pose(tree.find("c39999")).translation().x() == 2500.0);
  CHECK(tree.world_pose(tree.find("c19999")).translation().x() == 1250.0);
  CHECK(tree.pose_in(tree.find("c39999"), tree.find("c39997")).translation().x() == 0.125);
  CHECK(tree.pose_in(tree.find("c39999"), tree.find("c0")).translation().x() == 2499.9375);
}

TEST_CASE("a parent cycle through 40,000 frames is found", "[scene][limits][rai]") {
  REQUIRE_THROWS_WITH(rai::FrameTree(rai::parse_graph(chain(40000, true), "cycle.g")),
                      Contains("cycle.g: frame 'c0': its parent chain is a cycle"));
}

TEST_CASE("rai frame cap: counted after Include, named in the error", "[scene][limits][rai]") {
  SceneLimits limits;
  limits.max_rai_frames = 3;
  CHECK(rai::parse_graph("a {}\nb {}\nc {}\n", "ok.g", limits).size() == 3);
  REQUIRE_THROWS_WITH(rai::parse_graph("a {}\nb {}\nc {}\nd {}\n", "big.g", limits),
                      Contains("big.g: line 4: more than 3 frames (SceneLimits::max_rai_frames)"));
}

TEST_CASE("input file cap: larger files are refused before they are read", "[scene][limits]") {
  SceneLimits limits;
  const auto file = test::test_data("scene/minimal.json");
  const auto bytes = std::filesystem::file_size(file);
  limits.max_input_bytes = bytes;
  CHECK(read_text_file(file, limits).size() == bytes);
  limits.max_input_bytes = bytes - 1;
  REQUIRE_THROWS_WITH(read_text_file(file, limits),
                      Contains(std::to_string(bytes) + " bytes, more than the " +
                               std::to_string(bytes - 1) +
                               " an input file may have (SceneLimits::max_input_bytes)"));
}

TEST_CASE("wall, body and part caps: at the cap a scene passes, one more is named",
          "[scene][limits]") {
  const Scene scene = load_scene(test::test_data("scene/minimal.json"));  // 2 walls, 2 bodies, 3 parts
  SceneLimits limits;
  limits.max_walls = 2;
  limits.max_bodies = 2;
  limits.max_parts = 3;
  CHECK_NOTHROW(validate_scene(scene, "minimal.json", limits));
  limits.max_walls = 1;
  REQUIRE_THROWS_WITH(validate_scene(scene, "minimal.json", limits),
                      "minimal.json: walls: 2 walls, more than the 1 a scene may have "
                      "(SceneLimits::max_walls)");
  limits.max_walls = 2;
  limits.max_bodies = 1;
  REQUIRE_THROWS_WITH(validate_scene(scene, "minimal.json", limits),
                      Contains("bodies: 2 bodies, more than the 1 a scene may have"));
  limits.max_bodies = 2;
  limits.max_parts = 2;
  REQUIRE_THROWS_WITH(validate_scene(scene, "minimal.json", limits),
                      Contains("bodies: 3 body parts, more than the 2 a scene may have"));
}

TEST_CASE("scene text must be UTF-8: a JSON scene cannot hold anything else", "[scene][limits]") {
  // A rai frame name is raw bytes; saving such a scene made the JSON writer throw (fuzz_rai).
  Scene scene = load_scene(test::test_data("scene/minimal.json"));
  const std::string first_wall = scene.walls.at(0).name;
  for (const char* good : {"caf\xC3\xA9", "\xE2\x82\xAC", "\xF0\x9F\x98\x80"}) {
    scene.walls[0].name = good;
    CHECK_NOTHROW(validate_scene(scene, "s.json"));
  }
  // A lone continuation byte, a truncated sequence, an overlong '/', a surrogate, past U+10FFFF.
  for (const char* bad : {"w\x90", "w\xC3", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80"}) {
    scene.walls[0].name = bad;
    REQUIRE_THROWS_WITH(validate_scene(scene, "s.json"), Contains("s.json: walls[0].name: not valid UTF-8: '"));
  }
  scene.walls[0].name = first_wall;
  scene.paper_name = "Maze \xFF";
  REQUIRE_THROWS_WITH(validate_scene(scene, "s.json"), "s.json: paper_name: not valid UTF-8: 'Maze \\xff'");
}
