// An 8-bit RGBA raster, top row first, and its PNG file form (libpng).
#pragma once

#include "plot/colour.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace segman::plot {

class Image {
 public:
  Image() = default;
  /// A width x height image filled with `fill`. Requires width, height >= 0.
  Image(int width, int height, Rgba fill = Rgba::hex(0xFFFFFF));

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0 || height_ == 0; }

  /// The pixel in column x, row y (row 0 at the top). Requires 0 <= x < width, 0 <= y < height.
  Rgba pixel(int x, int y) const;
  void set_pixel(int x, int y, Rgba colour);
  /// Source-over blending of `colour` with its alpha scaled by `coverage` in [0, 1]; pixels
  /// outside the image are ignored (text may run off an edge).
  void blend_pixel(int x, int y, Rgba colour, double coverage);
  /// Copies `source` with its top-left corner at (x, y), clipped to this image.
  void paste(const Image& source, int x, int y);

  std::uint8_t* data() { return rgba_.data(); }
  const std::uint8_t* data() const { return rgba_.data(); }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> rgba_;
};

/// The box filter of anti-aliasing: each output pixel is the mean of a factor x factor block of
/// `samples` (top row first, RGBA8, sample_width = factor * width). factor 1 copies.
Image box_downsample(const std::uint8_t* samples, int sample_width, int sample_height, int factor);

/// Writes an 8-bit RGBA PNG. A file that cannot be written is an InputError naming it.
void write_png(const Image& image, const std::filesystem::path& path);
/// Reads any PNG libpng understands, converted to 8-bit RGBA. InputError when the file is
/// missing or not a PNG.
Image read_png(const std::filesystem::path& path);

}  // namespace segman::plot
