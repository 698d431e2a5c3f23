#include "run_spec.hpp"

#include "learning_errors.hpp"
#include "text_values.hpp"

#include <algorithm>
#include <numbers>
#include <string>
#include <vector>

namespace brio::learning {

Learner learner_from_string(const std::string& name) {
  if (name == "lasting") return Learner::lasting;
  if (name == "thesis") return Learner::thesis;
  throw InputError("learner", "expected 'lasting' or 'thesis', got '" + name + "'");
}

void reset_learner(RunSpec& spec) {
  qcon::QconConfig& a = spec.agent;
  a.output_activation = qcon::Activation::linear;
  a.epsilon = 0.05;  // epsilon-greedy's; the thesis learner keeps it in its files though it draws by temperature
  a.replay = {};
  a.learning_rate_schedule.reset();
  a.target = {};
  a.policy_average = {};
  spec.restart_after = 0;
}

namespace {

template <class T>
void require_count(const char* input, T value, T lo, T hi) {
  if (value < lo || value > hi) {
    throw InputError(input,
                     "expected " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + std::to_string(value));
  }
}

}  // namespace

void validate_run_limits(const RunSpec& spec) {
  using L = RunLimits;
  require_count("trials", spec.max_trials, 1LL, L::max_trials);
  require_count("steps", spec.max_steps, 1, L::max_steps);
  require_count("evaluation starts", spec.evaluation_starts, 1, L::max_evaluation_starts);
  require_count("evaluate every", spec.evaluate_every, 1, L::max_evaluate_every);
  if (!(spec.evaluation_span > 0.0 && spec.evaluation_span <= 1.0)) {
    throw InputError("evaluation span", "expected a share in (0, 1], got " + app::shortest_text(spec.evaluation_span));
  }
  require_count("stable pass", spec.stable_pass, 0, L::max_evaluation_starts);
  require_count("stable window", spec.stable_window, 0, L::max_stable_window);
  require_count("keep", spec.keep_candidates, 0, L::max_keep_candidates);
  require_count("restart", spec.restart_after, 0, static_cast<int>(L::max_trials));
  require_count("keep", spec.keep_starts, 1, L::max_keep_starts);
}

void require_area(const Maze& maze, int area) {
  if (area >= static_cast<int>(maze.areas().size())) {
    throw InputError("area", "maze '" + maze.name() + "' has " + std::to_string(maze.areas().size()) + " areas");
  }
}

void resolve_inputs(RunSpec& spec, const Maze& maze, bool all_areas) {
  if (!spec.path_inputs_where_possible || spec.task.area < 0) return;
  const MazePath path(maze.path());
  const auto& areas = maze.areas();
  const auto has_stretch = [&path](const Area& a) { return area_stretch(path, a).has_value(); };
  const bool stretched = all_areas ? std::all_of(areas.begin(), areas.end(), has_stretch)
                                   : spec.task.area < static_cast<int>(areas.size()) &&
                                         has_stretch(areas[static_cast<std::size_t>(spec.task.area)]);
  spec.task.inputs = stretched ? StateInputs::path : StateInputs::thesis;
}

BoardMechanism with_servo_rate(BoardMechanism mechanism, std::optional<double> rate) {
  if (rate) mechanism.roll.max_velocity = mechanism.pitch.max_velocity = *rate;
  return mechanism;
}

ModelPtr make_run_model(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec) {
  return make_model(maze, with_servo_rate(urdf_mechanism, spec.servo_rate), spec.physics);
}

qcon::AfterstateConfig motor_afterstates(const BoardMechanism& mechanism, const TaskConfig& task) {
  constexpr double deg = 180.0 / std::numbers::pi;
  qcon::AfterstateConfig a;
  for (const auto& offset : LearningTask::actions) {
    std::vector<double> row(static_cast<std::size_t>(LearningTask::input_count_for(task)), 0.0);
    // the state's motor positions: P1 = pitch (index 4), P2 = roll (index 5), the thesis's order
    row[4] = offset.pitch * task.action_step_deg * task.motor_scale;
    row[5] = offset.roll * task.action_step_deg * task.motor_scale;
    a.offsets.push_back(std::move(row));
  }
  a.ranges.push_back(
      {4, mechanism.pitch.lower * deg * task.motor_scale, mechanism.pitch.upper * deg * task.motor_scale});
  a.ranges.push_back({5, mechanism.roll.lower * deg * task.motor_scale, mechanism.roll.upper * deg * task.motor_scale});
  return a;
}

qcon::QconConfig run_agent_config(const RunSpec& spec, const BoardMechanism& run_mechanism) {
  qcon::QconConfig c = spec.agent;
  c.state_size = LearningTask::input_count_for(spec.task);
  c.action_count = static_cast<int>(LearningTask::actions.size());
  c.afterstate = {};
  if (c.architecture == qcon::Architecture::afterstate) c.afterstate = motor_afterstates(run_mechanism, spec.task);
  return c;
}

TaskConfig evaluation_task(const RunSpec& spec) {
  TaskConfig t = spec.task;
  t.random_start = true;
  t.start_span = spec.evaluation_span;
  return t;
}

const char* to_string(TeacherRule rule) noexcept { return rule == TeacherRule::speed ? "speed" : "path"; }

std::optional<TeacherRule> teacher_rule_from_string(const std::string& name) {
  if (name == "path") return TeacherRule::path;
  if (name == "speed") return TeacherRule::speed;
  return std::nullopt;
}

PathSpeedPlannerConfig teacher_planner(double action_step_deg) {
  // S27's search on classic by discrete actions: the best setting at each action step it tried
  struct Row {
    double step_deg, braking, corner_speed, gain, reaction;
  };
  constexpr Row rows[] = {{0.1, 1.0, 0.03, 8.0, 0.5},
                          {0.2, 0.3, 0.03, 12.0, 0.5},
                          {0.3, 0.3, 0.06, 8.0, 0.5},
                          {0.5, 0.3, 0.06, 8.0, 0.0},
                          {1.0, 0.3, 0.06, 12.0, 0.0}};
  Row chosen = rows[0];
  for (const Row& r : rows) {
    if (r.step_deg <= action_step_deg + 1e-9) chosen = r;
  }
  PathSpeedPlannerConfig c;
  c.braking = chosen.braking;
  c.corner_speed = chosen.corner_speed;
  c.lead = 0.02;
  c.gain = chosen.gain;
  c.reaction = chosen.reaction;
  return c;
}

const char* to_string(Measure measure) noexcept { return measure == Measure::stable ? "stable" : "first-pass"; }

Measure measure_from_string(const std::string& name) {
  if (name == "stable") return Measure::stable;
  if (name == "first-pass") return Measure::first_pass;
  throw InputError("measure", "expected 'first-pass' or 'stable', got '" + name + "'");
}

bool full_evaluations(const RunSpec& spec) { return spec.curve || spec.measure == Measure::stable; }

std::uint64_t evaluation_seed(std::uint64_t seed) noexcept { return seed ^ 0xe7a1e7a1e7a1e7a1ull; }

std::uint64_t keep_judging_seed(std::uint64_t seed) noexcept { return seed ^ 0x6b656570ull; }

}  // namespace brio::learning
