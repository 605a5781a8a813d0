#include "world/stability_step.hpp"

#include "world/box2d_shapes.hpp"

#include <box2d/b2_body.h>
#include <box2d/b2_circle_shape.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_world.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace segman {
namespace {

/// The scene geometry at the stability test's length scale.
class ScaledCopy {
 public:
  explicit ScaledCopy(double scale) : scale_(scale) {}

  b2Vec2 point(const Vec2& p) const { return to_b2(scale_ * p); }

  RoundedBox box(const RoundedBox& b) const {
    RoundedBox scaled = b;
    scaled.center *= scale_;
    scaled.size *= scale_;
    scaled.corner_radius *= scale_;
    for (Vec2& v : scaled.vertices) v *= scale_;
    return scaled;
  }

  double length(double l) const { return l / scale_; }  // back to scene metres

 private:
  double scale_;
};

b2Body* add_body(b2World& world, b2BodyType type, const b2Vec2& position) {
  b2BodyDef def;
  def.type = type;
  def.position = position;
  def.fixedRotation = true;  // nothing rotates while a plan runs (docs/planar-geometry.md)
  return world.CreateBody(&def);
}

void add_box(b2Body& body, const RoundedBox& box, const WorldParameters& parameters) {
  const Box2dShape shape = box2d_shape(box, parameters);
  b2FixtureDef fixture;
  fixture.shape = &shape.shape();
  fixture.density = 0.0f;  // mass is set per body below, never from the (possibly zero) core area
  body.CreateFixture(&fixture);
}

}  // namespace

double stability_wall_margin(const WorldParameters& parameters) {
  return 2.0 * b2_aabbExtension / parameters.stability_length_scale;
}

double largest_release_motion(const Scene& scene, const Configuration& config, const WorldParameters& parameters,
                              const std::vector<int>& walls) {
  if (config.bodies.size() != scene.bodies.size()) {
    throw std::invalid_argument("largest_release_motion: configuration has " + std::to_string(config.bodies.size()) +
                                " body positions, scene has " + std::to_string(scene.bodies.size()));
  }
  const ScaledCopy scaled(parameters.stability_length_scale);
  // On the heap: a b2World embeds Box2D's 100 KB stack allocator. Zero gravity: seen from above.
  const auto owned_world = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  b2World& world = *owned_world;
  world.SetContinuousPhysics(false);  // nothing moves fast: no time-of-impact sub-steps

  for (const int w : walls) {
    const NamedBox& wall = scene.walls.at(static_cast<std::size_t>(w));
    RoundedBox local = scaled.box(wall.box);
    local.center = Vec2::Zero();
    add_box(*add_body(world, b2_staticBody, scaled.point(wall.box.center)), local, parameters);
  }

  b2CircleShape agent_disc;
  agent_disc.m_radius = static_cast<float>(parameters.stability_length_scale * scene.agent.radius);
  add_body(world, b2_staticBody, scaled.point(config.agent))->CreateFixture(&agent_disc, 0.0f);

  std::vector<b2Body*> bodies;
  std::vector<b2Vec2> start;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    b2Body* body = add_body(world, b2_dynamicBody, scaled.point(config.bodies[i]));
    for (const NamedBox& part : scene.bodies[i].parts) add_box(*body, scaled.box(part.box), parameters);
    // Equal unit masses: the question is whether anything moves, not how mass splits the push.
    b2MassData mass;
    mass.mass = 1.0f;
    mass.center.SetZero();
    mass.I = 0.0f;
    body->SetMassData(&mass);
    bodies.push_back(body);
    start.push_back(body->GetPosition());
  }

  world.Step(static_cast<float>(parameters.stability_time_step), parameters.stability_velocity_iterations,
             parameters.stability_position_iterations);

  double motion = 0.0;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    motion = std::max(motion, static_cast<double>((bodies[i]->GetPosition() - start[i]).Length()));
  }
  return scaled.length(motion);
}

}  // namespace segman
