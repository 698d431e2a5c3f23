#include "board_frames.hpp"

#include <brio/error.hpp>

#include <Eigen/Geometry>
#include <string>

namespace brio::view {
namespace {

int checked_size(int pixels, const char* what) {
  if (pixels < 16 || pixels > 4096) {
    throw Error(std::string("render: ") + what + " must be 16 to 4096 pixels, got " + std::to_string(pixels));
  }
  return pixels;
}

}  // namespace

ViewState view_of(const Simulation& sim, int active_area) {
  const SimState& s = sim.state();
  ViewState v;
  v.roll = s.roll;
  v.pitch = s.pitch;
  v.ball = sim.ball().position;
  const Eigen::Matrix3d r = board_rotation(sim.mechanism(), s.roll, s.pitch);
  v.ball_orientation = Eigen::Quaterniond(r.transpose() * s.ball_orientation.toRotationMatrix());
  v.ball_radius = sim.params().ball_radius;
  v.active_area = active_area;
  return v;
}

BoardFrames::BoardFrames(const MazeDef& maze, const BoardMechanism& mechanism, int width, int height)
    : context_(checked_size(width, "width"), checked_size(height, "height")),
      font_(load_font_atlas(default_font_path(), 18)),
      renderer_(mechanism, font_),
      camera_(framing_camera(maze.field.x(), maze.field.y())) {
  renderer_.set_maze(maze);
}

std::vector<std::uint8_t> BoardFrames::frame(const Simulation& sim) {
  context_.bind();
  renderer_.draw(view_of(sim, -1), camera_, context_.width(), context_.height(), nullptr);
  return context_.read_rgb();
}

}  // namespace brio::view
