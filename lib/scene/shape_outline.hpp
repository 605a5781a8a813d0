// The outline of a shape as a polygon, for painting it (the LOG's regions, the plots).
#pragma once

#include "scene/scene.hpp"

#include <vector>

namespace segman {

/// A counter-clockwise polygon for `shape` (any form, any angle): each core vertex's arc of the
/// skin by about k = segments_per_quarter segments per quarter turn, the vertices on the arc (the
/// polygon lies inside the shape, within the arcs' sagitta); with k <= 0 (or no skin) every edge
/// of the core pushed out by the skin instead (the polygon then circumscribes the shape). A disc
/// (a point core) becomes a regular polygon of 4 max(k, 1) vertices on its circle. Throws
/// std::invalid_argument for a core of 2 distinct vertices (a zero-width box).
std::vector<Vec2> shape_outline(const RoundedBox& shape, int segments_per_quarter);

}  // namespace segman
