#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Exception.h>

#include "scene/scene.hpp"

namespace segman {

/// The point of a RealVectorStateSpace(2) state.
inline Vec2 plane_point(const ompl::base::State* state) {
  const double* values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  return {values[0], values[1]};
}

/// Exact nearest neighbours in the plane, for OMPL's tree planners over a RealVectorStateSpace(2):
/// a k-d tree grown as the elements arrive, its splits alternating x and y with the depth.
///
/// `T` is what the planner stores, a pointer whose `->state` is a 2D RealVectorStateSpace state
/// (RRTConnect::Motion*). Distances are Euclidean on the two coordinates, the metric of
/// RealVectorStateSpace(2); the distance function the planner sets is therefore not called. That
/// is the point: with OMPL's default GNAT, each distance is a std::function and a virtual call,
/// and a Bi-RRT whose trees reach ten thousand states spent a third of its time there.
///
/// Results equal GNAT's but for exact distance ties, which GNAT breaks by its (unseeded) pivots
/// and this structure by insertion order. Insertion into a k-d tree is unbalanced: states that
/// arrive sorted along one axis deepen one branch. The tree is rebuilt balanced (median splits)
/// when an insertion lands deeper than kDepthFactor x log2(size) and the size has doubled since
/// the last rebuild, which bounds the rebuilding to O(log n) amortized per insertion. Searches
/// keep their own stack, so no depth can overflow the call stack. That stack is a member: like
/// OMPL's GNATNoThreadSafety, one structure is not for queries from several threads at once.
template <typename T>
class PlaneNearestNeighbors final : public ompl::NearestNeighbors<T> {
 public:
  using ompl::NearestNeighbors<T>::add;  // the batch add, not hidden by the override below

  bool reportsSortedResults() const override { return true; }

  void clear() override {
    nodes_.clear();
    root_ = -1;
    rebuilt_at_ = 0;
  }

  void add(const T& data) override {
    const int depth = insert(Node{data, plane_point(data->state)});
    const std::size_t n = nodes_.size();
    if (n >= 2 * std::max<std::size_t>(rebuilt_at_, kMinRebuildSize) &&
        depth > kDepthFactor * std::log2(static_cast<double>(n)))
      rebuild();
  }

  bool remove(const T& data) override {
    const auto it = std::find_if(nodes_.begin(), nodes_.end(),
                                 [&](const Node& node) { return node.data == data; });
    if (it == nodes_.end()) return false;
    nodes_.erase(it);
    rebuild();
    return true;
  }

  T nearest(const T& data) const override {
    if (nodes_.empty())
      throw ompl::Exception("No elements found in nearest neighbors data structure");
    Nearest visitor;
    search(plane_point(data->state), visitor);
    return nodes_[visitor.index].data;
  }

  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override {
    collect(data, k, std::numeric_limits<double>::infinity(), nbh);
  }

  void nearestR(const T& data, double radius, std::vector<T>& nbh) const override {
    if (radius < 0.0) {
      nbh.clear();
      return;
    }
    collect(data, nodes_.size(), radius * radius, nbh);
  }

  std::size_t size() const override { return nodes_.size(); }

  void list(std::vector<T>& data) const override {
    data.clear();
    data.reserve(nodes_.size());
    for (const Node& node : nodes_) data.push_back(node.data);
  }

 private:
  /// An insertion deeper than this many times log2(size) is taken as a degenerate tree.
  static constexpr double kDepthFactor = 4.0;
  /// No rebuild below this size: a small tree is searched fast however it is shaped.
  static constexpr std::size_t kMinRebuildSize = 64;

  struct Node {
    T data;
    Vec2 point;
    std::array<int, 2> child{-1, -1};  // below and above (or on) the split, indices in nodes_
  };

  /// Links a new node under the existing ones; returns its depth (the root's is 0).
  int insert(Node node) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.push_back(std::move(node));
    if (root_ < 0) {
      root_ = index;
      return 0;
    }
    const Vec2& p = nodes_[index].point;
    int at = root_;
    for (int depth = 0;; ++depth) {
      const int axis = depth % 2;
      int& next = nodes_[at].child[p[axis] < nodes_[at].point[axis] ? 0 : 1];
      if (next < 0) {
        next = index;
        return depth + 1;
      }
      at = next;
    }
  }

