// The .g syntax layer: the constructs of the reference files, Include, and syntax errors reported
// with file and line.
#include "scene/input_error.hpp"
#include "scene/rai_graph.hpp"
#include "scene_test_support.hpp"

#include <catch2/catch.hpp>

using namespace segman;
using namespace segman::rai;
using Catch::Matchers::Contains;

namespace {

const Graph& attributes(const Graph& g, std::size_t i) { return std::get<Graph>(g.at(i).value); }

template <typename T>
const T& value_of(const Graph& g, std::string_view key) {
  const Node* node = find_node(g, key);
  REQUIRE(node);
  REQUIRE(std::holds_alternative<T>(node->value));
  return std::get<T>(node->value);
}

}  // namespace

TEST_CASE("a frame with a parent and attributes in both ':' and '=' styles", "[rai][graph]") {
  const Graph g = parse_graph(
      "obj1(obj1Joint) {\n"
      "    shape:ssBox, Q:[0.5 -1 .0], size:[.2 1.5 .2 .02], logical={ object } nomass:1,\n"
      "    joint:rigid, friction:.1  contact: 1\n"
      "}\n",
      "t.g");
  REQUIRE(g.size() == 1);
  CHECK(g[0].key == "obj1");
  CHECK(g[0].parents == std::vector<std::string>{"obj1Joint"});
  CHECK(g[0].line == 1);
  const Graph& a = attributes(g, 0);
  CHECK(value_of<Text>(a, "shape").text == "ssBox");
  CHECK(value_of<std::vector<double>>(a, "Q") == std::vector<double>{0.5, -1.0, 0.0});
  CHECK(value_of<std::vector<double>>(a, "size") == std::vector<double>{0.2, 1.5, 0.2, 0.02});
  CHECK(value_of<Graph>(a, "logical").at(0).key == "object");
  CHECK(std::get<bool>(value_of<Graph>(a, "logical").at(0).value));  // a bare key is true
  CHECK(value_of<double>(a, "nomass") == 1.0);
  CHECK(value_of<Text>(a, "joint").text == "rigid");
  CHECK(value_of<double>(a, "friction") == 0.1);
  CHECK(value_of<double>(a, "contact") == 1.0);
}

TEST_CASE("the `name(parent): {...}` form, comma-separated vectors and trailing commas",
          "[rai][graph]") {
  const Graph g = parse_graph(
      "obj1_cam_g(world): { X: [0 0.6, 2.1, 0.0004, -0.99999992, 0, 0], shape: marker, "
      "size: [0.1], width: 30 },\n"
      "block (floor) \t{  Q:[-1.4, 0.2, 0.2, -1, 0, 0, 0], inertia:[0 0 0] }",
      "t.g");
  REQUIRE(g.size() == 2);
  CHECK(g[0].key == "obj1_cam_g");
  CHECK(g[0].parents == std::vector<std::string>{"world"});
  CHECK(value_of<std::vector<double>>(attributes(g, 0), "X").size() == 7);
  CHECK(value_of<std::vector<double>>(attributes(g, 0), "X")[2] == 2.1);
  CHECK(value_of<std::vector<double>>(attributes(g, 1), "Q") ==
        std::vector<double>{-1.4, 0.2, 0.2, -1, 0, 0, 0});
}

TEST_CASE("strings, numbers, booleans and comments", "[rai][graph]") {
  const Graph g = parse_graph(
      "# a comment line\n"
      "f { Q:\"t(1.6 -.1 0.3)\" X:<t(0 0 1)> file:'sub/x.g' a:+3 b:1. c:-2e-3 # trailing\n"
      "    yes:true no:false off! names:[a b] quoted:[\"x y\" \"z\"] }",
      "t.g");
  const Graph& a = attributes(g, 0);
  CHECK(value_of<Text>(a, "Q").text == "t(1.6 -.1 0.3)");
  CHECK(value_of<Text>(a, "Q").quote == Text::Quote::kDouble);
  CHECK(value_of<Text>(a, "X").text == "t(0 0 1)");
  CHECK(value_of<Text>(a, "X").quote == Text::Quote::kAngle);
  CHECK(value_of<Text>(a, "file").quote == Text::Quote::kSingle);
  CHECK(value_of<double>(a, "a") == 3.0);
  CHECK(value_of<double>(a, "b") == 1.0);
  CHECK(value_of<double>(a, "c") == -0.002);
  CHECK(value_of<bool>(a, "yes"));
  CHECK_FALSE(value_of<bool>(a, "no"));
  CHECK_FALSE(value_of<bool>(a, "off"));
  CHECK(value_of<std::vector<std::string>>(a, "names") == std::vector<std::string>{"a", "b"});
  CHECK(value_of<std::vector<std::string>>(a, "quoted") == std::vector<std::string>{"x y", "z"});
}

