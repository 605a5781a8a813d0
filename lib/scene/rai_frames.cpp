#include "scene/rai_frames.hpp"

#include "scene/input_error.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

namespace segman::rai {
namespace {

std::string frame_field(const std::string& name) { return "frame " + quote(name); }

/// One frame as written, after merging repeated definitions.
struct Definition {
  std::string name;
  std::string parent;
  Graph attributes;
  std::string file;
  int line = 0;
  /// Where each key stands in `attributes` (a key may be written more than once): merging a
  /// later definition costs its own length, however often the frame is defined again. Made by
  /// the first merge: most frames are defined once and never need it.
  std::map<std::string, std::vector<std::size_t>> positions;

  /// A later definition's attribute replaces every earlier one of its key, or is appended.
  void merge(Graph&& later) {
    if (positions.empty())
      for (std::size_t i = 0; i < attributes.size(); ++i) positions[attributes[i].key].push_back(i);
    for (auto& attribute : later) {
      auto& at = positions[attribute.key];
      if (at.empty()) {
        at.push_back(attributes.size());
        attributes.push_back(std::move(attribute));
      } else {
        for (const std::size_t i : at) attributes[i] = attribute;
      }
    }
  }
};

std::vector<Definition> merge_definitions(Graph&& top_level) {
  std::vector<Definition> definitions;
  std::map<std::string, std::size_t> index_of;
  for (auto& node : top_level) {
    if (!node.is_graph())
      throw InputError(node.file, frame_field(node.key),
                       "expected a frame 'NAME (parent) { ... }' at line " +
                           std::to_string(node.line) + ", got a " + value_type_name(node.value));
    if (node.parents.size() > 1)
      throw InputError(node.file, frame_field(node.key),
                       "has " + std::to_string(node.parents.size()) +
                           " parents (rai's joint-insertion syntax is not supported)");
    const std::string parent = node.parents.empty() ? "" : node.parents.front();
    const auto [it, inserted] = index_of.emplace(node.key, definitions.size());
    if (inserted) {
      definitions.push_back(
          {node.key, parent, std::move(std::get<Graph>(node.value)), node.file, node.line, {}});
      continue;
    }
    Definition& earlier = definitions[it->second];
    earlier.merge(std::move(std::get<Graph>(node.value)));
    if (!parent.empty()) earlier.parent = parent;
    earlier.file = node.file;
    earlier.line = node.line;
  }
  return definitions;
}

std::vector<double> read_numbers(std::string_view text, const std::string& file,
                                 const std::string& field) {
  std::vector<double> numbers;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == ' ' || text[i] == '\t' || text[i] == ',' || text[i] == '\n' || text[i] == '\r') {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && text[j] != ' ' && text[j] != '\t' && text[j] != ',' &&
           text[j] != '\n' && text[j] != '\r')
      ++j;
    std::string_view token = text.substr(i, j - i);
    if (token.front() == '+') token.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size() || token.empty())
      throw InputError(file, field,
                       "malformed number " + quote(text.substr(i, j - i)));
    numbers.push_back(value);
    i = j;
  }
  return numbers;
}

Eigen::Quaterniond unit_quaternion(double w, double x, double y, double z, const std::string& file,
                                   const std::string& field) {
  Eigen::Quaterniond q(w, x, y, z);
  if (!(q.norm() > 0.0) || !std::isfinite(q.norm()))
    throw InputError(file, field, "quaternion has zero or non-finite norm");
  return q.normalized();
}

Eigen::AngleAxisd axis_rotation(double angle, double x, double y, double z,
                                const std::string& file, const std::string& field) {
  const Eigen::Vector3d axis(x, y, z);
  if (!(axis.norm() > 0.0) || !std::isfinite(axis.norm()))
    throw InputError(file, field, "rotation axis has zero or non-finite length");
  return Eigen::AngleAxisd(angle, axis.normalized());
}

/// `[x y z]` or `[x y z qw qx qy qz]`.
Pose pose_from_vector(const std::vector<double>& v, const std::string& file,
                      const std::string& field) {
  Pose pose = Pose::Identity();
  if (v.size() != 3 && v.size() != 7)
    throw InputError(file, field,
                     "expected [x y z] or [x y z qw qx qy qz], got " + std::to_string(v.size()) +
                         " numbers");
  pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  if (v.size() == 7)
    pose.linear() = unit_quaternion(v[3], v[4], v[5], v[6], file, field).toRotationMatrix();
  return pose;
}

Pose pose_from_value(const Value& value, const std::string& file, const std::string& field) {
  if (const auto* v = std::get_if<std::vector<double>>(&value))
    return pose_from_vector(*v, file, field);
  if (const auto* t = std::get_if<Text>(&value)) return parse_transformation(t->text, file, field);
  throw InputError(file, field,
                   std::string("expected a vector or a transformation string, got a ") +
                       value_type_name(value));
}

