#pragma once
// printable ASCII rasterised once by FreeType into one greyscale atlas, with the metrics to lay out text

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace brio::view {

// one glyph's place in the atlas and its metrics, in pixels
struct Glyph {
  int x = 0, y = 0, width = 0, height = 0;  // rectangle in the atlas
  int bearing_x = 0, bearing_y = 0;         // from the pen position to the bitmap's top-left corner (y up)
  int advance = 0;                          // pen advance
};

// the atlas for characters 32..126 at one pixel size
struct FontAtlas {
  int width = 0, height = 0;         // atlas size (px)
  std::vector<std::uint8_t> pixels;  // coverage, row by row from the top
  std::array<Glyph, 95> glyphs{};
  int line_height = 0;  // px between baselines
  int ascent = 0;       // px from the top of a line to its baseline

  // glyph for c, or for '?' outside 32..126
  const Glyph& glyph(char c) const;
  // width of a text line (px)
  int text_width(const std::string& text) const;
};

// rasterises the font file at pixel_size; throws std::runtime_error naming the file when it cannot be read
FontAtlas load_font_atlas(const std::filesystem::path& font_file, int pixel_size);

// the font the viewer uses: $BRIO_VIEW_FONT, else the DejaVu Sans Mono that Debian's fonts-dejavu-core installs
std::filesystem::path default_font_path();

}  // namespace brio::view
