// Offscreen rendering (EGL): a known scene drawn and checked pixel by pixel against the model's geometry and the
// camera's projection: the ball where the model puts it, hole openings dark, floor wood, and not a blank image.
#include "check.hpp"

#include "camera.hpp"
#include "font_atlas.hpp"
#include "gl_renderer.hpp"
#include "offscreen_context.hpp"
#include "png_file.hpp"
#include "scene_mesh.hpp"

#include <brio/brio.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace {

struct Rgb {
  double r, g, b;
  double luma() const { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }
};

// the mean colour of a 3 x 3 patch around pixel (x, y)
Rgb patch(const brio::view::RgbImage& image, double x, double y) {
  Rgb sum{0, 0, 0};
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const std::uint8_t* p = image.at(static_cast<int>(std::lround(x)) + dx, static_cast<int>(std::lround(y)) + dy);
      sum.r += p[0] / 9.0;
      sum.g += p[1] / 9.0;
      sum.b += p[2] / 9.0;
    }
  }
  return sum;
}

// where a board-frame point lands in the image
Eigen::Vector3d pixel_of(const brio::view::OrbitCamera& camera, const Eigen::Matrix4d& board, const Eigen::Vector3d& p,
                         int w, int h) {
  const Eigen::Vector4d world = board * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  return camera.project(world.head<3>(), w, h);
}

// a spot of open floor in the two holes corridor: on its centre line, halfway between hole 1's rim and the start
brio::Vec2 open_floor(const brio::Maze& corridor) {
  const brio::Hole& hole = corridor.holes().front();
  const double x = (hole.centre.x() + hole.radius + corridor.start().x() - 0.0065) / 2.0;
  return {x, corridor.field().y() / 2.0};
}

bool is_wood(const Rgb& c) { return c.r - c.b > 50.0 && c.r > 120.0; }
bool is_steel(const Rgb& c) { return std::abs(c.r - c.b) < 30.0 && c.luma() > 90.0; }

// one frame of maze at the given tilt with the ball at ball (board frame), seen by camera
brio::view::RgbImage render(brio::view::OffscreenContext& context, brio::view::GlRenderer& renderer,
                            const brio::view::OrbitCamera& camera, const brio::view::ViewState& v) {
  context.bind();
  renderer.draw(v, camera, context.width(), context.height(), nullptr);
  return {context.width(), context.height(), context.read_rgb()};
}

double luma_spread(const brio::view::RgbImage& image) {
  double sum = 0, sum2 = 0, n = 0;
  for (int y = 0; y < image.height; y += 4) {
    for (int x = 0; x < image.width; x += 4) {
      const std::uint8_t* p = image.at(x, y);
      const double l = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      sum += l;
      sum2 += l * l;
      n += 1;
    }
  }
  return std::sqrt(sum2 / n - (sum / n) * (sum / n));
}

}  // namespace

// the frame's size (pixels) and the ball's radius (m)
constexpr int w = 800, h = 600;
constexpr double r = 0.00635;

// what every case renders with: the board's mechanism, an offscreen context of w x h, the HUD font, a renderer
struct Scene {
  brio::BoardMechanism mechanism = brio::load_board_mechanism(brio::default_board_urdf_path());
  brio::view::OffscreenContext context{w, h};
  brio::view::FontAtlas font = brio::view::load_font_atlas(brio::view::default_font_path(), 16);
  brio::view::GlRenderer renderer{mechanism, font};
};

Scene& scene() {
  static Scene s;
  static const bool said = (std::printf("renderer: %s\n", s.context.renderer()), true);
  (void)said;
  return s;
}

// the two holes corridor, set on the renderer and seen at an angle, and an open spot of its floor
struct Corridor {
  brio::Maze maze;
  brio::view::OrbitCamera camera;
  brio::Vec2 spot;
};

Corridor corridor_at_an_angle(brio::view::GlRenderer& renderer) {
  const brio::Maze maze = brio::load_maze_by_name("two-holes");
  renderer.set_maze(maze.def());
  brio::view::OrbitCamera camera = brio::view::framing_camera(maze.field().x(), maze.field().y());
  camera.yaw = -1.2;
  camera.elevation = 1.0;
  return {maze, camera, open_floor(maze)};
}

