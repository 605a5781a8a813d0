// Object set generation (paper IV-B.2, "Subset generation"): the non-empty
// subsets o_set of the movable obstacles O, smallest first, produced one at a time.
//
// The search only needs the first few subsets that survive preliminary elimination (y per
// batch), so the power set (2^|O| - 1 subsets: 31 for Multi Block's 5 obstacles) is never built:
// the generator holds one combination and steps it (*ref* generate_obs_pairs builds the same order
// with itertools.combinations for r = 1, 2, ..., |O|).
#pragma once

#include "world/world.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace segman {

/// An obstacle subset o_set: indices into Scene::bodies, listed in the order the objects were
/// given to the generator.
using ObjectSet = std::vector<int>;

/// The bodies of `objects` as a BodyMask, e.g. the `ignore` mask of a World query that treats
/// o_set as removed (preliminary elimination).
inline BodyMask body_mask(const ObjectSet& objects) {
  BodyMask mask = 0;
  for (int body : objects) mask |= body_bit(body);
  return mask;
}

class ObjectSubsetGenerator {
 public:
  /// `objects`: the movable obstacles O (e.g. Scene::movable_obstacle_indices()).
  explicit ObjectSubsetGenerator(std::vector<int> objects);

  /// The next subset: all subsets of size 1, then of size 2, ...; within a size, in
  /// lexicographic order of the objects' positions in `objects` (for O = {a, b, c}: {a}, {b},
  /// {c}, {a, b}, {a, c}, {b, c}, {a, b, c}). nullopt once all are generated. O(|O|) per call.
  std::optional<ObjectSet> next();

  /// Subsets returned so far.
  std::uint64_t generated() const { return generated_; }
  /// 2^|O| - 1 (saturates at UINT64_MAX for |O| >= 64).
  std::uint64_t total() const;
  bool exhausted() const { return exhausted_; }

 private:
  /// Advances positions_ to the next combination of the same size; false when it was the last.
  bool advance_within_size();

  std::vector<int> objects_;
  std::vector<int> positions_;  ///< current combination: increasing positions into objects_
  std::uint64_t generated_ = 0;
  bool exhausted_ = false;
};

}  // namespace segman
