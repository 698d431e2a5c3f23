#pragma once
// draws a labyrinth frame with OpenGL 3.3 core: lit board, walls, holes cut out of the floor, markings, areas,
// a steel ball with its shadow, and the heads-up display; needs a current GL context

#include "camera.hpp"
#include "font_atlas.hpp"
#include "scene_mesh.hpp"
#include "view_state.hpp"

#include <brio/board_mechanism.hpp>
#include <brio/maze.hpp>

#include <memory>

namespace brio::view {

class GlRenderer {
public:
  // compiles the shaders and loads the font; throws std::runtime_error with the driver's message on failure
  GlRenderer(const BoardMechanism& mechanism, const FontAtlas& font);
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // (re)builds the board's meshes for a maze
  void set_maze(const MazeDef& maze);
  // draws one frame into the bound framebuffer of width x height pixels; hud may be null
  void draw(const ViewState& state, const OrbitCamera& camera, int width, int height, const HudInfo* hud);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace brio::view
