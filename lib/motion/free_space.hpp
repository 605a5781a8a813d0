// The configuration spaces that Bi-RRT searches (docs/design.md): which positions of the
// moving shape are collision-free. Both are R^2 (every task is axis-aligned, nothing rotates).
//
//  - Agent space: the agent disc against the walls and every body at its current World position,
//    except the bodies of a `passable` mask (obstacles the obstacle-subset search removes).
//  - Object-as-agent space (*ref* make_agent): the agent removed, one body (the goal object)
//    translating freely with an inflated footprint, against the walls and the other bodies except
//    the passable ones, plus extra blocking boxes (where a subgoal got stuck, paper IV-A
//    step 4) that are not part of the World.
//
// The spaces only read the World; they hold a reference to it, so it must outlive them.
#pragma once

#include "motion/rrt_parameters.hpp"
#include "scene/scene.hpp"
#include "world/world.hpp"

#include <vector>

namespace segman {

/// A collision-free region of R^2 bounded by the arena.
class FreeSpace {
 public:
  FreeSpace(const Vec2& lower, const Vec2& upper) : lower_(lower), upper_(upper) {}
  virtual ~FreeSpace() = default;

  /// True when the moving shape placed at `q` and grown by `margin` (its Minkowski sum with a disc
  /// of that radius) penetrates no obstacle by more than `tolerance`. Touching is free.
  virtual bool is_free(const Vec2& q, double margin = 0.0, double tolerance = 0.0) const = 0;

  /// is_free against the walls alone, the bodies left out: a way out of a contact may slide
  /// along the body it touches, never into a wall (leaves_without_entering_walls). By default
  /// is_free itself, which is stricter.
  virtual bool walls_free(const Vec2& q, double margin, double tolerance) const {
    return is_free(q, margin, tolerance);
  }

  /// A conservative test for path disproofs: false only when no position within `radius` of q
  /// is free at `tolerance`. By default the shape at q with `radius` more tolerance: a rigid shape
  /// moved by d penetrates at most d deeper, so this holds for any space whose shape does not
  /// change with q.
  virtual bool may_be_free_within(const Vec2& q, double radius, double tolerance) const {
    return is_free(q, 0.0, tolerance + radius);
  }

  /// The box the configuration ranges over: the arena floor.
  const Vec2& lower() const { return lower_; }
  const Vec2& upper() const { return upper_; }

 private:
  Vec2 lower_;
  Vec2 upper_;
};

/// Agent space: q is the agent's centre.
class AgentFreeSpace final : public FreeSpace {
 public:
  AgentFreeSpace(const World& world, BodyMask passable);
  bool is_free(const Vec2& q, double margin = 0.0, double tolerance = 0.0) const override;
  bool walls_free(const Vec2& q, double margin, double tolerance) const override;

 private:
  const World& world_;
  double radius_;
  BodyMask passable_;
};

/// What the object-as-agent space leaves out of, or adds to, the World.
struct ObjectSpaceOptions {
  /// Bodies removed from the space (the moving body is always excluded).
  BodyMask passable = 0;
  /// Extra obstacles in world coordinates, e.g. where the object got stuck following a path.
  std::vector<RoundedBox> blockers;
};

/// The object-as-agent footprint of `body`, relative to the body origin: the axis-aligned bound of
/// its parts (exactly the part for a one-part body), each side raised to at least
/// `min_side_in_agent_diameters` x 2 x agent radius about the bound's centre. The corner radius
/// is kept (a compound body's is the smallest of its parts', so the bound still contains them).
/// A one-part body that is a turned box: the same rule in the box's own frame (the result is
/// that box, turned, each side raised); other turned or polygonal parts count by their bounding
/// boxes (axis_aligned_cover), a larger footprint, which can only refuse a free place.
RoundedBox object_as_agent_footprint(const Scene& scene, int body,
                                     double min_side_in_agent_diameters);

/// Object-as-agent space of one query: q is the moving body's origin, from where the body is now
/// to `goal`. The footprint is the inflated one (object_as_agent_footprint) except within the
/// own-footprint zone around the start and the goal (RrtParameters).
class ObjectFreeSpace final : public FreeSpace {
 public:
  ObjectFreeSpace(const World& world, int body, const Vec2& goal,
                  const ObjectSpaceOptions& options, const RrtParameters& parameters);
  bool is_free(const Vec2& q, double margin = 0.0, double tolerance = 0.0) const override;
  /// The footprint changes at the own-footprint zones' edges: near a zone, the own one is tested.
  bool may_be_free_within(const Vec2& q, double radius, double tolerance) const override;

