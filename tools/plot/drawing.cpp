#include "plot/drawing.hpp"

#include <cmath>
#include <numbers>

namespace segman::plot {

Drawing::Drawing(int width, int height, Rgba background)
    : width_(width), height_(height), background_(background) {
  background_.a = 255;
}

void Drawing::add(Fill fill) {
  if (fill.pieces.empty() || fill.colour.a == 0) return;
  fills_.push_back(std::move(fill));
}

void Drawing::add(Label label) {
  if (label.text.empty() || label.colour.a == 0) return;
  labels_.push_back(std::move(label));
}

void Drawing::fill_convex(Polygon convex, Rgba colour) {
  add(Fill{{std::move(convex)}, FillRule::Union, colour, std::nullopt});
}

void Drawing::fill_union(std::vector<Polygon> convex_pieces, Rgba colour) {
  add(Fill{std::move(convex_pieces), FillRule::Union, colour, std::nullopt});
}

void Drawing::fill_even_odd(std::vector<Polygon> rings, Rgba colour,
                            std::optional<ClipRect> clip) {
  add(Fill{std::move(rings), FillRule::EvenOdd, colour, clip});
}

void Drawing::stroke(const Polygon& polyline, double width, Rgba colour, bool closed) {
  add(Fill{stroke_pieces(polyline, width, closed), FillRule::Union, colour, std::nullopt});
}

void Drawing::text(std::string text, Vec2 at, double size_px, Rgba colour, HAlign h, VAlign v,
                   bool bold) {
  add(Label{std::move(text), at, size_px, colour, h, v, bold, false});
}

void Drawing::append(const Drawing& other, const Vec2& offset) {
  for (Fill fill : other.fills_) {
    for (auto& piece : fill.pieces)
      for (auto& p : piece) p += offset;
    if (fill.clip) {
      fill.clip->min += offset;
      fill.clip->max += offset;
    }
    add(std::move(fill));
  }
  for (Label label : other.labels_) {
    label.at += offset;
    add(std::move(label));
  }
}

Polygon rectangle(const Vec2& min, const Vec2& max) {
  return {min, Vec2(max.x(), min.y()), max, Vec2(min.x(), max.y())};
}

Polygon disc(const Vec2& centre, double radius, int segments) {
  Polygon polygon;
  polygon.reserve(segments);
  for (int i = 0; i < segments; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / segments;
    polygon.push_back(centre + radius * Vec2(std::cos(angle), std::sin(angle)));
  }
  return polygon;
}

Polygon rounded_rectangle(const Vec2& centre, const Vec2& size, double radius,
                          int segments_per_quarter) {
  const Vec2 half = 0.5 * size;
  if (radius <= 0.0 || segments_per_quarter < 1) return rectangle(centre - half, centre + half);
  const Vec2 core = half - Vec2::Constant(radius);
  // Corner centres counter-clockwise from the lower right, each with its quarter's start angle.
  const Vec2 corners[4] = {{core.x(), -core.y()}, {core.x(), core.y()}, {-core.x(), core.y()},
                           {-core.x(), -core.y()}};
  Polygon polygon;
  polygon.reserve(4 * (segments_per_quarter + 1));
  for (int q = 0; q < 4; ++q) {
    const double start = (q - 1) * 0.5 * std::numbers::pi;
    for (int i = 0; i <= segments_per_quarter; ++i) {
      const double angle = start + 0.5 * std::numbers::pi * i / segments_per_quarter;
      polygon.push_back(centre + corners[q] + radius * Vec2(std::cos(angle), std::sin(angle)));
    }
  }
  return polygon;
}

std::vector<Polygon> stroke_pieces(const Polygon& polyline, double width, bool closed,
                                   int join_segments) {
  std::vector<Polygon> pieces;
  const std::size_t n = polyline.size();
  if (n == 0 || width <= 0.0) return pieces;
  const double half = 0.5 * width;
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec2& a = polyline[i];
    const Vec2& b = polyline[(i + 1) % n];
    const Vec2 d = b - a;
    const double length = d.norm();
    if (length < 1e-12) continue;
    const Vec2 normal = Vec2(-d.y(), d.x()) * (half / length);
    pieces.push_back({a + normal, a - normal, b - normal, b + normal});
  }
  for (const Vec2& p : polyline) pieces.push_back(disc(p, half, join_segments));
  return pieces;
}

Polygon grow_convex(const Polygon& convex, double distance) {
  const std::size_t n = convex.size();
  double twice_area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = convex[i];
    const Vec2& b = convex[(i + 1) % n];
    twice_area += a.x() * b.y() - a.y() * b.x();
  }
  // Outer normal of edge (a, b): to the right of it for a counter-clockwise polygon.
  const double side = twice_area >= 0.0 ? 1.0 : -1.0;
  const auto outer_normal = [&](std::size_t i) -> Vec2 {
    const Vec2 d = (convex[(i + 1) % n] - convex[i]).normalized();
    return Vec2(d.y(), -d.x()) * side;
  };
  Polygon grown;
  grown.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Vertex i joins edge i-1 and edge i: the moved vertex lies at `distance` from both moved
    // lines, along the bisector of their normals.
    const Vec2 n0 = outer_normal((i + n - 1) % n);
    const Vec2 n1 = outer_normal(i);
    const Vec2 bisector = n0 + n1;
    const double cos_half = bisector.norm() / 2.0;
    grown.push_back(convex[i] + bisector.normalized() * (distance / cos_half));
  }
  return grown;
}

std::optional<ArrowShape> arrow_shape(const Vec2& from, const Vec2& to, double shaft_width,
                                      double head_length, double head_width,
                                      double max_head_fraction) {
  const Vec2 d = to - from;
  const double length = d.norm();
  if (length < 1e-9) return std::nullopt;
  const Vec2 along = d / length;
  const Vec2 across(-along.y(), along.x());
  const double head = std::min(head_length, max_head_fraction * length);
  // A shortened head keeps its proportions.
  const double half_head_width = 0.5 * head_width * head / head_length;
  const double half_shaft = 0.5 * std::min(shaft_width, head_width * head / head_length);
  const Vec2 base = to - along * head;
  ArrowShape shape;
  shape.shaft = {from + across * half_shaft, from - across * half_shaft,
                 base - across * half_shaft, base + across * half_shaft};
  shape.head = {base + across * half_head_width, base - across * half_head_width, to};
  return shape;
}

}  // namespace segman::plot
