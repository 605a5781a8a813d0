// Grasp geometry (the paper's grasp model, touch): agent positions that touch a body, used as
// initial guesses of the pick and pick-and-place problems.
#pragma once

#include "world/world.hpp"

#include <optional>
#include <random>
#include <vector>

namespace segman {

/// The agent position nearest to `point` at which the agent disc of `radius` touches `body`
/// (signed distance 0): Newton steps point -= d * normal on the signed distance, exact in one
/// step wherever the closest feature does not change.
Vec2 project_to_touch(const World& world, int body, double radius, Vec2 point);

/// `grasp` (a place where the agent disc of `radius` touches `body`) slid along the body's
/// surface, still touching it, until the disc keeps `clearance` from every wall: each step moves
/// it along the contact's tangent by what the closest wall lacks, divided by how much of the
/// wall's normal the tangent carries. `grasp` itself when it keeps the clearance already; nullopt
/// when the face leaves no room for it (a wall across the face, or walls on both sides closer
/// than the clearance) or the slid place penetrates anything by more than `tolerance`. A box
/// placed off a corridor's middle has the middle of its face a hair from a wall, and a grasp
/// there is a collision a robot cannot follow.
std::optional<Vec2> slide_off_walls(const World& world, int body, double radius, const Vec2& grasp,
                                    double clearance, double tolerance);
/// slide_off_walls where it finds a place, else `grasp` as it is; `grasp` too when `clearance`
/// is not positive (no wall clearance asked for).
Vec2 slid_off_walls_or_kept(const World& world, int body, double radius, const Vec2& grasp,
                            double clearance, double tolerance);

/// Candidate grasps of `body` at its current position: the middle of every side of every part
/// pushed out by the agent radius (a flat contact, the most stable for a rigid carry), then both
/// ends of the flat part of every side (where a corridor leaves room only beside a wall), followed
/// by the touch point nearest `agent` (where an agent that already holds the body stays). Candidates
/// where the agent penetrates anything by more than `tolerance` are dropped; one closer to a wall
/// than `wall_clearance` is slid off it where its face leaves room (slide_off_walls), else kept
/// as it is; duplicates merged.
std::vector<Vec2> grasp_candidates(const World& world, int body, double radius, const Vec2& agent,
                                   double tolerance, double wall_clearance = 0.0);

/// A random touch point of `body`: the projection of a point drawn uniformly on a circle around
/// the body's bounding box (a random initial state of the pick problem). Draws where the agent
/// would penetrate something by more than `tolerance` are redrawn, up to `draws` times in all
/// (the last draw is returned if none is free): a grasp facing a wall is a wasted restart.
Vec2 random_grasp(const World& world, int body, double radius, std::mt19937_64& rng,
                  double tolerance, int draws);

/// A box bounding a body's parts at its current position, its sides along `axes`.
struct BodyBounds {
  Vec2 center = Vec2::Zero();     ///< world coordinates
  Vec2 half_size = Vec2::Zero();  ///< half extents along axes.col(0) and axes.col(1)
  Eigen::Matrix2d axes = Eigen::Matrix2d::Identity();  ///< the box's axes, world coordinates

  /// The box's axis 0 or 1 as a world direction.
  Vec2 axis(int i) const { return axes.col(i); }
  /// A world vector's coordinates along the box's axes.
  Vec2 local(const Vec2& v) const { return axes.transpose() * v; }
};
/// The smallest axis-aligned box holding `body`'s parts (world axes).
BodyBounds body_bounds(const World& world, int body);
/// The smallest box holding `body`'s parts in the body's own frame: its axes turned by the angle
/// its parts share modulo 90 degrees (discs have none), so a turned box is bounded by itself and
/// a push "along an axis" is along its faces in any turned world. body_bounds where the parts
/// share no angle, or share 0.
BodyBounds body_frame_bounds(const World& world, int body);
/// Where the agent disc of `radius` touches `bounds` at the middle of its side facing `sign`
/// (+1 or -1) along `axis` (0 or 1 of bounds.axes): the push or pull grasp of a carry along that
/// axis.
Vec2 side_middle(const BodyBounds& bounds, int axis, double sign, double radius);
/// Where the agent disc can stand on that side: side_middle when the disc there collides with
/// nothing but the bodies in `ignore` (World::disc_collides, `tolerance`), else the free place
/// nearest to it slid along the side, the disc's centre within the side's extent (a body at a
/// corridor's turn, off the corridor's middle, has a free side whose middle grazes a wall);
/// nullopt when the whole side faces a wall.
std::optional<Vec2> free_side_contact(const World& world, const BodyBounds& bounds, int axis,
                                      double sign, double radius, BodyMask ignore,
                                      double tolerance);

}  // namespace segman
