// 8-bit RGBA colours (straight, not premultiplied alpha) and the few operations the pictures need.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace segman::plot {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;

  /// 0xRRGGBB with an optional alpha.
  static constexpr Rgba hex(std::uint32_t rgb, std::uint8_t alpha = 255) {
    return Rgba{static_cast<std::uint8_t>((rgb >> 16) & 0xFF),
                static_cast<std::uint8_t>((rgb >> 8) & 0xFF), static_cast<std::uint8_t>(rgb & 0xFF),
                alpha};
  }
  /// The same colour with opacity `opacity` in [0, 1].
  constexpr Rgba with_opacity(double opacity) const {
    const double clamped = opacity < 0.0 ? 0.0 : (opacity > 1.0 ? 1.0 : opacity);
    return Rgba{r, g, b, static_cast<std::uint8_t>(clamped * 255.0 + 0.5)};
  }
  friend constexpr bool operator==(const Rgba&, const Rgba&) = default;
};

/// (1 - t) a + t b per channel, alpha included.
inline Rgba mix(const Rgba& a, const Rgba& b, double t) {
  const auto lerp = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround((1.0 - t) * x + t * y));
  };
  return Rgba{lerp(a.r, b.r), lerp(a.g, b.g), lerp(a.b, b.b), lerp(a.a, b.a)};
}

/// Largest per-channel difference of the colour channels (alpha ignored): how tests compare
/// a rendered pixel with the colour it should have.
inline int colour_distance(const Rgba& a, const Rgba& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

}  // namespace segman::plot
