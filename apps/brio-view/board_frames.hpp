#pragma once
// pictures of a simulated board without a window: an offscreen OpenGL context, the renderer and a camera framing
// the field, one RGB frame of a simulation's state at a time (the Python module's render(); brio-view draws the
// same scene); links libbrio and OpenGL only

#include "camera.hpp"
#include "font_atlas.hpp"
#include "gl_renderer.hpp"
#include "offscreen_context.hpp"
#include "view_state.hpp"

#include <brio/simulation.hpp>

#include <cstdint>
#include <vector>

namespace brio::view {

// what the renderer draws of sim now: the joint angles, the ball (board frame) and area (-1: none) in charge
ViewState view_of(const Simulation& sim, int active_area);

class BoardFrames {
public:
  // a width x height (pixels, 16 to 4096 each) renderer of maze on mechanism; throws brio::Error when there is no
  // OpenGL 3.3 context to be had or a size is out of range
  BoardFrames(const MazeDef& maze, const BoardMechanism& mechanism, int width, int height);
  // the renderer's objects deleted in their own context, whichever another BoardFrames made current since
  ~BoardFrames() { context_.bind(); }
  BoardFrames(const BoardFrames&) = delete;
  BoardFrames& operator=(const BoardFrames&) = delete;
  // sim's board now, height rows of width RGB pixels, the top row first
  std::vector<std::uint8_t> frame(const Simulation& sim);
  // span x span metres (0.01 to 0.3) of the board around sim's ball seen from straight above, image right along the
  // board's +x and up along +y: height rows of width luminance values (0.299 R + 0.587 G + 0.114 B), the top first
  std::vector<std::uint8_t> patch_around_ball(const Simulation& sim, double span);
  int width() const noexcept { return context_.width(); }
  int height() const noexcept { return context_.height(); }

private:
  MazeDef maze_;
  OffscreenContext context_;
  FontAtlas font_;
  GlRenderer renderer_;
  OrbitCamera camera_;
};

}  // namespace brio::view
