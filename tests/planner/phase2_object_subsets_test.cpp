// Object set generation (paper IV-B.2): order, count and laziness of ObjectSubsetGenerator.
#include "planner/phase2/object_subsets.hpp"

#include <catch2/catch.hpp>

#include <numeric>

using segman::ObjectSet;
using segman::ObjectSubsetGenerator;

TEST_CASE("subsets come smallest first, lexicographic within a size", "[phase2][subsets]") {
  ObjectSubsetGenerator generator({4, 7, 9});  // body indices, not positions
  CHECK(generator.total() == 7);
  const std::vector<ObjectSet> expected = {{4}, {7}, {9}, {4, 7}, {4, 9}, {7, 9}, {4, 7, 9}};
  for (const ObjectSet& subset : expected) {
    REQUIRE_FALSE(generator.exhausted());
    const auto next = generator.next();
    REQUIRE(next);
    CHECK(*next == subset);
  }
  CHECK(generator.exhausted());
  CHECK(generator.generated() == 7);
  CHECK_FALSE(generator.next());
  CHECK(generator.generated() == 7);
}

TEST_CASE("Multi Block's five obstacles give 31 subsets in order", "[phase2][subsets]") {
  ObjectSubsetGenerator generator({1, 3, 4, 5, 6});
  CHECK(generator.total() == 31);
  std::vector<ObjectSet> all;
  while (auto subset = generator.next()) all.push_back(*subset);
  REQUIRE(all.size() == 31);
  // Sizes 1 (5 subsets), 2 (10), 3 (10), 4 (5), 5 (1).
  const int sizes[] = {5, 10, 10, 5, 1};
  std::size_t at = 0;
  for (int k = 1; k <= 5; ++k)
    for (int i = 0; i < sizes[k - 1]; ++i, ++at) CHECK(all[at].size() == static_cast<std::size_t>(k));
  CHECK(all[5] == ObjectSet{1, 3});    // first pair
  CHECK(all[14] == ObjectSet{5, 6});   // last pair
  CHECK(all[15] == ObjectSet{1, 3, 4});
  CHECK(all[30] == ObjectSet{1, 3, 4, 5, 6});
  for (std::size_t i = 1; i < all.size(); ++i)
    if (all[i].size() == all[i - 1].size()) CHECK(all[i - 1] < all[i]);  // lexicographic
}

TEST_CASE("the generator is lazy: the first subsets of 60 objects come at once",
          "[phase2][subsets]") {
  std::vector<int> objects(60);
  std::iota(objects.begin(), objects.end(), 0);
  ObjectSubsetGenerator generator(objects);
  CHECK(generator.total() == (std::uint64_t{1} << 60) - 1);  // never enumerable up front
  for (int i = 0; i < 60; ++i) CHECK(*generator.next() == ObjectSet{i});
  CHECK(*generator.next() == ObjectSet{0, 1});
  CHECK(*generator.next() == ObjectSet{0, 2});
  CHECK(generator.generated() == 62);
  CHECK_FALSE(generator.exhausted());
}

TEST_CASE("no obstacles, no subsets", "[phase2][subsets]") {
  ObjectSubsetGenerator generator({});
  CHECK(generator.total() == 0);
  CHECK(generator.exhausted());
  CHECK_FALSE(generator.next());
}

TEST_CASE("an object set as a body mask", "[phase2][subsets]") {
  CHECK(segman::body_mask({}) == 0);
  CHECK(segman::body_mask({0, 3, 5}) == 0b101001);
}
