// The labyrinth as the thesis's learning problem: state scaling, the four relative actions and their limits, the
// action period, rewards and terminal events, areas and subgoals, starts, realism options, bad configs, and that
// the two holes task and the format example's areas are controllable by simple rules.
#include "check.hpp"

#include <brio/brio.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <tuple>

namespace {

const brio::BoardMechanism mechanism{};
const brio::PhysicsParams physics{};

TEST_CASE(state_and_actions) {
  const brio::Maze maze = brio::load_maze_by_name("two-holes");
  brio::TaskConfig config;
  brio::LearningTask task(maze, mechanism, physics, config);
  CHECK(task.steps_per_action() == 50);  // 0.05 s at 1 ms
  const brio::TaskState s0 = task.reset(1);
  // the start is the corridor's middle: position (0, 0) in the area frame, at rest, motors level
  for (double v : s0) CHECK_NEAR(v, 0.0, 1e-12);
  // (+0.1, +0.1): P1 (pitch) and P2 (roll) go up by 0.1 deg each
  brio::TaskStep st = task.step(2);
  CHECK_NEAR(st.state[4], 0.1, 1e-9);
  CHECK_NEAR(st.state[5], 0.1, 1e-9);
  CHECK_NEAR(task.simulation().state().time, 0.05, 1e-12);
  // positive pitch sends the ball to +x: after a second its scaled x velocity is positive and x = 10 (x_m - centre)
  for (int i = 0; i < 5; ++i) st = task.step(2);
  const double x_m = task.simulation().ball().position.x();
  CHECK_NEAR(st.state[0], 10.0 * (x_m - 0.08), 1e-9);
  CHECK(st.state[2] > 0.0);
  // the motors stop at the +-3 deg limits (on a board without holes, so the trial lasts)
  brio::MazeDef open;
  open.name = "open";
  open.field = {0.276, 0.231};
  open.start = {0.138, 0.1155};
  const brio::Maze open_maze(open);
  brio::LearningTask open_task(open_maze, mechanism, physics, config);
  open_task.reset(1);
  for (int i = 0; i < 40; ++i) st = open_task.step(3);  // (+, -)
  CHECK(st.end == brio::TaskEnd::none);
  CHECK_NEAR(st.state[4], 3.0, 1e-9);
  CHECK_NEAR(st.state[5], -3.0, 1e-9);
  CHECK_THROWS(brio::Error, task.step(4));
  CHECK_THROWS(brio::Error, task.step(-1));
}

TEST_CASE(holes_end_the_trial) {
  const brio::Maze maze = brio::load_maze_by_name("two-holes");
  brio::LearningTask task(maze, mechanism, physics, brio::TaskConfig{});
  task.reset(1);
  brio::TaskStep st;
  int steps = 0;
  // always pitch down: the ball rolls to -x, into the first hole
  while (st.end == brio::TaskEnd::none && steps < 600) {
    st = task.step(steps % 2 == 0 ? 0 : 1);
    ++steps;
  }
  std::printf("learning task: pitching down, the ball falls into hole %d after %d actions\n", st.hole, steps);
  CHECK(st.end == brio::TaskEnd::hole);
  CHECK(st.hole == 0);
  CHECK_NEAR(st.reward, -1.0, 0.0);
  CHECK(st.state[0] < -0.5);  // near the -x end, in decimetres from the centre
}

brio::MazeDef area_maze() {
  brio::MazeDef d;
  d.name = "areas";
  d.field = {0.2, 0.1};
  d.start = {0.03, 0.05};
  d.holes = {{{0.17, 0.02}, 0.0075}};
  d.areas = {{"left", {0.0, 0.0}, {0.1, 0.1}, {0.09, 0.05}, std::nullopt},
             {"right", {0.1, 0.0}, {0.2, 0.1}, {0.19, 0.09}, std::nullopt}};
  return d;
}

TEST_CASE(areas_and_subgoals) {
  const brio::Maze maze(area_maze());
  brio::TaskConfig config;
  config.area = 0;
  config.start = brio::Vec2(0.03, 0.05);
  config.rewards.hole = -0.5;
  brio::LearningTask task(maze, mechanism, physics, config);
  // the state is relative to the area's centre (0.05, 0.05)
  const brio::TaskState s = task.reset(3);
  CHECK_NEAR(s[0], 10.0 * (0.03 - 0.05), 1e-12);
  CHECK_NEAR(s[1], 0.0, 1e-12);
  // pitch up and keep roll level: the ball rolls along +x to the subgoal at (0.09, 0.05)
  brio::TaskStep st;
  int k = 0;
  for (; k < 600 && st.end == brio::TaskEnd::none; ++k) st = task.step(k % 2 == 0 ? 2 : 3);
  CHECK(st.end == brio::TaskEnd::subgoal);
  CHECK_NEAR(st.reward, 1.0, 0.0);
  const auto arrival = task.simulation().ball().velocity;
  const double speed = std::hypot(arrival.x(), arrival.y());
  const double pitch_deg = task.simulation().state().pitch * 180.0 / std::numbers::pi;
  CHECK(speed > 0.0 && pitch_deg > 0.5);
  // a subgoal that takes only a slower or a more level ball over: this one rolls past it and out of the area
  const auto hand_over_end = [&](double max_speed, double max_tilt_deg) {
    brio::TaskConfig c = config;
    c.handover_speed = max_speed;
    c.handover_tilt_deg = max_tilt_deg;
    brio::LearningTask t(maze, mechanism, physics, c);
    t.reset(3);
    brio::TaskStep e;
    for (int i = 0; i < 600 && e.end == brio::TaskEnd::none; ++i) e = t.step(i % 2 == 0 ? 2 : 3);
    return e.end;
  };
  CHECK(hand_over_end(0.5 * speed, 90.0) == brio::TaskEnd::left_area);
  CHECK(hand_over_end(1.0, 0.5 * pitch_deg) == brio::TaskEnd::left_area);
  CHECK(hand_over_end(2.0 * speed, 2.0 * pitch_deg) == brio::TaskEnd::subgoal);
  // a test of the hand-over sees the ball as it reaches the subgoal; turned down, the trial ends as lost, at the
  // hole's reward
  const auto checked_end = [&](bool accept, brio::TaskStart& seen, double& reward) {
    brio::TaskConfig c = config;
    c.handover_check = [accept, &seen](const brio::TaskStart& there) {
      seen = there;
      return accept;
    };
    brio::LearningTask t(maze, mechanism, physics, c);
    t.reset(3);
    brio::TaskStep e;
    for (int i = 0; i < 600 && e.end == brio::TaskEnd::none; ++i) e = t.step(i % 2 == 0 ? 2 : 3);
    reward = e.reward;
    return e.end;
  };
  brio::TaskStart seen;
  double reward = 0.0;
  CHECK(checked_end(false, seen, reward) == brio::TaskEnd::handover_lost);
  CHECK_NEAR(reward, -0.5, 0.0);
  CHECK((seen.position - brio::Vec2(0.09, 0.05)).norm() <= config.subgoal_radius);
  CHECK_NEAR(seen.velocity.norm(), speed, 1e-12);
  CHECK_NEAR(seen.pitch, task.simulation().state().pitch_command, 1e-12);
  CHECK(checked_end(true, seen, reward) == brio::TaskEnd::subgoal);
  CHECK_NEAR(reward, 1.0, 0.0);
  CHECK(std::string(brio::to_string(brio::TaskEnd::handover_lost)) == "handover_lost");
  // without a subgoal in the way the ball leaves the area
  config.start = brio::Vec2(0.05, 0.03);
  brio::LearningTask off(maze, mechanism, physics, config);
  off.reset(3);
  st = {};
  for (k = 0; k < 600 && st.end == brio::TaskEnd::none; ++k) st = off.step(k % 2 == 0 ? 2 : 3);
  CHECK(st.end == brio::TaskEnd::left_area);
  CHECK_NEAR(st.reward, 0.0, 0.0);
  // it has left once its centre is past the edge (x = 0.1) by more than the leave margin, and by no more than the
  // margin and one solver step's roll (steps of at most 10 ms)
  for (double margin : {0.0, 0.005}) {
    config.leave_margin = margin;
    brio::LearningTask t(maze, mechanism, physics, config);
    t.reset(3);
    st = {};
    for (k = 0; k < 600 && st.end == brio::TaskEnd::none; ++k) st = t.step(k % 2 == 0 ? 2 : 3);
    CHECK(st.end == brio::TaskEnd::left_area);
    const auto ball = t.simulation().ball();
    const double past = ball.position.x() - 0.1;
    CHECK(past > margin);
    CHECK(past <= margin + std::abs(ball.velocity.x()) * 0.01 + 1e-6);
  }
  config.leave_margin = -0.001;
  CHECK_THROWS(brio::Error, config.validate());
  config.leave_margin = std::nan("");
  CHECK_THROWS(brio::Error, config.validate());
  config.leave_margin = 0.0;
  for (double hold : {-0.001, 0.051, std::nan("")}) {
    config.wall_hold = hold;
    CHECK_THROWS(brio::Error, config.validate());
  }
  config.wall_hold = 0.003;
  config.validate();
  for (double margin : {-0.001, 0.2, std::nan("")}) {
    config.handover_stop_margin = margin;
    CHECK_THROWS(brio::Error, config.validate());
  }
  config.handover_stop_margin = 0.002;
  config.validate();
}

TEST_CASE(random_starts) {
  const brio::Maze maze = brio::load_maze_by_name("two-holes");
  brio::TaskConfig config;
  config.random_start = true;
  brio::LearningTask task(maze, mechanism, physics, config);
  const double r = physics.ball_radius;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    task.reset(seed);
    const auto b = task.simulation().ball();
    const brio::Vec2 p(b.position.x(), b.position.y());
    for (const brio::Hole& h : maze.holes()) CHECK((p - h.centre).norm() > h.radius);
    CHECK(p.x() >= r && p.y() >= r && p.x() <= 0.16 - r && p.y() <= 0.032 - r);
  }
  const brio::TaskState a = task.reset(42);
  const brio::TaskState b = task.reset(42);
  const brio::TaskState c = task.reset(43);
  CHECK(a == b);
  CHECK(a != c);
}

