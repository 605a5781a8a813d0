// Search traces (segman_bench --dump-search, lib/planner/phase2/search_dump.hpp): the reader,
// its errors, and the LOG and forest pictures, of
//  - a hand-made trace in the writer's layout whose geometry is worked out by hand, and
//  - tests/plot/data/two-blocks-seed1.search.json, written by segman_bench (two-blocks, seed 1)
//    and trimmed by tests/plot/data/trim_search_dump.py; the values checked below are read off
//    that file.
//
// The hand-made LOG: window [0, 2] x [0, 2]; red: the square [0.2, 0.6]^2; blue: [1.0, 1.8]^2
// with the hole [1.3, 1.5]^2; green: the rest (the window with two holes, and the island in the
// blue hole); a feasible candidate at (0.5, 1.5), an infeasible one at (0.5, 1.0). Without a
// scene panel the window's top-left corner is at pixel (margin, margin + header) and the world
// point (x, y) at (margin + 150 (x - min x), margin + header + 150 (max y - y))
// (LogStyle: 150 px/m, margin 12, header 52).
#include "plot/search_trace_reader.hpp"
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
  "format": "segman-search-trace", "format_version": 1,
  "task": "hand-made", "seed": 5, "unknown_field": [1, 2, 3],
  "rounds": [{
    "round": 0, "blockage_type": 1, "blocked": "type 1: the goal object has no path to the goal",
    "outcome": "cleared", "reason": "", "expansions": 2, "solution_node": 3,
    "selections": [0, 1, 3], "effort": {"eliminations": 2}, "eliminations": [], "clusterings": [],
    "trees": [{"id": 10, "subset": ["obj1"], "batch": 0, "cluster": 0,
               "removal_path": [], "segment": [], "initial_positions": [[0.4, 0.4]]},
              {"id": 11, "subset": ["obj1", "obj2"], "batch": 1, "cluster": 1,
               "removal_path": [], "segment": [], "initial_positions": [[0.4, 0.4], [1.5, 1.5]]}],
    "nodes": [
      {"id": 0, "tree": 10, "parent": -1, "subset": ["obj1"], "depth": 0, "visits": 2,
       "status": "expanded", "pnp_count": 0, "moved_object": "", "agent": [1.5, 0.5],
       "positions": [[0.4, 0.4]], "configuration_score": 0.7, "reachable_objects": 1,
       "reachable_other_objects": 0, "subset_weight": 1.0, "score": 0.5,
       "logs": [{"object": "obj1", "window": {"min": [-1, -1], "max": [1.5, 1.5]},
                 "red": 0.5, "green": 5.0, "blue": 0.75, "score": 0.7}],
       "relocations": [{"expansion": 0, "object": "obj1", "reachable": true,
                        "window": {"min": [-1, -1], "max": [1.5, 1.5]},
                        "red": 0.5, "green": 5.0, "blue": 0.75, "score": 0.7,
                        "candidates": [{"subgoal": [1.0, 0.4], "feasible": true, "child": 1,
                                        "placed": [1.0, 0.4], "score": 0.9},
                                       {"subgoal": [0.4, 1.0], "feasible": true, "child": 2,
                                        "placed": [0.4, 1.0], "score": 0.2}]}]},
      {"id": 1, "tree": 10, "parent": 0, "subset": ["obj1"], "depth": 1, "visits": 1,
       "status": "expanded", "pnp_count": 1, "moved_object": "obj1", "moved_to": [1.0, 0.4],
       "agent": [1.2, 0.6], "positions": [[1.0, 0.4]], "configuration_score": 0.8,
       "reachable_objects": 1, "reachable_other_objects": 0, "subset_weight": 1.0, "score": 0.9,
       "logs": [],
       "relocations": [{"expansion": 1, "object": "obj1", "reachable": true,
         "window": {"min": [0, 0], "max": [2, 2]},
         "red": 0.16, "green": 3.28, "blue": 0.56, "score": 0.75,
         "polygons": {
           "red": [{"outer": [[0.2, 0.2], [0.6, 0.2], [0.6, 0.6], [0.2, 0.6]], "holes": []}],
           "green": [{"outer": [[0, 0], [2, 0], [2, 2], [0, 2]],
                      "holes": [[[0.2, 0.2], [0.2, 0.6], [0.6, 0.6], [0.6, 0.2]],
                                [[1.0, 1.0], [1.0, 1.8], [1.8, 1.8], [1.8, 1.0]]]},
                     {"outer": [[1.3, 1.3], [1.5, 1.3], [1.5, 1.5], [1.3, 1.5]], "holes": []}],
           "blue": [{"outer": [[1.0, 1.0], [1.8, 1.0], [1.8, 1.8], [1.0, 1.8]],
                     "holes": [[[1.3, 1.3], [1.3, 1.5], [1.5, 1.5], [1.5, 1.3]]]}]},
         "candidates": [{"subgoal": [0.5, 1.5], "feasible": true, "child": 3,
                         "placed": [1.2, 0.4], "score": 1.0},
                        {"subgoal": [0.5, 1.0], "feasible": false, "child": -1,
                         "reason": "the optimizer diverged"}]}]},
      {"id": 2, "tree": 10, "parent": 0, "subset": ["obj1"], "depth": 1, "visits": 1,
       "status": "open", "pnp_count": 1, "moved_object": "obj1", "moved_to": [0.4, 1.0],
       "agent": [0.4, 1.3], "positions": [[0.4, 1.0]], "configuration_score": 0.3,
       "reachable_objects": -1, "reachable_other_objects": 0, "subset_weight": 1.0, "score": 0.2,
       "logs": [{"object": "obj1", "window": {"min": [-1, -1], "max": [1.5, 1.5]},
                 "red": 0.5, "green": 5.0, "blue": 0.75, "score": 0.3}],
       "relocations": []},
      {"id": 3, "tree": 10, "parent": 1, "subset": ["obj1"], "depth": 2, "visits": 1,
       "status": "solution", "pnp_count": 2, "moved_object": "obj1", "moved_to": [1.2, 0.4],
       "agent": [1.5, 0.5], "positions": [[1.2, 0.4]], "configuration_score": 0.9,
       "reachable_objects": 1, "reachable_other_objects": 0, "subset_weight": 1.0, "score": 1.0,
       "logs": [], "relocations": []},
      {"id": 4, "tree": 11, "parent": -1, "subset": ["obj1", "obj2"], "depth": 0, "visits": 1,
       "status": "dropped", "pnp_count": 0, "moved_object": "", "agent": [1.5, 0.5],
       "positions": [[0.4, 0.4], [1.5, 1.5]], "configuration_score": 0.1,
       "reachable_objects": 0, "reachable_other_objects": 0, "subset_weight": 0.5, "score": 0.1,
       "logs": [],
       "relocations": [{"expansion": 2, "object": "obj1", "reachable": false, "candidates": []},
                       {"expansion": 2, "object": "obj2", "reachable": false, "candidates": []}]}
    ]
  }]
})";

