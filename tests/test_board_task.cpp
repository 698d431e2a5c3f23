// The whole-board task (CyberRunner's): control periods that are whole physics steps, the rate commands against
// the servo's rate, the ball's acceleration against the rolling law, the progress reward adding up to the path
// travelled, a full start-to-goal play of classic that is never called a shortcut, the two shortcut rules, the
// discrete actions equal to the thesis task's, and bad commands.
#include "check.hpp"

#include <brio/brio.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

constexpr double deg = std::numbers::pi / 180.0;

// the default physics, its time steps made to divide period (s)
brio::ModelPtr model_of(const brio::Maze& maze, double period) {
  return brio::make_model(maze, brio::BoardMechanism{}, brio::with_steps_dividing(brio::PhysicsParams{}, period));
}

// a board with a wall across its middle, a path round the wall's right end and a gap at its left end: rolling
// straight up through the gap reaches the path's last stretch and the goal without following the path
brio::Maze u_turn_maze() {
  brio::MazeDef d;
  d.name = "u-turn";
  d.field = {0.25, 0.16};
  d.walls.push_back({{0.08, 0.08}, {0.19, 0.08}, 0.005, 0.012});
  d.start = {0.05, 0.04};
  d.path = {{0.05, 0.04}, {0.22, 0.04}, {0.22, 0.12}, {0.05, 0.12}};
  d.goal = brio::Goal{{0.05, 0.12}, 0.01};
  return brio::Maze(d);
}

template <typename F>
bool throws_with(F&& f, const std::string& phrase) {
  try {
    f();
  } catch (const brio::Error& e) {
    if (std::string(e.what()).find(phrase) != std::string::npos) return true;
    std::fprintf(stderr, "message: %s\n", e.what());
  }
  return false;
}

TEST_CASE(time_steps_divide_the_period) {
  CHECK_NEAR(brio::time_step_dividing(1.0 / 55.0, 0.001), 1.0 / (55.0 * 19.0), 1e-15);
  CHECK(brio::time_step_dividing(0.05, 0.001) == 0.05 / 50.0);
  CHECK(brio::time_step_dividing(0.0005, 0.001) == 0.0005);
  CHECK(throws_with([] { (void)brio::time_step_dividing(0.0, 0.001); }, "finite and positive"));
  CHECK(throws_with([] { (void)brio::time_step_dividing(0.01, NAN); }, "finite and positive"));
  const brio::Maze classic = brio::load_maze_by_name("classic");
  brio::BoardTaskConfig config;  // 55 Hz
  // 1/55 s is not a whole number of 1 ms steps: refused, with the step that would divide it
  CHECK(throws_with([&] { brio::BoardTask(brio::make_model(classic, brio::BoardMechanism{}), config); },
                    "not a whole number of physics"));
  brio::BoardTask task(model_of(classic, config.control_period), config);
  CHECK(task.steps_per_action() == 19);
  // the adaptive scheme's longest step stays a whole number of the new steps (10 of them: 9.57 ms)
  CHECK_NEAR(task.model()->physics().max_time_step, 10.0 / (55.0 * 19.0), 1e-15);
  task.reset(1);
  for (int i = 0; i < 55; ++i) (void)task.step(0.0, 0.0);
  CHECK_NEAR(task.simulation().state().time, 1.0, 1e-9);
}

TEST_CASE(rate_commands_turn_the_board_at_the_servo_rate) {
  const brio::Maze maze = u_turn_maze();
  brio::BoardTaskConfig config;
  config.start_noise = 0.0;
  brio::BoardTask task(model_of(maze, config.control_period), config);
  task.reset(3);
  const brio::TiltJoint& pitch = task.model()->mechanism().pitch;
  // half the servo's rate (30 deg/s) for one period: the command and the joint move 30/55 deg; the roll stays
  (void)task.step(0.5, 0.0);
  const double turn = 0.5 * pitch.max_velocity * config.control_period;
  CHECK_NEAR(task.simulation().state().pitch_command, turn, 1e-12);
  CHECK_NEAR(task.simulation().state().pitch, turn, 1e-9);
  CHECK_NEAR(task.simulation().state().roll, 0.0, 1e-12);
  // full rate backwards: the joint reaches the -3 deg limit after 3 deg / (60 deg/s) = 50 ms more and stays there
  for (int i = 0; i < 6; ++i) (void)task.step(-1.0, 0.0);
  CHECK_NEAR(task.simulation().state().pitch, pitch.lower, 1e-9);
  double obs[brio::board_cyberrunner_size];
  task.observe(obs);
  CHECK_NEAR(obs[4], pitch.lower, 1e-9);
  CHECK_NEAR(obs[0], task.simulation().ball().position.x(), 1e-15);
}

