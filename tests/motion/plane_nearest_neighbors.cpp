// The Bi-RRT's nearest-neighbour structure: exact answers, checked against OMPL's linear scan.
#include "motion/plane_nearest_neighbors.hpp"

#include <ompl/datastructures/NearestNeighborsLinear.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

using namespace segman;
namespace ob = ompl::base;

namespace {

/// What RRTConnect stores: a pointer to something with a `state`.
struct Motion {
  ob::State* state = nullptr;
};

/// Motions at given points of a RealVectorStateSpace(2), freed with the pool.
class MotionPool {
 public:
  MotionPool() : space_(std::make_shared<ob::RealVectorStateSpace>(2)) {}
  MotionPool(const MotionPool&) = delete;
  MotionPool& operator=(const MotionPool&) = delete;
  ~MotionPool() {
    for (auto& m : motions_) space_->freeState(m->state);
  }
  Motion* at(double x, double y) {
    auto motion = std::make_unique<Motion>();
    motion->state = space_->allocState();
    double* v = motion->state->as<ob::RealVectorStateSpace::StateType>()->values;
    v[0] = x;
    v[1] = y;
    motions_.push_back(std::move(motion));
    return motions_.back().get();
  }
  double distance(const Motion* a, const Motion* b) const {
    return space_->distance(a->state, b->state);
  }

 private:
  std::shared_ptr<ob::RealVectorStateSpace> space_;
  std::vector<std::unique_ptr<Motion>> motions_;
};

std::vector<double> distances(const MotionPool& pool, const Motion* q,
                              const std::vector<Motion*>& found) {
  std::vector<double> d;
  for (const Motion* m : found) d.push_back(pool.distance(q, m));
  return d;
}

/// Both structures hold the same motions; every query must give the same distances.
void check_against_linear(MotionPool& pool, const PlaneNearestNeighbors<Motion*>& tree,
                          const ompl::NearestNeighborsLinear<Motion*>& linear,
                          std::mt19937& rng, int queries) {
  REQUIRE(tree.size() == linear.size());
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  std::vector<Motion*> a, b;
  for (int i = 0; i < queries; ++i) {
    Motion* q = pool.at(u(rng), u(rng));
    CHECK(pool.distance(q, tree.nearest(q)) == pool.distance(q, linear.nearest(q)));
    tree.nearestK(q, 7, a);
    linear.nearestK(q, 7, b);
    CHECK(distances(pool, q, a) == distances(pool, q, b));
    tree.nearestR(q, 0.3, a);
    linear.nearestR(q, 0.3, b);
    CHECK(distances(pool, q, a) == distances(pool, q, b));
  }
}

}  // namespace

TEST_CASE("four motions: the nearest, the two nearest in order, those within a radius") {
  MotionPool pool;
  PlaneNearestNeighbors<Motion*> tree;
  Motion* origin = pool.at(0, 0);
  Motion* right = pool.at(1, 0);
  Motion* up = pool.at(0, 1);
  Motion* far = pool.at(2, 2);
  tree.add({origin, right, up, far});
  CHECK(tree.nearest(pool.at(0.9, 0.2)) == right);
  CHECK(tree.nearest(pool.at(5, 5)) == far);
  std::vector<Motion*> found;
  // From (0.2, 0.1): 0.05 to the origin, 0.65 to (1, 0), 0.85 to (0, 1) (squared distances).
  tree.nearestK(pool.at(0.2, 0.1), 3, found);
  CHECK(found == std::vector<Motion*>{origin, right, up});
  tree.nearestR(pool.at(0.2, 0.1), std::sqrt(0.7), found);
  CHECK(found == std::vector<Motion*>{origin, right});
  tree.list(found);
  CHECK(found == std::vector<Motion*>{origin, right, up, far});
  CHECK(tree.remove(right));
  CHECK_FALSE(tree.remove(right));
  CHECK(tree.nearest(pool.at(0.9, 0.2)) == origin);
  tree.clear();
  CHECK(tree.size() == 0);
  CHECK_THROWS(tree.nearest(pool.at(0, 0)));
}

TEST_CASE("uniform motions: the same answers as OMPL's linear scan") {
  MotionPool pool;
  PlaneNearestNeighbors<Motion*> tree;
  ompl::NearestNeighborsLinear<Motion*> linear;
  linear.setDistanceFunction([&](Motion* const& a, Motion* const& b) { return pool.distance(a, b); });
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<Motion*> added;
  for (int i = 0; i < 3000; ++i) {
    Motion* m = pool.at(u(rng), u(rng));
    tree.add(m);
    linear.add(m);
    added.push_back(m);
  }
  check_against_linear(pool, tree, linear, rng, 300);
  // Removing relinks the rest; the answers stay exact.
  for (int i = 0; i < 3000; i += 10) {
    CHECK(tree.remove(added[i]));
    CHECK(linear.remove(added[i]));
  }
  check_against_linear(pool, tree, linear, rng, 100);
}

TEST_CASE("motions that arrive sorted, on a line and on repeated points, stay exact") {
  // Sorted along x at one y: every insertion deepens one branch until the tree is rebuilt.
  // Repeated points: equal coordinates go to one side, in insertion and in rebuilding alike.
  MotionPool pool;
  PlaneNearestNeighbors<Motion*> tree;
  ompl::NearestNeighborsLinear<Motion*> linear;
  linear.setDistanceFunction([&](Motion* const& a, Motion* const& b) { return pool.distance(a, b); });
  for (int i = 0; i < 4000; ++i) {
    Motion* m = pool.at(-2.0 + 0.001 * i, 0.5);
    tree.add(m);
    linear.add(m);
  }
  for (int i = 0; i < 500; ++i) {
    Motion* m = pool.at(0.25 * (i % 5), -0.5);
    tree.add(m);
    linear.add(m);
  }
  std::mt19937 rng(11);
  check_against_linear(pool, tree, linear, rng, 300);
}
