// Search dumps: the loose reader, its errors, and the LOG and forest pictures of a hand-made
// dump whose geometry is worked out by hand.
//
// The LOG: window [0, 2] x [0, 2]; red: the square [0.2, 0.6]^2; blue: [1.0, 1.8]^2 with the hole
// [1.3, 1.5]^2; one candidate at (0.5, 1.5). Without a scene panel the window's top-left corner
// is at pixel (margin, margin + header) and the world point (x, y) at
//   (margin + 150 x, margin + header + 150 (2 - y))   (LogStyle: 150 px/m, margin 12, header 52).
#include "plot/search_dump.hpp"
#include "plot/search_pictures.hpp"
#include "plot_test_support.hpp"
#include "scene/input_error.hpp"

#include <catch2/catch.hpp>

using namespace segman;
using namespace segman::plot;
using segman::plot_test::describe;
using segman::plot_test::near_colour;

namespace {

constexpr const char* kDump = R"({
  "task": "hand-made", "seed": 5, "unknown_field": [1, 2, 3],
  "searches": [{
    "blocked": "type1",
    "trees": [{"id": 10, "object_set": ["obj1"], "cluster": 0, "subset_score": 1.0},
              {"id": 11, "object_set": ["obj1", "obj2"]}],
    "nodes": [
      {"id": 0, "tree": 10, "parent": null, "score": 0.5, "visits": 2, "expanded": true},
      {"id": 1, "tree": 10, "parent": 0, "score": 0.9, "expanded": true,
       "relocation": {"object": "obj1", "from": [0.4, 0.4], "to": [1.0, 0.4]}},
      {"id": 2, "tree": 10, "parent": 0, "score": 0.2},
      {"id": 3, "tree": 10, "parent": 1, "score": 1.0, "solution": true,
       "configuration": {"agent": [1.5, 0.5], "bodies": {"obj1": [1.2, 0.4]}},
       "logs": [{"object": "obj1", "purpose": "score",
                 "window": {"min": [0, 0], "max": [2, 2]},
                 "red": [[[0.2, 0.2], [0.6, 0.2], [0.6, 0.6], [0.2, 0.6]]],
                 "blue": [{"outer": [[1.0, 1.0], [1.8, 1.0], [1.8, 1.8], [1.0, 1.8]],
                           "holes": [[[1.3, 1.3], [1.3, 1.5], [1.5, 1.5], [1.5, 1.3]]]}],
                 "areas": {"red": 0.16, "green": 3.28, "blue": 0.6},
                 "candidates": [[0.5, 1.5]]}]},
      {"id": 4, "tree": 11, "score": 0.1}
    ]
  }]
})";

SearchDump dump_from(const std::string& text, segman::plot_test::ScratchDir& dir) {
  dir.write("dump.json", text);
  return read_search_dump(dir.path / "dump.json");
}

}  // namespace

TEST_CASE("search dump: fields read, ids resolved to indices, unknown fields ignored") {
  segman::plot_test::ScratchDir dir("dump");
  const SearchDump dump = dump_from(kDump, dir);
  CHECK(dump.task == "hand-made");
  CHECK(dump.seed == 5u);
  REQUIRE(dump.searches.size() == 1);
  const DumpSearch& s = dump.searches[0];
  CHECK(s.blocked == "type1");
  REQUIRE(s.trees.size() == 2);
  CHECK(object_set_label(s.trees[1].object_set) == "{obj1, obj2}");
  REQUIRE(s.nodes.size() == 5);
  CHECK(s.nodes[0].parent == -1);
  CHECK(s.nodes[3].parent == 1);
  CHECK(s.nodes[4].tree == 1);  // tree id 11 is the second tree
  CHECK(s.nodes[0].visits == 2);
  CHECK(s.nodes[3].solution);
  REQUIRE(s.nodes[3].logs.size() == 1);
  const DumpLog& log = s.nodes[3].logs[0];
  CHECK(log.red.size() == 1);
  REQUIRE(log.blue.size() == 1);
  CHECK(log.blue[0].holes.size() == 1);
  CHECK(log.green_area == 3.28);
  CHECK(s.nodes[3].configuration->bodies.at("obj1") == Vec2(1.2, 0.4));
}

TEST_CASE("search dump: a single search at the top level is read as one search") {
  segman::plot_test::ScratchDir dir("single");
  const SearchDump dump = dump_from(R"({"nodes": [{"id": 0, "tree": 0, "score": 1}]})", dir);
  REQUIRE(dump.searches.size() == 1);
  CHECK(dump.searches[0].trees.size() == 1);  // made up from the node's tree id
}