  /// The footprint used with the body origin at q, grown by `margin`, in world coordinates. A
  /// body of several parts is tested part by part instead (see parts_), not with this box.
  RoundedBox footprint_at(const Vec2& q, double margin = 0.0) const;
  int body() const { return body_; }

 private:
  /// True when q is within `reach` of an end whose own-footprint zone applies.
  bool near_own_zone(const Vec2& q, double reach) const;
  /// `box` (world coordinates) penetrates no blocker and nothing of the World by more than
  /// `tolerance`.
  bool box_is_free(const RoundedBox& box, double tolerance) const;

  const World& world_;
  int body_;
  Vec2 start_, goal_;
  double own_zone_radius_;  ///< around start_ and goal_ ...
  bool start_zone_ = true;  ///< ... where the inflated footprint does not fit
  bool goal_zone_ = true;
  RoundedBox own_;          ///< the body's own footprint, relative to its origin
  RoundedBox inflated_;     ///< the object-as-agent footprint, relative to its origin
  BodyMask ignore_;         ///< passable bodies and the moving body itself
  std::vector<RoundedBox> blockers_;
  /// The parts of a body of several, relative to its origin; empty for a one-part body. Such a
  /// body is tested part by part, without the object-as-agent inflation: its bound would cover
  /// what the body encloses (Lock's L-shaped lock holds two bodies in its hook, so its bound
  /// collides wherever it goes). The inflation keeps room for the agent beside a goal object,
  /// and every goal object has one part.
  std::vector<RoundedBox> parts_;
};

/// Signed distance between two axis-aligned rounded boxes (pass axis_aligned_cover() of a turned one): positive = gap, negative = penetration
/// depth (exact for axis-aligned shapes: the core rectangles' distance or minus their smallest
/// overlap, less both corner radii).
double rounded_box_distance(const RoundedBox& a, const RoundedBox& b);

/// The smallest axis-aligned rounded box holding `shape`: `shape` itself when it is axis-aligned
/// (a disc included), else the bounding box of its core grown by its skin (corner radius = skin).
/// For the analytic tests that only know axis-aligned boxes (rounded_box_distance), where a
/// larger obstacle is the safe side: they may call a free place blocked, never the reverse.
RoundedBox axis_aligned_cover(const RoundedBox& shape);

/// True when every point of the polyline, checked at most `step` apart along each segment (both
/// ends included), is free in `space` with the given margin/tolerance. The check a planner runs
/// on a path it modified (e.g. after smoothing) before trusting it.
bool path_is_free(const FreeSpace& space, const std::vector<Vec2>& path, double step,
                  double margin = 0.0, double tolerance = 0.0);

/// A way out of the endpoint `from` (a grasp, an agent left on the box it placed): true when the
/// states of a -> b at most `step` apart (both ends included), each grown by step / 2, penetrate
/// by at most `tolerance` (the endpoint's contact may slide along the body it touches), and those
/// farther than `near` from `from` enter no wall at all (FreeSpace::walls_free). The tolerance
/// alone let a way out cut a corridor's corner 0.72 mm deep.
bool leaves_without_entering_walls(const FreeSpace& space, const Vec2& from, const Vec2& a,
                                   const Vec2& b, double step, double tolerance, double near);

}  // namespace segman
