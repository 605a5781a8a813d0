#include "world/world.hpp"

#include "world/box2d_shapes.hpp"
#include "world/narrow_phase.hpp"
#include "world/stability_step.hpp"

#include <box2d/b2_body.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_world.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace segman {

/// One fixture of the world. The fixture's user data points here.
struct World::ShapeEntry {
  ShapeRef ref;
  const b2PolygonShape* polygon = nullptr;  ///< the fixture's shape, in its owner's frame
  Vec2 lower = Vec2::Zero();                ///< bounds of the rounded box in its owner's frame
  Vec2 upper = Vec2::Zero();
};

namespace {

/// Float rounding of the bounds handed to Box2D's broad phase (metres): the double-precision
/// bounds test in for_each_shape_near is the real filter.
constexpr double kBroadPhaseSlack = 1e-5;

/// Adapts a callable to Box2D's query callback interface.
template <class Report>
class QueryAdapter final : public b2QueryCallback {
 public:
  explicit QueryAdapter(Report& report) : report_(report) {}
  bool ReportFixture(b2Fixture* fixture) override { return report_(*fixture); }

 private:
  Report& report_;
};

bool boxes_overlap(const Vec2& lower_a, const Vec2& upper_a, const Vec2& lower_b, const Vec2& upper_b) {
  return (lower_a.array() <= upper_b.array()).all() && (lower_b.array() <= upper_a.array()).all();
}

}  // namespace

World::World(const Scene& scene) : World(scene, WorldParameters{}) {}

World::World(const Scene& scene, const WorldParameters& parameters)
    : scene_(scene), parameters_(parameters), world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  if (body_count() > kMaxBodies) {
    throw std::invalid_argument("World: " + std::to_string(body_count()) + " bodies, at most " +
                                std::to_string(kMaxBodies) + " fit a BodyMask");
  }
  std::size_t shape_count = scene_.walls.size();
  for (const Body& body : scene_.bodies) shape_count += body.parts.size();
  shapes_.reserve(shape_count);  // fixtures keep pointers into shapes_: it must never reallocate

  auto add_fixture = [this](b2Body& owner, const RoundedBox& local_box, ShapeRef ref) {
    const b2PolygonShape polygon = rounded_box_polygon(local_box, parameters_);
    ShapeEntry& entry = shapes_.emplace_back();
    entry.ref = ref;
    entry.lower = local_box.center - 0.5 * local_box.size;
    entry.upper = local_box.center + 0.5 * local_box.size;
    b2FixtureDef def;
    def.shape = &polygon;  // Box2D copies it
    def.density = 0.0f;
    def.userData.pointer = reinterpret_cast<std::uintptr_t>(&entry);
    entry.polygon = static_cast<const b2PolygonShape*>(owner.CreateFixture(&def)->GetShape());
  };

  for (int i = 0; i < static_cast<int>(scene_.walls.size()); ++i) {
    const RoundedBox& box = scene_.walls[i].box;
    b2BodyDef def;
    def.type = b2_staticBody;
    def.position = to_b2(box.center);
    b2Body* wall = world_->CreateBody(&def);
    add_fixture(*wall, RoundedBox{Vec2::Zero(), box.size, box.corner_radius}, ShapeRef{ShapeRef::Kind::Wall, i, 0});
    wall_bodies_.push_back(wall);
  }
  for (int i = 0; i < body_count(); ++i) {
    const Body& body = scene_.bodies[i];
    b2BodyDef def;
    def.type = b2_kinematicBody;
    def.position = to_b2(body.position);
    b2Body* movable = world_->CreateBody(&def);
    body_first_shape_.push_back(shapes_.size());
    for (int k = 0; k < static_cast<int>(body.parts.size()); ++k) {
      add_fixture(*movable, body.parts[k].box, ShapeRef{ShapeRef::Kind::Body, i, k});
    }
    movable_bodies_.push_back(movable);
    body_positions_.push_back(body.position);
  }
  commit_moves();
}

