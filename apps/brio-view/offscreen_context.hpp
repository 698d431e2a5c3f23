#pragma once
// an OpenGL 3.3 core context without a display (EGL, Mesa's surfaceless platform) and a multisampled framebuffer
// to draw into, read back as RGB rows from the top

#include <cstdint>
#include <vector>

namespace brio::view {

class OffscreenContext {
public:
  // creates the context and a width x height framebuffer with 4x multisampling; throws std::runtime_error saying
  // which EGL or GL step failed
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // makes the context current on this thread (several may live in one process) and binds its framebuffer
  void bind();
  // resolves the multisampled image and returns width*height*3 bytes, rows from the top
  std::vector<std::uint8_t> read_rgb();
  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  // the GL_RENDERER string
  const char* renderer() const;

private:
  int width_, height_;
  void* display_ = nullptr;
  void* context_ = nullptr;
  unsigned framebuffer_ = 0, colour_ = 0, depth_ = 0;
  unsigned resolve_framebuffer_ = 0, resolve_colour_ = 0;
};

}  // namespace brio::view
