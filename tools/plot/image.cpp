#include "plot/image.hpp"

#include "scene/input_error.hpp"

#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace segman::plot {

Image::Image(int width, int height, Rgba fill) : width_(width), height_(height) {
  if (width < 0 || height < 0) throw std::invalid_argument("Image: negative size");
  rgba_.resize(static_cast<std::size_t>(width) * height * 4);
  for (std::size_t i = 0; i < rgba_.size(); i += 4) {
    rgba_[i] = fill.r;
    rgba_[i + 1] = fill.g;
    rgba_[i + 2] = fill.b;
    rgba_[i + 3] = fill.a;
  }
}

Rgba Image::pixel(int x, int y) const {
  const std::uint8_t* p = &rgba_[(static_cast<std::size_t>(y) * width_ + x) * 4];
  return Rgba{p[0], p[1], p[2], p[3]};
}

void Image::set_pixel(int x, int y, Rgba colour) {
  std::uint8_t* p = &rgba_[(static_cast<std::size_t>(y) * width_ + x) * 4];
  p[0] = colour.r;
  p[1] = colour.g;
  p[2] = colour.b;
  p[3] = colour.a;
}

void Image::blend_pixel(int x, int y, Rgba colour, double coverage) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_ || coverage <= 0.0) return;
  const double alpha = std::min(1.0, coverage) * colour.a / 255.0;
  std::uint8_t* p = &rgba_[(static_cast<std::size_t>(y) * width_ + x) * 4];
  const auto over = [alpha](std::uint8_t dst, std::uint8_t src) {
    return static_cast<std::uint8_t>(dst + (src - dst) * alpha + 0.5);
  };
  p[0] = over(p[0], colour.r);
  p[1] = over(p[1], colour.g);
  p[2] = over(p[2], colour.b);
  p[3] = static_cast<std::uint8_t>(p[3] + (255 - p[3]) * alpha + 0.5);
}

void Image::paste(const Image& source, int x, int y) {
  for (int row = 0; row < source.height(); ++row) {
    const int ty = y + row;
    if (ty < 0 || ty >= height_) continue;
    const int first = std::max(0, -x);
    const int last = std::min(source.width(), width_ - x);
    if (first >= last) continue;
    std::copy_n(source.data() + (static_cast<std::size_t>(row) * source.width() + first) * 4,
                static_cast<std::size_t>(last - first) * 4,
                rgba_.data() + (static_cast<std::size_t>(ty) * width_ + x + first) * 4);
  }
}

namespace {

/// Sums the factor x factor blocks of one output row into `sums` (RGBA per output pixel). The
/// factor is a template argument for the usual factors so that the inner loops unroll.
template <int Factor>
void sum_blocks(const std::uint8_t* samples, int sample_width, int factor, int width,
                unsigned* sums) {
  const int f = Factor > 0 ? Factor : factor;
  for (int sy = 0; sy < f; ++sy) {
    const std::uint8_t* sample = samples + static_cast<std::size_t>(sy) * sample_width * 4;
    unsigned* sum = sums;
    for (int x = 0; x < width; ++x, sum += 4)
      for (int k = 0; k < f; ++k, sample += 4)
        for (int c = 0; c < 4; ++c) sum[c] += sample[c];
  }
}

}  // namespace

Image box_downsample(const std::uint8_t* samples, int sample_width, int sample_height,
                     int factor) {
  const int width = sample_width / factor;
  const int height = sample_height / factor;
  Image out(width, height);
  const float scale = 1.0f / static_cast<float>(factor * factor);
  std::vector<unsigned> sums(static_cast<std::size_t>(width) * 4);
  for (int y = 0; y < height; ++y) {
    std::fill(sums.begin(), sums.end(), 0u);
    const std::uint8_t* rows = samples + static_cast<std::size_t>(y) * factor * sample_width * 4;
    switch (factor) {
      case 2: sum_blocks<2>(rows, sample_width, factor, width, sums.data()); break;
      case 3: sum_blocks<3>(rows, sample_width, factor, width, sums.data()); break;
      case 4: sum_blocks<4>(rows, sample_width, factor, width, sums.data()); break;
      default: sum_blocks<0>(rows, sample_width, factor, width, sums.data()); break;
    }
    std::uint8_t* dst = out.data() + static_cast<std::size_t>(y) * width * 4;
    for (std::size_t i = 0; i < sums.size(); ++i)
      dst[i] = static_cast<std::uint8_t>(static_cast<float>(sums[i]) * scale + 0.5f);
  }
  return out;
}

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors through longjmp by default; these handlers throw instead, which the libpng
// manual allows for C++ callers: no libpng frame holds an object that needs destroying, and the
// x86-64 ABI gives every C frame unwind tables (Debian's libpng16.so has its .eh_frame).
[[noreturn]] void png_throw(png_structp, png_const_charp message) {
  throw std::runtime_error(message);
}
void png_ignore_warning(png_structp, png_const_charp) {}

}  // namespace

void write_png(const Image& image, const std::filesystem::path& path) {
  File file(std::fopen(path.c_str(), "wb"));
  if (!file) throw InputError(path.string(), "", "cannot write the PNG file");
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, png_throw, png_ignore_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: out of memory");
  }
  try {
    png_init_io(png, file.get());
    // Level 6 (zlib's default): a 1 MP chart takes ~20 ms; level 9 would double it for ~3 %.
    png_set_compression_level(png, 6);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width()),
                 static_cast<png_uint_32>(image.height()), 8, PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height(); ++y)
      png_write_row(png, image.data() + static_cast<std::size_t>(y) * image.width() * 4);
    png_write_end(png, nullptr);
  } catch (const std::runtime_error& e) {
    png_destroy_write_struct(&png, &info);
    throw InputError(path.string(), "", std::string("cannot write the PNG file: ") + e.what());
  }
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0) throw InputError(path.string(), "", "cannot write the PNG file");
}

Image read_png(const std::filesystem::path& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError(path.string(), "", "cannot open the PNG file");
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, png_throw, png_ignore_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw std::runtime_error("libpng: out of memory");
  }
  Image image;
  try {
    png_init_io(png, file.get());
    png_read_info(png, info);
    // Whatever the file holds (palette, grey, 16 bit, no alpha): expand to RGBA8.
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    image = Image(static_cast<int>(png_get_image_width(png, info)),
                  static_cast<int>(png_get_image_height(png, info)));
    for (int y = 0; y < image.height(); ++y)
      png_read_row(png, image.data() + static_cast<std::size_t>(y) * image.width() * 4, nullptr);
    png_read_end(png, nullptr);
  } catch (const std::runtime_error& e) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(path.string(), "", std::string("not a readable PNG file: ") + e.what());
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace segman::plot
