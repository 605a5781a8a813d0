// The kinematic layer: rai transformation strings, Q/X composition, repeated definitions, and the
// world pose of every frame of the 15 reference scenes against the poses rai itself computed.
#include "scene/input_error.hpp"
#include "scene/rai_frames.hpp"
#include "scene_test_support.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace segman;
using namespace segman::rai;
using Catch::Matchers::Contains;

namespace {

Pose parse(const std::string& text) { return parse_transformation(text, "t.g", "frame 'f'"); }

Eigen::Vector3d translation_of(const FrameTree& tree, const std::string& name) {
  const int index = tree.find(name);
  REQUIRE(index >= 0);
  return tree.world_pose(index).translation();
}

FrameTree tree_of(const std::string& text) { return FrameTree(parse_graph(text, "t.g")); }

}  // namespace

TEST_CASE("t() and d() strings: tags apply left to right in the moving frame", "[rai][frames]") {
  CHECK(parse("t(1.6 -.1 0.3)").translation().isApprox(Eigen::Vector3d(1.6, -0.1, 0.3)));
  CHECK(parse("<t(0 0 1)>").translation() == Eigen::Vector3d(0, 0, 1));
  CHECK(parse("t(1, 2, 3)").translation() == Eigen::Vector3d(1, 2, 3));

  // Translate, then turn: the turn does not move the origin.
  const Pose a = parse("t(1 0 0) d(90 0 0 1)");
  CHECK(a.translation().isApprox(Eigen::Vector3d(1, 0, 0), 1e-15));
  const Eigen::Matrix3d quarter_turn =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  CHECK(a.linear().isApprox(quarter_turn));
  // Turn, then translate along the turned x axis, which is world y.
  CHECK(parse("d(90 0 0 1) t(1 0 0)").translation().isApprox(Eigen::Vector3d(0, 1, 0), 1e-15));
  // The axis is normalised; r() takes radians; q() a (w x y z) quaternion, normalised.
  CHECK(parse("d(180 0 0 5)").linear().isApprox(parse("r(3.141592653589793 0 0 1)").linear()));
  CHECK(parse("q(2 0 0 0)").linear().isIdentity());
  CHECK(parse("d(180 1 0 0)").linear()(2, 2) == Approx(-1.0));
}

TEST_CASE("malformed transformation strings are errors naming the field", "[rai][frames]") {
  REQUIRE_THROWS_WITH(parse("E(0 0 1)"),
                      Contains("t.g: frame 'f': ") && Contains("unsupported transformation tag "
                                                               "'E'"));
  REQUIRE_THROWS_WITH(parse("t(1 2)"), Contains("t(...) takes 3 numbers, got 2"));
  REQUIRE_THROWS_WITH(parse("d(90 0 0 0)"), Contains("rotation axis has zero"));
  REQUIRE_THROWS_WITH(parse("q(0 0 0 0)"), Contains("zero or non-finite norm"));
  REQUIRE_THROWS_WITH(parse("t(1 2 3"), Contains("unterminated '('"));
  REQUIRE_THROWS_WITH(parse("t(1 x 3)"), Contains("malformed number 'x'"));
  REQUIRE_THROWS_WITH(parse("t 1 2 3"), Contains("expected tag(...)"));
}

TEST_CASE("Q composes with the parent's pose, X is absolute, and Q wins over X", "[rai][frames]") {
  const FrameTree tree = tree_of(
      "world { X:[0 0 .1] }\n"
      "turned (world) { Q:\"t(1 0 0) d(90 0 0 1)\" }\n"
      "child (turned) { Q:[0.5 0 0] }\n"
      "grandchild (child) { Q:[0 0 0.2, -1, 0, 0, 0] }\n"  // quaternion -1: identity
      "absolute (turned) { X:[0.3 0.4 0.5] }\n"
      "both (turned) { X:[9 9 9], Q:[0 0.5 0] }\n"
      "bare (child) { shape:camera }\n");
  CHECK(translation_of(tree, "turned").isApprox(Eigen::Vector3d(1, 0, 0.1)));
  CHECK(translation_of(tree, "child").isApprox(Eigen::Vector3d(1, 0.5, 0.1)));  // x turned to y
  CHECK(translation_of(tree, "grandchild").isApprox(Eigen::Vector3d(1, 0.5, 0.3)));
  CHECK(translation_of(tree, "absolute") == Eigen::Vector3d(0.3, 0.4, 0.5));
  CHECK(translation_of(tree, "both").isApprox(Eigen::Vector3d(0.5, 0, 0.1)));  // y turned to -x
  CHECK(translation_of(tree, "bare").isApprox(Eigen::Vector3d(1, 0.5, 0.1)));  // no Q: parent's
  // pose_in composes down from the ancestor: exact for unrotated offsets.
  const Pose offset = tree.pose_in(tree.find("grandchild"), tree.find("turned"));
  CHECK(offset.translation() == Eigen::Vector3d(0.5, 0, 0.2));
  CHECK(tree.pose_in(tree.find("absolute"), tree.find("turned")).translation().isApprox(
      Eigen::Vector3d(0.4, 0.7, 0.4)));
  CHECK(tree.children(tree.find("turned")) ==
        std::vector<int>{tree.find("child"), tree.find("absolute"), tree.find("both")});
}

