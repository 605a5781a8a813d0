// Turns a Drawing into an Image: the fills through the OSMesa rasteriser, then the labels through
// FreeType on top. Holds both (an OpenGL context and the loaded fonts), so keep one Renderer
// for a batch of pictures: creating it costs ~20 ms, the first picture ~50 ms more (llvmpipe
// compiles its shaders), later pictures only their drawing time. One Renderer per thread.
#pragma once

#include "plot/drawing.hpp"
#include "plot/fonts.hpp"
#include "plot/image.hpp"
#include "plot/offscreen_rasterizer.hpp"
#include "plot/plot_parameters.hpp"

namespace segman::plot {

class Renderer {
 public:
  explicit Renderer(const PlotParameters& parameters = {});

  const PlotParameters& parameters() const { return parameters_; }
  /// For layouts that measure text before they draw it.
  const Fonts& fonts() const { return fonts_; }

  Image render(const Drawing& drawing);
  /// render() written to `path` as PNG.
  void render_png(const Drawing& drawing, const std::filesystem::path& path);

 private:
  PlotParameters parameters_;
  OffscreenRasterizer rasterizer_;
  Fonts fonts_;
};

}  // namespace segman::plot
