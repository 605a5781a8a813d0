// Small operations on waypoint paths (polylines of positions).
#pragma once

#include "scene/scene.hpp"

#include <vector>

namespace segman {

/// Total Euclidean length of the polyline.
double path_length(const std::vector<Vec2>& path);

/// The same polyline with points inserted evenly on every segment longer than `max_step`, so that
/// no two consecutive points are farther apart than max_step. The original points are kept.
/// max_step <= 0 returns the path unchanged.
std::vector<Vec2> densify(const std::vector<Vec2>& path, double max_step);

}  // namespace segman
