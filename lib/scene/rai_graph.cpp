#include "scene/rai_graph.hpp"

#include "scene/input_error.hpp"
#include "scene/input_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace segman::rai {
namespace {

namespace fs = std::filesystem;

/// Characters that end a key (rai's own key stop set, plus '#' for comments and brackets).
constexpr std::string_view kKeyStops = " \t\n\r,;([{}]=:!'\"<>#)";
/// Characters that end a bare word or number value.
constexpr std::string_view kValueStops = " \t\n\r,;}]#";

bool is_one_of(char c, std::string_view set) { return set.find(c) != std::string_view::npos; }

std::string show(char c) {
  if (c == '\n') return "end of line";
  return quote(std::string_view(&c, 1));
}

/// Recursive-descent parser over one file's text. Include nodes are expanded by the caller of
/// parse(), which knows the include stack.
class Parser {
 public:
  /// `nodes` counts the nodes made so far by every file of one import (see Includes).
  Parser(std::string_view text, std::string file, const SceneLimits& limits, std::size_t& nodes)
      : s_(text), file_(std::move(file)), limits_(limits), nodes_(nodes) {}

  Graph parse() {
    Graph nodes = parse_nodes(0);
    if (pos_ < s_.size()) fail("unmatched '}'");
    return nodes;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { fail_at(line_, problem); }
  [[noreturn]] void fail_at(int line, const std::string& problem) const {
    throw InputError(file_, "line " + std::to_string(line), problem);
  }

  bool at_end() const { return pos_ >= s_.size(); }
  char peek() const { return at_end() ? '\0' : s_[pos_]; }
  char take() {
    const char c = s_[pos_++];
    if (c == '\n') ++line_;
    return c;
  }

  /// Skips blanks, newlines and '#' comments.
  void skip_space() {
    while (!at_end()) {
      const char c = peek();
      if (c == '#') {
        while (!at_end() && peek() != '\n') take();
      } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        take();
      } else {
        return;
      }
    }
  }

  std::string read_until(std::string_view stops) {
    const std::size_t begin = pos_;
    while (!at_end() && !is_one_of(peek(), stops)) take();
    return std::string(s_.substr(begin, pos_ - begin));
  }

  /// Nodes until '}' (left unconsumed) or the end of the text.
  Graph parse_nodes(int depth) {
    Graph nodes;
    for (;;) {
      skip_space();
      while (peek() == ',' || peek() == ';') {
        take();
        skip_space();
      }
      if (at_end() || peek() == '}') return nodes;
      nodes.push_back(parse_node(depth));
    }
  }

  Node parse_node(int depth) {
    if (++nodes_ > limits_.max_rai_nodes)
      fail("more than " + std::to_string(limits_.max_rai_nodes) +
           " nodes in the file and its includes (SceneLimits::max_rai_nodes)");
    Node node;
    node.file = file_;
    node.line = line_;
    node.key = read_until(kKeyStops);
    if (node.key.empty()) fail("expected a name, found " + show(peek()));
    skip_space();
    if (peek() == '(') {
      take();
      node.parents = parse_parents();
      skip_space();
    }
    const char c = peek();
    if (c == ':' || c == '=') {
      take();
      skip_space();
      if (at_end() || is_one_of(peek(), ",;}"))
        fail("missing value after '" + std::string(1, c) + "' of " + quote(node.key));
      node.value = parse_value(depth);
    } else if (is_one_of(c, "{[<\"'!")) {
      node.value = parse_value(depth);
    }  // else: a bare key, the boolean true
    return node;
  }

  std::vector<std::string> parse_parents() {
    const int open_line = line_;
    std::vector<std::string> parents;
    for (;;) {
      skip_space();
      if (at_end()) fail_at(open_line, "unterminated '(' of a parent list");
      if (peek() == ')') {
        take();
        return parents;
      }
      if (peek() == ',') {
        take();
        continue;
      }
      const std::string name = read_until(kKeyStops);
      if (name.empty()) fail("unexpected " + show(peek()) + " in a parent list");
      parents.push_back(name);
    }
  }

  Value parse_value(int depth) {
    const char c = peek();
    switch (c) {
      case '{': return parse_subgraph(depth);
      case '[': return parse_list();
      case '"': return Text{read_delimited('"'), Text::Quote::kDouble};
      case '<': return Text{read_delimited('>'), Text::Quote::kAngle};
      case '\'': return Text{read_delimited('\''), Text::Quote::kSingle};
      case '!': take(); return false;
      default: break;
    }
    if (is_one_of(c, "+-.0123456789")) return parse_number(read_until(kValueStops));
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::string word = read_until(kValueStops);
      if (word == "true") return true;
      if (word == "false") return false;
      return Text{word, Text::Quote::kWord};
    }
    fail("unexpected " + show(c) + " where a value was expected");
  }

  Graph parse_subgraph(int depth) {
    if (depth + 1 > limits_.max_brace_depth)
      fail("braces nested deeper than " + std::to_string(limits_.max_brace_depth));
    const int open_line = line_;
    take();  // '{'
    Graph nodes = parse_nodes(depth + 1);
    if (at_end()) fail_at(open_line, "unterminated '{' (file truncated?)");
    take();  // '}'
    return nodes;
  }

  /// The text up to the closing delimiter, which is consumed (the opening one is at pos_).
  std::string read_delimited(char close) {
    const int open_line = line_;
    take();
    const std::size_t begin = pos_;
    while (!at_end() && peek() != close) take();
    if (at_end())
      fail_at(open_line, std::string("unterminated string (missing ") + show(close) + ")");
    std::string text(s_.substr(begin, pos_ - begin));
    take();
    return text;
  }