TEST_CASE(the_ball_rolls_by_the_rolling_law) {
  // on the open lower corridor, tilted +x at the 3 deg limit: a = 5/7 g sin(3 deg) = 0.367 m/s^2 once the board is
  // there (rolling resistance takes a little off)
  const brio::Maze maze = u_turn_maze();
  brio::BoardTaskConfig config;
  config.start_noise = 0.0;
  brio::BoardTask task(model_of(maze, config.control_period), config);
  task.reset(1);
  for (int i = 0; i < 4; ++i) (void)task.step(1.0, 0.0);  // 3 deg reached within 50 ms
  CHECK_NEAR(task.simulation().state().pitch, 3.0 * deg, 1e-9);
  const double v0 = task.simulation().ball().velocity.x();
  for (int i = 0; i < 11; ++i) (void)task.step(0.0, 0.0);  // 0.2 s at full tilt
  const double a = (task.simulation().ball().velocity.x() - v0) / (11.0 * config.control_period);
  const double law = 5.0 / 7.0 * 9.81 * std::sin(3.0 * deg);
  CHECK(a > 0.9 * law);
  CHECK(a < 1.01 * law);
}

TEST_CASE(progress_rewards_add_up_to_the_path_travelled) {
  const brio::Maze maze = u_turn_maze();
  brio::BoardTaskConfig config;
  config.start_noise = 0.0;
  brio::BoardTask task(model_of(maze, config.control_period), config);
  task.reset(1);
  const double from = task.along();
  double total = 0.0;
  brio::BoardStep st;
  // right along the corridor: 3 deg within 3 periods, then held there (a rate of 0) for 0.7 s
  for (int i = 0; i < 40 && !task.ended(); ++i) {
    st = task.step(i < 3 ? 1.0 : 0.0, 0.0);
    total += st.reward;
  }
  CHECK(task.along() > from + 0.02);
  CHECK_NEAR(total, config.progress_reward * (task.along() - from), 1e-9);
  CHECK_NEAR(task.progress(), task.along() / task.path().length(), 1e-12);
}

TEST_CASE(classic_played_along_its_path_is_no_shortcut) {
  // the path-following rule's play of classic, action by action in the thesis task and in the board task at the
  // thesis's 50 ms with its discrete actions: the same ball, and the whole path without a jump the rule calls a
  // shortcut (every action moves the path point by less than 0.057 m), to the goal
  const brio::Maze maze = brio::load_maze_by_name("classic");
  const brio::ModelPtr model = model_of(maze, 0.05);
  brio::TaskConfig thesis;
  brio::LearningTask reference(model, thesis);
  brio::BoardTaskConfig config;
  config.control_period = thesis.action_period;
  config.actions = brio::BoardActions::discrete;
  config.observation = brio::BoardObservation::thesis;
  config.start_noise = 0.0;
  config.max_steps = 4800;
  brio::BoardTask task(model, config);
  brio::TaskState s = reference.reset(1);
  task.reset(1);
  double largest = 0.0;
  double obs[brio::board_thesis_size];
  brio::BoardStep st;
  while (!task.ended()) {
    const int action = brio::follow_path(reference, maze, s);
    s = reference.step(action).state;
    st = task.step(action);
    largest = std::max(largest, st.advance);
    task.observe(obs);
    for (int k = 0; k < brio::board_thesis_size; ++k) CHECK(obs[k] == s[static_cast<std::size_t>(k)]);
  }
  std::printf("classic by the path rule: %s after %d actions (%.2f s), largest advance %.4f m\n",
              brio::to_string(task.end()), task.steps(), task.simulation().state().time, largest);
  CHECK(task.end() == brio::BoardEnd::goal);
  CHECK(largest < config.shortcut_jump);
  CHECK(task.progress() > 0.97);
}

