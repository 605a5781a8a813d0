#include "world/world.hpp"

#include "world/box2d_shapes.hpp"
#include "world/narrow_phase.hpp"
#include "world/stability_step.hpp"

#include <box2d/b2_dynamic_tree.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace segman {

/// One shape of the world.
struct World::ShapeEntry {
  ShapeRef ref;
  Box2dShape shape;           ///< in its owner's frame (a wall's centre, a body's origin)
  Vec2 lower = Vec2::Zero();  ///< bounds of the shape in its owner's frame
  Vec2 upper = Vec2::Zero();
};

/// The parts of one movable body: shapes_[first, first + count), their joint bounds and a tree of
/// them, all in the body's frame.
struct World::BodyShapes {
  std::size_t first = 0;
  std::size_t count = 0;
  Vec2 lower = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 upper = Vec2::Constant(-std::numeric_limits<double>::infinity());
  std::unique_ptr<b2DynamicTree> tree;
};

namespace {

/// Float rounding of the bounds handed to Box2D's trees (metres): the double-precision bounds
/// test in for_each_shape_near is the real filter.
constexpr double kBroadPhaseSlack = 1e-5;

b2AABB tree_bounds(const Vec2& lower, const Vec2& upper) {
  b2AABB bounds;
  bounds.lowerBound = to_b2(lower.array() - kBroadPhaseSlack);
  bounds.upperBound = to_b2(upper.array() + kBroadPhaseSlack);
  return bounds;
}

/// Adapts a callable taking a shape index to b2DynamicTree::Query's callback interface.
template <class Report>
class TreeQuery {
 public:
  TreeQuery(const b2DynamicTree& tree, Report& report) : tree_(tree), report_(report) {}
  bool QueryCallback(int proxy) {
    return report_(reinterpret_cast<std::uintptr_t>(tree_.GetUserData(proxy)));
  }

 private:
  const b2DynamicTree& tree_;
  Report& report_;
};

/// Calls report(shape index) for each proxy of `tree` overlapping [lower, upper] until it
/// returns false; returns false if it was stopped.
template <class Report>
bool query_tree(const b2DynamicTree& tree, const Vec2& lower, const Vec2& upper, Report&& report) {
  bool go_on = true;
  auto until_stopped = [&](std::size_t shape) { return go_on = report(shape); };
  TreeQuery<decltype(until_stopped)> query(tree, until_stopped);
  tree.Query(&query, tree_bounds(lower, upper));
  return go_on;
}

b2CircleShape disc_at_origin(double radius) {
  b2CircleShape disc;
  disc.m_p.SetZero();
  disc.m_radius = static_cast<float>(radius);
  return disc;
}

bool boxes_overlap(const Vec2& lower_a, const Vec2& upper_a, const Vec2& lower_b, const Vec2& upper_b) {
  return (lower_a.array() <= upper_b.array()).all() && (lower_b.array() <= upper_a.array()).all();
}

}  // namespace

World::World(const Scene& scene) : World(scene, WorldParameters{}) {}

