// Where area tasks start and hand over: states handed over by a neighbour, braking before holes (as the mechanics
// of a tilted board say it stops a ball), random starts kept clear of holes, and the subgoal's hand-over rule.
#include "area_maze.hpp"
#include "check.hpp"

#include <brio/brio.hpp>
#include <brio/maze_areas.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

namespace {

const brio::BoardMechanism mechanism{};
const brio::PhysicsParams physics{};
using task_test::area_maze;

}  // namespace

// random starts may take a state handed over by a neighbouring area: its ball position, velocity and motors
TEST_CASE(handed_over_starts) {
  const brio::Maze maze(area_maze());
  brio::TaskConfig config;
  config.area = 0;
  config.random_start = true;
  const brio::TaskStart h{brio::Vec2(0.04, 0.06), brio::Vec2(0.02, -0.01), -0.005, 0.01};
  config.handed_over = {h};
  config.handed_over_share = 1.0;
  brio::LearningTask task(maze, mechanism, physics, config);
  const brio::TaskState s = task.reset(7);
  CHECK_NEAR(s[0], 10.0 * (0.04 - 0.05), 1e-12);
  CHECK_NEAR(s[1], 10.0 * (0.06 - 0.05), 1e-12);
  CHECK_NEAR(s[2], 10.0 * 0.02, 1e-12);
  CHECK_NEAR(s[3], 10.0 * -0.01, 1e-12);
  CHECK_NEAR(task.simulation().state().pitch_command, 0.01, 1e-12);
  CHECK_NEAR(task.simulation().state().roll_command, -0.005, 1e-12);
  // at a share of one half, about half of 400 starts are the handed-over one
  config.handed_over_share = 0.5;
  brio::LearningTask half(maze, mechanism, physics, config);
  int handed = 0;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    half.reset(seed);
    const auto p = half.simulation().ball().position;
    handed += std::abs(p.x() - 0.04) < 1e-12 && std::abs(p.y() - 0.06) < 1e-12 ? 1 : 0;
  }
  std::printf("handed-over starts: %d of 400 at a share of 0.5\n", handed);
  CHECK(handed >= 170 && handed <= 230);
  config.handed_over_share = 1.5;
  CHECK_THROWS(brio::Error, brio::LearningTask(maze, mechanism, physics, config));
  config.handed_over_share = 0.5;
  config.handed_over[0].velocity.x() = std::nan("");
  CHECK_THROWS(brio::Error, brio::LearningTask(maze, mechanism, physics, config));
  config.handed_over.clear();
  config.handover_speed = 0.0;
  CHECK_THROWS(brio::Error, brio::LearningTask(maze, mechanism, physics, config));
}

// braking by the actions from level, each axis turned 0.1 deg per 50 ms against the ball's velocity: the ball's
// deceleration k w t (k = 5/7 g, w = 2 deg/s, small angles) stops a ball at v0 after (2/3) v0 T, T = sqrt(2 v0 / k w)
// (the tilt lagging a whole step), or after v0 T' - k w (T'^3 / 6 + P T'^2 / 2) with the tilt a step ahead (P = 50 ms)
TEST_CASE(braking_before_holes) {
  const double v0 = 0.04, k = 5.0 / 7.0 * physics.gravity, w = 0.1 * std::numbers::pi / 180.0 / 0.05, p = 0.05;
  const double lag_t = std::sqrt(2.0 * v0 / (k * w)), lag = 2.0 / 3.0 * v0 * lag_t;
  const double lead_t = -p + std::sqrt(p * p + 2.0 * v0 / (k * w));
  const double lead = v0 * lead_t - k * w * (lead_t * lead_t * lead_t / 6.0 + p * lead_t * lead_t / 2.0);
  CHECK(lead < lag && lead > 0.01);
  const brio::TaskConfig config;
  const brio::Vec2 from(0.05, 0.05);
  // a hole whose rim lies rim_at ahead of the ball along direction
  const auto stops = [&](const brio::Vec2& direction, double rim_at, double margin, bool wall_between) {
    brio::MazeDef d;
    d.name = "brake";
    d.field = {0.2, 0.2};
    d.start = {0.02, 0.02};
    d.holes = {{from + direction * (rim_at + 0.0075), 0.0075}};
    if (wall_between) {
      // 2 mm thick, its near face 2 mm beyond the ball's surface
      const brio::Vec2 c = from + direction * (physics.ball_radius + 0.003), across(-direction.y(), direction.x());
      d.walls = {{c - 0.02 * across, c + 0.02 * across, 0.002, 0.012}};
    }
    const brio::ModelPtr model = brio::make_model(brio::Maze(d), mechanism, physics);
    return brio::stops_clear_of_holes(*model, config, from, v0 * direction, 0.0, 0.0, margin);
  };
  for (const brio::Vec2& direction :
       {brio::Vec2(1.0, 0.0), brio::Vec2(0.0, 1.0), brio::Vec2(-1.0, 0.0), brio::Vec2(0.0, -1.0)}) {
    CHECK(stops(direction, lag + 0.001, 0.0, false));
    CHECK(!stops(direction, lead - 0.001, 0.0, false));
    // the margin keeps the ball that much further from the rim
    CHECK(!stops(direction, lag + 0.001, 0.002, false));
    CHECK(stops(direction, lag + 0.003, 0.002, false));
    // a wall in the way stops it first
    CHECK(stops(direction, lead - 0.001, 0.0, true));
  }
  // a ball at rest is stopped wherever it is
  brio::MazeDef d;
  d.name = "rest";
  d.field = {0.2, 0.2};
  d.start = {0.02, 0.02};
  d.holes = {{{0.06, 0.05}, 0.0075}};
  const brio::ModelPtr model = brio::make_model(brio::Maze(d), mechanism, physics);
  CHECK(brio::stops_clear_of_holes(*model, config, from, {0.0, 0.0}, 0.0, 0.0, 0.0));
}

