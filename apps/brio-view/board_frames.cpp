#include "board_frames.hpp"

#include "scene_mesh.hpp"

#include <brio/error.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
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
    : maze_(maze),
      context_(checked_size(width, "width"), checked_size(height, "height")),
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

std::vector<std::uint8_t> BoardFrames::patch_around_ball(const Simulation& sim, double span) {
  if (!(span >= 0.01 && span <= 0.3)) {
    throw Error("render: the patch must span 0.01 to 0.3 m, got " + std::to_string(span));
  }
  const SimState& s = sim.state();
  const Eigen::Vector3d b = sim.ball().position;
  const Eigen::Vector4d world =
      board_to_world(maze_, sim.mechanism(), s.roll, s.pitch) * Eigen::Vector4d(b.x(), b.y(), 0.0, 1.0);
  // straight down on the ball's floor point, far enough that the field of view's height is span
  OrbitCamera above;
  above.target = world.head<3>();
  above.yaw = -std::numbers::pi / 2.0;
  above.elevation = std::numbers::pi / 2.0;
  above.distance = span / 2.0 / std::tan(above.fov_y / 2.0);
  context_.bind();
  renderer_.draw(view_of(sim, -1), above, context_.width(), context_.height(), nullptr);
  const std::vector<std::uint8_t> rgb = context_.read_rgb();
  std::vector<std::uint8_t> grey(rgb.size() / 3);
  for (std::size_t i = 0; i < grey.size(); ++i) {
    grey[i] = static_cast<std::uint8_t>(
        std::lround(0.299 * rgb[3 * i] + 0.587 * rgb[3 * i + 1] + 0.114 * rgb[3 * i + 2]));
  }
  return grey;
}

}  // namespace brio::view
