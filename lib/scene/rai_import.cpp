#include "scene/rai_import.hpp"

#include "scene/input_error.hpp"
#include "scene/rai_frames.hpp"
#include "scene/scene_validation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <sstream>

namespace segman {
namespace {

using rai::Frame;
using rai::FrameTree;
using rai::Pose;

enum class RaiShape { kNone, kBox, kDisc, kPolygon, kUnsupported };

/// What a rai shape type is from above. Cameras and markers are drawing aids, never geometry.
RaiShape shape_kind(const std::string& shape) {
  if (shape.empty() || shape == "camera" || shape == "marker") return RaiShape::kNone;
  if (shape == "ssBox" || shape == "box") return RaiShape::kBox;
  if (shape == "ssCylinder" || shape == "cylinder") return RaiShape::kDisc;
  if (shape == "ssCvx") return RaiShape::kPolygon;
  return RaiShape::kUnsupported;
}

std::string number_text(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

/// Maps the frame tree of one .g file to a Scene (see rai_import.hpp for the rules).
class SceneBuilder {
 public:
  SceneBuilder(const std::filesystem::path& g_file, const RaiImportOptions& options,
               const SceneLimits& limits)
      : file_(g_file.string()), options_(options), limits_(limits),
        tree_(rai::read_graph_file(g_file, limits)) {
    agent_name_ = role(options_.agent, {"agent", "gripper"}, "ego", "--agent");
    if (options_.object.empty() && options_.goal.empty()) pair_marked_goal_objects();
    if (object_name_.empty()) {
      object_name_ = role(options_.object, {"movable_go"}, "obj", "--object");
      goal_name_ = role(options_.goal, {"goal"}, "goal", "--goal");
    }
    obstacles_ = options_.obstacles;
    if (obstacles_.empty())
      for (const Frame& f : tree_.frames())
        if (marked(f, {"movable_o"}) && f.name != object_name_) obstacles_.push_back(f.name);
  }

  /// Several frames marked movable_go, as multi-object rai scenes have them (obj1..objN with
  /// goal1..goalN): each goal object is paired with the goal frame of the same trailing number,
  /// the first pair being the scene's goal object. Frames that do not pair one to one are an
  /// InputError naming them. One marked object leaves the roles to role().
  void pair_marked_goal_objects() {
    std::vector<std::string> objects, goals;
    for (const Frame& f : tree_.frames()) {
      if (marked(f, {"movable_go"})) objects.push_back(f.name);
      if (marked(f, {"goal"})) goals.push_back(f.name);
    }
    if (objects.size() < 2) return;
    const auto number = [](const std::string& name) {
      std::size_t k = name.size();
      while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
      return name.substr(k);
    };
    std::vector<std::pair<std::string, std::string>> pairs;
    for (const std::string& object : objects) {
      std::vector<std::string> matching;
      for (const std::string& goal : goals)
        if (!number(object).empty() && number(goal) == number(object)) matching.push_back(goal);
      if (matching.size() != 1 || goals.size() != objects.size())
        throw InputError(file_, "--object",
                         "frames " + quote(objects[0]) + " and " + quote(objects[1]) +
                             " both carry the movable_go marker and the goal frames do not pair "
                             "with them one to one (number them objK and goalK, or choose one "
                             "with --object)");
      pairs.emplace_back(object, matching.front());
    }
    object_name_ = pairs.front().first;
    goal_name_ = pairs.front().second;
    more_pairs_.assign(pairs.begin() + 1, pairs.end());
  }

  Scene build(const std::filesystem::path& g_file) {
    Scene scene;
    scene.task = options_.task.empty() ? g_file.stem().string() : options_.task;
    scene.paper_name = options_.paper_name.empty() ? scene.task : options_.paper_name;
    scene.category = !options_.category.empty()
                         ? options_.category
                         : (obstacles_.empty() ? "no-obstacle" : "with-obstacle");
    scene.source = "rai " + g_file.filename().string();

    floor_ = required_frame(options_.floor, "floor", "--floor");
    agent_ = required_frame(agent_name_, "agent", "--agent");
    goal_ = required_frame(goal_name_, "goal", "--goal");
    for (const auto& [object, goal] : more_pairs_)
      more_goal_frames_.push_back(required_frame(goal, "goal", "--goal"));
    find_joint_roots();
    read_arena(scene);
    read_agent(scene);
    read_goal(scene);
    read_walls(scene);
    read_bodies(scene);
    read_task_bodies(scene);
    validate_scene(scene, file_, limits_);
    return scene;
  }

 private:
  [[noreturn]] void fail(int frame, const std::string& problem) const {
    const Frame& f = tree_.frames()[frame];
    throw InputError(f.file, "frame " + quote(f.name), problem);
  }

  static bool marked(const Frame& f, std::initializer_list<const char*> markers) {
    for (const std::string& m : f.markers)
      for (const char* wanted : markers)
        if (m == wanted) return true;
    return false;
  }

  /// The frame of a role: `option` when given, else the one frame with one of `markers`, else
  /// `fallback`. Two marked frames: the file must say which (InputError naming both).
  std::string role(const std::string& option, std::initializer_list<const char*> markers,
                   const char* fallback, const char* flag) const {
    if (!option.empty()) return option;
    std::vector<std::string> found;
    for (const Frame& f : tree_.frames())
      if (marked(f, markers)) found.push_back(f.name);
    if (found.size() > 1)
      throw InputError(file_, flag,
                       "frames " + quote(found[0]) + " and " + quote(found[1]) + " both carry the " +
                           *markers.begin() + " marker (choose one with " + flag + ")");
    return found.empty() ? fallback : found.front();
  }

  int required_frame(const std::string& name, const char* role, const char* flag) const {
    const int index = tree_.find(name);
    if (index < 0)
      throw InputError(file_, std::string(role),
                       "no frame named " + quote(name) + " (choose it with " + flag + ")");
    return index;
  }

  /// The nearest frame on the path from `index` to the root (itself included) that moves: has a
  /// joint, or is the agent. -1 for static frames.
  int joint_root(int index) const { return joint_roots_[index]; }

  /// joint_root() of every frame, each chain walked once (the tree has no cycles).
  void find_joint_roots() {
    const auto& frames = tree_.frames();
    constexpr int kUnknown = -2;
    joint_roots_.assign(frames.size(), kUnknown);
    std::vector<int> walk;
    for (int start = 0; start < static_cast<int>(frames.size()); ++start) {
      walk.clear();
      int root = -1;
      for (int f = start; f >= 0; f = frames[f].parent) {
        if (joint_roots_[f] != kUnknown) {
          root = joint_roots_[f];
          break;
        }
        if (!frames[f].joint.empty() || f == agent_) {
          root = f;
          break;
        }
        walk.push_back(f);
      }
      for (const int f : walk) joint_roots_[f] = root;
      if (root >= 0 && joint_roots_[root] == kUnknown) joint_roots_[root] = root;
    }
  }

  /// Is frame `index` a contact shape that must appear in the 2D world?
  bool is_collision_shape(int index) const {
    const Frame& f = tree_.frames()[index];
    if (!f.contact) return false;
    const RaiShape kind = shape_kind(f.shape);
    if (kind == RaiShape::kUnsupported)
      fail(index, "shape " + quote(f.shape) + " is not supported (ssBox, box, ssCylinder, cylinder, ssCvx)");
    return kind != RaiShape::kNone;
  }

  /// Rotation angle about z of a world rotation, rejecting any tilt of the z axis.
  double planar_angle(int index, const Eigen::Matrix3d& R) const {
    if (std::abs(R(2, 2) - 1.0) > limits_.rotation_tolerance)
      fail(index, "is rotated out of the plane (its z axis points along (" + number_text(R(0, 2)) +
                      ", " + number_text(R(1, 2)) + ", " + number_text(R(2, 2)) + "))");
    return std::atan2(R(1, 0), R(0, 0));
  }

  /// A box's turn about z: a multiple of 90 degrees (within SceneLimits::rotation_tolerance) is
  /// applied by swapping extents, so that an axis-aligned file stays an axis-aligned scene
  /// (`swap`, angle 0); any other turn is kept as the box's angle.
  struct BoxTurn {
    bool swap = false;
    double angle = 0.0;
  };
  BoxTurn box_turn(int index, const Eigen::Matrix3d& R) const {
    const double angle = planar_angle(index, R);
    const double quarter = std::numbers::pi / 2;
    const double turns = std::round(angle / quarter);
    if (std::abs(angle - turns * quarter) > limits_.rotation_tolerance) return BoxTurn{false, angle};
    return BoxTurn{static_cast<long long>(std::abs(turns)) % 2 == 1, 0.0};
  }

  void need_size(int index, std::size_t n, const char* layout) const {
    const Frame& f = tree_.frames()[index];
    if (f.size.size() < n)
      fail(index, f.shape + " size needs " + layout + ", got " + std::to_string(f.size.size()) +
                      " numbers");
  }

  /// The footprint (extents and corner radius; centre left at zero) of a box or disc frame whose
  /// world rotation is `R` (callers have checked the shape kind).
  RoundedBox footprint(int index, const Eigen::Matrix3d& R) const {
    const Frame& f = tree_.frames()[index];
    RoundedBox box;
    if (shape_kind(f.shape) == RaiShape::kDisc) {
      planar_angle(index, R);
      return make_disc(Vec2::Zero(), disc_radius(index));
    }
    if (shape_kind(f.shape) == RaiShape::kPolygon) return convex_footprint(index, R);
    if (f.shape == "ssBox") {
      need_size(index, 4, "[sx sy sz r]");
      box.corner_radius = f.size[3];
    } else {
      need_size(index, 3, "[sx sy sz]");
    }
    box.size = Vec2(f.size[0], f.size[1]);
    const BoxTurn turn = box_turn(index, R);
    if (turn.swap) box.size = Vec2(box.size.y(), box.size.x());
    box.angle = turn.angle;
    return box;
  }

  /// An ssCvx seen from above: the x, y of its `core` points (a prism's two layers give each
  /// point twice: the first is kept), in the order written, counter-clockwise (a clockwise list is
  /// reversed); `size` [r] its skin radius. Convexity is then validate_scene's rule.
  RoundedBox convex_footprint(int index, const Eigen::Matrix3d& R) const {
    const Frame& f = tree_.frames()[index];
    if (f.core.empty() || f.core.size() % 3 != 0)
      fail(index, "ssCvx needs core: [x y z ...] (3 numbers per point), got " + std::to_string(f.core.size()) +
                      " numbers");
    std::vector<Vec2> points;
    for (std::size_t k = 0; k + 2 < f.core.size(); k += 3) {
      const Vec2 p(f.core[k], f.core[k + 1]);
      if (points.size() > limits_.max_polygon_vertices) break;  // validate_scene names the cap
      if (std::find(points.begin(), points.end(), p) == points.end()) points.push_back(p);
    }
    double twice_area = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Vec2& a = points[k];
      const Vec2& b = points[(k + 1) % points.size()];
      twice_area += a.x() * b.y() - a.y() * b.x();
    }
    if (twice_area < 0.0) std::reverse(points.begin(), points.end());
    return RoundedBox{Vec2::Zero(), Vec2::Zero(), f.size.empty() ? 0.0 : f.size.back(), planar_angle(index, R),
                      segman::ShapeKind::Polygon, std::move(points)};
  }

  double disc_radius(int index) const {
    need_size(index, 2, "[height radius ...]");
    return tree_.frames()[index].size[1];
  }

  Vec2 world_xy(int index) const { return tree_.world_pose(index).translation().head<2>(); }

  /// The floor and the goal are rectangles in the Scene: a disc there would silently change.
  void require_box(int index, const char* role) const {
    const Frame& f = tree_.frames()[index];
    if (shape_kind(f.shape) != RaiShape::kBox)
      fail(index, std::string("the ") + role + " must be an ssBox or box, has shape " +
                      quote(f.shape));
  }

  void read_arena(Scene& scene) const {
    require_box(floor_, "floor");
    const Pose pose = tree_.world_pose(floor_);
    RoundedBox box = footprint(floor_, pose.linear());
    box.center = pose.translation().head<2>();
    // A turned floor (a turned `world`): the arena is the sampling region, its bounding box.
    const Bounds bounds = shape_bounds(box);
    scene.arena_min = bounds.lower;
    scene.arena_max = bounds.upper;
  }

  void read_agent(Scene& scene) const {
    const Frame& f = tree_.frames()[agent_];
    if (shape_kind(f.shape) != RaiShape::kDisc)
      fail(agent_, "the agent must be an ssCylinder or cylinder, has shape " + quote(f.shape));
    planar_angle(agent_, tree_.world_pose(agent_).linear());
    scene.agent.name = f.name;
    scene.agent.position = world_xy(agent_);
    scene.agent.radius = disc_radius(agent_);
  }

  void read_goal(Scene& scene) const {
    scene.goal = goal_region(goal_);
    for (std::size_t k = 0; k < more_pairs_.size(); ++k)
      scene.more_goals.push_back({more_pairs_[k].first, goal_region(more_goal_frames_[k])});
  }

  Goal goal_region(int frame) const {
    require_box(frame, "goal");
    const Pose pose = tree_.world_pose(frame);
    const RoundedBox box = footprint(frame, pose.linear());
    return Goal{tree_.frames()[frame].name, pose.translation().head<2>(), box.size, box.angle};
  }

  NamedBox world_box(int index) const {
    const Pose pose = tree_.world_pose(index);
    RoundedBox box = footprint(index, pose.linear());
    box.center = pose.translation().head<2>();
    return {tree_.frames()[index].name, box};
  }

  void read_walls(Scene& scene) const {
    const int n = static_cast<int>(tree_.frames().size());
    for (int i = 0; i < n; ++i) {
      const bool is_goal = i == goal_ || std::find(more_goal_frames_.begin(), more_goal_frames_.end(),
                                                   i) != more_goal_frames_.end();
      if (i == floor_ || is_goal || joint_root(i) >= 0 || !is_collision_shape(i)) continue;
      scene.walls.push_back(world_box(i));
    }
  }

  /// Every rigid body with at least one contact part; other jointed frames may carry no contact
  /// shape (the agent is handled by read_agent, and may not carry extra shapes either).
  void read_bodies(Scene& scene) const {
    const int n = static_cast<int>(tree_.frames().size());
    std::vector<std::vector<int>> parts_of(tree_.frames().size());  // by joint root, file order
    for (int i = 0; i < n; ++i)
      if (joint_root(i) >= 0 && i != agent_ && is_collision_shape(i)) parts_of[joint_root(i)].push_back(i);
    for (int b = 0; b < n; ++b) {
      const Frame& root = tree_.frames()[b];
      if (root.joint.empty() && b != agent_) continue;
      const std::vector<int>& parts = parts_of[b];
      if (b == agent_) {
        if (!parts.empty())
          fail(parts.front(),
               "is a contact shape attached to the agent; the agent must be a single disc");
        continue;
      }
      if (root.joint != "rigid") {
        if (!parts.empty())
          fail(b, "joint " + quote(root.joint) + " is not supported: only rigid bodies (joint: rigid) "
                  "and the agent can move in the 2D world");
        continue;
      }
      if (parts.empty()) continue;
      scene.bodies.push_back(rigid_body(b, parts));
    }
  }

  Body rigid_body(int b, const std::vector<int>& parts) const {
    const Pose body_pose = tree_.world_pose(b);
    Body body;
    body.name = tree_.frames()[b].name;
    body.position = body_pose.translation().head<2>();
    for (int p : parts) {
      const Pose world = tree_.world_pose(p);
      RoundedBox box = footprint(p, world.linear());
      // Offset composed down from the body frame (exact for unrotated offsets), in world axes.
      box.center = (body_pose.linear() * tree_.pose_in(p, b).translation()).head<2>();
      body.parts.push_back({tree_.frames()[p].name, box});
    }
    return body;
  }

  /// The goal object and the movable obstacles must be bodies of the scene.
  void read_task_bodies(Scene& scene) const {
    auto require_body = [&](const std::string& name, const std::string& role, const char* flag) {
      if (scene.body_index(name) >= 0) return;
      const int frame = tree_.find(name);
      if (frame < 0)
        throw InputError(file_, role, "no frame named " + quote(name) + " (" + flag + ")");
      fail(frame, "is not a movable body (" + std::string(flag) +
                      " needs a frame with joint: rigid and a contact shape)");
    };
    require_body(object_name_, "goal object", "--object");
    scene.goal_object = object_name_;
    for (const auto& [object, goal] : more_pairs_) require_body(object, "goal object", "--object");
    for (const auto& name : obstacles_)
      require_body(name, "movable obstacle", "--obstacles");
    scene.movable_obstacles = obstacles_;
  }

  std::string file_;
  const RaiImportOptions& options_;
  std::string agent_name_, object_name_, goal_name_;  ///< the roles' frames (options or markers)
  /// Further goal objects and their goal frames (several frames marked movable_go), by name and
  /// by frame index of the goal.
  std::vector<std::pair<std::string, std::string>> more_pairs_;
  std::vector<int> more_goal_frames_;
  std::vector<std::string> obstacles_;
  const SceneLimits& limits_;
  FrameTree tree_;
  int floor_ = -1, agent_ = -1, goal_ = -1;
  std::vector<int> joint_roots_;
};

}  // namespace

Scene import_rai(const std::filesystem::path& g_file, const RaiImportOptions& options,
                 const SceneLimits& limits) {
  return SceneBuilder(g_file, options, limits).build(g_file);
}

}  // namespace segman
