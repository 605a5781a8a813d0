// Shared helpers of the plot tests: one Renderer per test binary (creating an OSMesa context
// and loading the fonts is the slow part), scratch folders, pixel lookups.
#pragma once

#include "plot/colour.hpp"
#include "plot/image.hpp"
#include "plot/renderer.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace segman::plot_test {

using plot::colour_distance;
using plot::Image;
using plot::Renderer;
using plot::Rgba;

/// The renderer every test shares. DISPLAY is unset before it is created: the off-screen path
/// must not need an X server.
inline Renderer& shared_renderer() {
  static Renderer* renderer = [] {
    ::unsetenv("DISPLAY");
    return new Renderer();
  }();
  return *renderer;
}

/// tests/plot/data/: fixtures of the plot tests (SEGMAN_TEST_DATA_DIR is tests/data/).
inline std::filesystem::path plot_data_dir() {
  return std::filesystem::path(SEGMAN_TEST_DATA_DIR).parent_path() / "plot" / "data";
}

/// A fresh scratch folder under the system temp directory, removed at scope exit.
struct ScratchDir {
  explicit ScratchDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / ("segman_plot_test_" + name)) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() { std::filesystem::remove_all(path); }
  void write(const std::string& file, const std::string& text) const {
    std::filesystem::create_directories((path / file).parent_path());
    std::ofstream(path / file, std::ios::binary) << text;
  }
  std::filesystem::path path;
};

/// The pixel containing the point p (pixel coordinates, x right, y down).
inline Rgba pixel_at(const Image& image, double x, double y) {
  return image.pixel(static_cast<int>(x), static_cast<int>(y));
}

/// Catch matcher-like check: `actual` within `tolerance` of `expected` on every channel.
inline bool near_colour(const Rgba& actual, const Rgba& expected, int tolerance = 3) {
  return colour_distance(actual, expected) <= tolerance;
}

inline std::string describe(const Rgba& c) {
  return "rgb(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + ")";
}

}  // namespace segman::plot_test