TEST_CASE(realism) {
  const brio::Maze maze = brio::load_maze_by_name("two-holes");
  brio::TaskConfig config;
  config.realism.action_delay = 2;
  brio::LearningTask delayed(maze, mechanism, physics, config);
  delayed.reset(1);
  CHECK_NEAR(delayed.step(2).state[4], 0.0, 1e-12);  // nothing applied yet
  CHECK_NEAR(delayed.step(2).state[4], 0.0, 1e-12);
  CHECK_NEAR(delayed.step(2).state[4], 0.1, 1e-9);  // the first action, two periods late

  brio::TaskConfig noisy;
  noisy.realism.observation_noise = 0.01;
  brio::LearningTask task(maze, mechanism, physics, noisy);
  double sum_sq = 0.0;
  int n = 0;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const brio::TaskState s = task.reset(seed);
    const brio::TaskState truth = task.true_state();
    for (int i = 0; i < 6; ++i) {
      sum_sq += (s[static_cast<std::size_t>(i)] - truth[static_cast<std::size_t>(i)]) *
                (s[static_cast<std::size_t>(i)] - truth[static_cast<std::size_t>(i)]);
      ++n;
    }
  }
  const double sd = std::sqrt(sum_sq / n);
  std::printf("learning task: observation noise sd 0.01 measured as %.4f over %d values\n", sd, n);
  CHECK_NEAR(sd, 0.01, 0.001);

  brio::TaskConfig spread;
  spread.realism.mass_spread = 0.2;
  spread.realism.friction_spread = 0.5;
  brio::LearningTask varied(maze, mechanism, physics, spread);
  varied.reset(5);
  CHECK(varied.simulation().params().ball_density != physics.ball_density);
  CHECK(std::abs(varied.simulation().params().ball_density / physics.ball_density - 1.0) <= 0.2);
}

