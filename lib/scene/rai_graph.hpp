// Syntax layer of the rai importer: reads the subset of rai's `.g` graph format that the reference
// scenes use into a tree of key/value nodes. It knows nothing about frames or geometry; that is
// rai_frames.hpp.
//
// Accepted grammar (a node per frame at top level, attribute nodes inside braces):
//   node    := key [ '(' parent* ')' ] [ (':' | '=') ] [ value ] [ ',' | ';' ]
//   value   := '{' node* '}'                       subgraph (a frame's attributes, `logical:{..}`)
//            | '[' item* ']'                       numbers (or words / "strings"), ',' optional
//            | '"' text '"' | '<' text '>'         strings, e.g. transformations "t(1 0 0)"
//            | '\'' path '\''                       a file name
//            | number | word | '!'                 `.1`, `-2`, `ssBox`, `true`; '!' means false
//   no value                                       the boolean true (`{ object }`)
//   '#' ... end of line                            comment
// Both `name (parent) { ... }` and `name(parent): { ... }` forms occur in the reference files.
// `Include: <relative/path.g>` (or '...' / "...") at top level is replaced by the nodes of that
// file, the path taken relative to the including file, as rai does.
//
// Errors (bad syntax, truncated file, missing or cyclic Include) are InputError "FILE: line N:
// problem".
#pragma once

#include "scene/scene_limits.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace segman::rai {

struct Node;
using Graph = std::vector<Node>;

/// A string value, remembering how it was written ('<' and '\'' delimit file names and
/// transformations, '"' general text, a bare word an identifier such as a shape type).
struct Text {
  enum class Quote { kWord, kDouble, kAngle, kSingle };
  std::string text;
  Quote quote = Quote::kWord;
};

using Value =
    std::variant<bool, double, std::vector<double>, std::vector<std::string>, Text, Graph>;

struct Node {
  std::string key;
  std::vector<std::string> parents;
  Value value = true;
  std::string file;  ///< where the node was written (Include expands across files)
  int line = 0;

  bool is_graph() const { return std::holds_alternative<Graph>(value); }
  /// "FILE:LINE", for messages.
  std::string where() const { return file + ":" + std::to_string(line); }
};

/// Parses `text`; `file` names it in errors and anchors relative Include paths.
Graph parse_graph(std::string_view text, const std::filesystem::path& file,
                  const SceneLimits& limits = {});

/// Reads and parses `file`, expanding Include nodes in place.
Graph read_graph_file(const std::filesystem::path& file, const SceneLimits& limits = {});

/// The first attribute called `key` in `graph`, or nullptr.
const Node* find_node(const Graph& graph, std::string_view key);

/// Human name of a value's type ("number", "vector", "string", "subgraph", ...), for messages.
const char* value_type_name(const Value& value);

}  // namespace segman::rai