SearchDump dump_from(const std::string& text, segman::plot_test::ScratchDir& dir) {
  dir.write("dump.json", text);
  return read_search_dump(dir.path / "dump.json");
}

/// The real trace of segman_bench (see the file comment).
SearchDump two_blocks() {
  return read_search_dump(segman::plot_test::plot_data_dir() / "two-blocks-seed1.search.json");
}

/// The pixel of world point p in a LOG picture drawn without a scene panel.
Rgba log_pixel(const Image& image, const LogStyle& style, const DumpLog& log, const Vec2& p) {
  return image.pixel(
      static_cast<int>(style.margin_px + style.pixels_per_metre * (p.x() - log.window_min.x())),
      static_cast<int>(style.margin_px + style.header_px +
                       style.pixels_per_metre * (log.window_max.y() - p.y())));
}

void check_log_colour(const Image& image, const LogStyle& style, const DumpLog& log, double x,
                      double y, Rgba expected) {
  const Rgba actual = log_pixel(image, style, log, Vec2(x, y));
  INFO("world (" << x << ", " << y << ") is " << describe(actual) << ", expected "
                 << describe(expected));
  CHECK(near_colour(actual, expected));
}

}  // namespace

TEST_CASE("search dump: the writer's fields read, ids resolved to indices, the rest derived") {
  segman::plot_test::ScratchDir dir("dump");
  const SearchDump dump = dump_from(kDump, dir);
  CHECK(dump.task == "hand-made");
  CHECK(dump.seed == 5u);
  REQUIRE(dump.searches.size() == 1);
  const DumpSearch& s = dump.searches[0];
  CHECK(s.blocked == "type 1: the goal object has no path to the goal");
  CHECK(s.outcome == "cleared");
  REQUIRE(s.trees.size() == 2);
  CHECK(object_set_label(s.trees[1].object_set) == "{obj1, obj2}");
  CHECK(s.trees[1].batch == 1);
  REQUIRE(s.nodes.size() == 5);
  CHECK(s.nodes[0].parent == -1);
  CHECK(s.nodes[3].parent == 1);
  CHECK(s.nodes[4].tree == 1);  // tree id 11 is the second tree
  CHECK(s.nodes[0].visits == 2);
  // expanded: status "expanded"; solution: the round's solution_node.
  CHECK(s.nodes[0].expanded);
  CHECK(s.nodes[1].expanded);
  CHECK_FALSE(s.nodes[3].expanded);
  CHECK_FALSE(s.nodes[4].expanded);  // "dropped"
  CHECK(s.solution_node == 3);
  CHECK(s.nodes[3].solution);
  CHECK_FALSE(s.nodes[1].solution);
  CHECK(s.nodes[0].reachable == 1);
  CHECK_FALSE(s.nodes[2].reachable);  // -1: not known
  // relocation: moved_object from the parent's position to the node's.
  CHECK_FALSE(s.nodes[0].relocation);
  REQUIRE(s.nodes[3].relocation);
  CHECK(s.nodes[3].relocation->object == "obj1");
  CHECK(s.nodes[3].relocation->from == Vec2(1.0, 0.4));
  CHECK(s.nodes[3].relocation->to == Vec2(1.2, 0.4));
  // configuration: agent + {subset[i]: positions[i]}.
  CHECK(s.nodes[3].configuration.agent == Vec2(1.5, 0.5));
  CHECK(s.nodes[3].configuration.bodies.at("obj1") == Vec2(1.2, 0.4));
  CHECK(s.nodes[4].configuration.bodies.at("obj2") == Vec2(1.5, 1.5));
  // "logs": scoring LOGs, areas only.
  REQUIRE(s.nodes[2].scoring_logs.size() == 1);
  CHECK(s.nodes[2].scoring_logs[0].purpose == "score");
  CHECK(s.nodes[2].scoring_logs[0].green_area == 5.0);
  CHECK_FALSE(s.nodes[2].scoring_logs[0].has_regions);
  // "relocations": LOGs around the current position, polygons when recorded.
  REQUIRE(s.nodes[0].logs.size() == 1);
  CHECK_FALSE(s.nodes[0].logs[0].has_regions);
  REQUIRE(s.nodes[1].logs.size() == 1);
  const DumpLog& log = s.nodes[1].logs[0];
  CHECK(log.purpose == "subgoals");
  CHECK(log.expansion == 1);
  CHECK(log.has_regions);
  CHECK(log.red.size() == 1);
  CHECK(log.green.size() == 2);
  CHECK(log.green[0].holes.size() == 2);
  REQUIRE(log.blue.size() == 1);
  CHECK(log.blue[0].holes.size() == 1);
  CHECK(log.green_area == 3.28);
  REQUIRE(log.candidates.size() == 2);
  CHECK(log.candidates[0].child == 3);
  CHECK(log.candidates[0].placed == Vec2(1.2, 0.4));
  CHECK_FALSE(log.candidates[1].feasible);
  CHECK(log.candidates[1].reason == "the optimizer diverged");
  CHECK(s.nodes[4].unreachable == std::vector<std::string>{"obj1", "obj2"});
  CHECK(s.start_bodies.at("obj2") == Vec2(1.5, 1.5));
}

