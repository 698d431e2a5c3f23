// The labyrinth as the thesis's learning problem: state scaling, the four relative actions and their limits, the
// action period, rewards and terminal events, areas and subgoals, starts, realism options, bad configs, and that
// the two holes task and the format example's areas are controllable by simple rules.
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

using task_test::area_maze;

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
  // a committee's test of the hand-over sees the ball as it reaches the subgoal (handover_state); turned down, the
  // trial ends as lost, at the hole's reward (refuse_handover)
  const auto checked_end = [&](bool accept, brio::TaskStart& seen, double& reward) {
    brio::LearningTask t(maze, mechanism, physics, config);
    t.reset(3);
    brio::TaskStep e;
    for (int i = 0; i < 600 && e.end == brio::TaskEnd::none; ++i) e = t.step(i % 2 == 0 ? 2 : 3);
    if (e.end == brio::TaskEnd::subgoal) {
      seen = t.handover_state();
      if (!accept) e = t.refuse_handover(e);
    }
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
  // only a step that reached the subgoal can be refused
  {
    brio::LearningTask t(maze, mechanism, physics, config);
    t.reset(3);
    CHECK_THROWS(brio::Error, (void)t.refuse_handover(t.step(0)));
  }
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
        if (brio::LearningTask::actions[static_cast<std::size_t>(a)] == brio::ActionOffset{.roll = dr, .pitch = dp}) {
          action = a;
        }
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

TEST_CASE(areas_are_controllable) {
  for (int area : {0, 1}) {
    const int path = path_following_plays(area, true, 20), straight = path_following_plays(area, false, 20);
    std::printf("area %d: following the path reaches the subgoal from %d of 20 starts, aiming straight at it %d\n",
                area, path, straight);
    CHECK(path >= 17);
    if (area == 0) CHECK(straight <= 12);
  }
}

// the path-speed planner's law as a teacher of an area (follow_speed_profile, with S27's setting for 0.1 deg
// actions on classic): on classic's 27 areas under the areas' actions (0.1 deg every 25 ms) and hand-overs (at most
// 0.1 m/s and 1 deg), from 4 starts each on the area's stretch of path, it reaches the subgoal at least as often as
// the path-following rule and in less time on average (measured: both 108 of 108, 1.15 s against 2.19 s; with a
// corner speed of 0.06 m/s only 78, in 0.82 s); no play is faster than the rolling law allows, sqrt(2 d / a) for
// the straight distance d from start to subgoal at the most acceleration a tilt of 3 deg about both axes gives,
// 5/7 g sin(3 deg) sqrt(2)
struct TeacherPlays {
  int reached = 0;
  double seconds = 0.0;  // summed over the plays that reached the subgoal
  bool beat_the_rolling_law = false;
};

template <typename Teacher>
TeacherPlays teacher_plays(const brio::Maze& maze, int area, Teacher&& teacher) {
  brio::TaskConfig config;
  config.area = area;
  config.action_period = 0.025;
  config.random_start = true;
  config.handover_speed = 0.1;
  config.handover_tilt_deg = 1.0;
  brio::LearningTask task(maze, mechanism, physics, config);
  const double a = 5.0 / 7.0 * physics.gravity * std::sin(3.0 * std::numbers::pi / 180.0) * std::sqrt(2.0);
  TeacherPlays out;
  for (int start = 0; start < 4; ++start) {
    brio::TaskState s = task.reset(500 + static_cast<std::uint64_t>(start));
    const auto p0 = task.simulation().ball().position;
    const double d = (brio::Vec2(p0.x(), p0.y()) - *task.subgoal()).norm();
    for (int k = 0; k < 1200; ++k) {
      const brio::TaskStep st = task.step(teacher(task, s));
      s = st.state;
      if (st.end == brio::TaskEnd::none) continue;
      if (st.end == brio::TaskEnd::subgoal) {
        const double t = (k + 1) * config.action_period;
        ++out.reached;
        out.seconds += t;
        out.beat_the_rolling_law |= t < std::sqrt(2.0 * d / a) - 0.025;
      }
      break;
    }
  }
  return out;
}

TEST_CASE(speed_teacher_is_faster_than_the_path_rule) {
  const brio::Maze classic = brio::load_maze_by_name("classic");
  brio::MazeDef def = classic.def();
  def.areas = brio::compute_areas(classic);
  const brio::Maze maze(def);
  brio::PathSpeedPlannerConfig law;
  law.corner_speed = 0.03;
  law.lead = 0.02;
  law.reaction = 0.5;
  const brio::PathSpeedProfile profile(brio::MazePath(maze.path()), mechanism, physics.gravity,
                                       0.1 * std::numbers::pi / 180.0 / 0.025, law);
  int path_reached = 0, speed_reached = 0;
  double path_s = 0.0, speed_s = 0.0;
  for (int area = 0; area < static_cast<int>(maze.areas().size()); ++area) {
    const TeacherPlays path = teacher_plays(maze, area, [&](const brio::LearningTask& t, const brio::TaskState& s) {
      return brio::follow_path(t, maze, s);
    });
    const TeacherPlays speed = teacher_plays(maze, area, [&](const brio::LearningTask& t, const brio::TaskState&) {
      return brio::follow_speed_profile(t, profile);
    });
    CHECK(!path.beat_the_rolling_law && !speed.beat_the_rolling_law);
    path_reached += path.reached;
    speed_reached += speed.reached;
    path_s += path.seconds;
    speed_s += speed.seconds;
  }
  const int plays = 4 * static_cast<int>(maze.areas().size());
  std::printf(
      "classic's areas: the path rule reaches %d of %d subgoals in %.2f s on average, the speed law %d in %.2f s\n",
      path_reached, plays, path_s / std::max(1, path_reached), speed_reached, speed_s / std::max(1, speed_reached));
  CHECK(speed_reached >= path_reached);
  CHECK(speed_s / std::max(1, speed_reached) < path_s / std::max(1, path_reached));
}

TEST_MAIN("test_learning_task")
