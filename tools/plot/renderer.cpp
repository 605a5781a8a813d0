#include "plot/renderer.hpp"

namespace segman::plot {

Renderer::Renderer(const PlotParameters& parameters)
    : parameters_(parameters), fonts_(parameters.text) {}

Image Renderer::render(const Drawing& drawing) {
  Image image = rasterizer_.rasterize(drawing, parameters_.render.supersampling);
  for (const Label& label : drawing.labels()) fonts_.draw(image, label);
  return image;
}

void Renderer::render_png(const Drawing& drawing, const std::filesystem::path& path) {
  write_png(render(drawing), path);
}

}  // namespace segman::plot