// a ball at rest on a board tilted by t0 towards a hole: braking (each joint turned 0.1 deg per 50 ms back to
// level and beyond) stops it after (2/3) k t0^3 / w^2 with the tilt lagging (k = 5/7 g, w = 2 deg/s, small
// angles), after (2/3) k (t0 - w P)^3 / w^2 with it a step ahead (P = 50 ms); stops_clear_of_holes calls a ball
// at rest stopped, keeps_clear_of_holes follows it for the whole horizon
TEST_CASE(braking_from_rest) {
  const double k = 5.0 / 7.0 * physics.gravity, w = 0.1 * std::numbers::pi / 180.0 / 0.05, p = 0.05;
  const double t0 = std::numbers::pi / 180.0;
  const double lag = 2.0 / 3.0 * k * t0 * t0 * t0 / (w * w);
  const double lead = 2.0 / 3.0 * k * std::pow(t0 - w * p, 3) / (w * w);
  CHECK(lead > 0.014 && lag < 0.021);
  const brio::TaskConfig config;
  const brio::Vec2 from(0.05, 0.05);
  // pitch drives +x, roll drives -y
  for (const auto& [direction, pitch, roll] :
       {std::tuple{brio::Vec2(1.0, 0.0), t0, 0.0}, std::tuple{brio::Vec2(0.0, -1.0), 0.0, t0},
        std::tuple{brio::Vec2(-1.0, 0.0), -t0, 0.0}}) {
    const auto keeps = [&](double rim_at) {
      brio::MazeDef d;
      d.name = "rest";
      d.field = {0.2, 0.2};
      d.start = {0.02, 0.02};
      d.holes = {{from + direction * (rim_at + 0.0075), 0.0075}};
      const brio::ModelPtr model = brio::make_model(brio::Maze(d), mechanism, physics);
      return brio::keeps_clear_of_holes(*model, config, from, {0.0, 0.0}, roll, pitch, 0.0);
    };
    CHECK(!keeps(lead - 0.002));
    CHECK(keeps(lag + 0.002));
  }
}

// with start_stop_margin, every random start of an area is one that braking keeps that far from the holes' rims
// (the format example's right area, whose path passes 10 mm from a hole's rim, has starts that it does not)
TEST_CASE(random_starts_clear_of_holes) {
  brio::MazeDef def = brio::load_maze(BRIO_TEST_DATA_DIR "/two-areas.maze").def();
  def.areas[0].entry = brio::Vec2(0.02, 0.02);
  def.areas[1].entry = brio::Vec2(0.1, 0.068);
  const brio::ModelPtr model = brio::make_model(brio::Maze(def), mechanism, physics);
  brio::TaskConfig c;
  c.area = 1;
  c.random_start = true;
  c.start_speed = 0.1;
  c.start_tilt_deg = 1.0;
  const auto clear_starts = [&](const brio::TaskConfig& config, int trials) {
    brio::LearningTask task(model, config);
    int clear = 0;
    for (int i = 0; i < trials; ++i) {
      task.reset(static_cast<std::uint64_t>(1000 + i));
      const brio::BallOnBoard b = task.simulation().ball();
      const brio::SimState& s = task.simulation().state();
      clear += brio::keeps_clear_of_holes(*model, config, {b.position.x(), b.position.y()},
                                          {b.velocity.x(), b.velocity.y()}, s.roll_command, s.pitch_command, 0.005);
    }
    return clear;
  };
  const int unfiltered = clear_starts(c, 300);
  c.start_stop_margin = 0.005;
  const int filtered = clear_starts(c, 300);
  std::printf("random starts in the right area that braking keeps 5 mm clear: %d of 300, with the margin %d\n",
              unfiltered, filtered);
  CHECK(unfiltered < 300);
  CHECK(filtered == 300);
  // the same seed, the same start
  brio::LearningTask a(model, c), b(model, c);
  CHECK(a.reset(77) == b.reset(77));
  c.start_stop_margin = 0.2;
  CHECK_THROWS(brio::Error, brio::LearningTask(model, c));
}