  /// Relinks every node into a balanced tree: at each level the median along the depth's axis
  /// splits the rest into those below it and those above or on it, as insert() sends them. The
  /// nodes keep their places in nodes_, so list() still reports insertion order.
  void rebuild() {
    std::vector<int> order(nodes_.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      order[i] = static_cast<int>(i);
      nodes_[i].child = {-1, -1};
    }
    rebuilt_at_ = nodes_.size();
    root_ = -1;
    struct Range {
      std::ptrdiff_t begin, end;
      int depth, parent, side;
    };
    std::vector<Range> ranges;
    if (!order.empty()) ranges.push_back({0, static_cast<std::ptrdiff_t>(order.size()), 0, -1, 0});
    while (!ranges.empty()) {
      const Range r = ranges.back();
      ranges.pop_back();
      const int axis = r.depth % 2;
      const auto coordinate = [&](int i) { return nodes_[i].point[axis]; };
      const auto begin = order.begin() + r.begin, end = order.begin() + r.end;
      const auto mid = begin + (r.end - r.begin) / 2;
      std::nth_element(begin, mid, end, [&](int a, int b) { return coordinate(a) < coordinate(b); });
      const double split = coordinate(*mid);
      const auto above = std::partition(begin, end, [&](int a) { return coordinate(a) < split; });
      std::iter_swap(above, std::find_if(above, end, [&](int a) { return coordinate(a) == split; }));
      const int node = *above;
      (r.parent < 0 ? root_ : nodes_[r.parent].child[r.side]) = node;
      const std::ptrdiff_t at = above - order.begin();
      if (at > r.begin) ranges.push_back({r.begin, at, r.depth + 1, node, 0});
      if (at + 1 < r.end) ranges.push_back({at + 1, r.end, r.depth + 1, node, 1});
    }
  }

  /// Visits the nodes that may lie within `visitor.bound()` (a squared distance) of `q`, nearer
  /// subtrees first; `visitor.offer(d2, index)` is called for each node so reached. A subtree is
  /// skipped when the squared distance from q to its region already exceeds the bound: the
  /// region's per-axis gaps are kept along the way (Arya and Mount's incremental distance).
  template <typename Visitor>
  void search(const Vec2& q, Visitor& visitor) const {
    stack_.clear();
    stack_.push_back({root_, 0, Vec2::Zero(), 0.0});
    while (!stack_.empty()) {
      const Pending p = stack_.back();
      stack_.pop_back();
      if (p.lower > visitor.bound()) continue;
      const Node& node = nodes_[p.node];
      visitor.offer((q - node.point).squaredNorm(), p.node);
      const int axis = p.depth % 2;
      const double diff = q[axis] - node.point[axis];
      const int near = diff < 0.0 ? 0 : 1;
      if (const int far = node.child[1 - near]; far >= 0) {
        Pending f{far, p.depth + 1, p.gap, p.lower - p.gap[axis] * p.gap[axis] + diff * diff};
        f.gap[axis] = std::abs(diff);
        stack_.push_back(f);
      }
      if (node.child[near] >= 0) stack_.push_back({node.child[near], p.depth + 1, p.gap, p.lower});
    }
  }

  /// The nearest node: the first found at the least squared distance.
  struct Nearest {
    double best = std::numeric_limits<double>::infinity();
    int index = -1;
    double bound() const { return best; }
    void offer(double d2, int i) {
      if (d2 < best) {
        best = d2;
        index = i;
      }
    }
  };

  /// Up to `k` nearest nodes within squared distance `limit`, kept in a max-heap.
  struct Nearests {
    std::size_t k;
    double limit;
    std::priority_queue<std::pair<double, int>> heap;
    double bound() const { return heap.size() < k ? limit : heap.top().first; }
    void offer(double d2, int i) {
      if (d2 > limit || (heap.size() == k && d2 >= heap.top().first)) return;
      heap.emplace(d2, i);
      if (heap.size() > k) heap.pop();
    }
  };

  void collect(const T& data, std::size_t k, double limit, std::vector<T>& nbh) const {
    nbh.clear();
    if (k == 0 || nodes_.empty()) return;
    Nearests visitor{k, limit, {}};
    search(plane_point(data->state), visitor);
    nbh.resize(visitor.heap.size());
    for (auto at = nbh.rbegin(); at != nbh.rend(); ++at) {
      *at = nodes_[visitor.heap.top().second].data;
      visitor.heap.pop();
    }
  }

  struct Pending {
    int node, depth;
    Vec2 gap;      // per axis, from q to the node's region
    double lower;  // gap.squaredNorm(): a lower bound on the distance squared
  };

  std::vector<Node> nodes_;
  int root_ = -1;               // index in nodes_, -1 when empty
  mutable std::vector<Pending> stack_;  // the search's, kept to spare an allocation per query
  std::size_t rebuilt_at_ = 0;  // size at the last rebuild
};

}  // namespace segman