World::World(const Scene& scene, const WorldParameters& parameters)
    : scene_(scene), parameters_(parameters), wall_tree_(std::make_unique<b2DynamicTree>()) {
  if (body_count() > kMaxBodies) {
    throw std::invalid_argument("World: " + std::to_string(body_count()) + " bodies, at most " +
                                std::to_string(kMaxBodies) + " fit a BodyMask");
  }
  std::size_t shape_count = scene_.walls.size();
  for (const Body& body : scene_.bodies) shape_count += body.parts.size();
  shapes_.reserve(shape_count);

  // A shape in its owner's frame; the tree proxy's user data is its index in shapes_.
  auto add_shape = [this](b2DynamicTree& tree, const RoundedBox& local_box, const Vec2& tree_offset,
                          ShapeRef ref) -> const ShapeEntry& {
    ShapeEntry& entry = shapes_.emplace_back();
    entry.ref = ref;
    entry.shape = box2d_shape(local_box, parameters_);
    const Bounds local_bounds = shape_bounds(local_box);
    entry.lower = local_bounds.lower;
    entry.upper = local_bounds.upper;
    const auto index = static_cast<std::uintptr_t>(shapes_.size() - 1);
    // CreateProxy fattens the bounds it is given by b2_aabbExtension (10 cm) for proxies that
    // move; ours never do, so it is handed bounds shrunk by as much and stores tight ones.
    b2AABB bounds = tree_bounds(tree_offset + entry.lower, tree_offset + entry.upper);
    const b2Vec2 extension(b2_aabbExtension, b2_aabbExtension);
    bounds.lowerBound += extension;
    bounds.upperBound -= extension;
    tree.CreateProxy(bounds, reinterpret_cast<void*>(index));
    return entry;
  };

  for (int i = 0; i < static_cast<int>(scene_.walls.size()); ++i) {
    RoundedBox local = scene_.walls[i].box;
    local.center = Vec2::Zero();
    add_shape(*wall_tree_, local, scene_.walls[i].box.center, ShapeRef{ShapeRef::Kind::Wall, i, 0});
  }
  bodies_.resize(scene_.bodies.size());
  for (int i = 0; i < body_count(); ++i) {
    const Body& body = scene_.bodies[i];
    BodyShapes& shapes = bodies_[i];
    shapes.tree = std::make_unique<b2DynamicTree>();
    shapes.first = shapes_.size();
    shapes.count = body.parts.size();
    for (int k = 0; k < static_cast<int>(body.parts.size()); ++k) {
      const ShapeEntry& part =
          add_shape(*shapes.tree, body.parts[k].box, Vec2::Zero(), ShapeRef{ShapeRef::Kind::Body, i, k});
      shapes.lower = shapes.lower.cwiseMin(part.lower);
      shapes.upper = shapes.upper.cwiseMax(part.upper);
    }
    body_positions_.push_back(body.position);
  }
}

World::~World() = default;

// ---- Configuration ----

void World::set_body_position(int body, const Vec2& position) { body_positions_.at(body) = position; }

Vec2 World::body_position(int body) const { return body_positions_.at(body); }

void World::set_configuration(const Configuration& config) {
  if (static_cast<int>(config.bodies.size()) != body_count()) {
    throw std::invalid_argument("World::set_configuration: " + std::to_string(config.bodies.size()) +
                                " body positions for " + std::to_string(body_count()) + " bodies");
  }
  body_positions_ = config.bodies;
}

Configuration World::configuration(const Vec2& agent) const { return Configuration{agent, body_positions_}; }

Vec2 World::owner_position(const ShapeRef& ref) const {
  return ref.kind == ShapeRef::Kind::Wall ? scene_.walls[ref.index].box.center : body_positions_[ref.index];
}

// ---- Broad phase ----

/// Calls visit(entry, owner_position) for every shape whose rounded box overlaps [lower, upper]
/// (walls always, bodies unless in `ignore`), until visit returns false.
template <class Visit>
void World::for_each_shape_near(const Vec2& lower, const Vec2& upper, BodyMask ignore, Visit&& visit) const {
  // Box2D's trees hold float bounds: filter exactly here.
  const auto report = [&](std::size_t shape) {
    const ShapeEntry& entry = shapes_[shape];
    const Vec2 origin = owner_position(entry.ref);
    if (!boxes_overlap(lower, upper, origin + entry.lower, origin + entry.upper)) return true;
    return visit(entry, origin);
  };
  if (!query_tree(*wall_tree_, lower, upper, report)) return;
  for (int b = 0; b < body_count(); ++b) {
    if ((ignore & body_bit(b)) != 0) continue;
    const BodyShapes& body = bodies_[b];
    const Vec2& origin = body_positions_[b];
    if (!boxes_overlap(lower, upper, origin + body.lower, origin + body.upper)) continue;
    if (body.count == 1) {  // most bodies: no tree walk
      if (!report(body.first)) return;
    } else if (!query_tree(*body.tree, lower - origin, upper - origin, report)) {
      return;
    }
  }
}