// classic's a2 turns down off its top corridor, whose dead end holds hole 1 at (0.011, 0.216): a ball at the turn
// (0.034, 0.218) rolling left at the hand-over's 0.1 m/s needs v^2 / (2 5/7 g sin 3 deg) = 13.6 mm to stop even at
// the joints' full 3 deg at once, more than the 10.5 mm to 5 mm from that hole's rim, so braking cannot keep it
// clear; at rest there, it stays clear. Such starts are a good share of a2's, nearly all rolling left, and the
// start filter draws them again
TEST_CASE(classic_a2_starts_that_roll_into_the_dead_end) {
  const brio::Maze classic = brio::load_maze_by_name("classic");
  brio::MazeDef def = classic.def();
  def.areas = brio::compute_areas(classic);
  const brio::ModelPtr model = brio::make_model(brio::Maze(def), mechanism, physics);
  brio::TaskConfig c;
  c.action_period = 0.025;
  const double margin = 0.005, v = 0.1, g = physics.gravity;
  const brio::Hole& hole1 = model->maze().holes().front();
  const brio::Vec2 turn(0.034, 0.218);
  CHECK((hole1.centre - brio::Vec2(0.011, 0.216)).norm() < 1e-9);
  const double room = turn.x() - (hole1.centre.x() + hole1.radius + margin);
  const double stop_at_3_deg = v * v / (2.0 * 5.0 / 7.0 * g * std::sin(3.0 * std::numbers::pi / 180.0));
  std::printf("a2's turn: %.1f mm to 5 mm from hole 1's rim, %.1f mm to stop from 0.1 m/s at 3 deg\n", 1e3 * room,
              1e3 * stop_at_3_deg);
  CHECK(stop_at_3_deg > room);
  CHECK(!brio::keeps_clear_of_holes(*model, c, turn, {-v, 0.0}, 0.0, 0.0, margin));
  CHECK(brio::keeps_clear_of_holes(*model, c, turn, {0.0, 0.0}, 0.0, 0.0, margin));
  c.area = 1;
  c.random_start = true;
  c.start_speed = v;
  c.start_tilt_deg = 1.0;
  const auto count = [&](const brio::TaskConfig& config, int& leftwards) {
    brio::LearningTask task(model, config);
    int kept = 0;
    leftwards = 0;
    for (int i = 0; i < 300; ++i) {
      task.reset(static_cast<std::uint64_t>(3000 + i));
      const brio::BallOnBoard b = task.simulation().ball();
      const brio::SimState& s = task.simulation().state();
      const bool k =
          brio::keeps_clear_of_holes(*model, config, {b.position.x(), b.position.y()}, {b.velocity.x(), b.velocity.y()},
                                     s.roll_command, s.pitch_command, margin);
      kept += k;
      leftwards += !k && b.velocity.x() < 0.0;
    }
    return kept;
  };
  int leftwards = 0;
  const int kept = count(c, leftwards);
  std::printf("a2's random starts kept 5 mm clear: %d of 300; of the others %d roll left\n", kept, leftwards);
  CHECK(kept < 270);
  CHECK(leftwards >= 0.7 * (300 - kept));
  c.start_stop_margin = margin;
  CHECK(count(c, leftwards) == 300);
}