TEST_CASE("a frame defined twice is one frame whose later definition's keys win", "[rai][frames]") {
  const FrameTree tree = tree_of(
      "world {}\n"
      "other {}\n"
      "obj (world) { shape:ssBox, size:[.3 .3 .2 .02], Q:[1 0 0], contact:1 }\n"
      "obj (other) { Q:[2 0 0] }\n");
  REQUIRE(tree.frames().size() == 3);
  const Frame& obj = tree.frames()[2];
  CHECK(obj.name == "obj");
  CHECK(obj.parent == tree.find("other"));
  CHECK(obj.shape == "ssBox");  // kept from the first definition
  CHECK(obj.contact);
  CHECK(translation_of(tree, "obj") == Eigen::Vector3d(2, 0, 0));
  CHECK(obj.line == 4);
}

TEST_CASE("frame-level errors name the frame", "[rai][frames]") {
  REQUIRE_THROWS_WITH(tree_of("a (nowhere) {}"),
                      Contains("t.g: frame 'a': unknown parent 'nowhere'"));
  REQUIRE_THROWS_WITH(tree_of("a (b) {}\nb (a) {}"), Contains("parent chain is a cycle"));
  REQUIRE_THROWS_WITH(tree_of("a {}\nb {}\nj (a b) {}"), Contains("frame 'j': has 2 parents"));
  REQUIRE_THROWS_WITH(tree_of("a: 3"), Contains("frame 'a'") && Contains("got a number"));
  REQUIRE_THROWS_WITH(tree_of("a { Q:[1 2] }"),
                      Contains("frame 'a': Q: ") && Contains("got 2 numbers"));
  REQUIRE_THROWS_WITH(tree_of("a { Q:{} }"),
                      Contains("frame 'a': Q: ") && Contains("got a subgraph"));
  REQUIRE_THROWS_WITH(tree_of("a { size:\"big\" }"), Contains("frame 'a': size: "));
  REQUIRE_THROWS_WITH(tree_of("a { shape:[1 2] }"), Contains("frame 'a': shape: "));
  REQUIRE_THROWS_WITH(tree_of("a { contact:\"yes\" }"), Contains("frame 'a': contact: "));
}

TEST_CASE("an uninterpreted pose key only matters when the pose is used", "[rai][frames]") {
  const FrameTree tree = tree_of("world {}\ncam (world) { rel:[0 0 2 1 0 0 0] }\nlens (cam) {}\n");
  REQUIRE_THROWS_WITH(tree.world_pose(tree.find("lens")),
                      Contains("frame 'cam': pose key 'rel' is not supported"));
  CHECK(tree.world_pose(tree.find("world")).isApprox(Pose::Identity()));
}

TEST_CASE("world poses of every frame of the reference scenes equal rai's "
          "own", "[rai][frames][reference]") {
  int frames_checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::test_data("resolved"))) {
    if (entry.path().extension() != ".json") continue;
    const auto ref = nlohmann::json::parse(test::read_text(entry.path()));
    const std::string task = ref["task"];
    INFO("task " << task);
    const auto g_file = test::test_data("rai-reference/" + task + "/" + task + ".g");
    const FrameTree tree(read_graph_file(g_file));
    for (const auto& frame : ref["frames"]) {
      const std::string name = frame["name"];
      INFO("frame " << name);
      const int index = tree.find(name);
      REQUIRE(index >= 0);
      const Pose pose = tree.world_pose(index);
      const auto& p = frame["position"];
      CHECK((pose.translation() - Eigen::Vector3d(p[0], p[1], p[2])).cwiseAbs().maxCoeff() <= 1e-9);
      const auto& q = frame["quaternion"];
      const Eigen::Quaterniond rq(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                                  q[3].get<double>());
      CHECK((pose.linear() - rq.toRotationMatrix()).cwiseAbs().maxCoeff() <= 1e-9);
      CHECK(tree.frames()[index].shape == frame["shape"].get<std::string>());
      CHECK(tree.frames()[index].contact == (frame["contact"].get<int>() != 0));
      const std::string joint = frame["joint"].is_null() ? "" : frame["joint"].get<std::string>();
      CHECK(tree.frames()[index].joint == joint);
      ++frames_checked;
    }
  }
  CHECK(frames_checked == 236);  // every frame of the 15 resolved files
}
