// Small hand-built scenes for the world tests (every number in the tests is worked out by hand
// from these shapes), and the comparison they share.
#pragma once

#include "scene/scene.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

namespace segman::test {

/// Box2D computes in float, in the query's local frame: results are exact to this (metres).
inline constexpr double kExact = 1e-6;

inline void check_near(const Vec2& actual, const Vec2& expected) {
  CHECK(actual.x() == Approx(expected.x()).margin(kExact));
  CHECK(actual.y() == Approx(expected.y()).margin(kExact));
}

inline NamedBox named_box(std::string name, Vec2 center, Vec2 size, double corner_radius = 0.0) {
  return NamedBox{std::move(name), RoundedBox{center, size, corner_radius}};
}

inline Body body(std::string name, Vec2 position, std::vector<NamedBox> parts) {
  return Body{std::move(name), position, std::move(parts)};
}

/// A 4.1 m arena with no walls, the agent parked in a corner, no bodies.
inline Scene empty_scene() {
  Scene scene;
  scene.task = "hand-built";
  scene.paper_name = "Hand Built";
  scene.category = "no-obstacle";
  scene.agent.position = Vec2(-1.5, -1.5);
  scene.agent.radius = 0.2;
  scene.goal.center = Vec2(1.5, 1.5);
  return scene;
}

/// The shape most tests measure against: a wall centred at the origin, 1.0 x 0.4 with corner
/// radius 0.05, so its core rectangle is 0.9 x 0.3 (core corners at (+-0.45, +-0.15)).
inline NamedBox slab() { return named_box("slab", Vec2::Zero(), Vec2(1.0, 0.4), 0.05); }

/// A 1.0 x 0.2 wall "shelf" at the origin (top at y = 0.1, corner radius 0.02) and a 0.3 x 0.3
/// box "obj" (corner radius 0.02) resting on it at (0, 0.25); the agent parked far away.
inline Scene shelf_scene() {
  Scene scene = empty_scene();
  scene.walls.push_back(named_box("shelf", Vec2::Zero(), Vec2(1.0, 0.2), 0.02));
  scene.bodies.push_back(body("obj", Vec2(0.0, 0.25), {named_box("obj", Vec2::Zero(), Vec2(0.3, 0.3), 0.02)}));
  return scene;
}

}  // namespace segman::test
