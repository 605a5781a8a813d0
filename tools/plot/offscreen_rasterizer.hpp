// Off-screen rasterisation of a Drawing's fills with OSMesa (Mesa's software OpenGL: llvmpipe or
// softpipe). No display, no X server, no window system: the context renders into memory we own,
// so it works with DISPLAY unset and in CI.
//
// Anti-aliasing is supersampling: each tile is rendered at `supersampling` samples per pixel
// along each axis and box-filtered down (OSMesa's framebuffer has no multisampling). Large
// pictures are rendered in tiles, so neither the context's size limit nor memory bounds them.
//
// Fills use the stencil buffer, which gives both fill rules without tessellation: pieces are
// drawn as triangle fans into the stencil only (REPLACE for a union of convex pieces, INVERT for
// even-odd rings), then one rectangle covering them paints where the stencil is set and clears
// it again. A single convex piece is drawn directly.
//
// One rasteriser owns one OSMesa context, bound to the calling thread while it renders: use one
// rasteriser per thread.
#pragma once

#include "plot/drawing.hpp"
#include "plot/image.hpp"

#include <cstdint>
#include <vector>

struct osmesa_context;

namespace segman::plot {

class OffscreenRasterizer {
 public:
  /// Creates the OSMesa context (RGBA, 8 stencil bits, no depth buffer). Throws
  /// std::runtime_error when OSMesa cannot create it.
  OffscreenRasterizer();
  ~OffscreenRasterizer();
  OffscreenRasterizer(const OffscreenRasterizer&) = delete;
  OffscreenRasterizer& operator=(const OffscreenRasterizer&) = delete;

  /// The fills of `drawing` (labels are not drawn here) on its background, at `supersampling`
  /// (>= 1) samples per pixel per axis.
  Image rasterize(const Drawing& drawing, int supersampling);

 private:
  void render_tile(const Drawing& drawing, int x0, int y0, int width, int height, int factor);

  osmesa_context* context_ = nullptr;
  int max_tile_samples_ = 0;
  std::vector<std::uint8_t> samples_;
};

}  // namespace segman::plot
