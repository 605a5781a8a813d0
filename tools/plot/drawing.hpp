// A picture as data: filled polygons (drawn in order by the OSMesa rasteriser) and text labels
// (drawn on top by FreeType), in pixel coordinates of the final image: x to the right, y down,
// pixel (i, j) covering [i, i+1] x [j, j+1]. Everything visible reduces to two kinds of fill, so
// the rasteriser stays small and every shape helper below is a pure, testable function.
#pragma once

#include "plot/colour.hpp"
#include "scene/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace segman::plot {

/// A closed polygon (closing edge implicit) or an open polyline, by context.
using Polygon = std::vector<Vec2>;

enum class FillRule {
  Union,    ///< the union of the pieces, each drawn once (no double blending where they
            ///< overlap); every piece must be convex
  EvenOdd,  ///< inside an odd number of rings: polygons with holes, any simple rings
};

/// An axis-aligned pixel rectangle a fill is clipped to.
struct ClipRect {
  Vec2 min = Vec2::Zero(), max = Vec2::Zero();
};

struct Fill {
  std::vector<Polygon> pieces;
  FillRule rule = FillRule::Union;
  Rgba colour;
  std::optional<ClipRect> clip;  ///< none: the whole picture
};

enum class HAlign { Left, Centre, Right };
/// Middle centres the capital letters (and digits) on the anchor, which is what labels beside a
/// tick or a swatch want.
enum class VAlign { Top, Middle, Baseline, Bottom };

struct Label {
  std::string text;  ///< UTF-8
  Vec2 at = Vec2::Zero();
  double size_px = 12.0;
  Rgba colour = Rgba::hex(0x1A1A1A);
  HAlign h = HAlign::Left;
  VAlign v = VAlign::Baseline;
  bool bold = false;
  /// Turned 90 degrees counter-clockwise (reads bottom to top, like a y-axis title); the
  /// alignments then apply in the turned frame (h along the text, v across it).
  bool vertical = false;
};

class Drawing {
 public:
  /// `background` is made opaque: pictures are written without transparency.
  Drawing(int width, int height, Rgba background);

  int width() const { return width_; }
  int height() const { return height_; }
  Rgba background() const { return background_; }
  const std::vector<Fill>& fills() const { return fills_; }
  const std::vector<Label>& labels() const { return labels_; }

  /// Appends a fill; one without pieces or with a fully transparent colour is dropped.
  void add(Fill fill);
  void add(Label label);

  void fill_convex(Polygon convex, Rgba colour);
  void fill_union(std::vector<Polygon> convex_pieces, Rgba colour);
  void fill_even_odd(std::vector<Polygon> rings, Rgba colour,
                     std::optional<ClipRect> clip = std::nullopt);
  /// A line of `width` with round joins and round ends (see stroke_pieces).
  void stroke(const Polygon& polyline, double width, Rgba colour, bool closed = false);
  void text(std::string text, Vec2 at, double size_px, Rgba colour, HAlign h = HAlign::Left,
            VAlign v = VAlign::Baseline, bool bold = false);

  /// Appends every fill and label of `other` shifted by `offset` (clip rectangles too).
  void append(const Drawing& other, const Vec2& offset);

 private:
  int width_;
  int height_;
  Rgba background_;
  std::vector<Fill> fills_;
  std::vector<Label> labels_;
};

// ---- shapes (pure functions, any frame) ----

/// The axis-aligned rectangle [min, max], counter-clockwise in a y-up frame.
Polygon rectangle(const Vec2& min, const Vec2& max);
/// A regular `segments`-gon inscribed in the circle.
Polygon disc(const Vec2& centre, double radius, int segments);
/// The outline of a rectangle of full extents `size` whose corners are quarter circles of
/// `radius` (rai ssBox seen from above), each approximated by `segments_per_quarter` chords.
/// radius 0 gives the plain rectangle.
Polygon rounded_rectangle(const Vec2& centre, const Vec2& size, double radius,
                          int segments_per_quarter);
/// Convex pieces covering a polyline of `width`: one rectangle per non-degenerate segment and a
/// disc of diameter `width` at every vertex (round joins and caps). `closed` adds the closing
/// segment. Draw them with FillRule::Union.
std::vector<Polygon> stroke_pieces(const Polygon& polyline, double width, bool closed,
                                   int join_segments = 12);
/// The convex polygon pushed outwards by `distance` (every edge moved along its outer normal;
/// the outline silhouette of an arrow). Requires a convex polygon without repeated vertices.
Polygon grow_convex(const Polygon& convex, double distance);

/// An arrow from `from` to `to` as two convex pieces: the shaft ends where the head begins, the
/// head's tip is at `to`. The head is shortened to at most max_head_fraction of a short arrow.
/// nullopt for an arrow shorter than 1e-9.
struct ArrowShape {
  Polygon shaft;
  Polygon head;
};
std::optional<ArrowShape> arrow_shape(const Vec2& from, const Vec2& to, double shaft_width,
                                      double head_length, double head_width,
                                      double max_head_fraction);

}  // namespace segman::plot