TEST_CASE(ball_on_the_corridor) {
  auto& [mechanism, context, font, renderer] = scene();
  const auto [corridor, camera, spot] = corridor_at_an_angle(renderer);
  // the ball, level and tilted, on the two holes corridor seen at an angle
  for (const double tilt_deg : {0.0, 2.5}) {
    brio::view::ViewState v;
    v.roll = -tilt_deg * std::numbers::pi / 180.0;
    v.pitch = tilt_deg * std::numbers::pi / 180.0;
    v.ball_radius = r;
    v.ball = Eigen::Vector3d(spot.x(), spot.y(), r);
    const brio::view::RgbImage image = render(context, renderer, camera, v);
    const Eigen::Matrix4d board = brio::view::board_to_world(corridor.def(), mechanism, v.roll, v.pitch);
    // the ball's upper half (what the camera sees of it) is steel where the projection puts it
    const Eigen::Vector3d ball_px = pixel_of(camera, board, v.ball + Eigen::Vector3d(0, 0, r * 0.5), w, h);
    const Rgb ball = patch(image, ball_px.x(), ball_px.y());
    if (!is_steel(ball)) {
      test::fail(__FILE__, __LINE__,
                 "no ball at its projected pixel (" + std::to_string(ball.r) + ", " + std::to_string(ball.g) + ", " +
                     std::to_string(ball.b) + ")");
    }
    // and just beside it, along the corridor either way, the floor is wood
    for (const double side : {1.8 * r, -1.8 * r}) {
      const Eigen::Vector3d px = pixel_of(camera, board, {v.ball.x() + side, v.ball.y(), 0.0}, w, h);
      const Rgb c = patch(image, px.x(), px.y());
      if (!is_wood(c)) {
        test::fail(__FILE__, __LINE__,
                   "no floor beside the ball (" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " +
                       std::to_string(c.b) + ")");
      }
    }
    CHECK(luma_spread(image) > 20.0);
    if (tilt_deg > 0.0)
      brio::view::write_png(std::filesystem::temp_directory_path() / "brio_view_render_ball.png", image);
  }
}

TEST_CASE(moved_ball) {
  auto& [mechanism, context, font, renderer] = scene();
  const auto [corridor, camera, spot] = corridor_at_an_angle(renderer);
  // the ball moved along the corridor: its old place shows floor, its new place steel
  brio::view::ViewState moved;
  moved.ball_radius = r;
  const brio::Vec2 there = spot + brio::Vec2(0.05, 0.0);
  moved.ball = Eigen::Vector3d(there.x(), there.y(), r);
  const brio::view::RgbImage image = render(context, renderer, camera, moved);
  const Eigen::Matrix4d level = brio::view::board_to_world(corridor.def(), mechanism, 0.0, 0.0);
  CHECK(is_wood(patch(image, pixel_of(camera, level, {spot.x(), spot.y(), 0.0}, w, h).x(),
                      pixel_of(camera, level, {spot.x(), spot.y(), 0.0}, w, h).y())));
  const Eigen::Vector3d new_px = pixel_of(camera, level, moved.ball + Eigen::Vector3d(0, 0, r * 0.5), w, h);
  CHECK(is_steel(patch(image, new_px.x(), new_px.y())));
}

TEST_CASE(classic_holes_from_above) {
  auto& [mechanism, context, font, renderer] = scene();
  // every hole of the classic board, seen from straight above (so that no wall hides one), is a dark opening
  const brio::Maze classic = brio::load_maze_by_name("classic");
  renderer.set_maze(classic.def());
  brio::view::OrbitCamera above = brio::view::framing_camera(classic.field().x(), classic.field().y());
  above.elevation = std::numbers::pi / 2.0;
  for (const double tilt_deg : {0.0, -2.0}) {
    brio::view::ViewState v;
    v.pitch = tilt_deg * std::numbers::pi / 180.0;
    v.ball = Eigen::Vector3d(classic.start().x(), classic.start().y(), r);
    const brio::view::RgbImage top = render(context, renderer, above, v);
    const Eigen::Matrix4d board = brio::view::board_to_world(classic.def(), mechanism, 0.0, v.pitch);
    int dark = 0, lit_floor = 0;
    for (const brio::Hole& hole : classic.holes()) {
      const Eigen::Vector3d px = pixel_of(above, board, {hole.centre.x(), hole.centre.y(), 0.0}, w, h);
      dark += patch(top, px.x(), px.y()).luma() < 60.0 ? 1 : 0;
      // the floor a little past the rim, towards the field's centre... unless a wall stands there
      const brio::Vec2 out = hole.centre + (hole.radius + 0.0015) * brio::Vec2(0.0, 1.0);
      bool free = true;
      for (const auto& wall : classic.walls()) free = free && brio::distance_to_wall(wall, out) > 0.002;
      const Eigen::Vector3d rim = pixel_of(above, board, {out.x(), out.y(), 0.0}, w, h);
      lit_floor += (!free || patch(top, rim.x(), rim.y()).luma() > 100.0) ? 1 : 0;
    }
    if (dark != static_cast<int>(classic.holes().size())) {
      test::fail(__FILE__, __LINE__,
                 std::to_string(dark) + " of " + std::to_string(classic.holes().size()) + " hole centres are dark");
    }
    CHECK(lit_floor >= static_cast<int>(classic.holes().size()) - 4);
    CHECK(luma_spread(top) > 20.0);
    if (tilt_deg == 0.0)
      brio::view::write_png(std::filesystem::temp_directory_path() / "brio_view_render_holes.png", top);
  }
}

TEST_MAIN("test_view_render")