TEST_CASE("search dump: the trace segman_bench wrote for two-blocks, seed 1") {
  const SearchDump dump = two_blocks();
  CHECK(dump.task == "two-blocks");
  CHECK(dump.seed == 1u);
  REQUIRE(dump.searches.size() == 2);

  const DumpSearch& r0 = dump.searches[0];
  CHECK(r0.round == 0);
  CHECK(r0.blockage_type == 1);
  CHECK(r0.blocked == "type 1: the goal object has no path to the goal");
  CHECK(r0.outcome == "cleared");
  REQUIRE(r0.trees.size() == 3);
  CHECK(r0.trees[2].object_set == std::vector<std::string>{"obj1", "obj2"});
  CHECK(r0.trees[1].cluster == 1);
  REQUIRE(r0.nodes.size() == 12);
  int expanded = 0;
  for (const DumpNode& n : r0.nodes) expanded += n.expanded ? 1 : 0;
  CHECK(expanded == 3);  // nodes 0, 1, 2

  // Node 2: tree {obj1}, child of node 0, obj1 moved from (-0.75, -1.3) (node 0) to node 2's.
  const DumpNode& n2 = r0.nodes[2];
  CHECK(n2.id == 2);
  CHECK(n2.score == 1.42771117802164);
  CHECK(n2.parent == 0);
  CHECK(n2.tree == 0);
  CHECK(n2.depth == 1);
  CHECK(n2.visits == 2);
  REQUIRE(n2.relocation);
  CHECK(n2.relocation->object == "obj1");
  CHECK(n2.relocation->from == Vec2(-0.75, -1.3));
  CHECK(n2.relocation->to == Vec2(-1.527554940794209, -1.352808780095688));
  CHECK(n2.configuration.agent == Vec2(-1.2275549610375607, -1.0520001845968856));

  // Node 9: the solution, obj1 moved on from node 2's position.
  CHECK(r0.solution_node == 9);
  const DumpNode& n9 = r0.nodes[9];
  CHECK(n9.solution);
  CHECK(n9.status == "solution");
  CHECK(n9.parent == 2);
  REQUIRE(n9.relocation);
  CHECK(n9.relocation->from == Vec2(-1.527554940794209, -1.352808780095688));
  CHECK(n9.relocation->to == Vec2(-1.845286250149592, -1.4936488369878032));
  CHECK(r0.nodes[8].configuration.bodies.size() == 2);  // the root of {obj1, obj2}

  // Scoring LOG of node 0 (around obj1's initial position).
  REQUIRE(r0.nodes[0].scoring_logs.size() == 1);
  const DumpLog& score_log = r0.nodes[0].scoring_logs[0];
  CHECK(score_log.object == "obj1");
  CHECK(score_log.red_area == 0.8649999999999993);
  CHECK(score_log.window_max == Vec2(0.8, 0.25));
  // Node 0's relocation LOG lost its polygons in the trimming; node 2's kept them.
  REQUIRE(r0.nodes[0].logs.size() == 1);
  CHECK_FALSE(r0.nodes[0].logs[0].has_regions);
  REQUIRE(n2.logs.size() == 1);
  const DumpLog& log = n2.logs[0];
  CHECK(log.has_regions);
  CHECK(log.object == "obj1");
  CHECK(log.window_min == Vec2(-2.05, -2.05));
  CHECK(log.window_max == Vec2(-0.727554940794209, -0.552808780095688));
  CHECK(log.red_area == 0.6319636279110101);
  CHECK(log.red.size() == 3);
  REQUIRE(log.green.size() == 1);
  CHECK(log.green[0].holes.size() == 1);  // obj2, inside the free space
  CHECK(log.blue.size() == 1);
  REQUIRE(log.candidates.size() == 6);
  CHECK(log.candidates[0].child == 9);
  CHECK(log.candidates[0].subgoal == Vec2(-1.8454016119432797, -1.4937312563998144));
  CHECK_FALSE(log.candidates[3].feasible);
  CHECK_THAT(log.candidates[3].reason, Catch::StartsWith("penetration between steps"));

  // Round 1 starts where round 0's solution left obj1.
  const DumpSearch& r1 = dump.searches[1];
  CHECK(r1.blockage_type == 0);
  CHECK(r1.solution_node == 2);
  CHECK(r1.trees[1].object_set == std::vector<std::string>{"obj2"});
  CHECK(r1.start_bodies.at("obj1") == Vec2(-1.845286250149592, -1.4936488369878032));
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
  const auto trace = [](const std::string& round) {
    return R"({"format": "segman-search-trace", "format_version": 1, "rounds": [{)" + round + "}]}";
  };
  const std::string tree = R"("trees": [{"id": 0, "subset": ["obj1"]}], )";
  const auto node = [](int id, int parent, const std::string& extra,
                       const std::string& moved = "") {
    return R"({"id": )" + std::to_string(id) + R"(, "tree": 0, "parent": )" +
           std::to_string(parent) + R"(, "status": "open", "agent": [0, 0], "moved_object": ")" +
           moved + "\"" + extra + "}";
  };
  const std::string ok = R"(, "score": 1, "positions": [[0, 0]])";
  CHECK_THAT(error(trace(tree + R"("nodes": [)" + node(0, -1, ok) + "]")), Catch::Equals("no error"));

  CHECK_THAT(error(R"({"searches": [{"nodes": []}]})"), Catch::Contains(": format: missing"));
  CHECK_THAT(error(R"({"format": "x", "format_version": 1, "rounds": []})"),
             Catch::Contains("format: 'x' is not \"segman-search-trace\""));
  CHECK_THAT(error(R"({"format": "segman-search-trace", "format_version": 2, "rounds": []})"),
             Catch::Contains("format_version: unsupported format_version 2"));
  CHECK_THAT(error(R"({"format": "segman-search-trace", "format_version": 1})"),
             Catch::Contains("dump.json: rounds: missing"));
  CHECK_THAT(error(trace(R"("trees": [])")), Catch::Contains("rounds[0].nodes: missing"));
  CHECK_THAT(error(trace(R"("nodes": [])")), Catch::Contains("rounds[0].trees: missing"));
  CHECK_THAT(error(trace(tree + R"("nodes": [)" + node(0, -1, R"(, "positions": [[0, 0]])") + "]")),
             Catch::Contains("rounds[0].nodes[0].score: missing"));
  CHECK_THAT(error(trace(tree + R"("nodes": [)" +
                         node(0, -1, R"(, "score": "high", "positions": [[0, 0]])") + "]")),
             Catch::Contains("rounds[0].nodes[0].score: not a number"));
  CHECK_THAT(error(trace(tree + R"("nodes": [)" + node(0, 7, ok) + "]")),
             Catch::Contains("rounds[0].nodes[0].parent: no other node has id 7"));
  CHECK_THAT(error(trace(tree + R"("nodes": [)" + node(0, 1, ok) + ", " + node(1, 0, ok) + "]")),
             Catch::Contains("the parent links form a cycle"));
  CHECK_THAT(error(trace(tree + R"("nodes": [)" + node(0, -1, ok) + ", " + node(0, -1, ok) + "]")),
             Catch::Contains("rounds[0].nodes[1].id: duplicate node id 0"));
  CHECK_THAT(error(trace(R"("trees": [{"id": 1, "subset": []}], "nodes": [)" + node(0, -1, ok) +
                         "]")),
             Catch::Contains("rounds[0].nodes[0].tree: no tree has id 0"));
  CHECK_THAT(error(trace(tree + R"("nodes": [)" +
                         node(0, -1, R"(, "score": 1, "positions": [[0, 0], [1, 1]])") + "]")),
             Catch::Contains("rounds[0].nodes[0].positions: 2 positions for the 1 objects"));
  CHECK_THAT(error(trace(tree + R"("nodes": [)" + node(0, -1, ok) + ", " +
                         node(1, 0, ok, "obj9") + "]")),
             Catch::Contains("rounds[0].nodes[1].moved_object: 'obj9' is not in its tree's "
                             "subset {obj1}"));
  CHECK_THAT(error(trace(tree + R"("nodes": [)" +
                         node(0, -1, ok + R"(, "relocations": [{"object": "obj1",
                              "reachable": true, "window": {"min": [0, 0], "max": [1]}}])") +
                         "]")),
             Catch::Contains("rounds[0].nodes[0].relocations[0].window.max: not a point"));
  CHECK_THAT(error(trace(tree + R"("nodes": [)" +
                         node(0, -1, ok + R"(, "logs": [{"object": "obj1", "window":
                              {"min": [0, 0], "max": [1, 1]}, "red": "a lot"}])") +
                         "]")),
             Catch::Contains("rounds[0].nodes[0].logs[0].red: not a number"));
  CHECK_THAT(error(trace(tree + R"("solution_node": 5, "nodes": [)" + node(0, -1, ok) + "]")),
             Catch::Contains("rounds[0].solution_node: no node has id 5"));
  CHECK_THAT(error("{"), Catch::Contains("not valid JSON"));
}