TEST_CASE("search dump: malformed dumps are input errors naming the JSON path") {
  segman::plot_test::ScratchDir dir("bad");
  const auto error = [&](const std::string& text) {
    try {
      dump_from(text, dir);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error(R"({"nodes": [{"id": 0, "tree": 0}]})"),
             Catch::Contains("search.nodes[0].score: missing"));
  CHECK_THAT(error(R"({"nodes": [{"id": 0, "tree": 0, "score": "high"}]})"),
             Catch::Contains("search.nodes[0].score: not a number"));
  CHECK_THAT(error(R"({"nodes": [{"id": 0, "tree": 0, "score": 1, "parent": 7}]})"),
             Catch::Contains("search.nodes[0].parent: no other node has id 7"));
  CHECK_THAT(error(R"({"nodes": [{"id": 0, "tree": 0, "score": 1, "parent": 1},
                                 {"id": 1, "tree": 0, "score": 1, "parent": 0}]})"),
             Catch::Contains("the parent links form a cycle"));
  CHECK_THAT(error(R"({"nodes": [{"id": 0, "tree": 0, "score": 1},
                                 {"id": 0, "tree": 0, "score": 2}]})"),
             Catch::Contains("duplicate node id 0"));
  CHECK_THAT(error(R"({"trees": [{"id": 1}], "nodes": [{"id": 0, "tree": 2, "score": 1}]})"),
             Catch::Contains("search.nodes[0].tree: no tree has id 2"));
  CHECK_THAT(error(R"({"searches": [{"nodes": [{"id": 0, "tree": 0, "score": 1,
                 "logs": [{"object": "o", "window": {"min": [0, 0], "max": [1]}}]}]}]})"),
             Catch::Contains("searches[0].nodes[0].logs[0].window.max: not a point"));
  CHECK_THAT(error("{"), Catch::Contains("not valid JSON"));
}

TEST_CASE("LOG selection: the last node with a LOG by default, errors for impossible choices") {
  segman::plot_test::ScratchDir dir("select");
  const SearchDump dump = dump_from(kDump, dir);
  const SelectedLog chosen = select_log(dump, {}, "d.json");
  CHECK(chosen.node->id == 3);
  CHECK(chosen.log->object == "obj1");
  CHECK_THROWS_WITH(select_log(dump, {0, 2, ""}, "d.json"), "d.json: --node: node 2 has no LOG");
  CHECK_THROWS_WITH(select_log(dump, {0, 9, ""}, "d.json"), "d.json: --node: no node has id 9");
  CHECK_THROWS_WITH(select_log(dump, {0, std::nullopt, "obj7"}, "d.json"),
                    "d.json: --object: no node has a LOG of obj7");
  CHECK_THROWS_WITH(select_log(dump, {1, std::nullopt, ""}, "d.json"),
                    "d.json: --search-index: the dump holds 1 searches");
}

TEST_CASE("LOG picture: red, blue (with its hole green), green and the candidate where the "
          "window puts them") {
  segman::plot_test::ScratchDir dir("log");
  const SearchDump dump = dump_from(kDump, dir);
  Renderer& renderer = segman::plot_test::shared_renderer();
  const PlotParameters& p = renderer.parameters();
  const Image image = renderer.render(
      log_picture(dump, select_log(dump, {}, "d.json"), nullptr, p, renderer.fonts()));
  const LogStyle& style = p.log;
  REQUIRE(style.pixels_per_metre == 150.0);
  const auto at = [&](double x, double y) {
    return image.pixel(static_cast<int>(style.margin_px + 150.0 * x),
                       static_cast<int>(style.margin_px + style.header_px + 150.0 * (2.0 - y)));
  };
  const auto check = [&](double x, double y, Rgba expected) {
    INFO("world (" << x << ", " << y << ") is " << describe(at(x, y)) << ", expected "
                   << describe(expected));
    CHECK(near_colour(at(x, y), expected));
  };
  check(0.4, 0.4, style.red);
  check(1.1, 1.1, style.blue);
  check(1.7, 1.7, style.blue);
  check(1.4, 1.4, style.green);  // the hole
  check(1.5, 0.5, style.green);
  check(0.9, 0.9, style.green);
  check(0.5, 1.5, style.candidate);
}

TEST_CASE("forest layout: leaves in consecutive slots, parents centred over their children") {
  segman::plot_test::ScratchDir dir("forest");
  const SearchDump dump = dump_from(kDump, dir);
  Renderer& renderer = segman::plot_test::shared_renderer();
  const ForestStyle& style = renderer.parameters().forest;
  const ForestLayout layout = forest_layout(dump.searches[0], style, renderer.fonts());
  const auto& c = layout.node_centres;
  // Tree {obj1}: 0 -> (1 -> 3), 2. Leaves 3 and 2 take slots 0 and 1; 1 sits over 3; 0 halfway.
  const double s = style.sibling_spacing_px;
  CHECK(c[3].x() - c[2].x() == Approx(-s));
  CHECK(c[1].x() == Approx(c[3].x()));
  CHECK(c[0].x() == Approx(0.5 * (c[3].x() + c[2].x())));
  CHECK(c[1].y() - c[0].y() == Approx(style.level_spacing_px));
  CHECK(c[3].y() - c[0].y() == Approx(2.0 * style.level_spacing_px));
  CHECK(c[2].y() == Approx(c[1].y()));
  // Tree {obj1, obj2} comes after it, its root on the first row.
  CHECK(c[4].x() > c[2].x() + s);
  CHECK(c[4].y() == Approx(c[0].y()));

  // Rendered: the node of the highest score (1.0) has the high-score colour, the lowest (0.1)
  // the low-score colour (looked at above the score text inside each node).
  const Image image =
      renderer.render(forest_picture(dump, 0, renderer.parameters(), renderer.fonts(), "d"));
  const double above = 0.75 * style.node_radius_px;
  CHECK(near_colour(image.pixel(c[3].x(), c[3].y() - above), style.high_score));
  CHECK(near_colour(image.pixel(c[4].x(), c[4].y() - above), style.low_score));
}
