// Rendering speed of brio-view's renderer offscreen (EGL; Mesa's llvmpipe on a machine without a GPU): one frame of
// classic with the HUD, drawn and finished, at two sizes; and the read-back of a frame into memory.
#include "font_atlas.hpp"
#include "gl_renderer.hpp"
#include "offscreen_context.hpp"

#include <brio/brio.hpp>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main() {
  const brio::Maze maze = brio::load_maze_by_name("classic");
  const brio::BoardMechanism mechanism = brio::load_board_mechanism(brio::default_board_urdf_path());
  const brio::view::FontAtlas font = brio::view::load_font_atlas(brio::view::default_font_path(), 18);
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{800, 500}}) {
    brio::view::OffscreenContext context(w, h);
    brio::view::GlRenderer renderer(mechanism, font);
    renderer.set_maze(maze.def());
    const brio::view::OrbitCamera camera = brio::view::framing_camera(maze.field().x(), maze.field().y());
    brio::view::HudInfo hud;
    hud.lines = {"play classic", "time   1.00 s", "path  10.0 % of 196 cm", "knobs  pitch +1.00 deg  roll +0.00 deg"};
    hud.q_values = std::array<double, 4>{-0.1, -0.2, -0.15, -0.3};
    hud.chosen_action = 0;
    std::vector<double> draw_ms, read_ms;
    for (int rep = 0; rep < 7; ++rep) {
      const int frames = 20;
      brio::view::ViewState v;
      v.ball = Eigen::Vector3d(maze.start().x(), maze.start().y(), 0.00635);
      auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < frames; ++k) {
        v.pitch = 0.001 * k;
        context.bind();
        renderer.draw(v, camera, w, h, &hud);
        glFinish();
      }
      auto t1 = std::chrono::steady_clock::now();
      draw_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count() / frames);
      t0 = std::chrono::steady_clock::now();
      const auto pixels = context.read_rgb();
      t1 = std::chrono::steady_clock::now();
      read_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      if (pixels.empty()) return 1;
    }
    std::printf("%dx%d (%s): draw %.2f ms per frame (%.0f frames/s), read back %.2f ms (medians of 7 x 20 frames)\n", w,
                h, context.renderer(), median(draw_ms), 1000.0 / median(draw_ms), median(read_ms));
  }
  return 0;
}