/// Calls on(proximity) (world frame) for every world shape within `margin` of `polygon` placed
/// with its frame origin at `origin`, [lower, upper] being its bounds in the world; stops when
/// `on` returns false.
template <class OnProximity>
void World::for_each_polygon_proximity(const b2Shape& query, const Vec2& lower, const Vec2& upper,
                                       const Vec2& origin, BodyMask ignore, double margin, OnProximity&& on) const {
  const Vec2 extent = Vec2::Constant(std::max(margin, 0.0));
  for_each_shape_near(lower - extent, upper + extent, ignore, [&](const ShapeEntry& entry, const Vec2& other_origin) {
    const auto proximity = narrow_phase::shape_pair(query, entry.shape.shape(), other_origin - origin, margin,
                                                    parameters_.core_contact_gap);
    return !proximity || on(in_world_frame(*proximity, entry.ref, origin));
  });
}

template <class OnProximity>
void World::for_each_part_proximity(int body, const Vec2& position, BodyMask ignore, double margin,
                                    OnProximity&& on) const {
  ignore |= body_bit(body);  // a body never collides with itself
  bool go_on = true;
  int query_part = 0;
  auto until_stopped = [&](Proximity proximity) {
    proximity.query_part = query_part;
    return go_on = on(proximity);
  };
  for (std::size_t k = 0; go_on && k < scene_.bodies.at(body).parts.size(); ++k) {
    query_part = static_cast<int>(k);
    const ShapeEntry& part = shapes_[bodies_[body].first + k];
    for_each_polygon_proximity(part.shape.shape(), position + part.lower, position + part.upper, position, ignore, margin,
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
    collides = narrow_phase::disc_penetrates_shape(radius, entry.shape.shape(), origin - center, tolerance);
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
  RoundedBox local = box;
  local.center = Vec2::Zero();
  const Box2dShape shape = box2d_shape(local, parameters_);
  const Bounds bounds = shape_bounds(box);
  bool collides = false;
  for_each_polygon_proximity(shape.shape(), bounds.lower, bounds.upper, box.center, ignore, -tolerance,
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
    if (auto proximity = narrow_phase::shape_pair(disc_at_origin(radius), entry.shape.shape(), origin - center, margin,
                                                  parameters_.core_contact_gap)) {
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
    const ShapeEntry& part = shapes_[bodies_[body].first + k];
    const auto proximity = narrow_phase::shape_pair(disc_at_origin(radius), part.shape.shape(), origin - center,
                                                    std::numeric_limits<double>::infinity(), parameters_.core_contact_gap);
    if (proximity && proximity->distance < closest.distance) closest = in_world_frame(*proximity, part.ref, center);
  }
  return closest;
}

// ---- Stability ----

bool World::is_stable(const Configuration& config, double max_motion) const {
  return release_motion(config) <= max_motion;
}

double World::release_motion(const Configuration& config) const {
  if (static_cast<int>(config.bodies.size()) != body_count())
    throw std::invalid_argument("World::release_motion: the configuration does not match the scene");
  // The walls near some body at `config`, in scene order (see stability_wall_margin).
  const Vec2 margin = Vec2::Constant(stability_wall_margin(parameters_));
  const BodyMask no_bodies = ~BodyMask{0};
  std::vector<int> walls;
  for (int b = 0; b < body_count(); ++b) {
    const Vec2& at = config.bodies[b];
    for_each_shape_near(at + bodies_[b].lower - margin, at + bodies_[b].upper + margin, no_bodies,
                        [&](const ShapeEntry& entry, const Vec2&) {
                          walls.push_back(entry.ref.index);
                          return true;
                        });
  }
  std::sort(walls.begin(), walls.end());
  walls.erase(std::unique(walls.begin(), walls.end()), walls.end());
  return largest_release_motion(scene_, config, parameters_, walls);
}

}  // namespace segman