// the braking check (which watches only the holes and walls whose gap can have closed) answers as its definition:
// every hole and wall within reach tested at every millisecond, holes first; on classic, from random places,
// velocities, tilts and margins
bool stops_clear_by_definition(const brio::Model& model, const brio::TaskConfig& config, const brio::Vec2& p,
                               const brio::Vec2& v, double pitch, double roll, double margin) {
  const brio::Maze& maze = model.maze();
  const brio::BoardMechanism& joints = model.mechanism();
  const double r = model.physics().ball_radius, k = 5.0 / 7.0 * model.physics().gravity;
  const double step = config.action_step_deg * std::numbers::pi / 180.0;
  const double dt = 0.001, longest = 3.0;
  const int per_action = std::max(1, static_cast<int>(std::lround(config.action_period / dt)));
  const double tilt_max = std::max({std::abs(joints.pitch.lower), std::abs(joints.pitch.upper),
                                    std::abs(joints.roll.lower), std::abs(joints.roll.upper)});
  const double reach = v.norm() * longest + 0.5 * k * std::sin(tilt_max) * longest * longest + r + margin;
  brio::Vec2 x = p, u = v;
  double joint_p = pitch, joint_r = roll, command_p = pitch, command_r = roll;
  for (int i = 0; i * dt < longest; ++i) {
    if (u.dot(v) <= 0.0) return true;
    if (i % per_action == 0) {
      const double dp = std::abs(u.x()) > 1e-4 ? (u.x() > 0.0 ? -1.0 : 1.0) : (command_p > 0.0 ? -1.0 : 1.0);
      const double dr = std::abs(u.y()) > 1e-4 ? (u.y() > 0.0 ? 1.0 : -1.0) : (command_r > 0.0 ? -1.0 : 1.0);
      command_p = brio::clamp_to_limits(joints.pitch, command_p + dp * step);
      command_r = brio::clamp_to_limits(joints.roll, command_r + dr * step);
    }
    joint_p = brio::servo_advance(joints.pitch, joint_p, command_p, dt);
    joint_r = brio::servo_advance(joints.roll, joint_r, command_r, dt);
    u += dt * brio::Vec2(k * std::sin(joint_p), -k * std::sin(joint_r));
    x += dt * u;
    for (const brio::Hole& h : maze.holes()) {
      if ((h.centre - p).norm() <= reach + h.radius && (x - h.centre).norm() < h.radius + margin) return false;
    }
    for (const brio::Wall& w : maze.walls()) {
      if (brio::distance_to_wall(w, p) <= reach && brio::distance_to_wall(w, x) < r) return true;
    }
    if (x.x() < r || x.y() < r || x.x() > maze.field().x() - r || x.y() > maze.field().y() - r) return true;
  }
  return true;
}

TEST_CASE(braking_check_as_defined) {
  const brio::ModelPtr model = brio::make_model(brio::load_maze_by_name("classic"), mechanism, physics);
  const brio::TaskConfig config;
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double deg = std::numbers::pi / 180.0;
  int cases = 0, clear = 0, agree = 0;
  while (cases < 3000) {
    const brio::Vec2 p(model->maze().field().x() * unit(rng), model->maze().field().y() * unit(rng));
    if (!brio::ball_fits(model->maze(), p, physics.ball_radius)) continue;
    const double speed = 0.3 * unit(rng), heading = 2.0 * std::numbers::pi * unit(rng);
    const brio::Vec2 v(speed * std::cos(heading), speed * std::sin(heading));
    const double pitch = (6.0 * unit(rng) - 3.0) * deg, roll = (6.0 * unit(rng) - 3.0) * deg;
    const double margin = 0.004 * unit(rng);
    const bool fast = brio::stops_clear_of_holes(*model, config, p, v, roll, pitch, margin);
    agree += fast == stops_clear_by_definition(*model, config, p, v, pitch, roll, margin);
    clear += fast;
    ++cases;
  }
  std::printf("braking check: %d of %d cases as defined (%d stop clear)\n", agree, cases, clear);
  CHECK(agree == cases);
  // both answers are well represented, so the comparison means something
  CHECK(clear > cases / 10 && clear < cases * 9 / 10);
}

// the subgoal of an area hands over only inside the next area when asked; the last area's is not affected
TEST_CASE(handover_inside_next) {
  brio::MazeDef d = area_maze();
  d.areas = {{"left", {0.0, 0.0}, {0.1, 0.1}, {0.095, 0.05}, std::nullopt},
             {"right", {0.09, 0.0}, {0.2, 0.1}, {0.19, 0.09}, std::nullopt}};
  const brio::Maze maze(d);
  const auto reaches = [&](int area, const brio::Vec2& p, bool inside_next) {
    brio::TaskConfig c;
    c.area = area;
    c.start = p;
    c.handover_inside_next = inside_next;
    brio::LearningTask t(maze, mechanism, physics, c);
    t.reset(3);
    return brio::reaches_subgoal(c, t.simulation(), maze.areas()[static_cast<std::size_t>(area)].subgoal, false);
  };
  CHECK(reaches(0, {0.087, 0.05}, false));
  CHECK(!reaches(0, {0.087, 0.05}, true));
  CHECK(reaches(0, {0.092, 0.05}, true));
  CHECK(reaches(1, {0.185, 0.09}, true));
}

TEST_MAIN("test_area_starts")
