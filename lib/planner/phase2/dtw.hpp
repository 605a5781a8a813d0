// Dynamic time warping (paper IV-B.2, ref. [27]): the distance between two path segments that
// the clustering of obstacle subsets compares.
#pragma once

#include "scene/scene.hpp"

#include <vector>

namespace segman {

/// The exact DTW distance between point sequences a and b: the minimum, over monotone
/// alignments that match a[0] with b[0] and a.back() with b.back(), of the summed Euclidean
/// distances of the matched points (steps (i+1, j), (i, j+1), (i+1, j+1)):
///   D(i, j) = |a_i - b_j| + min(D(i-1, j), D(i, j-1), D(i-1, j-1)),  D(0, 0) = |a_0 - b_0|.
/// O(|a| |b|) time, O(min(|a|, |b|)) memory. Symmetric. 0 for two empty sequences, +infinity when
/// exactly one is empty (nothing to align with).
/// *ref* uses fastdtw (radius 1), an approximation of this value from above; segments of
/// a few dozen points make the exact O(nm) recursion cheap.
double dtw_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

}  // namespace segman