TEST_CASE(shortcuts_end_the_episode) {
  const brio::Maze maze = u_turn_maze();
  brio::BoardTaskConfig config;
  config.start_noise = 0.0;
  // rolling straight up (roll negative sends the ball to +y) through the gap at the wall's left end
  auto roll_up = [&](brio::BoardTaskConfig c) {
    brio::BoardTask task(model_of(maze, c.control_period), c);
    task.reset(1);
    brio::BoardStep st;
    double total = 0.0;
    while (!task.ended()) {
      st = task.step(0.0, -1.0);
      total += st.reward;
    }
    return std::make_pair(st, total);
  };
  // seen from a path point that may move 0.5 m ahead in one step: the jump to the last stretch (0.42 m ahead)
  brio::BoardTaskConfig wide = config;
  wide.path_reach = 0.5;
  const auto [jump, jump_total] = roll_up(wide);
  CHECK(jump.end == brio::BoardEnd::shortcut);
  CHECK(jump.advance > 0.3);
  CHECK(jump.reward == 0.0);
  CHECK(jump_total < 5.0);  // the jump is not paid for
  // under the default reach the jump is out of sight, and the goal, reached 0.4 m short of its path point, is
  const auto [goal, goal_total] = roll_up(config);
  CHECK(goal.end == brio::BoardEnd::shortcut);
  CHECK(goal_total < 5.0);
  CHECK(goal.terminated());
}

TEST_CASE(a_snapshot_replays_bit_for_bit) {
  const brio::Maze classic = brio::load_maze_by_name("classic");
  brio::BoardTaskConfig config;
  brio::BoardTask task(model_of(classic, config.control_period), config);
  task.reset(3);
  // commands that swing both ways, so the servos start and stop and the adaptive steps change length
  auto command = [](int k) { return std::array<double, 2>{std::sin(0.37 * k), std::cos(0.23 * k)}; };
  for (int k = 0; k < 60; ++k) (void)task.step(0.3 * command(k)[0], 0.3 * command(k)[1]);
  const brio::BoardTaskSnapshot there = task.snapshot();
  auto play_on = [&] {
    std::vector<double> seen;
    std::vector<double> obs(static_cast<std::size_t>(task.observation_size()));
    for (int k = 60; k < 160 && !task.ended(); ++k) {
      const brio::BoardStep st = task.step(0.3 * command(k)[0], 0.3 * command(k)[1]);
      task.observe(obs.data());
      seen.insert(seen.end(), obs.begin(), obs.end());
      seen.push_back(st.reward);
      seen.push_back(static_cast<double>(st.end));
    }
    seen.push_back(static_cast<double>(task.simulation().state().steps));
    return seen;
  };
  const std::vector<double> first = play_on();
  // elsewhere in between: a rollout that tilts hard one way
  task.restore(there);
  for (int k = 0; k < 40 && !task.ended(); ++k) (void)task.step(1.0, -1.0);
  task.restore(there);
  const std::vector<double> again = play_on();
  CHECK(first.size() > 100 * static_cast<std::size_t>(task.observation_size()));
  CHECK(first == again);  // every value bit for bit
  CHECK(task.steps() == 160);
}

TEST_CASE(bad_commands_are_refused) {
  const brio::Maze maze = u_turn_maze();
  brio::BoardTaskConfig config;
  const brio::ModelPtr model = model_of(maze, config.control_period);
  brio::BoardTask task(model, config);
  task.reset(1);
  CHECK(throws_with([&] { (void)task.step(1.5, 0.0); }, "must be in [-1, 1], got 1.5"));
  CHECK(throws_with([&] { (void)task.step(0.0, NAN); }, "got nan"));
  CHECK(throws_with([&] { (void)task.step(2); }, "takes rate commands"));
  brio::BoardTaskConfig c = config;
  c.max_steps = 2;
  brio::BoardTask short_task(model, c);
  short_task.reset(1);
  (void)short_task.step(0.0, 0.0);
  const brio::BoardStep last = short_task.step(0.0, 0.0);
  CHECK(last.end == brio::BoardEnd::timeout);
  CHECK(last.truncated() && !last.terminated());
  CHECK(throws_with([&] { (void)short_task.step(0.0, 0.0); }, "reset before the next step"));
  c = config;
  c.shortcut_jump = -1.0;
  CHECK(throws_with([&] { brio::BoardTask(model, c); }, "shortcut_jump"));
  c = config;
  c.path_reach = 0.01;
  CHECK(throws_with([&] { brio::BoardTask(model, c); }, "path_reach"));
  brio::MazeDef no_path;
  no_path.name = "open";
  no_path.start = {0.1, 0.1};
  CHECK(throws_with([&] { brio::BoardTask(brio::make_model(brio::Maze(no_path), brio::BoardMechanism{}), config); },
                    "no marked path"));
}

}  // namespace

