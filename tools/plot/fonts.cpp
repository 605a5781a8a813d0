#include "plot/fonts.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <vector>

namespace segman::plot {

std::u32string decode_utf8(std::string_view text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    int length = byte < 0x80 ? 1 : (byte >> 5) == 0x6 ? 2 : (byte >> 4) == 0xE ? 3
                                                                : (byte >> 3) == 0x1E ? 4 : 0;
    if (length == 0 || i + length > text.size()) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    char32_t cp = length == 1 ? byte : byte & (0xFF >> (length + 1));
    bool valid = true;
    for (int k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      valid = valid && (next >> 6) == 0x2;
      cp = (cp << 6) | (next & 0x3F);
    }
    out.push_back(valid ? cp : U'\uFFFD');
    i += valid ? length : 1;
  }
  return out;
}

namespace {

struct Glyph {
  FT_UInt index = 0;
  int width = 0, rows = 0, left = 0, top = 0;
  double advance = 0.0;
  std::vector<std::uint8_t> coverage;  // rows x width, top row first
};

/// Coverage mask of a laid-out line: baseline at row `baseline`, pen origin at column `origin`.
struct LineMask {
  int width = 0, height = 0, baseline = 0, origin = 0;
  double advance = 0.0;
  std::vector<std::uint8_t> coverage;
};

class Face {
 public:
  Face(FT_Library library, const std::filesystem::path& file) {
    if (FT_New_Face(library, file.c_str(), 0, &face_) != 0)
      throw std::runtime_error("font " + file.string() +
                               " not found or unreadable (Debian package fonts-dejavu-core)");
  }
  ~Face() { FT_Done_Face(face_); }
  Face(const Face&) = delete;
  Face& operator=(const Face&) = delete;

  /// Sets the size all following calls use; sizes are cached in 1/64 px.
  void use_size(double size_px) {
    size_key_ = static_cast<long>(std::lround(size_px * 64.0));
    FT_Set_Char_Size(face_, 0, size_key_, 72, 72);  // 72 dpi: 1 pt = 1 px
  }
  double ascender() const { return face_->size->metrics.ascender / 64.0; }
  double descender() const { return -face_->size->metrics.descender / 64.0; }

  const Glyph& glyph(char32_t code_point) {
    const auto key = std::make_pair(size_key_, code_point);
    if (const auto it = cache_.find(key); it != cache_.end()) return it->second;
    Glyph g;
    g.index = FT_Get_Char_Index(face_, code_point);
    if (FT_Load_Glyph(face_, g.index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) == 0) {
      const FT_GlyphSlot slot = face_->glyph;
      const FT_Bitmap& bitmap = slot->bitmap;
      g.width = static_cast<int>(bitmap.width);
      g.rows = static_cast<int>(bitmap.rows);
      g.left = slot->bitmap_left;
      g.top = slot->bitmap_top;
      g.advance = slot->advance.x / 64.0;
      g.coverage.resize(static_cast<std::size_t>(g.width) * g.rows);
      for (int y = 0; y < g.rows; ++y)
        for (int x = 0; x < g.width; ++x)
          g.coverage[static_cast<std::size_t>(y) * g.width + x] =
              bitmap.buffer[y * bitmap.pitch + x];
    }
    return cache_.emplace(key, std::move(g)).first->second;
  }

  double kerning(FT_UInt left, FT_UInt right) const {
    if (!FT_HAS_KERNING(face_) || left == 0 || right == 0) return 0.0;
    FT_Vector delta{};
    FT_Get_Kerning(face_, left, right, FT_KERNING_DEFAULT, &delta);
    return delta.x / 64.0;
  }