std::string word_value(const Node& node, const std::string& file, const std::string& field) {
  if (const auto* t = std::get_if<Text>(&node.value)) return t->text;
  throw InputError(file, field + ": " + node.key,
                   std::string("expected a name, got a ") + value_type_name(node.value));
}

std::vector<double> size_value(const Node& node, const std::string& file,
                               const std::string& field) {
  if (const auto* v = std::get_if<std::vector<double>>(&node.value)) return *v;
  if (const auto* d = std::get_if<double>(&node.value)) return {*d};
  throw InputError(file, field + ": size",
                   std::string("expected numbers, got a ") + value_type_name(node.value));
}

bool contact_value(const Node& node, const std::string& file, const std::string& field) {
  if (const auto* d = std::get_if<double>(&node.value)) return *d != 0.0;
  if (const auto* b = std::get_if<bool>(&node.value)) return *b;
  throw InputError(file, field + ": contact",
                   std::string("expected a number, got a ") + value_type_name(node.value));
}

/// Interprets the attributes of one (merged) definition.
Frame read_frame(const Definition& def, const std::map<std::string, int>& index_of) {
  Frame frame;
  frame.name = def.name;
  frame.file = def.file;
  frame.line = def.line;
  const std::string field = frame_field(def.name);
  const Graph& a = def.attributes;
  if (!def.parent.empty()) {
    const auto it = index_of.find(def.parent);
    if (it == index_of.end())
      throw InputError(def.file, field, "unknown parent " + quote(def.parent));
    frame.parent = it->second;
  }
  const Node* shape = find_node(a, "shape");
  if (!shape) shape = find_node(a, "type");  // rai's old name for `shape`
  if (shape) frame.shape = word_value(*shape, def.file, field);
  if (const Node* joint = find_node(a, "joint")) frame.joint = word_value(*joint, def.file, field);
  if (const Node* size = find_node(a, "size")) frame.size = size_value(*size, def.file, field);
  if (const Node* core = find_node(a, "core")) frame.core = size_value(*core, def.file, field);
  if (const Node* contact = find_node(a, "contact"))
    frame.contact = contact_value(*contact, def.file, field);
  if (const Node* q = find_node(a, "Q"))
    frame.relative = pose_from_value(q->value, def.file, field + ": Q");
  for (const char* key : {"X", "pose"})
    if (const Node* x = find_node(a, key))
      frame.absolute = pose_from_value(x->value, def.file, field + ": " + key);
  for (const char* key : {"A", "B", "rel"})
    if (find_node(a, key)) frame.unsupported_key = key;
  for (const char* key : {"agent", "goal", "movable_go", "movable_o"})
    if (find_node(a, key)) frame.markers.emplace_back(key);
  if (const Node* logical = find_node(a, "logical"); logical && logical->is_graph())
    for (const Node& n : std::get<Graph>(logical->value)) frame.markers.push_back(n.key);
  return frame;
}

}  // namespace

Pose parse_transformation(const std::string& text, const std::string& file,
                          const std::string& field) {
  Pose pose = Pose::Identity();
  std::size_t i = 0;
  while (i < text.size()) {
    const char tag = text[i];
    if (tag == ' ' || tag == '\t' || tag == '<' || tag == '>' || tag == '\n' || tag == '\r') {
      ++i;
      continue;
    }
    const std::size_t open = text.find_first_not_of(" \t", i + 1);
    if (open == std::string::npos || text[open] != '(')
      throw InputError(file, field,
                       "malformed transformation " + quote(text) + " (expected tag(...))");
    const std::size_t close = text.find(')', open);
    if (close == std::string::npos)
      throw InputError(file, field, "unterminated '(' in transformation " + quote(text));
    const std::vector<double> x =
        read_numbers(std::string_view(text).substr(open + 1, close - open - 1), file, field);
    auto need = [&](std::size_t n) {
      if (x.size() != n)
        throw InputError(file, field,
                         printable(std::string_view(&tag, 1)) + "(...) takes " + std::to_string(n) +
                             " numbers, got " + std::to_string(x.size()));
    };
    switch (tag) {
      case 't':
        need(3);
        pose.translate(Eigen::Vector3d(x[0], x[1], x[2]));
        break;
      case 'd':
        need(4);
        pose.rotate(axis_rotation(x[0] * std::numbers::pi / 180.0, x[1], x[2], x[3], file, field));
        break;
      case 'r':
        need(4);
        pose.rotate(axis_rotation(x[0], x[1], x[2], x[3], file, field));
        break;
      case 'q':
        need(4);
        pose.rotate(unit_quaternion(x[0], x[1], x[2], x[3], file, field));
        break;
      default:
        throw InputError(file, field,
                         "unsupported transformation tag " + quote(std::string_view(&tag, 1)) +
                             " (supported: t, d, r, q)");
    }
    i = close + 1;
  }
  return pose;
}