TEST_CASE("LOG selection: the last node with a LOG with polygons by default, errors for "
          "impossible choices") {
  segman::plot_test::ScratchDir dir("select");
  const SearchDump dump = dump_from(kDump, dir);
  const SelectedLog chosen = select_log(dump, {}, "d.json");
  CHECK(chosen.node->id == 1);
  CHECK(chosen.log->object == "obj1");
  // Node 0's LOG has no polygons, node 2 only a scoring LOG.
  CHECK_THROWS_WITH(select_log(dump, {0, 0, ""}, "d.json"),
                    "d.json: --node: node 0 has no LOG with polygons");
  CHECK_THROWS_WITH(select_log(dump, {0, 2, ""}, "d.json"),
                    "d.json: --node: node 2 has no LOG with polygons");
  CHECK_THROWS_WITH(select_log(dump, {0, 9, ""}, "d.json"),
                    "d.json: --node: rounds[0] has no node with id 9");
  CHECK_THROWS_WITH(select_log(dump, {0, std::nullopt, "obj7"}, "d.json"),
                    "d.json: --object: no node of rounds[0] has a LOG of obj7 with polygons");
  CHECK_THROWS_WITH(select_log(dump, {1, std::nullopt, ""}, "d.json"),
                    "d.json: --search-index: the dump holds 1 round");

  const SearchDump real = two_blocks();
  const SelectedLog last = select_log(real, {}, "t.json");
  CHECK(last.node->id == 2);  // node 0's polygons were trimmed, node 1's too
  CHECK(select_log(real, {1, std::nullopt, "obj2"}, "t.json").node->id == 1);
}

