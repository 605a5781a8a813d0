// The polygons a local occupancy grid (LOG, paper IV-B.3) is painted with, in plain doubles:
// footprints of rounded boxes and discs as simple counter-clockwise polygons, and the
// polygons-with-holes a LOG region is returned as (for plotting / JSON dumps).
#pragma once

#include "scene/scene.hpp"

#include <vector>

namespace segman {

/// A simple polygon: vertices in counter-clockwise order, the closing edge implicit.
using Polygon2 = std::vector<Vec2>;

/// A region of the plane: one outer boundary (counter-clockwise) and its holes (clockwise).
struct PolygonWithHoles2 {
  Polygon2 outer;
  std::vector<Polygon2> holes;
};

/// The signed area of a polygon (shoelace): positive when counter-clockwise.
double signed_area(const Polygon2& polygon);
/// |outer| minus the holes' areas.
double area(const PolygonWithHoles2& region);

/// A regular `segments`-gon inscribed in the circle (centre, radius), first vertex on the +x
/// axis: area segments/2 * r^2 * sin(2 pi / segments). Requires segments >= 3, radius > 0.
Polygon2 disc_polygon(const Vec2& centre, double radius, int segments);

/// The footprint of a rounded box. corner_segments_per_quarter = 0 (or a zero corner radius):
/// the bounding rectangle of `box.size`. k > 0: each rounded corner becomes k segments (k + 1
/// vertices on the corner circle from the axis-aligned tangent points), i.e. the polygon is the
/// core rectangle (size - 2r) grown by a regular 4k-gon of radius r, of area
///   (sx - 2r)(sy - 2r) + 2 r (sx + sy - 4r) + 2k r^2 sin(pi / (2k)).
/// Requires positive extents. A turned box or a convex polygon (scene format 4): the same rule
/// per core vertex (its arc by about k segments per quarter turn; k = 0 pushes every edge out by
/// the skin, circumscribing the shape as the bounding rectangle does).
Polygon2 footprint_polygon(const RoundedBox& box, int corner_segments_per_quarter);

}  // namespace segman