TEST_CASE(bad_configs) {
  const brio::Maze maze = brio::load_maze_by_name("two-holes");
  brio::TaskConfig c;
  c.action_period = 0.0505;  // not a whole number of 1 ms steps
  CHECK_THROWS(brio::Error, brio::LearningTask(maze, mechanism, physics, c));
  c = {};
  c.area = 0;  // two-holes has no areas
  CHECK_THROWS(brio::Error, brio::LearningTask(maze, mechanism, physics, c));
  c = {};
  c.action_period = -1.0;
  CHECK_THROWS(brio::Error, c.validate());
  c = {};
  c.rewards.hole = std::nan("");
  CHECK_THROWS(brio::Error, c.validate());
  c = {};
  c.realism.action_delay = 1000;
  CHECK_THROWS(brio::Error, c.validate());
}

}  // namespace

// the two holes task is controllable with a margin: moving each motor one step towards a target tilt of
// -3 (x + Vx) for pitch and +3 (y + Vy) for roll (state units: the ball is pushed back towards the centre, its
// velocity damped) lasts the 600 actions from 20 random starts in the central half; it still does with 30 % of the
// actions replaced by random ones; the same rule with the pitch's sign flipped falls into a hole from every start
int controlled_plays(double pitch_sign, int random_percent) {
  const brio::Maze maze = brio::load_maze_by_name("two-holes");
  brio::TaskConfig config;
  config.random_start = true;
  config.start_span = 0.5;
  brio::LearningTask task(maze, mechanism, physics, config);
  std::mt19937_64 noise(7);
  int lasted = 0;
  for (int start = 0; start < 20; ++start) {
    brio::TaskState s = task.reset(1000 + static_cast<std::uint64_t>(start));
    bool fell = false;
    for (int k = 0; k < 600 && !fell; ++k) {
      const double pitch = std::clamp(pitch_sign * 3.0 * (s[0] + s[2]), -3.0, 3.0);
      const double roll = std::clamp(3.0 * (s[1] + s[3]), -3.0, 3.0);
      const int dp = pitch > s[4] ? 1 : -1, dr = roll > s[5] ? 1 : -1;
      int action = 0;
      for (int a = 0; a < 4; ++a) {
        if (brio::LearningTask::actions[static_cast<std::size_t>(a)] == std::array<int, 2>{dp, dr}) action = a;
      }
      if (static_cast<int>(noise() % 100) < random_percent) action = static_cast<int>(noise() % 4);
      const brio::TaskStep st = task.step(action);
      s = st.state;
      fell = st.end != brio::TaskEnd::none;
    }
    lasted += fell ? 0 : 1;
  }
  return lasted;
}

