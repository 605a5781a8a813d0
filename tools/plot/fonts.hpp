// Text: DejaVu Sans (regular and bold) rasterised by FreeType with light hinting, anti-aliased,
// composited onto an Image. Glyphs are cached per size. Not thread-safe (one Fonts per thread).
#pragma once

#include "plot/drawing.hpp"
#include "plot/image.hpp"
#include "plot/plot_parameters.hpp"

#include <memory>
#include <string_view>

namespace segman::plot {

class Fonts {
 public:
  /// Loads the two faces of `style`. A missing font file is a std::runtime_error that names it
  /// and the Debian package that provides it.
  explicit Fonts(const TextStyle& style);
  ~Fonts();
  Fonts(const Fonts&) = delete;
  Fonts& operator=(const Fonts&) = delete;

  /// The advance width of `text` (UTF-8) in pixels, kerning included.
  double width(std::string_view text, double size_px, bool bold = false) const;
  /// Height of the capital letters above the baseline.
  double cap_height(double size_px, bool bold = false) const;
  /// The face's ascender above and descender below the baseline (both positive).
  double ascender(double size_px, bool bold = false) const;
  double descender(double size_px, bool bold = false) const;

  /// Draws `label` onto `image` (source-over, clipped to the image).
  void draw(Image& image, const Label& label) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The code points of a UTF-8 string; an invalid byte becomes U+FFFD.
std::u32string decode_utf8(std::string_view text);

}  // namespace segman::plot