TEST_MAIN("test_board_task")

// the floors of a path by the rolling law: an L of 0.3 m and 0.4 m at 3 deg, a = 5/7 g sin 3 deg
TEST_CASE(path_time_floors_by_the_rolling_law) {
  const double g = 9.81, a = 5.0 / 7.0 * g * std::sin(3.0 * deg);
  const brio::PathTimeFloors f = brio::path_time_floors({{0.0, 0.0}, {0.3, 0.0}, {0.3, 0.4}}, g, 3.0 * deg);
  // rest to rest on each leg: half the leg accelerating, half braking, 2 sqrt(l / a)
  CHECK(std::abs(f.stop_at_corners - (2.0 * std::sqrt(0.3 / a) + 2.0 * std::sqrt(0.4 / a))) < 1e-12);
  CHECK(std::abs(f.wall_at_corners - (std::sqrt(0.6 / a) + std::sqrt(0.8 / a))) < 1e-12);
  CHECK(std::abs(f.straight - 2.0 * std::sqrt(0.7 / a)) < 1e-12);
  CHECK(f.wall_at_corners < f.stop_at_corners);
  CHECK(std::isinf(brio::path_time_floors({{0.0, 0.0}, {0.3, 0.0}}, g, 0.0).straight));
}

// the planner's speed profile brakes into each corner at braking times the rolling law's deceleration (v^2 falls by
// 2 a per metre), is corner_speed at the corner and never above top_speed; it plays the u-turn to its goal along the
// path, no shortcut; bad settings are refused by name
TEST_CASE(path_speed_planner_brakes_by_the_rolling_law) {
  const brio::BoardTaskConfig c;
  brio::BoardTask task(model_of(u_turn_maze(), c.control_period), c);
  task.reset(3);
  brio::PathSpeedPlannerConfig p;
  p.braking = 0.5;
  p.corner_speed = 0.05;
  p.top_speed = 0.4;
  const brio::PathSpeedPlanner planner(task, p);
  CHECK(planner.corners().size() == 3);  // two corners of the u-turn and the path's end
  CHECK(std::abs(planner.corners()[0] - 0.17) < 1e-12 && std::abs(planner.corners()[1] - 0.25) < 1e-12);
  const double a = 0.5 * 5.0 / 7.0 * brio::PhysicsParams{}.gravity * std::sin(3.0 * deg);
  const double corner = planner.corners()[0];
  CHECK(std::abs(planner.speed_at(corner) - 0.05) < 1e-12);
  for (double before : {0.001, 0.01, 0.05}) {
    const double v = planner.speed_at(corner - before);
    CHECK(std::abs(v * v - (0.05 * 0.05 + 2.0 * a * before)) < 1e-9);
  }
  CHECK(std::abs(planner.speed_at(0.0) - std::min(0.4, std::sqrt(0.05 * 0.05 + 2.0 * a * corner))) < 1e-9);
  while (!task.ended()) {
    const auto u = planner.act(task);
    CHECK(std::abs(u[0]) <= 1.0 && std::abs(u[1]) <= 1.0);
    task.step(u[0], u[1]);
  }
  std::printf("planner on the u-turn: %s after %.2f s\n", brio::to_string(task.end()), task.steps() * c.control_period);
  CHECK(task.end() == brio::BoardEnd::goal);
  brio::PathSpeedPlannerConfig bad = p;
  bad.braking = 0.0;
  CHECK(throws_with([&] { brio::PathSpeedPlanner(task, bad); }, "braking"));
  bad = p;
  bad.top_speed = 0.01;
  CHECK(throws_with([&] { brio::PathSpeedPlanner(task, bad); }, "top_speed"));
  bad = p;
  bad.reaction = -1.0;
  CHECK(throws_with([&] { brio::PathSpeedPlanner(task, bad); }, "reaction"));
  CHECK(throws_with([&] { (void)planner.act_discrete(task); }, "discrete"));
}

