// Kinematic layer of the rai importer: turns the top-level nodes of a parsed .g graph into a tree
// of frames with world poses, the way rai's Configuration::readFromGraph does, for the attributes
// the reference scenes use. What the frames mean for the 2D task is decided in rai_import.cpp.
//
// Per frame (attributes inside its braces, later attributes overriding earlier ones):
//   - parent: the name in parentheses (at most one; the frame is a root without);
//   - `Q`: pose relative to the parent, `X` (alias `pose`): absolute world pose. Both may be a
//     vector [x y z] or [x y z qw qx qy qz] (rai quaternion order, normalised, sign ignored) or a
//     string of rai transformation tags applied left to right: t(x y z) translation,
//     d(deg ax ay az) rotation in degrees about an axis, r(rad ax ay az) the same in radians,
//     q(w x y z) quaternion; '<' '>' around it are optional. If both Q and X are given, Q wins,
//     as in rai (Frame::read applies X, then Q).
//   - `shape` (or the old `type`), `size`, `contact` (non-zero: collides), `joint`.
// Other attributes (colour, mass, logical, limits ...) are ignored. The keys `A`, `B` (joint
// pre/post transforms) and `rel` are not interpreted; a frame using them gets a pose only if
// nothing asks for it (e.g. the heat-map cameras), otherwise world_pose() throws.
//
// A frame defined twice is one frame: the later definition's attributes override the earlier
// ones key by key and a parent given again replaces the old one; the frame keeps the position of
// its first definition in file order. (The reference's resolved frame lists contain every name
// once; the bundled .g files define every frame once.)
#pragma once

#include "scene/rai_graph.hpp"

#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace segman::rai {

using Pose = Eigen::Isometry3d;

struct Frame {
  std::string name;
  int parent = -1;                 ///< index in FrameTree::frames(), -1 for a root
  std::string shape;               ///< e.g. "ssBox"; empty when the frame has no shape
  std::vector<double> size;        ///< as written (rai's layout depends on the shape)
  std::vector<double> core;        ///< `core` of an ssCvx: its points, x y z each
  bool contact = false;            ///< rai `contact` non-zero: the shape collides
  std::string joint;               ///< e.g. "rigid", "transXY"; empty when none
  std::optional<Pose> relative;    ///< `Q`
  std::optional<Pose> absolute;    ///< `X`; ignored when `relative` is set
  std::string unsupported_key;     ///< a pose key this importer does not interpret (A, B, rel)
  /// Role markers: the frame's attributes among agent, goal, movable_go, movable_o, and the keys
  /// of its `logical: { ... }` subgraph (e.g. gripper, object), in the order written.
  std::vector<std::string> markers;
  std::string file;                ///< where the (last) definition was written
  int line = 0;
};

class FrameTree {
 public:
  /// Throws InputError naming the frame: non-frame top-level node, several or unknown parents,
  /// a parent cycle, a malformed or mistyped Q/X/shape/size/contact/joint.
  explicit FrameTree(Graph top_level);

  const std::vector<Frame>& frames() const { return frames_; }
  /// Index of the frame called `name`, or -1.
  int find(std::string_view name) const;
  /// Frames whose parent is `index`, in file order.
  std::vector<int> children(int index) const;
  /// World pose of frame `index`; throws InputError if it or an ancestor has an unsupported key.
  Pose world_pose(int index) const;
  /// Pose of `index` in the frame of its ancestor `ancestor` (composed along the chain, so an
  /// unrotated offset comes out exactly as written).
  Pose pose_in(int index, int ancestor) const;

 private:
  [[noreturn]] void fail(const Frame& frame, const std::string& problem) const;

  std::vector<Frame> frames_;
  std::map<std::string, int> index_of_;
  mutable std::vector<std::optional<Pose>> world_poses_;  ///< computed on first use
  /// The last pose_in() of each frame: (ancestor, pose in it); a body's parts share their chain.
  mutable std::vector<std::optional<std::pair<int, Pose>>> pose_in_cache_;
};

/// Parses a rai transformation string ("t(1 0 0) d(90 0 0 1)", optionally in '<' '>').
/// Throws InputError(file, field, ...) on an unknown tag or a malformed number list.
Pose parse_transformation(const std::string& text, const std::string& file,
                          const std::string& field);

}  // namespace segman::rai