TEST_CASE(the_task_is_controllable) {
  const int steered = controlled_plays(-1.0, 0), noisy = controlled_plays(-1.0, 30), wrong = controlled_plays(1.0, 0);
  std::printf(
      "two holes, steering the tilt: %d of 20 starts last 600 actions, %d with 30 %% random actions, %d with "
      "the pitch's sign flipped\n",
      steered, noisy, wrong);
  CHECK(steered == 20);
  CHECK(noisy == 20);
  CHECK(wrong == 0);
}

// the format example's areas are controllable too: steering the tilt (at most 1.5 deg) towards a point 2 cm ahead on
// the maze's marked path, the ball's velocity damped, reaches the subgoal from at least 17 of 20 evaluation starts in
// both areas (measured 18 and 20); the same rule aimed straight at area 0's subgoal reaches it from at most 12
// (measured 9: the hole lies between the area's centre and its subgoal), as the learnt agents do (docs/results.md)
int path_following_plays(int area, bool along_path, int starts) {
  const brio::Maze maze = brio::load_maze(BRIO_TEST_DATA_DIR "/two-areas.maze");
  brio::TaskConfig config;
  config.area = area;
  config.random_start = true;
  config.start_span = 0.5;
  brio::LearningTask task(maze, mechanism, physics, config);
  const brio::Vec2 subgoal = *task.subgoal();
  int reached = 0;
  for (int start = 0; start < starts; ++start) {
    brio::TaskState s = task.reset(2000 + static_cast<std::uint64_t>(start));
    for (int k = 0; k < 600; ++k) {
      const int action = along_path ? brio::follow_path(task, maze, s) : brio::steer_towards(task, s, subgoal);
      const brio::TaskStep st = task.step(action);
      s = st.state;
      if (st.end != brio::TaskEnd::none) {
        reached += st.end == brio::TaskEnd::subgoal ? 1 : 0;
        break;
      }
    }
  }
  return reached;
}

