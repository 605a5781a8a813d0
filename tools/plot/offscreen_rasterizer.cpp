#include "plot/offscreen_rasterizer.hpp"

#include <GL/osmesa.h>

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace segman::plot {

namespace {

/// Tiles are at most this many samples on a side: 4096^2 RGBA samples are 64 MiB, and OSMesa
/// contexts accept at least this (OSMESA_MAX_WIDTH is 16384 on Mesa 22).
constexpr int kPreferredTileSamples = 4096;

void draw_fan(const Polygon& polygon) {
  glVertexPointer(2, GL_DOUBLE, sizeof(Vec2), polygon.data());
  glDrawArrays(GL_TRIANGLE_FAN, 0, static_cast<GLsizei>(polygon.size()));
}

void set_colour(const Rgba& c) { glColor4ub(c.r, c.g, c.b, c.a); }

/// The tile a picture is being drawn in: its top-left pixel, size and samples per pixel.
struct Tile {
  int x0, y0, width, height, factor;
};

/// Restricts drawing to `clip` (pixel coordinates) through the scissor box, which is in the
/// tile's window coordinates: samples, origin at the bottom left.
void set_clip(const std::optional<ClipRect>& clip, const Tile& tile) {
  if (!clip) {
    glDisable(GL_SCISSOR_TEST);
    return;
  }
  const auto samples = [&tile](double pixels) {
    return static_cast<GLint>(std::lround(pixels * tile.factor));
  };
  const GLint left = samples(clip->min.x() - tile.x0);
  const GLint right = samples(clip->max.x() - tile.x0);
  const GLint bottom = samples(tile.y0 + tile.height - clip->max.y());
  const GLint top = samples(tile.y0 + tile.height - clip->min.y());
  glEnable(GL_SCISSOR_TEST);
  glScissor(left, bottom, std::max(0, right - left), std::max(0, top - bottom));
}

/// Paints `fill` through the stencil (see the file comment of offscreen_rasterizer.hpp).
void draw_fill(const Fill& fill, const Tile& tile) {
  set_clip(fill.clip, tile);
  if (fill.rule == FillRule::Union && fill.pieces.size() == 1) {
    set_colour(fill.colour);
    draw_fan(fill.pieces.front());
    return;
  }
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (const auto& piece : fill.pieces)
    for (const auto& p : piece) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  if (!(lo.x() <= hi.x() && lo.y() <= hi.y())) return;

  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  if (fill.rule == FillRule::Union) {
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  } else {
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  }
  for (const auto& piece : fill.pieces)
    if (piece.size() >= 3) draw_fan(piece);

  // Cover: paint where the stencil is non-zero and reset it to zero on the way.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  glStencilFunc(GL_NOTEQUAL, 0, 0xFF);
  glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
  set_colour(fill.colour);
  const Polygon cover = rectangle(lo, hi);
  draw_fan(cover);
  glDisable(GL_STENCIL_TEST);
}

}  // namespace

OffscreenRasterizer::OffscreenRasterizer() {
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, /*depthBits=*/0, /*stencilBits=*/8,
                                    /*accumBits=*/0, nullptr);
  if (!context_) throw std::runtime_error("OSMesa: cannot create an off-screen OpenGL context");
  GLint max_width = 0, max_height = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height);
  max_tile_samples_ = kPreferredTileSamples;
  if (max_width > 0) max_tile_samples_ = std::min<int>(max_tile_samples_, max_width);
  if (max_height > 0) max_tile_samples_ = std::min<int>(max_tile_samples_, max_height);
}

OffscreenRasterizer::~OffscreenRasterizer() { OSMesaDestroyContext(context_); }

Image OffscreenRasterizer::rasterize(const Drawing& drawing, int supersampling) {
  const int factor = std::clamp(supersampling, 1, max_tile_samples_);
  Image image(drawing.width(), drawing.height(), drawing.background());
  const int tile = max_tile_samples_ / factor;  // in output pixels
  for (int y0 = 0; y0 < drawing.height(); y0 += tile)
    for (int x0 = 0; x0 < drawing.width(); x0 += tile) {
      const int width = std::min(tile, drawing.width() - x0);
      const int height = std::min(tile, drawing.height() - y0);
      render_tile(drawing, x0, y0, width, height, factor);
      image.paste(box_downsample(samples_.data(), width * factor, height * factor, factor), x0,
                  y0);
    }
  return image;
}

void OffscreenRasterizer::render_tile(const Drawing& drawing, int x0, int y0, int width,
                                      int height, int factor) {
  const int sample_width = width * factor;
  const int sample_height = height * factor;
  samples_.resize(static_cast<std::size_t>(sample_width) * sample_height * 4);
  if (!OSMesaMakeCurrent(context_, samples_.data(), GL_UNSIGNED_BYTE, sample_width,
                         sample_height))
    throw std::runtime_error("OSMesa: cannot bind the off-screen buffer");
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top row, like Image

  glViewport(0, 0, sample_width, sample_height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // Pixel coordinates of the whole picture, y down; the tile's rectangle fills the viewport.
  glOrtho(x0, x0 + width, y0 + height, y0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  const Rgba bg = drawing.background();
  glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
  glClearStencil(0);
  glStencilMask(0xFF);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  // Straight alpha over an opaque background; the alpha channel stays 1 (not written).
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  glEnableClientState(GL_VERTEX_ARRAY);
  const Tile tile{x0, y0, width, height, factor};
  for (const Fill& fill : drawing.fills()) draw_fill(fill, tile);
  glDisable(GL_SCISSOR_TEST);
  glDisableClientState(GL_VERTEX_ARRAY);
  glFinish();
}

}  // namespace segman::plot
