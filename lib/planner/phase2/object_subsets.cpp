#include "planner/phase2/object_subsets.hpp"

#include <limits>
#include <numeric>
#include <utility>

namespace segman {

ObjectSubsetGenerator::ObjectSubsetGenerator(std::vector<int> objects)
    : objects_(std::move(objects)), exhausted_(objects_.empty()) {}

std::uint64_t ObjectSubsetGenerator::total() const {
  const std::size_t n = objects_.size();
  if (n >= 64) return std::numeric_limits<std::uint64_t>::max();
  return (std::uint64_t{1} << n) - 1;
}

bool ObjectSubsetGenerator::advance_within_size() {
  // Standard lexicographic successor of a k-combination of {0..n-1}: the rightmost position
  // that can still move right is incremented and the ones after it are packed behind it.
  const int n = static_cast<int>(objects_.size());
  const int k = static_cast<int>(positions_.size());
  for (int i = k - 1; i >= 0; --i) {
    if (positions_[i] < n - k + i) {
      ++positions_[i];
      for (int j = i + 1; j < k; ++j) positions_[j] = positions_[j - 1] + 1;
      return true;
    }
  }
  return false;
}

std::optional<ObjectSet> ObjectSubsetGenerator::next() {
  if (exhausted_) return std::nullopt;
  if (positions_.empty()) {
    positions_ = {0};  // the first subset: the first object alone
  } else if (!advance_within_size()) {
    const std::size_t size = positions_.size() + 1;
    if (size > objects_.size()) {
      exhausted_ = true;
      return std::nullopt;
    }
    positions_.resize(size);
    std::iota(positions_.begin(), positions_.end(), 0);  // smallest combination of the new size
  }
  ++generated_;
  if (generated_ == total()) exhausted_ = true;  // the full set was just produced
  ObjectSet subset;
  subset.reserve(positions_.size());
  for (int p : positions_) subset.push_back(objects_[p]);
  return subset;
}

}  // namespace segman
