#include "parameters.hpp"

#include "text_values.hpp"
#include "learning_errors.hpp"

#include <brio/error.hpp>
#include <qcon/error.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

namespace brio::learning {
namespace {

double number(const std::string& name, const std::string& text) {
  const auto v = app::parse_finite(text);
  if (!v) throw InputError(name, "'" + text + "' is not a finite number");
  return *v;
}

// "off" (unset) or a number
std::optional<double> number_or_off(const std::string& name, const std::string& text) {
  if (text == "off") return std::nullopt;
  return number(name, text);
}

// true for yes, false for no; anything else refused, naming both
bool either(const std::string& name, const std::string& text, const std::string& yes, const std::string& no) {
  if (text != yes && text != no) throw InputError(name, "expected '" + yes + "' or '" + no + "', got '" + text + "'");
  return text == yes;
}

int whole(const std::string& name, const std::string& text) {
  const double v = number(name, text);
  if (v != std::floor(v) || std::abs(v) > 1e9) throw InputError(name, "'" + text + "' is not a whole number");
  return static_cast<int>(v);
}

qcon::TemperatureSchedule parse_schedule(const std::string& name, const std::string& text) {
  const auto parts = app::split(text, ':');
  qcon::TemperatureSchedule s;
  const auto kind = qcon::schedule_from_string(parts[0]);
  if (!kind) throw InputError(name, "unknown kind '" + parts[0] + "' (linear, exponential or constant)");
  s.kind = *kind;
  if (s.kind == qcon::ScheduleKind::constant) {
    if (parts.size() != 2) throw InputError(name, "expected 'constant:T', got '" + text + "'");
    s.start = s.end = number(name, parts[1]);
    return s;
  }
  if (parts.size() != 4) {
    throw InputError(name, "expected 'linear:START:END:STEP' or 'exponential:START:END:FACTOR', got '" + text + "'");
  }
  s.start = number(name, parts[1]);
  s.end = number(name, parts[2]);
  const double rate = number(name, parts[3]);
  if (s.kind == qcon::ScheduleKind::linear) {
    s.step = rate;
  } else {
    s.factor = rate;
  }
  return s;
}

// the shortest text that parses back to v
std::string number_text(double v) { return app::shortest_text(v); }

std::string off_or_number_text(const std::optional<double>& v) { return v ? number_text(*v) : "off"; }

std::string schedule_text(const qcon::TemperatureSchedule& s) {
  const std::string kind(qcon::to_string(s.kind));
  if (s.kind == qcon::ScheduleKind::constant) return kind + ":" + number_text(s.start);
  return kind + ":" + number_text(s.start) + ":" + number_text(s.end) + ":" +
         number_text(s.kind == qcon::ScheduleKind::linear ? s.step : s.factor);
}

std::string hidden_text(const std::vector<int>& hidden) {
  std::string out;
  for (const int h : hidden) out += (out.empty() ? "" : "x") + std::to_string(h);
  return out;
}

std::string replay_text(const qcon::ReplayConfig& r) {
  if (!r.enabled) return "off";
  if (r.kind == qcon::ReplayKind::lessons) return std::to_string(r.lessons);
  return "uniform:" + std::to_string(r.capacity) + ":" + std::to_string(r.updates) +
         (r.ending_updates > 0 ? ":" + std::to_string(r.ending_updates) : "");
}

std::string handover_text(const TaskConfig& t) {
  if (std::isinf(t.handover_speed) && std::isinf(t.handover_tilt_deg)) return "off";
  return number_text(t.handover_speed) + ":" + number_text(t.handover_tilt_deg);
}

std::string explore_text(const qcon::QconConfig& a) {
  const std::string name(qcon::to_string(a.exploration));
  if (a.exploration == qcon::Exploration::epsilon_greedy) return name + ":" + number_text(a.epsilon);
  if (a.exploration == qcon::Exploration::epsilon_persistent) {
    return name + ":" + number_text(a.epsilon) + ":" + std::to_string(a.persistence);
  }
  return name;
}

// "off" or a whole number
std::optional<int> off_or_count(const std::string& name, const std::string& text) {
  if (text == "off") return std::nullopt;
  return whole(name, text);
}

// a data table, one entry per parameter: longer than a function should be, on purpose
std::vector<Parameter> make_table() {  // NOLINT(readability-function-size)
  std::vector<Parameter> t;
  t.push_back({"alpha", "NUMBER", "-",
               "backprop learning rate (default 0.01; areas 0.04; the thesis learner 0.2, Table 4.3)", "0.5",
               [](RunSpec& s, const std::string& v) { s.agent.learning_rate = number("alpha", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.agent.learning_rate); }});
  t.push_back({"alpha-schedule", "off | linear:START:END:STEP | exponential:START:END:FACTOR", "-",
               "the learning rate per trial instead of alpha, falling from START to END (default off)",
               "exponential:0.01:0.002:0.995",
               [](RunSpec& s, const std::string& v) {
                 if (v == "off") {
                   s.agent.learning_rate_schedule.reset();
                 } else {
                   s.agent.learning_rate_schedule = parse_schedule("alpha-schedule", v);
                 }
               },
               [](const RunSpec& s) -> std::string {
                 return s.agent.learning_rate_schedule ? schedule_text(*s.agent.learning_rate_schedule) : "off";
               }});
  t.push_back({"hidden", "COUNT", "units", "hidden units of each net (default 40; the thesis learner 10)", "4",
               [](RunSpec& s, const std::string& v) { s.agent.hidden = {whole("hidden", v)}; },
               [](const RunSpec& s) -> std::string { return hidden_text(s.agent.hidden); }});
  t.push_back({"gamma", "NUMBER", "-", "discount per action (default 0.95; areas 0.985; the thesis learner 0.8)", "0.9",
               [](RunSpec& s, const std::string& v) { s.agent.discount = number("gamma", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.agent.discount); }});
  t.push_back({"schedule", "linear:START:END:STEP | exponential:START:END:FACTOR | constant:T", "-",
               "Boltzmann temperature, or epsilon-annealed's epsilon, per trial (default exponential:1:0.1:0.91; the "
               "thesis's floor is 0.0002)",
               "linear:1:0.01:0.01",
               [](RunSpec& s, const std::string& v) { s.agent.schedule = parse_schedule("schedule", v); },
               [](const RunSpec& s) -> std::string { return schedule_text(s.agent.schedule); }});
  t.push_back({"temperature", "START:END", "-", "the schedule's first and last temperature, keeping its kind and rate",
               "2:0.05",
               [](RunSpec& s, const std::string& v) {
                 const auto parts = app::split(v, ':');
                 if (parts.size() != 2) throw InputError("temperature", "expected START:END, got '" + v + "'");
                 s.agent.schedule.start = number("temperature", parts[0]);
                 s.agent.schedule.end = number("temperature", parts[1]);
               },
               [](const RunSpec& s) -> std::string {
                 return number_text(s.agent.schedule.start) + ":" + number_text(s.agent.schedule.end);
               }});
  t.push_back({"reward", "HOLE/STEP", "-",
               "rewards in a hole and on any other step (default -1/0; areas -0.5/0, +1 at "
               "the subgoal)",
               "-0.5/0.01",
               [](RunSpec& s, const std::string& v) {
                 const auto parts = app::split(v, '/');
                 if (parts.size() != 2) throw InputError("reward", "expected 'HOLE/STEP' (e.g. -1/0), got '" + v + "'");
                 s.task.rewards.hole = number("reward", parts[0]);
                 s.task.rewards.step = number("reward", parts[1]);
               },
               [](const RunSpec& s) -> std::string {
                 return number_text(s.task.rewards.hole) + "/" + number_text(s.task.rewards.step);
               }});
  t.push_back({"progress-reward", "NUMBER", "-",
               "on an area's stretch of path, the reward for coming its whole length forward, paid as the ball goes "
               "(default 0; areas 1)",
               "0.5", [](RunSpec& s, const std::string& v) { s.task.rewards.progress = number("progress-reward", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.task.rewards.progress); }});
  t.push_back({"leave-reward", "NUMBER", "-", "reward for rolling out of an area (default 0; areas -0.5, as a hole)",
               "-0.5", [](RunSpec& s, const std::string& v) { s.task.rewards.left_area = number("leave-reward", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.task.rewards.left_area); }});
  t.push_back(
      {"activation", "lin | logistic | symmetric | tanh | linear", "-",
       "hidden unit function (default tanh; the thesis learner lin)", "lin",
       [](RunSpec& s, const std::string& v) {
         const auto a = qcon::activation_from_string(v);
         if (!a) throw InputError("activation", "unknown '" + v + "' (lin, logistic, symmetric, tanh, linear)");
         s.agent.hidden_activation = *a;
       },
       [](const RunSpec& s) -> std::string { return std::string(qcon::to_string(s.agent.hidden_activation)); }});
  t.push_back({"period", "SECONDS", "s",
               "time between actions, a whole number of physics steps (default 0.05; areas 0.025)", "0.04",
               [](RunSpec& s, const std::string& v) { s.task.action_period = number("period", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.task.action_period); }});
  t.push_back({"maze", "FILE | NAME", "-", "maze file or built-in name (default two-holes)", "easy",
               [](RunSpec& s, const std::string& v) {
                 if (v.empty()) throw InputError("maze", "expected a file or a built-in name, got ''");
                 s.maze = v;
               },
               [](const RunSpec& s) -> std::string { return s.maze; }});
  t.push_back(
      {"replay", "off | LESSONS | uniform:CAPACITY:UPDATES[:ENDINGS]", "-",
       "Lin's experience replay of the last LESSONS trials after each trial, or UPDATES updates after each step "
       "on transitions drawn uniformly from the last CAPACITY, then ENDINGS more on transitions drawn from the last "
       "CAPACITY that ended a trial (default uniform:100000:4; areas uniform:100000:64; the thesis learner off)",
       "5",
       [](RunSpec& s, const std::string& v) {
         const auto parts = app::split(v, ':');
         if (parts[0] == "uniform") {
           if (parts.size() != 3 && parts.size() != 4) {
             throw InputError(
                 "replay",
                 "expected 'uniform:CAPACITY:UPDATES' or 'uniform:CAPACITY:UPDATES:ENDINGS', got '" + v + "'");
           }
           s.agent.replay.enabled = true;
           s.agent.replay.kind = qcon::ReplayKind::uniform;
           s.agent.replay.capacity = whole("replay", parts[1]);
           s.agent.replay.updates = whole("replay", parts[2]);
           s.agent.replay.ending_updates = parts.size() == 4 ? whole("replay", parts[3]) : 0;
           return;
         }
         const auto n = off_or_count("replay", v);
         s.agent.replay.enabled = n.has_value();
         s.agent.replay.kind = qcon::ReplayKind::lessons;
         s.agent.replay.ending_updates = 0;
         if (n) s.agent.replay.lessons = *n;
       },
       [](const RunSpec& s) -> std::string { return replay_text(s.agent.replay); }});
  t.push_back({"target", "off | UPDATES", "updates",
               "target nets copied every UPDATES updates (default 1000; the thesis learner off)", "100",
               [](RunSpec& s, const std::string& v) {
                 const auto n = off_or_count("target", v);
                 s.agent.target.enabled = n.has_value();
                 if (n) s.agent.target.sync_interval = *n;
               },
               [](const RunSpec& s) -> std::string {
                 return s.agent.target.enabled ? std::to_string(s.agent.target.sync_interval) : "off";
               }});
  t.push_back({"rolling", "NUMBER", "-", "rolling resistance coefficient (default 1e-4)", "0.001",
               [](RunSpec& s, const std::string& v) { s.physics.rolling_resistance = number("rolling", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.physics.rolling_resistance); }});
  t.push_back({"servo", "urdf | DEG_PER_S", "deg/s",
               "servo rate of both joints; urdf: the URDF's velocity limits, 60 (default urdf)", "20",
               [](RunSpec& s, const std::string& v) {
                 if (v == "urdf") {
                   s.servo_rate.reset();
                 } else {
                   const double deg = number("servo", v);
                   const double top = max_servo_rate * 180.0 / std::numbers::pi;
                   if (!(deg > 0.0 && deg <= top)) {
                     throw InputError("servo", "expected 'urdf' or a rate in (0, " + number_text(top) + "] deg/s (" +
                                                   number_text(max_servo_rate) + " rad/s), got '" + v + "'");
                   }
                   s.servo_rate = deg * std::numbers::pi / 180.0;
                 }
               },
               [](const RunSpec& s) -> std::string {
                 return s.servo_rate ? number_text(*s.servo_rate * 180.0 / std::numbers::pi) : "urdf";
               }});
  t.push_back({"start", "fixed | random", "-",
               "training trials start at the maze's start or anywhere in the area "
               "(default fixed; areas random)",
               "random",
               [](RunSpec& s, const std::string& v) { s.task.random_start = !either("start", v, "fixed", "random"); },
               [](const RunSpec& s) -> std::string { return std::string(s.task.random_start ? "random" : "fixed"); }});
  t.push_back({"start-speed", "M_PER_S", "m/s",
               "random starts on an area's stretch of path roll along it at a speed uniform in [0, this] (default 0; "
               "areas 0.1)",
               "0.1", [](RunSpec& s, const std::string& v) { s.task.start_speed = number("start-speed", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.task.start_speed); }});
  t.push_back({"start-tilt", "DEG", "deg",
               "random starts begin with each motor at a uniform angle in [-this, this] (default 0; areas 1)", "2",
               [](RunSpec& s, const std::string& v) { s.task.start_tilt_deg = number("start-tilt", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.task.start_tilt_deg); }});
  t.push_back({"start-span", "FRACTION", "-",
               "random starts come from this central fraction of the area's extent, in (0, 1] (default 1; the "
               "evaluations' starts 0.5; on an area's stretch of path, its first fraction)",
               "0.5", [](RunSpec& s, const std::string& v) { s.task.start_span = number("start-span", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.task.start_span); }});
  t.push_back({"start-offset", "METRES", "m",
               "random starts on an area's stretch of path lie up to this far to either side of it (default 0.004)",
               "0.002", [](RunSpec& s, const std::string& v) { s.task.path_start_offset = number("start-offset", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.task.path_start_offset); }});
  t.push_back({"leave-margin", "METRES", "m",
               "a ball has left its area once its centre is this far outside the area's rectangle, and a committee's "
               "agent keeps the ball as far (default 0; areas 0)",
               "0.003", [](RunSpec& s, const std::string& v) { s.task.leave_margin = number("leave-margin", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.task.leave_margin); }});
  t.push_back({"wall-hold", "METRES", "m",
               "up to this far beyond a side of its area's rectangle, a ball pressed against a wall or the frame "
               "beyond that side has not left the area, in training and in a committee's play (default 0; areas 0)",
               "0.003", [](RunSpec& s, const std::string& v) { s.task.wall_hold = number("wall-hold", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.task.wall_hold); }});
  t.push_back({"inputs", "thesis | path | auto", "-",
               "what the nets see: the thesis's state (x, y, Vx, Vy, P1, P2), or it and the path inputs of an area's "
               "stretch (how far along it, the path 2 cm ahead, the nearest hole; docs/learning.md); auto: path "
               "where the area (with --all-areas, every area) has a stretch of path, else thesis (default thesis; "
               "areas auto)",
               "auto",
               [](RunSpec& s, const std::string& v) {
                 s.path_inputs_where_possible = v == "auto";
                 if (s.path_inputs_where_possible) return;
                 const auto inputs = state_inputs_from_string(v);
                 if (!inputs) throw InputError("inputs", "expected 'thesis', 'path' or 'auto', got '" + v + "'");
                 s.task.inputs = *inputs;
               },
               [](const RunSpec& s) -> std::string {
                 return s.path_inputs_where_possible ? "auto" : std::string(to_string(s.task.inputs));
               }});
  t.push_back({"handover", "off | SPEED:TILT", "m/s:deg",
               "an area's subgoal counts only for a ball at most SPEED fast with both motors within TILT of level, "
               "so that the next area can take it over; a faster or tilted ball rolls on (default off; areas 0.1:1)",
               "0.1:2",
               [](RunSpec& s, const std::string& v) {
                 if (v == "off") {
                   s.task.handover_speed = s.task.handover_tilt_deg = std::numeric_limits<double>::infinity();
                   return;
                 }
                 const auto parts = app::split(v, ':');
                 if (parts.size() != 2) throw InputError("handover", "expected 'off' or 'SPEED:TILT', got '" + v + "'");
                 s.task.handover_speed = number("handover", parts[0]);
                 s.task.handover_tilt_deg = number("handover", parts[1]);
               },
               [](const RunSpec& s) -> std::string { return handover_text(s.task); }});
  t.push_back(
      {"handover-inside", "on | off", "-",
       "an area's subgoal counts only for a ball inside the next area (its rectangle, the leave margin and "
       "the wall hold), in training and in a committee's play (default off; areas on)",
       "on",
       [](RunSpec& s, const std::string& v) {
         s.task.handover_inside_next = either("handover-inside", v, "on", "off");
       },
       [](const RunSpec& s) -> std::string { return std::string(s.task.handover_inside_next ? "on" : "off"); }});
  t.push_back(
      {"start-stop", "off | METRES", "m",
       "random starts (not handed-over ones) only where braking by the actions keeps the ball's centre this far from "
       "every hole's rim for 3 s (brio::keeps_clear_of_holes); others are drawn again (default off; areas 0.005)",
       "0.002", [](RunSpec& s, const std::string& v) { s.task.start_stop_margin = number_or_off("start-stop", v); },
       [](const RunSpec& s) -> std::string { return off_or_number_text(s.task.start_stop_margin); }});
  t.push_back(
      {"handover-stop", "off | METRES", "m",
       "an area's subgoal counts only for a ball that braking by the actions stops before its centre comes "
       "this near a hole's rim (brio::stops_clear_of_holes); one that cannot be stopped in time rolls on "
       "(default off; areas 0.002)",
       "0.002",
       [](RunSpec& s, const std::string& v) { s.task.handover_stop_margin = number_or_off("handover-stop", v); },
       [](const RunSpec& s) -> std::string { return off_or_number_text(s.task.handover_stop_margin); }});
  t.push_back({"step", "SECONDS", "s", "physics time step (default 0.001)", "0.002",
               [](RunSpec& s, const std::string& v) { s.physics.time_step = number("step", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.physics.time_step); }});
  t.push_back({"max-step", "SECONDS", "s",
               "longest adaptive physics step, a whole number of steps; each step as long as the ball's speed and "
               "its distance to walls, hole rims and the goal allow (docs/physics.md; default 0.01; 0: fixed steps)",
               "0.005", [](RunSpec& s, const std::string& v) { s.physics.max_time_step = number("max-step", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.physics.max_time_step); }});
  t.push_back({"explore",
               "boltzmann | boltzmann-relative | greedy | epsilon-greedy:EPSILON | epsilon-annealed | "
               "epsilon-persistent:EPSILON:LONGEST",
               "-",
               "action selection while learning (default epsilon-greedy:0.05; areas epsilon-persistent:0.05:100; the "
               "thesis learner boltzmann, with the "
               "schedule's temperature; boltzmann-relative scales it by each state's spread of Q values; "
               "epsilon-annealed takes epsilon from the schedule; epsilon-persistent repeats each random action for "
               "a run of 1 to LONGEST actions, P(n) ~ 1/n^2)",
               "epsilon-greedy:0.1",
               [](RunSpec& s, const std::string& v) {
                 const auto parts = app::split(v, ':');
                 const auto e = qcon::exploration_from_string(parts[0]);
                 const std::size_t fields = !e                                            ? 0u
                                            : *e == qcon::Exploration::epsilon_greedy     ? 2u
                                            : *e == qcon::Exploration::epsilon_persistent ? 3u
                                                                                          : 1u;
                 if (!e || parts.size() != fields) {
                   throw InputError("explore",
                                    "expected 'boltzmann', 'boltzmann-relative', 'greedy', 'epsilon-greedy:EPSILON', "
                                    "'epsilon-annealed' or 'epsilon-persistent:EPSILON:LONGEST', got '" +
                                        v + "'");
                 }
                 s.agent.exploration = *e;
                 if (fields >= 2) s.agent.epsilon = number("explore", parts[1]);
                 if (fields == 3) s.agent.persistence = whole("explore", parts[2]);
               },
               [](const RunSpec& s) -> std::string { return explore_text(s.agent); }});
  t.push_back({"action-step", "DEGREES", "deg", "how far each action turns each motor (default 0.1, the thesis)", "0.2",
               [](RunSpec& s, const std::string& v) { s.task.action_step_deg = number("action-step", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.task.action_step_deg); }});
  t.push_back({"teacher", "K", "trials",
               "every K-th training trial (the 1st, the K+1-th, ...) is played by the path-following rule and learnt "
               "from, as Lin's lessons from a teacher (default 0: none; areas 10)",
               "3",
               [](RunSpec& s, const std::string& v) {
                 const int k = whole("teacher", v);
                 if (k < 0 || k > 1000000) throw InputError("teacher", "expected 0 (none) to 1000000, got '" + v + "'");
                 s.teacher_every = k;
               },
               [](const RunSpec& s) -> std::string { return std::to_string(s.teacher_every); }});
  t.push_back({"teacher-rule", "path | speed", "-",
               "who plays the teacher's trials: the path-following rule, or the path-speed planner's law that "
               "brakes into corners and rolls fast between them (default path)",
               "speed",
               [](RunSpec& s, const std::string& v) {
                 const auto r = teacher_rule_from_string(v);
                 if (!r) throw InputError("teacher-rule", "expected 'path' or 'speed', got '" + v + "'");
                 s.teacher_rule = *r;
               },
               [](const RunSpec& s) -> std::string { return to_string(s.teacher_rule); }});
  t.push_back({"motor-scale", "NUMBER", "1/deg",
               "scale of the motor positions in the state (default 1: degrees, as the thesis)", "0.333",
               [](RunSpec& s, const std::string& v) { s.task.motor_scale = number("motor-scale", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.task.motor_scale); }});
  t.push_back({"average", "off | RATE | corrected:RATE", "-",
               "greedy play (evaluations, the saved agent) follows a running average of the nets, each update "
               "weighted RATE in (0, 1] (Polyak averaging), from the initial nets or, corrected, bias-corrected as "
               "Adam's moments so that the initial nets weigh nothing (default corrected:0.000003; areas 0.00001; the "
               "thesis learner off)",
               "0.0001",
               [](RunSpec& s, const std::string& v) {
                 constexpr std::string_view corrected = "corrected:";
                 s.agent.policy_average.enabled = v != "off";
                 s.agent.policy_average.corrected = v.starts_with(corrected);
                 if (s.agent.policy_average.enabled) {
                   s.agent.policy_average.rate =
                       number("average", s.agent.policy_average.corrected ? v.substr(corrected.size()) : v);
                 }
               },
               [](const RunSpec& s) -> std::string {
                 if (!s.agent.policy_average.enabled) return "off";
                 return (s.agent.policy_average.corrected ? "corrected:" : "") +
                        number_text(s.agent.policy_average.rate);
               }});
  t.push_back(
      {"restart", "off | TRIALS", "trials",
       "when no greedy evaluation has passed (9 of 10; with --measure first-pass, all) for TRIALS trials "
       "since the run or its last restart began or since its last passing evaluation, the run starts again "
       "with fresh nets, replay and exploration, its trials counting on towards the cap (default 100; "
       "areas off; the thesis learner off)",
       "300",
       [](RunSpec& s, const std::string& v) {
         if (v == "off") {
           s.restart_after = 0;
           return;
         }
         const int k = whole("restart", v);
         if (k < 1 || k > 1000000) throw InputError("restart", "expected off or 1 to 1000000 trials, got '" + v + "'");
         s.restart_after = k;
       },
       [](const RunSpec& s) -> std::string { return s.restart_after == 0 ? "off" : std::to_string(s.restart_after); }});
  t.push_back(
      {"keep", "last | best:C:N", "-",
       "the run's agent: the one training ends with, or the best of it and the agents of the C best greedy "
       "evaluations, each played again from N fresh starts of the evaluations' kind (brio train --json says the "
       "seed brio eval replays them with; default last)",
       "best:3:30",
       [](RunSpec& s, const std::string& v) {
         if (v == "last") {
           s.keep_candidates = 0;
           return;
         }
         const auto parts = app::split(v, ':');
         if (parts.size() != 3 || parts[0] != "best") {
           throw InputError("keep", "expected 'last' or 'best:C:N', got '" + v + "'");
         }
         const int c = whole("keep", parts[1]);
         const int n = whole("keep", parts[2]);
         if (c < 1 || c > 100 || n < 1 || n > 10000) {
           throw InputError("keep", "expected 1 to 100 candidates and 1 to 10000 starts, got '" + v + "'");
         }
         s.keep_candidates = c;
         s.keep_starts = n;
       },
       [](const RunSpec& s) -> std::string {
         return s.keep_candidates == 0
                    ? "last"
                    : "best:" + std::to_string(s.keep_candidates) + ":" + std::to_string(s.keep_starts);
       }});
  t.push_back({"advantage", "K", "-",
               "advantage learning: action gaps widened by 1/K, in [0.001, 1] (default 1: Q-learning, the thesis)",
               "0.2", [](RunSpec& s, const std::string& v) { s.agent.advantage_scale = number("advantage", v); },
               [](const RunSpec& s) -> std::string { return number_text(s.agent.advantage_scale); }});
  t.push_back({"architecture", "net-per-action | single-net | afterstate", "-",
               "one net per action (the thesis learner), one net with an output per action, or one net valuing the "
               "state each action commands, the motor positions it sets (default afterstate; the thesis learner "
               "net-per-action)",
               "net-per-action",
               [](RunSpec& s, const std::string& v) {
                 const auto a = qcon::architecture_from_string(v);
                 if (!a) {
                   throw InputError("architecture",
                                    "expected 'net-per-action', 'single-net' or 'afterstate', got '" + v + "'");
                 }
                 s.agent.architecture = *a;
               },
               [](const RunSpec& s) -> std::string { return std::string(qcon::to_string(s.agent.architecture)); }});
  return t;
}

}  // namespace

const std::vector<Parameter>& parameters() {
  static const std::vector<Parameter> table = make_table();
  return table;
}

const Parameter* find_parameter(const std::string& name) {
  for (const Parameter& p : parameters()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::string parameter_names() {
  std::string out;
  for (const Parameter& p : parameters()) out += (out.empty() ? "" : ", ") + p.name;
  return out;
}

void validate_spec(const RunSpec& spec) {
  validate_run_limits(spec);
  // the afterstate model comes from the run's mechanism; the default one stands in for it here
  run_agent_config(spec, BoardMechanism{}).validate();
  spec.task.validate();
  spec.physics.validate();
  if (spec.servo_rate) validate_mechanism(with_servo_rate(BoardMechanism{}, spec.servo_rate));
}

void apply_parameter(RunSpec& spec, const std::string& name, const std::string& value) {
  const Parameter* p = find_parameter(name);
  if (!p) throw InputError("", "unknown parameter '" + name + "' (known: " + parameter_names() + ")");
  RunSpec next = spec;
  p->assign(next, value);
  try {
    validate_spec(next);
  } catch (const brio::Error& e) {
    throw InputError(name + "=" + value, e.what());
  } catch (const qcon::Error& e) {
    throw InputError(name + "=" + value, e.what());
  }
  spec = std::move(next);
}

void apply_settings(RunSpec& spec, const std::vector<std::string>& settings) {
  for (const std::string& kv : settings) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw InputError("setting", "expected NAME=VALUE, got '" + kv + "'");
    apply_parameter(spec, kv.substr(0, eq), kv.substr(eq + 1));
  }
}

bool sets_parameter(const std::vector<std::string>& settings, const std::string& name) {
  return std::any_of(settings.begin(), settings.end(),
                     [&](const std::string& kv) { return kv.rfind(name + "=", 0) == 0; });
}

std::string parameter_examples() {
  std::string out;
  for (const Parameter& p : parameters()) out += p.name + "=" + p.example + "\n";
  return out;
}

std::string parameters_help() {
  std::string out = "Parameters (--set NAME=VALUE, --param NAME):\n";
  for (const Parameter& p : parameters()) {
    out += "  " + p.name + "=" + p.syntax + (p.unit == "-" ? "" : " (" + p.unit + ")") + "\n      " + p.help + "\n";
  }
  return out;
}

std::string parameters_markdown() {
  std::string out = "| parameter | value | unit | what it sets |\n|---|---|---|---|\n";
  for (const Parameter& p : parameters()) {
    std::string syntax = p.syntax;
    for (std::size_t i = 0; (i = syntax.find('|', i)) != std::string::npos; i += 2) syntax.replace(i, 1, "\\|");
    out += "| `" + p.name + "` | `" + syntax + "` | " + p.unit + " | " + p.help + " |\n";
  }
  return out;
}

}  // namespace brio::learning