World::~World() = default;

// ---- Configuration ----

void World::set_body_position(int body, const Vec2& position) {
  body_positions_.at(body) = position;
  movable_bodies_[body]->SetTransform(to_b2(position), 0.0f);
  commit_moves();
}

Vec2 World::body_position(int body) const { return body_positions_.at(body); }

void World::set_configuration(const Configuration& config) {
  if (static_cast<int>(config.bodies.size()) != body_count()) {
    throw std::invalid_argument("World::set_configuration: " + std::to_string(config.bodies.size()) +
                                " body positions for " + std::to_string(body_count()) + " bodies");
  }
  for (int i = 0; i < body_count(); ++i) {
    body_positions_[i] = config.bodies[i];
    movable_bodies_[i]->SetTransform(to_b2(config.bodies[i]), 0.0f);
  }
  commit_moves();
}

Configuration World::configuration(const Vec2& agent) const { return Configuration{agent, body_positions_}; }

void World::commit_moves() {
  // SetTransform re-inserts a fixture into the dynamic tree at once (queries see it), but also
  // appends it to the broad phase's move buffer, which only b2World::Step drains. A zero-length
  // step drains it without simulating; no contacts arise since no body is dynamic.
  world_->Step(0.0f, 0, 0);
}

Vec2 World::owner_position(const ShapeRef& ref) const {
  return ref.kind == ShapeRef::Kind::Wall ? scene_.walls[ref.index].box.center : body_positions_[ref.index];
}

// ---- Broad phase ----

/// Calls visit(entry, owner_position) for every shape whose rounded box overlaps [lower, upper]
/// (walls always, bodies unless in `ignore`), until visit returns false.
template <class Visit>
void World::for_each_shape_near(const Vec2& lower, const Vec2& upper, BodyMask ignore, Visit&& visit) const {
  auto report = [&](b2Fixture& fixture) {
    const ShapeEntry& entry = *reinterpret_cast<const ShapeEntry*>(fixture.GetUserData().pointer);
    if (entry.ref.kind == ShapeRef::Kind::Body && (ignore & body_bit(entry.ref.index)) != 0) return true;
    const Vec2 origin = owner_position(entry.ref);
    // Box2D's tree holds float bounds fattened by b2_aabbExtension (10 cm): filter exactly here.
    if (!boxes_overlap(lower, upper, origin + entry.lower, origin + entry.upper)) return true;
    return visit(entry, origin);
  };
  QueryAdapter<decltype(report)> adapter(report);
  b2AABB bounds;
  bounds.lowerBound = to_b2(lower.array() - kBroadPhaseSlack);
  bounds.upperBound = to_b2(upper.array() + kBroadPhaseSlack);
  world_->QueryAABB(&adapter, bounds);
}

/// Calls on(proximity) (world frame) for every world shape within `margin` of `polygon` placed
/// with its frame origin at `origin`, [lower, upper] being its bounds in the world; stops when
/// `on` returns false.
template <class OnProximity>
void World::for_each_polygon_proximity(const b2PolygonShape& polygon, const Vec2& lower, const Vec2& upper,
                                       const Vec2& origin, BodyMask ignore, double margin, OnProximity&& on) const {
  const Vec2 extent = Vec2::Constant(std::max(margin, 0.0));
  for_each_shape_near(lower - extent, upper + extent, ignore, [&](const ShapeEntry& entry, const Vec2& other_origin) {
    const auto proximity = narrow_phase::polygon_polygon(polygon, *entry.polygon, other_origin - origin, margin,
                                                         parameters_.core_contact_gap);
    return !proximity || on(in_world_frame(*proximity, entry.ref, origin));
  });
}