  /// Lays `text` out on one line and rasterises it into a coverage mask.
  LineMask line(std::string_view text) {
    struct Placed {
      const Glyph* glyph;
      int x;
    };
    std::vector<Placed> placed;
    double pen = 0.0;
    FT_UInt previous = 0;
    int min_x = 0, max_x = 0;
    for (char32_t cp : decode_utf8(text)) {
      const Glyph& g = glyph(cp);
      pen += kerning(previous, g.index);
      const int x = static_cast<int>(std::lround(pen));
      placed.push_back({&g, x});
      min_x = std::min(min_x, x + g.left);
      max_x = std::max(max_x, x + g.left + g.width);
      pen += g.advance;
      previous = g.index;
    }
    LineMask mask;
    mask.advance = pen;
    mask.baseline = static_cast<int>(std::ceil(ascender()));
    mask.height = mask.baseline + static_cast<int>(std::ceil(descender()));
    mask.origin = -min_x;
    mask.width = std::max(max_x, static_cast<int>(std::ceil(pen))) - min_x;
    mask.coverage.assign(static_cast<std::size_t>(mask.width) * mask.height, 0);
    for (const Placed& p : placed) {
      const Glyph& g = *p.glyph;
      for (int y = 0; y < g.rows; ++y) {
        const int my = mask.baseline - g.top + y;
        if (my < 0 || my >= mask.height) continue;
        for (int x = 0; x < g.width; ++x) {
          const int mx = mask.origin + p.x + g.left + x;
          std::uint8_t& cell = mask.coverage[static_cast<std::size_t>(my) * mask.width + mx];
          cell = std::max(cell, g.coverage[static_cast<std::size_t>(y) * g.width + x]);
        }
      }
    }
    return mask;
  }

 private:
  FT_Face face_ = nullptr;
  long size_key_ = 0;
  std::map<std::pair<long, char32_t>, Glyph> cache_;
};

}  // namespace

struct Fonts::Impl {
  FT_Library library = nullptr;
  std::unique_ptr<Face> regular, bold;

  Face& face(bool is_bold, double size_px) {
    Face& f = is_bold ? *bold : *regular;
    f.use_size(size_px);
    return f;
  }
};

Fonts::Fonts(const TextStyle& style) : impl_(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&impl_->library) != 0)
    throw std::runtime_error("FreeType: cannot initialise the library");
  try {
    const std::filesystem::path dir(style.font_directory);
    impl_->regular = std::make_unique<Face>(impl_->library, dir / style.regular_font);
    impl_->bold = std::make_unique<Face>(impl_->library, dir / style.bold_font);
  } catch (...) {
    impl_->regular.reset();
    FT_Done_FreeType(impl_->library);
    throw;
  }
}

Fonts::~Fonts() {
  impl_->regular.reset();
  impl_->bold.reset();
  FT_Done_FreeType(impl_->library);
}

double Fonts::width(std::string_view text, double size_px, bool bold) const {
  return impl_->face(bold, size_px).line(text).advance;
}

double Fonts::cap_height(double size_px, bool bold) const {
  return impl_->face(bold, size_px).glyph(U'H').top;
}

double Fonts::ascender(double size_px, bool bold) const {
  return impl_->face(bold, size_px).ascender();
}

double Fonts::descender(double size_px, bool bold) const {
  return impl_->face(bold, size_px).descender();
}

void Fonts::draw(Image& image, const Label& label) const {
  Face& face = impl_->face(label.bold, label.size_px);
  const LineMask mask = face.line(label.text);
  const double along = label.h == HAlign::Left ? 0.0
                       : label.h == HAlign::Centre ? 0.5 * mask.advance
                                                    : mask.advance;
  // Distance from the anchor to the baseline, across the text (towards the glyphs' bottom).
  const double across = label.v == VAlign::Top      ? face.ascender()
                        : label.v == VAlign::Middle ? 0.5 * face.glyph(U'H').top
                        : label.v == VAlign::Bottom ? -face.descender()
                                                     : 0.0;
  const double coverage_scale = 1.0 / 255.0;
  if (!label.vertical) {
    const int left = static_cast<int>(std::lround(label.at.x() - along)) - mask.origin;
    const int top = static_cast<int>(std::lround(label.at.y() + across)) - mask.baseline;
    for (int y = 0; y < mask.height; ++y)
      for (int x = 0; x < mask.width; ++x)
        image.blend_pixel(left + x, top + y, label.colour,
                          mask.coverage[static_cast<std::size_t>(y) * mask.width + x] *
                              coverage_scale);
    return;
  }
  // Turned counter-clockwise: mask (x, y) goes to (left + y, bottom - x); the pen origin sits
  // `along` below the anchor and the baseline `across` to the right of it.
  const int bottom = static_cast<int>(std::lround(label.at.y() + along)) + mask.origin;
  const int left = static_cast<int>(std::lround(label.at.x() + across)) - mask.baseline;
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x)
      image.blend_pixel(left + y, bottom - x, label.colour,
                        mask.coverage[static_cast<std::size_t>(y) * mask.width + x] *
                            coverage_scale);
}

}  // namespace segman::plot