// with the thesis's discrete actions (0.1 deg per 25 ms) the tilt takes 2 x 3 / 0.1 periods, 1.5 s, to swing from
// one limit to the other; a reaction of R swings brakes that much earlier: the speed u allowed d before a corner
// rolls u R 1.5 s on and then brakes to corner_speed at the rolling law's rate, u t + (u^2 - v^2) / 2a = d (and
// where that u is below corner_speed, corner_speed, which needs no braking); the
// planner acting by those actions plays the u-turn to its goal, and each action turns both motors towards its tilt
TEST_CASE(path_speed_planner_brakes_early_for_slow_discrete_actions) {
  brio::BoardTaskConfig c;
  c.control_period = 0.025;
  c.actions = brio::BoardActions::discrete;
  brio::BoardTask task(model_of(u_turn_maze(), c.control_period), c);
  task.reset(3);
  brio::PathSpeedPlannerConfig p;
  p.braking = 0.5;
  p.corner_speed = 0.05;
  p.reaction = 0.5;
  const brio::PathSpeedPlanner planner(task, p);
  const double a = 0.5 * 5.0 / 7.0 * brio::PhysicsParams{}.gravity * std::sin(3.0 * deg);
  const double t = 0.5 * (2.0 * 3.0 / 0.1) * 0.025;
  const double corner = planner.corners()[0];
  CHECK(std::abs(planner.speed_at(corner) - 0.05) < 1e-12);
  CHECK(std::abs(planner.speed_at(corner - 0.005) - 0.05) < 1e-12);
  for (double before : {0.06, 0.08, 0.12}) {
    const double u = planner.speed_at(corner - before);
    CHECK(std::abs(u * t + (u * u - 0.05 * 0.05) / (2.0 * a) - before) < 1e-9);
  }
  brio::PathSpeedPlannerConfig at_once = p;
  at_once.reaction = 0.0;
  CHECK(brio::PathSpeedPlanner(task, at_once).speed_at(corner - 0.08) > planner.speed_at(corner - 0.08) + 0.01);
  while (!task.ended()) {
    const double pitch = task.simulation().state().pitch_command;
    const int action = planner.act_discrete(task);
    CHECK(action >= 0 && action <= 3);
    task.step(action);
    // the command moved one step (or stayed at its limit)
    const double moved = std::abs(task.simulation().state().pitch_command - pitch);
    CHECK(std::abs(moved - 0.1 * deg) < 1e-12 || moved < 1e-12);
  }
  std::printf("planner by discrete actions on the u-turn: %s after %.2f s\n", brio::to_string(task.end()),
              task.steps() * c.control_period);
  CHECK(task.end() == brio::BoardEnd::goal);
  CHECK(throws_with([&] { (void)planner.act(task); }, "rate commands"));
}

// the state a task is in, bit for bit: the simulation's, the commands, the path point, the steps
bool same_state(const brio::BoardTaskSnapshot& a, const brio::BoardTaskSnapshot& b) {
  const brio::SimState &s = a.simulation, &t = b.simulation;
  return s.time == t.time && s.steps == t.steps && s.ball_position == t.ball_position &&
         s.ball_orientation.coeffs() == t.ball_orientation.coeffs() && s.ball_velocity == t.ball_velocity &&
         s.ball_angular_velocity == t.ball_angular_velocity && s.roll == t.roll && s.pitch == t.pitch &&
         s.roll_command == t.roll_command && s.pitch_command == t.pitch_command && s.roll_rate == t.roll_rate &&
         s.pitch_rate == t.pitch_rate && a.roll_command == b.roll_command && a.pitch_command == b.pitch_command &&
         a.along == b.along && a.best == b.best && a.steps == b.steps && a.end == b.end;
}

