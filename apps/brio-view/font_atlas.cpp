#include "font_atlas.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdlib>
#include <stdexcept>

namespace brio::view {

const Glyph& FontAtlas::glyph(char c) const {
  const int k = static_cast<unsigned char>(c) - 32;
  return glyphs[static_cast<std::size_t>(k >= 0 && k < 95 ? k : '?' - 32)];
}

int FontAtlas::text_width(const std::string& text) const {
  int w = 0;
  for (char c : text) w += glyph(c).advance;
  return w;
}

FontAtlas load_font_atlas(const std::filesystem::path& font_file, int pixel_size) {
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("FreeType could not start");
  FT_Face face = nullptr;
  if (FT_New_Face(library, font_file.c_str(), 0, &face) != 0) {
    FT_Done_FreeType(library);
    throw std::runtime_error(font_file.string() + ": cannot read this font (set BRIO_VIEW_FONT to a .ttf file)");
  }
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixel_size));

  FontAtlas atlas;
  const int cell = pixel_size * 2;
  atlas.width = cell * 16;
  atlas.height = cell * 6;
  atlas.pixels.assign(static_cast<std::size_t>(atlas.width * atlas.height), 0);
  atlas.ascent = static_cast<int>(face->size->metrics.ascender >> 6);
  atlas.line_height = static_cast<int>(face->size->metrics.height >> 6);
  for (int k = 0; k < 95; ++k) {
    if (FT_Load_Char(face, static_cast<FT_ULong>(32 + k), FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face->glyph;
    Glyph& out = atlas.glyphs[static_cast<std::size_t>(k)];
    out.x = (k % 16) * cell;
    out.y = (k / 16) * cell;
    out.width = std::min(static_cast<int>(g->bitmap.width), cell);
    out.height = std::min(static_cast<int>(g->bitmap.rows), cell);
    out.bearing_x = g->bitmap_left;
    out.bearing_y = g->bitmap_top;
    out.advance = static_cast<int>(g->advance.x >> 6);
    for (int row = 0; row < out.height; ++row) {
      for (int col = 0; col < out.width; ++col) {
        atlas.pixels[static_cast<std::size_t>((out.y + row) * atlas.width + out.x + col)] =
            g->bitmap.buffer[row * g->bitmap.pitch + col];
      }
    }
  }
  FT_Done_Face(face);
  FT_Done_FreeType(library);
  return atlas;
}

std::filesystem::path default_font_path() {
  if (const char* env = std::getenv("BRIO_VIEW_FONT"); env != nullptr && *env != '\0') return env;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";
}

}  // namespace brio::view