template <class OnProximity>
void World::for_each_part_proximity(int body, const Vec2& position, BodyMask ignore, double margin,
                                    OnProximity&& on) const {
  ignore |= body_bit(body);  // a body never collides with itself
  bool go_on = true;
  auto until_stopped = [&](const Proximity& proximity) { return go_on = on(proximity); };
  for (std::size_t k = 0; go_on && k < scene_.bodies.at(body).parts.size(); ++k) {
    const ShapeEntry& part = shapes_[body_first_shape_[body] + k];
    for_each_polygon_proximity(*part.polygon, position + part.lower, position + part.upper, position, ignore, margin,
                               until_stopped);
  }
}

Proximity World::in_world_frame(Proximity proximity, const ShapeRef& other, const Vec2& origin) {
  proximity.other = other;
  proximity.point_on_query += origin;
  proximity.point_on_other += origin;
  return proximity;
}

// ---- Boolean checks ----

bool World::disc_collides(const Vec2& center, double radius, BodyMask ignore, double tolerance) const {
  bool collides = false;
  const Vec2 extent = Vec2::Constant(radius);
  for_each_shape_near(center - extent, center + extent, ignore, [&](const ShapeEntry& entry, const Vec2& origin) {
    collides = narrow_phase::disc_penetrates(radius, *entry.polygon, origin - center, tolerance);
    return !collides;
  });
  return collides;
}

bool World::body_collides(int body, const Vec2& position, BodyMask ignore, double tolerance) const {
  bool collides = false;
  for_each_part_proximity(body, position, ignore, -tolerance, [&](const Proximity& proximity) {
    collides = proximity.distance < -tolerance;
    return !collides;
  });
  return collides;
}

bool World::box_collides(const RoundedBox& box, BodyMask ignore, double tolerance) const {
  const b2PolygonShape polygon = rounded_box_polygon(RoundedBox{Vec2::Zero(), box.size, box.corner_radius}, parameters_);
  const Vec2 half = 0.5 * box.size;
  bool collides = false;
  for_each_polygon_proximity(polygon, box.center - half, box.center + half, box.center, ignore, -tolerance,
                             [&](const Proximity& proximity) {
                               collides = proximity.distance < -tolerance;
                               return !collides;
                             });
  return collides;
}

// ---- Signed distances ----

void World::disc_proximities(const Vec2& center, double radius, BodyMask ignore, double margin,
                             std::vector<Proximity>& out) const {
  const Vec2 extent = Vec2::Constant(radius + margin);
  for_each_shape_near(center - extent, center + extent, ignore, [&](const ShapeEntry& entry, const Vec2& origin) {
    if (auto proximity = narrow_phase::disc_polygon(radius, *entry.polygon, origin - center, margin)) {
      out.push_back(in_world_frame(*proximity, entry.ref, center));
    }
    return true;
  });
}

void World::body_proximities(int body, const Vec2& position, BodyMask ignore, double margin,
                             std::vector<Proximity>& out) const {
  for_each_part_proximity(body, position, ignore, margin, [&](const Proximity& proximity) {
    out.push_back(proximity);
    return true;
  });
}

Proximity World::disc_body_distance(const Vec2& center, double radius, int body) const {
  Proximity closest;
  closest.other = ShapeRef{ShapeRef::Kind::Body, body, 0};
  closest.distance = std::numeric_limits<double>::infinity();
  const Vec2 origin = body_positions_.at(body);
  for (std::size_t k = 0; k < scene_.bodies[body].parts.size(); ++k) {
    const ShapeEntry& part = shapes_[body_first_shape_[body] + k];
    const auto proximity = narrow_phase::disc_polygon(radius, *part.polygon, origin - center,
                                                      std::numeric_limits<double>::infinity());
    if (proximity && proximity->distance < closest.distance) closest = in_world_frame(*proximity, part.ref, center);
  }
  return closest;
}

// ---- Stability ----

bool World::is_stable(const Configuration& config, double max_motion) const {
  return release_motion(config) <= max_motion;
}

double World::release_motion(const Configuration& config) const {
  return largest_release_motion(scene_, config, parameters_);
}

}  // namespace segman
