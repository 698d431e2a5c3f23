#pragma once
// RGB images as PNG files (libpng), written atomically: a temporary file beside the target, then a rename

#include <cstdint>
#include <filesystem>
#include <vector>

namespace brio::view {

// an 8-bit RGB image, rows from the top
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 3

  // the pixel at (x, y), x right, y down
  const std::uint8_t* at(int x, int y) const {
    return &pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3];
  }
};

// writes image to path; throws std::runtime_error naming the file on failure (nothing is left behind)
void write_png(const std::filesystem::path& path, const RgbImage& image);
// PNG bytes of image in memory
std::vector<std::uint8_t> encode_png(const RgbImage& image);
// reads an 8-bit RGB or RGBA PNG (alpha dropped); throws std::runtime_error naming the file
RgbImage read_png(const std::filesystem::path& path);

}  // namespace brio::view