TEST_CASE("syntax errors name the file and the line", "[rai][graph]") {
  REQUIRE_THROWS_WITH(parse_graph("a {}\nb (world) {\n  Q:[1 2 3]\n", "trunc.g"),
                      Contains("trunc.g: line 2: ") && Contains("unterminated '{'"));
  REQUIRE_THROWS_WITH(parse_graph("a { Q:[1 2 3", "t.g"), Contains("unterminated '['"));
  REQUIRE_THROWS_WITH(parse_graph("a { Q:[1 2 3 }", "t.g"), Contains("unexpected '}' in a list"));
  REQUIRE_THROWS_WITH(parse_graph("a { Q:\"t(1 2 3) }\n", "t.g"), Contains("unterminated string"));
  REQUIRE_THROWS_WITH(parse_graph("a {}\n\nb { Q:[1.4.1 0 0] }", "num.g"),
                      Contains("num.g: line 3: ") && Contains("malformed number '1.4.1'"));
  REQUIRE_THROWS_WITH(parse_graph("a { x:1e999 }", "t.g"), Contains("out of range"));
  REQUIRE_THROWS_WITH(parse_graph("a {}\n}", "t.g"), Contains("line 2: unmatched '}'"));
  REQUIRE_THROWS_WITH(parse_graph("a { x:[1 b] }", "t.g"), Contains("mixes numbers and words"));
  REQUIRE_THROWS_WITH(parse_graph("a { x: }", "t.g"), Contains("missing value after ':'"));
  REQUIRE_THROWS_WITH(parse_graph("a (world { }", "t.g"), Contains("in a parent list"));
  REQUIRE_THROWS_WITH(parse_graph("a { x:@ }", "t.g"), Contains("unexpected '@'"));
}

TEST_CASE("deeply nested braces are rejected instead of exhausting the stack", "[rai][graph]") {
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "x:{";
  deep += std::string(100000, '}');
  REQUIRE_THROWS_WITH(parse_graph(deep, "deep.g"), Contains("nested deeper than 64"));
}

TEST_CASE("Include pulls in a file relative to the including one, with <> or ''",
          "[rai][graph][include]") {
  const Graph g = read_graph_file(test::test_data("rai/syntax.g"));
  // base.g's six frames come first, in place of the Include line.
  REQUIRE(g.size() > 7);
  CHECK(g[0].key == "world");
  CHECK_THAT(g[0].file, Contains("base.g"));
  CHECK(g[5].key == "outwall_e");
  CHECK(g[6].key == "world_offset");
  CHECK_THAT(g[6].file, Contains("syntax.g"));
  CHECK(g.back().key == "extra_block");  // from more/extra.g, included with quotes
  CHECK_THAT(g.back().file, Contains("extra.g"));
  CHECK(g.back().line == 3);
  for (const auto& node : g) CHECK(node.key != "Include");
}

TEST_CASE("a missing or cyclic Include is an error at the including line",
          "[rai][graph][include]") {
  test::ScratchDir dir;
  const auto missing = dir.write("missing.g", "a {}\nInclude: <nowhere.g>\n");
  REQUIRE_THROWS_WITH(read_graph_file(missing),
                      Contains("missing.g: line 2: ") && Contains("does not exist"));
  const auto a = dir.write("a.g", "Include: 'b.g'\n");
  dir.write("b.g", "x {}\nInclude: <a.g>\n");
  REQUIRE_THROWS_WITH(read_graph_file(a), Contains("b.g: line 2: ") && Contains("cyclic"));
  const auto self = dir.write("self.g", "Include: <self.g>\n");
  REQUIRE_THROWS_WITH(read_graph_file(self), Contains("cyclic"));
  const auto number = dir.write("number.g", "Include: 3\n");
  REQUIRE_THROWS_WITH(read_graph_file(number), Contains("Include needs a file name"));
  REQUIRE_THROWS_WITH(read_graph_file(dir.path() / "absent.g"), Contains("no such file"));
}