FrameTree::FrameTree(Graph top_level) {
  const std::vector<Definition> definitions = merge_definitions(std::move(top_level));
  for (std::size_t i = 0; i < definitions.size(); ++i)
    index_of_[definitions[i].name] = static_cast<int>(i);
  for (const auto& def : definitions) frames_.push_back(read_frame(def, index_of_));

  // Parent cycles, in one pass: each chain is walked once up to a frame already known to reach a
  // root; meeting a frame of the walk in progress again closes a cycle.
  enum class Mark : unsigned char { kUnseen, kOnWalk, kReachesRoot };
  std::vector<Mark> mark(frames_.size(), Mark::kUnseen);
  std::vector<int> walk;
  for (std::size_t start = 0; start < frames_.size(); ++start) {
    walk.clear();
    for (int f = static_cast<int>(start); f >= 0 && mark[f] != Mark::kReachesRoot;
         f = frames_[f].parent) {
      if (mark[f] == Mark::kOnWalk) fail(frames_[start], "its parent chain is a cycle");
      mark[f] = Mark::kOnWalk;
      walk.push_back(f);
    }
    for (const int f : walk) mark[f] = Mark::kReachesRoot;
  }
  world_poses_.resize(frames_.size());
  pose_in_cache_.resize(frames_.size());
}

void FrameTree::fail(const Frame& frame, const std::string& problem) const {
  throw InputError(frame.file, frame_field(frame.name), problem);
}

int FrameTree::find(std::string_view name) const {
  const auto it = index_of_.find(std::string(name));
  return it == index_of_.end() ? -1 : it->second;
}

std::vector<int> FrameTree::children(int index) const {
  std::vector<int> result;
  for (std::size_t i = 0; i < frames_.size(); ++i)
    if (frames_[i].parent == index) result.push_back(static_cast<int>(i));
  return result;
}

Pose FrameTree::world_pose(int index) const {
  // Up the chain to the first frame whose world pose is known (or a root, or an absolute X),
  // then down, composing parent * Q: iterative, so a chain of any length costs no stack, and each
  // pose is computed once. An unsupported key is reported for the lowest frame that has one.
  std::vector<int> chain;
  for (int f = index; f >= 0 && !world_poses_.at(static_cast<std::size_t>(f)); f = frames_[f].parent) {
    const Frame& frame = frames_[f];
    if (!frame.unsupported_key.empty())
      fail(frame, "pose key " + quote(frame.unsupported_key) + " is not supported (use Q or X)");
    chain.push_back(f);
    if (!frame.relative && frame.absolute) break;
  }
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Frame& frame = frames_[*it];
    if (!frame.relative && frame.absolute) {
      world_poses_[*it] = *frame.absolute;
      continue;
    }
    const Pose parent = frame.parent >= 0 ? *world_poses_[frame.parent] : Pose::Identity();
    world_poses_[*it] = frame.relative ? parent * *frame.relative : parent;
  }
  return *world_poses_[index];
}

Pose FrameTree::pose_in(int index, int ancestor) const {
  world_pose(index);  // reports unsupported keys on the chain
  // Like world_pose: up to `ancestor` (or a frame whose pose in it is known, or an absolute X),
  // then down composing parent * Q, each frame once. Chains of one or two frames below the
  // ancestor, as rai's compound bodies have, come out exactly as written.
  const auto known = [&](int f) {
    return f == ancestor || (pose_in_cache_[f] && pose_in_cache_[f]->first == ancestor);
  };
  const auto pose_of = [&](int f) {
    return f == ancestor ? Pose::Identity() : pose_in_cache_[f]->second;
  };
  std::vector<int> chain;
  for (int f = index; !known(f); f = frames_[f].parent) {
    if (f < 0) throw std::logic_error("FrameTree::pose_in: not an ancestor");
    chain.push_back(f);
    if (!frames_[f].relative && frames_[f].absolute) break;
  }
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Frame& frame = frames_[*it];
    Pose pose;
    if (frame.relative)
      pose = pose_of(frame.parent) * *frame.relative;
    else if (frame.absolute)
      pose = world_pose(ancestor).inverse() * *frame.absolute;
    else
      pose = pose_of(frame.parent);
    pose_in_cache_[*it] = std::make_pair(ancestor, pose);
  }
  return pose_of(index);
}

}  // namespace segman::rai