// the path inputs, worked out by hand on the format example's area 0 (path (0.02, 0.02) -> (0.08, 0.02) -> (0.1,
// 0.068), holes at (0.06, 0.05) and (0.125, 0.02)): how far along the stretch, the path 2 cm on, the nearest hole
TEST_CASE(path_inputs) {
  // the example's areas have no entries; with area 0's at the path's start it has a stretch of path to see
  brio::MazeDef def = brio::load_maze(BRIO_TEST_DATA_DIR "/two-areas.maze").def();
  const brio::Maze plain(def);
  def.areas[0].entry = brio::Vec2(0.02, 0.02);
  const brio::Maze maze(def);
  brio::TaskConfig config;
  config.area = 0;
  config.inputs = brio::StateInputs::path;
  config.start = brio::Vec2(0.04, 0.02);
  brio::LearningTask task(maze, mechanism, physics, config);
  CHECK(task.input_count() == 11);
  task.reset(1);
  const auto [from, to] = *task.stretch();
  CHECK_NEAR(from, 0.0, 1e-12);
  CHECK_NEAR(to, 0.06 + std::hypot(0.02, 0.048), 1e-9);
  brio::PathInputs in = task.observed_path_inputs();
  CHECK(in == task.true_path_inputs());
  CHECK_NEAR(in[0], 0.02 / to, 1e-9);
  // 2 cm on along the first leg, in decimetres
  CHECK_NEAR(in[1], 0.2, 1e-9);
  CHECK_NEAR(in[2], 0.0, 1e-9);
  // the hole (0.06, 0.05) is 3.6 cm away, nearer than (0.125, 0.02)
  CHECK_NEAR(in[3], 0.2, 1e-9);
  CHECK_NEAR(in[4], 0.3, 1e-9);
  // 1 cm before the kink the point 2 cm on lies 1 cm up the second leg, along (0.02, 0.048) / 0.052
  config.start = brio::Vec2(0.07, 0.02);
  brio::LearningTask kink(maze, mechanism, physics, config);
  kink.reset(1);
  in = kink.observed_path_inputs();
  CHECK_NEAR(in[1], 10.0 * (0.08 + 0.01 * 0.02 / 0.052 - 0.07), 1e-9);
  CHECK_NEAR(in[2], 10.0 * (0.01 * 0.048 / 0.052), 1e-9);
  // a hole farther than 5 cm reads as 5 cm away in its direction
  const brio::MazePath path(maze.path());
  const brio::Vec2 far(0.19, 0.07);
  in = brio::path_inputs(maze, path, {from, to}, to, far, 10.0);
  const brio::Vec2 d = (brio::Vec2(0.125, 0.02) - far).normalized() * 0.5;
  CHECK_NEAR(in[0], 1.0, 1e-12);
  CHECK_NEAR(in[3], d.x(), 1e-9);
  CHECK_NEAR(in[4], d.y(), 1e-9);
  // random starts: the fraction lies within the start span; observation noise reaches the path inputs too
  config.start.reset();
  config.random_start = true;
  config.start_span = 0.5;
  config.realism.observation_noise = 0.01;
  brio::LearningTask noisy(maze, mechanism, physics, config);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    noisy.reset(seed);
    const brio::PathInputs t = noisy.true_path_inputs();
    CHECK(t[0] >= 0.0 && t[0] <= 0.5 + 1e-9);
    CHECK(noisy.observed_path_inputs() != t);
  }
  // the whole field has no stretch of path to see
  brio::TaskConfig field;
  field.inputs = brio::StateInputs::path;
  CHECK_THROWS(brio::Error, brio::LearningTask(brio::load_maze_by_name("two-holes"), mechanism, physics, field));
  CHECK(brio::LearningTask(maze, mechanism, physics, brio::TaskConfig{}).input_count() == 6);
  field.area = 0;
  CHECK_THROWS(brio::Error, brio::LearningTask(plain, mechanism, physics, field));
}

// random starts may take a state handed over by a neighbouring area: its ball position, velocity and motors
TEST_CASE(handed_over_starts) {
  const brio::Maze maze(area_maze());
  brio::TaskConfig config;
  config.area = 0;
  config.random_start = true;
  const brio::TaskStart h{brio::Vec2(0.04, 0.06), brio::Vec2(0.02, -0.01), 0.01, -0.005};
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

TEST_CASE(areas_are_controllable) {
  for (int area : {0, 1}) {
    const int path = path_following_plays(area, true, 20), straight = path_following_plays(area, false, 20);
    std::printf("area %d: following the path reaches the subgoal from %d of 20 starts, aiming straight at it %d\n",
                area, path, straight);
    CHECK(path >= 17);
    if (area == 0) CHECK(straight <= 12);
  }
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
      return brio::keeps_clear_of_holes(*model, config, from, {0.0, 0.0}, pitch, roll, 0.0);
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
                                          {b.velocity.x(), b.velocity.y()}, s.pitch_command, s.roll_command, 0.005);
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
    const bool fast = brio::stops_clear_of_holes(*model, config, p, v, pitch, roll, margin);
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

TEST_MAIN("test_learning_task")