TEST_CASE("LOG picture: red, blue (with its hole green), green and the candidates where the "
          "window puts them") {
  segman::plot_test::ScratchDir dir("log");
  const SearchDump dump = dump_from(kDump, dir);
  Renderer& renderer = segman::plot_test::shared_renderer();
  const PlotParameters& p = renderer.parameters();
  const SelectedLog selected = select_log(dump, {}, "d.json");
  const Image image = renderer.render(log_picture(dump, selected, nullptr, p, renderer.fonts()));
  const LogStyle& style = p.log;
  REQUIRE(style.pixels_per_metre == 150.0);
  const auto check = [&](double x, double y, Rgba expected) {
    check_log_colour(image, style, *selected.log, x, y, expected);
  };
  check(0.4, 0.4, style.red);
  check(1.1, 1.1, style.blue);
  check(1.7, 1.7, style.blue);
  check(1.4, 1.4, style.green);  // the hole
  check(1.5, 0.5, style.green);
  check(0.9, 0.9, style.green);
  check(0.5, 1.5, style.candidate);
  check(0.5, 1.0, style.infeasible_candidate);
}

TEST_CASE("LOG picture of the real trace: the regions and candidates of node 2's relocation") {
  const SearchDump dump = two_blocks();
  Renderer& renderer = segman::plot_test::shared_renderer();
  const PlotParameters& p = renderer.parameters();
  const SelectedLog selected = select_log(dump, {0, 2, ""}, "t.json");
  const Image image = renderer.render(log_picture(dump, selected, nullptr, p, renderer.fonts()));
  const LogStyle& style = p.log;
  const DumpLog& log = *selected.log;
  // Window [-2.05, -0.7276] x [-2.05, -0.5528]: 198 x 224 px. Each point below lies at least
  // 9 px from every region's boundary and 27 px from every candidate.
  check_log_colour(image, style, log, -1.3, -0.75, style.red);     // obj2 (a hole of green)
  check_log_colour(image, style, log, -1.5276, -1.35, style.red);  // obj1 where node 2 has it
  check_log_colour(image, style, log, -0.8, -1.3, style.blue);     // obj1's initial footprint
  check_log_colour(image, style, log, -1.1, -1.1, style.blue);     // the path with o_set removed
  check_log_colour(image, style, log, -1.2, -1.6, style.green);
  check_log_colour(image, style, log, -1.3, -1.0, style.green);
  check_log_colour(image, style, log, -1.8454016119432797, -1.4937312563998144, style.candidate);
  check_log_colour(image, style, log, -1.873766479314219, -0.9797754374872361,
                   style.infeasible_candidate);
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

TEST_CASE("forest picture of the real trace: three trees, scores coloured, both rounds drawn") {
  const SearchDump dump = two_blocks();
  Renderer& renderer = segman::plot_test::shared_renderer();
  const ForestStyle& style = renderer.parameters().forest;
  const DumpSearch& r0 = dump.searches[0];
  const ForestLayout layout = forest_layout(r0, style, renderer.fonts());
  REQUIRE(layout.tree_centres.size() == 3);
  const auto& c = layout.node_centres;
  // Node 9 (the solution) is a child of node 2, a child of node 0, the root of {obj1}.
  CHECK(c[9].y() - c[2].y() == Approx(style.level_spacing_px));
  CHECK(c[2].y() - c[0].y() == Approx(style.level_spacing_px));
  CHECK(c[8].y() == Approx(c[0].y()));  // the root of {obj1, obj2}
  CHECK(c[8].x() > c[7].x());           // right of {obj2}'s nodes

  // Scores span 0.7149 (node 8) to 1.5211 (nodes 9, 10, 11).
  const Image image = renderer.render(forest_picture(dump, 0, renderer.parameters(),
                                                     renderer.fonts(), "t.json"));
  const double above = 0.75 * style.node_radius_px;
  CHECK(near_colour(image.pixel(c[9].x(), c[9].y() - above), style.high_score));
  CHECK(near_colour(image.pixel(c[8].x(), c[8].y() - above), style.low_score));
  CHECK(image.width() >= layout.width);

  const Image second = renderer.render(forest_picture(dump, 1, renderer.parameters(),
                                                      renderer.fonts(), "t.json"));
  CHECK(second.width() > 0);
  CHECK_THROWS_WITH(forest_picture(dump, 2, renderer.parameters(), renderer.fonts(), "t.json"),
                    "t.json: --search-index: the dump holds 2 rounds");
}