  double parse_number(const std::string& token) {
    std::string_view digits = token;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) fail("number " + quote(token) + " is out of range");
    if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty())
      fail("malformed number " + quote(token));
    return value;
  }

  /// `[1 2, 3]` -> numbers; `[a "b"]` -> strings; mixing is an error.
  Value parse_list() {
    const int open_line = line_;
    take();  // '['
    std::vector<double> numbers;
    std::vector<std::string> strings;
    for (;;) {
      skip_space();
      if (at_end()) fail_at(open_line, "unterminated '[' (file truncated?)");
      const char c = peek();
      if (c == ']') {
        take();
        break;
      }
      if (c == ',') {
        take();
        continue;
      }
      if (c == '"') {
        strings.push_back(read_delimited('"'));
      } else if (is_one_of(c, "+-.0123456789")) {
        numbers.push_back(parse_number(read_until(" \t\n\r,]#")));
      } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
        strings.push_back(read_until(" \t\n\r,]#"));
      } else {
        fail("unexpected " + show(c) + " in a list");
      }
      if (!numbers.empty() && !strings.empty()) fail("list mixes numbers and words");
    }
    if (!strings.empty()) return strings;
    return numbers;
  }

  std::string_view s_;
  std::string file_;
  const SceneLimits& limits_;
  std::size_t& nodes_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

/// What the expansion of one import has seen so far: the files being included (for cycles and
/// depth), how many Include lines it has expanded, and the bytes read and nodes parsed in all
/// its files. An import is one input: a file that includes another 256 times is as large as
/// the text it makes the parser read, and the caps bound that, not each file alone.
struct Includes {
  std::vector<fs::path> stack;
  std::size_t expanded = 0;
  std::size_t bytes = 0;
  std::size_t nodes = 0;
};

Graph parse_with_includes(std::string_view text, const fs::path& file, const SceneLimits& limits,
                          Includes& includes);

Graph read_with_includes(const fs::path& file, const SceneLimits& limits, Includes& includes) {
  return parse_with_includes(read_text_file(file, limits), file, limits, includes);
}

/// Replaces each top-level `Include: <path>` node by the nodes of that file.
Graph parse_with_includes(std::string_view text, const fs::path& file, const SceneLimits& limits,
                          Includes& includes) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(file, ec);
  includes.stack.push_back(ec ? file : canonical);
  includes.bytes += text.size();
  Graph parsed = Parser(text, file.string(), limits, includes.nodes).parse();
  Graph out;
  const auto fail_at = [&file](const Node& node, const std::string& problem) {
    throw InputError(file.string(), "line " + std::to_string(node.line), problem);
  };
  const auto check_frame_count = [&](const Node& node) {
    if (out.size() > limits.max_rai_frames)
      fail_at(node, "more than " + std::to_string(limits.max_rai_frames) +
                        " frames (SceneLimits::max_rai_frames)");
  };
  for (auto& node : parsed) {
    if (node.key != "Include") {
      out.push_back(std::move(node));
      check_frame_count(out.back());
      continue;
    }
    const auto* path = std::get_if<Text>(&node.value);
    if (!path || path->text.empty()) fail_at(node, "Include needs a file name, e.g. Include: <base.g>");
    const fs::path included = file.parent_path() / path->text;
    const fs::path included_canonical = fs::weakly_canonical(included, ec);
    if (std::find(includes.stack.begin(), includes.stack.end(),
                  ec ? included : included_canonical) != includes.stack.end())
      fail_at(node, "Include of " + quote(path->text) + " is cyclic");
    if (static_cast<int>(includes.stack.size()) >= limits.max_include_depth)
      fail_at(node, "Include nested deeper than " + std::to_string(limits.max_include_depth));
    if (++includes.expanded > limits.max_includes)
      fail_at(node, "more than " + std::to_string(limits.max_includes) +
                        " Include lines expanded in all (SceneLimits::max_includes)");
    std::error_code exists_ec;
    if (!fs::is_regular_file(included, exists_ec))
      fail_at(node, "included file " + quote(included.string(), 4 * kEchoedChars) + " does not exist");
    const std::string included_text = read_text_file(included, limits);
    if (includes.bytes + included_text.size() > limits.max_input_bytes)
      fail_at(node, "Include of " + quote(path->text) + " makes more than " +
                        std::to_string(limits.max_input_bytes) +
                        " bytes in all (SceneLimits::max_input_bytes)");
    Graph sub = parse_with_includes(included_text, included, limits, includes);
    for (auto& n : sub) out.push_back(std::move(n));
    check_frame_count(node);
  }
  includes.stack.pop_back();
  return out;
}

}  // namespace

Graph parse_graph(std::string_view text, const fs::path& file, const SceneLimits& limits) {
  Includes includes;
  return parse_with_includes(text, file, limits, includes);
}

Graph read_graph_file(const fs::path& file, const SceneLimits& limits) {
  Includes includes;
  return read_with_includes(file, limits, includes);
}

const Node* find_node(const Graph& graph, std::string_view key) {
  for (const auto& node : graph)
    if (node.key == key) return &node;
  return nullptr;
}

const char* value_type_name(const Value& value) {
  struct Visitor {
    const char* operator()(bool) const { return "boolean"; }
    const char* operator()(double) const { return "number"; }
    const char* operator()(const std::vector<double>&) const { return "vector"; }
    const char* operator()(const std::vector<std::string>&) const { return "list of words"; }
    const char* operator()(const Text&) const { return "string"; }
    const char* operator()(const Graph&) const { return "subgraph"; }
  };
  return std::visit(Visitor{}, value);
}

}  // namespace segman::rai
