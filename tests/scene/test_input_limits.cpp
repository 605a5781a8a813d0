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

TEST_CASE("rai node cap: every node counts, at every level and in every included file",
          "[scene][limits][rai]") {
  SceneLimits limits;
  limits.max_rai_nodes = 5;
  // a, its attribute b, and c with the two keys of its logical subgraph: five nodes.
  CHECK(rai::parse_graph("a { b }\nc { logical:{ d } }\n", "ok.g", limits).size() == 2);
  REQUIRE_THROWS_WITH(
      rai::parse_graph("a { b }\nc { logical:{ d e } }\n", "big.g", limits),
      "big.g: line 2: more than 5 nodes in the file and its includes (SceneLimits::max_rai_nodes)");
  // a, b, the Include line and c in both.g (parsed first), then p and q in part.g: six nodes.
  test::ScratchDir dir;
  dir.write("part.g", "p { q }\n");
  const auto both = dir.write("both.g", "a { b }\nInclude: <part.g>\nc\n");
  limits.max_rai_nodes = 6;
  CHECK(rai::read_graph_file(both, limits).size() == 3);
  limits.max_rai_nodes = 5;
  REQUIRE_THROWS_WITH(rai::read_graph_file(both, limits),
                      Contains("part.g: line 1: more than 5 nodes in the file and its includes"));
}

TEST_CASE("rai byte cap: an import reads at most max_input_bytes in all its files",
          "[scene][limits][rai]") {
  test::ScratchDir dir;
  const std::string part_text = "p { q }\n";  // 8 bytes
  dir.write("part.g", part_text);
  const std::string main_text = "Include: <part.g>\nInclude: <part.g>\n";  // 36 bytes
  const auto main = dir.write("main.g", main_text);
  SceneLimits limits;
  limits.max_input_bytes = main_text.size() + 2 * part_text.size();
  CHECK(rai::read_graph_file(main, limits).size() == 2);
  limits.max_input_bytes -= 1;
  REQUIRE_THROWS_WITH(rai::read_graph_file(main, limits),
                      Contains("main.g: line 2: Include of 'part.g' makes more than 51 bytes in all "
                               "(SceneLimits::max_input_bytes)"));
}

TEST_CASE("JSON depth cap: checked in a pass of its own, before or after a syntax error",
          "[scene][limits]") {
  SceneLimits limits;
  limits.max_json_depth = 3;
  CHECK(parse_json_text("[[[1]]]", "ok.json", limits).dump() == "[[[1]]]");
  REQUIRE_THROWS_WITH(parse_json_text("[[[[1]]]]", "deep.json", limits),
                      "deep.json: arrays and objects nested more than 3 levels deep "
                      "(SceneLimits::max_json_depth)");
  // Whichever comes first in the text is reported.
  REQUIRE_THROWS_WITH(parse_json_text("[[[[1]]]] x", "deep.json", limits),
                      Contains("nested more than 3 levels deep"));
  REQUIRE_THROWS_WITH(parse_json_text("[1,,[[[[1]]]]]", "bad.json", limits),
                      Contains("bad.json: not valid JSON: parse error at line 1, column 4"));
  REQUIRE_THROWS_WITH(parse_json_text("[1e999]", "big.json", limits),
                      "big.json: not valid JSON: number overflow parsing '1e999'");
  // An array of many objects, which nlohmann's callback parser walks once per object.
  std::string many = "[";
  for (int i = 0; i < 100000; ++i) many += i ? ",{\"k\":[0]}" : "{\"k\":[0]}";
  many += "]";
  CHECK(parse_json_text(many, "many.json").size() == 100000);
}