// steps to the goal of the u-turn from seed 3 by act (a planner's), or -1 where the ball does not get there
template <typename Act>
int steps_to_goal(brio::BoardTask& task, Act&& act) {
  task.reset(3);
  while (!task.ended()) {
    const auto u = act(task);
    task.step(u[0], u[1]);
  }
  return task.end() == brio::BoardEnd::goal ? task.steps() : -1;
}

// the rollout planner plays its candidates ahead and puts the task back bit for bit, so the episode it plays is the
// one its choices make, the same each time; on the u-turn it takes the goal sooner than its base setting alone, as
// a rollout choice that always keeps the base among its candidates should, and never by a shortcut
TEST_CASE(rollout_planner_restores_the_task_and_beats_its_base) {
  const brio::BoardTaskConfig c;
  brio::BoardTask task(model_of(u_turn_maze(), c.control_period), c);
  brio::PathSpeedPlannerConfig base;
  base.corner_speed = 0.03;
  const brio::PathSpeedPlanner alone(task, base);
  const int base_steps = steps_to_goal(task, [&](brio::BoardTask& t) { return alone.act(t); });
  CHECK(base_steps > 0);
  brio::RolloutPlanner ahead(task, base, brio::rollout_candidates(base), brio::RolloutPlannerConfig{});
  bool restored = true;
  const int steps = steps_to_goal(task, [&](brio::BoardTask& t) {
    const brio::BoardTaskSnapshot before = t.snapshot();
    const auto u = ahead.act(t);
    restored = restored && same_state(before, t.snapshot());
    return u;
  });
  std::printf("rollouts on the u-turn: %d steps against the base's %d; %lld steps played ahead\n", steps, base_steps,
              static_cast<long long>(ahead.rollout_steps()));
  CHECK(restored);
  CHECK(steps > 0 && steps < base_steps);
  CHECK(ahead.rollout_steps() > steps);
  brio::RolloutPlanner again(task, base, brio::rollout_candidates(base), brio::RolloutPlannerConfig{});
  CHECK(steps_to_goal(task, [&](brio::BoardTask& t) { return again.act(t); }) == steps);
  // the candidates: the base first, corners faster, never above the top speed
  const auto candidates = brio::rollout_candidates(base);
  CHECK(candidates.size() == 11 && candidates[0].corner_speed == base.corner_speed);
  base.top_speed = 0.12;
  for (const auto& k : brio::rollout_candidates(base)) CHECK(k.corner_speed <= 0.12);
  brio::RolloutPlannerConfig bad;
  bad.horizon_s = 0.0;
  CHECK(throws_with([&] { brio::RolloutPlanner(task, base, candidates, bad); }, "horizon_s"));
  bad = {};
  bad.max_off_path = NAN;
  CHECK(throws_with([&] { brio::RolloutPlanner(task, base, candidates, bad); }, "max_off_path"));
  CHECK(throws_with([&] { brio::RolloutPlanner(task, base, {}, brio::RolloutPlannerConfig{}); }, "candidate"));
}

// a rollout whose ball has a wall between it and its path point is in the corridor beside the route, lost however
// far along it gets: with a wall between the start and the path every candidate is refused at once, without it
// none is
TEST_CASE(rollout_planner_refuses_a_ball_beside_its_route) {
  auto maze_with = [](bool wall) {
    brio::MazeDef d;
    d.name = "beside";
    d.field = {0.25, 0.16};
    if (wall) d.walls.push_back({{0.02, 0.05}, {0.2, 0.05}, 0.005, 0.012});
    d.start = {0.05, 0.064};
    d.path = {{0.03, 0.04}, {0.22, 0.04}};
    d.goal = brio::Goal{{0.22, 0.04}, 0.01};
    return brio::Maze(d);
  };
  brio::BoardTaskConfig c;
  c.start_noise = 0.0;
  for (bool wall : {false, true}) {
    brio::BoardTask task(model_of(maze_with(wall), c.control_period), c);
    task.reset(1);
    const brio::PathSpeedPlannerConfig base;
    brio::RolloutPlanner ahead(task, base, brio::rollout_candidates(base), brio::RolloutPlannerConfig{});
    const auto u = ahead.act(task);
    CHECK(std::abs(u[0]) <= 1.0 && std::abs(u[1]) <= 1.0);
    CHECK(ahead.unsafe_choices() == (wall ? 1 : 0));
  }
}
