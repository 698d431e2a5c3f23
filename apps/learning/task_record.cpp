#include "task_record.hpp"

#include "default_sets.hpp"
#include "parameters.hpp"
#include "text_values.hpp"
#include "learning_errors.hpp"

#include <brio/data_files.hpp>
#include <brio/error.hpp>
#include <brio/maze_format.hpp>
#include <brio/version.hpp>
#include <qcon/error.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>

namespace brio::learning {
namespace {

std::string exact(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// one recorded field: its key, how it is written and how it is read back
struct Field {
  std::string key;
  std::function<std::string()> get;
  std::function<bool(const std::string&)> set;  // false: the text is not a valid value
  bool added_later = false;                     // records of older versions lack it: its default is what they did
  std::function<bool()> omitted{};              // when it returns true the field is not written (read back as unset)
};

Field later(Field f) {
  f.added_later = true;
  return f;
}

// an optional setting written only when set: records without it read back as unset, as before it existed
Field unless_off(Field f, const std::optional<double>& v) {
  f.omitted = [&v] { return !v.has_value(); };
  return later(std::move(f));
}

Field real(std::string key, double& v) {
  return {std::move(key), [&v] { return exact(v); },
          [&v](const std::string& t) {
            const auto x = app::parse_finite(t);
            if (x) v = *x;
            return x.has_value();
          }};
}

// a setting that may be off (unset): "off" or a finite number
Field optional_real(std::string key, std::optional<double>& v) {
  return {std::move(key), [&v] { return v ? exact(*v) : std::string("off"); },
          [&v](const std::string& t) {
            if (t == "off") {
              v.reset();
              return true;
            }
            const auto x = app::parse_finite(t);
            if (x) v = *x;
            return x.has_value();
          }};
}

// a bound that may be off (infinite): "off" or a finite number
Field limit(std::string key, double& v) {
  return {std::move(key), [&v] { return std::isinf(v) ? std::string("off") : exact(v); },
          [&v](const std::string& t) {
            if (t == "off") {
              v = std::numeric_limits<double>::infinity();
              return true;
            }
            const auto x = app::parse_finite(t);
            if (x) v = *x;
            return x.has_value();
          }};
}

// a whole number of type T: digits with an optional minus sign for signed types, nothing else
template <class T>
Field whole(std::string key, T& v) {
  return {std::move(key), [&v] { return std::to_string(v); },
          [&v](const std::string& t) {
            T x{};
            const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
            if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) return false;
            v = x;
            return true;
          }};
}

Field flag(std::string key, bool& v) {
  return {std::move(key), [&v] { return std::string(v ? "on" : "off"); },
          [&v](const std::string& t) {
            if (t != "on" && t != "off") return false;
            v = t == "on";
            return true;
          }};
}

Field text(std::string key, std::string& v) {
  return {std::move(key), [&v] { return v; },
          [&v](const std::string& t) {
            v = t;
            return true;
          }};
}

Field joint(std::vector<Field>& out, const std::string& prefix, TiltJoint& j) {
  out.push_back(text(prefix + ".name", j.name));
  out.push_back(real(prefix + ".axis.x", j.axis.x()));
  out.push_back(real(prefix + ".axis.y", j.axis.y()));
  out.push_back(real(prefix + ".axis.z", j.axis.z()));
  out.push_back(real(prefix + ".lower", j.lower));
  out.push_back(real(prefix + ".upper", j.upper));
  out.push_back(real(prefix + ".max_velocity", j.max_velocity));
  // written only for a servo of finite acceleration: records without it had (and read back as) an instant one
  Field acceleration = later(limit(prefix + ".max_acceleration", j.max_acceleration));
  acceleration.omitted = [&j] { return std::isinf(j.max_acceleration); };
  return acceleration;
}

// every field of a record; the same list writes and reads, so they cannot drift apart
std::vector<Field> fields(TaskRecord& r, std::uint64_t& seed, double& servo, bool& has_servo, bool& has_start,
                          Vec2& start, std::string& agent_text) {
  std::vector<Field> f;
  RunSpec& s = r.spec;
  f.push_back(text("brio.version", r.brio_version));
  f.push_back(text("brio.maze", s.maze));
  f.push_back(text("brio.maze.name", r.maze_name));
  f.push_back(text("brio.maze.hash", r.maze_hash));
  f.push_back(whole("brio.seed", seed));
  f.push_back(whole("brio.run.max_trials", s.max_trials));
  f.push_back(whole("brio.run.max_steps", s.max_steps));
  f.push_back(whole("brio.run.evaluate_every", s.evaluate_every));
  f.push_back(whole("brio.run.evaluation_starts", s.evaluation_starts));
  f.push_back(real("brio.run.evaluation_span", s.evaluation_span));
  f.push_back(flag("brio.run.stop_when_learned", s.stop_when_learned));
  f.push_back({"brio.run.measure", [&s] { return std::string(to_string(s.measure)); },
               [&s](const std::string& t) {
                 if (t != to_string(Measure::stable) && t != to_string(Measure::first_pass)) return false;
                 s.measure = measure_from_string(t);
                 return true;
               }});
  f.push_back(whole("brio.run.stable_pass", s.stable_pass));
  f.push_back(whole("brio.run.stable_window", s.stable_window));
  f.push_back(flag("brio.run.curve", s.curve));
  f.push_back(later(whole("brio.run.keep_candidates", s.keep_candidates)));
  f.push_back(later(whole("brio.run.keep_starts", s.keep_starts)));
  f.push_back(later(whole("brio.run.restart_after", s.restart_after)));
  f.push_back(flag("brio.run.servo", has_servo));
  f.push_back(real("brio.run.servo_rate", servo));
  TaskConfig& t = s.task;
  f.push_back(whole("brio.task.area", t.area));
  f.push_back(real("brio.task.action_period", t.action_period));
  f.push_back(real("brio.task.action_step_deg", t.action_step_deg));
  f.push_back(real("brio.task.state_scale", t.state_scale));
  f.push_back(real("brio.task.motor_scale", t.motor_scale));
  f.push_back(real("brio.task.subgoal_radius", t.subgoal_radius));
  f.push_back(flag("brio.task.random_start", t.random_start));
  f.push_back(real("brio.task.start_span", t.start_span));
  f.push_back(later(real("brio.task.start_speed", t.start_speed)));
  f.push_back(later(real("brio.task.start_tilt_deg", t.start_tilt_deg)));
  f.push_back(later(real("brio.task.path_start_offset", t.path_start_offset)));
  f.push_back(later(real("brio.task.leave_margin", t.leave_margin)));
  f.push_back(later(real("brio.task.wall_hold", t.wall_hold)));
  f.push_back(later({"brio.task.inputs", [&t] { return std::string(to_string(t.inputs)); },
                     [&t](const std::string& v) {
                       const auto inputs = state_inputs_from_string(v);
                       if (inputs) t.inputs = *inputs;
                       return inputs.has_value();
                     }}));
  f.push_back(later(limit("brio.task.handover_speed", t.handover_speed)));
  f.push_back(later(limit("brio.task.handover_tilt_deg", t.handover_tilt_deg)));
  f.push_back(later(optional_real("brio.task.handover_stop_margin", t.handover_stop_margin)));
  f.push_back(unless_off(optional_real("brio.task.start_stop_margin", t.start_stop_margin), t.start_stop_margin));
  f.push_back(later(flag("brio.task.handover_inside_next", t.handover_inside_next)));
  f.push_back(flag("brio.task.fixed_start", has_start));
  f.push_back(real("brio.task.start.x", start.x()));
  f.push_back(real("brio.task.start.y", start.y()));
  f.push_back(real("brio.task.rewards.hole", t.rewards.hole));
  f.push_back(real("brio.task.rewards.subgoal", t.rewards.subgoal));
  f.push_back(real("brio.task.rewards.left_area", t.rewards.left_area));
  f.push_back(real("brio.task.rewards.step", t.rewards.step));
  f.push_back(later(real("brio.task.rewards.progress", t.rewards.progress)));
  f.push_back(real("brio.task.realism.observation_noise", t.realism.observation_noise));
  f.push_back(whole("brio.task.realism.action_delay", t.realism.action_delay));
  f.push_back(real("brio.task.realism.friction_spread", t.realism.friction_spread));
  f.push_back(real("brio.task.realism.mass_spread", t.realism.mass_spread));
  PhysicsParams& p = s.physics;
  f.push_back(real("brio.physics.gravity", p.gravity));
  f.push_back(real("brio.physics.time_step", p.time_step));
  f.push_back(later(real("brio.physics.max_time_step", p.max_time_step)));
  f.push_back(real("brio.physics.ball_radius", p.ball_radius));
  f.push_back(real("brio.physics.ball_density", p.ball_density));
  f.push_back(real("brio.physics.floor_friction", p.floor_friction));
  f.push_back(real("brio.physics.wall_friction", p.wall_friction));
  f.push_back(real("brio.physics.wall_restitution", p.wall_restitution));
  f.push_back(real("brio.physics.bounce_threshold", p.bounce_threshold));
  f.push_back(real("brio.physics.rolling_resistance", p.rolling_resistance));
  f.push_back(real("brio.physics.floor_thickness", p.floor_thickness));
  f.push_back(real("brio.physics.contact_erp", p.contact_erp));
  f.push_back(real("brio.physics.contact_cfm", p.contact_cfm));
  f.push_back(real("brio.physics.surface_layer", p.surface_layer));
  f.push_back(real("brio.physics.max_speed", p.max_speed));
  f.push_back(joint(f, "brio.mechanism.roll", r.mechanism.roll));
  f.push_back(joint(f, "brio.mechanism.pitch", r.mechanism.pitch));
  f.push_back(real("brio.mechanism.pivot.x", r.mechanism.pivot.x()));
  f.push_back(real("brio.mechanism.pivot.y", r.mechanism.pivot.y()));
  f.push_back(real("brio.mechanism.pivot.z", r.mechanism.pivot.z()));
  // the agent's learning settings are qcon's own and live in the agent block; its text here says how it was set
  f.push_back(text("brio.agent", agent_text));
  return f;
}

std::string agent_summary(const qcon::QconConfig& a) {
  std::string h;
  for (int n : a.hidden) h += (h.empty() ? "" : "x") + std::to_string(n);
  return "alpha=" + exact(a.learning_rate) + " hidden=" + h + " gamma=" + exact(a.discount) +
         " exploration=" + std::string(qcon::to_string(a.exploration));
}

}  // namespace

std::string fnv1a64_hex(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

std::string maze_hash(const Maze& maze) { return fnv1a64_hex(format_maze(maze)); }

TaskRecord make_task_record(const RunSpec& spec, const Maze& maze, const BoardMechanism& urdf_mechanism) {
  TaskRecord r;
  r.spec = spec;
  const auto file = resolve_maze_path(spec.maze);
  const bool builtin = !std::filesystem::exists(spec.maze);
  r.spec.maze = builtin ? spec.maze : std::filesystem::absolute(file).lexically_normal().string();
  r.maze_name = maze.name();
  r.maze_hash = maze_hash(maze);
  r.mechanism = with_servo_rate(urdf_mechanism, spec.servo_rate);
  r.brio_version = brio::version();
  return r;
}

qcon::AgentMetadata to_metadata(const TaskRecord& record) {
  TaskRecord r = record;
  std::uint64_t seed = r.spec.seed;
  double servo = r.spec.servo_rate.value_or(0.0);
  bool has_servo = r.spec.servo_rate.has_value();
  bool has_start = r.spec.task.start.has_value();
  Vec2 start = r.spec.task.start.value_or(Vec2(0.0, 0.0));
  std::string agent_text = agent_summary(r.spec.agent);
  qcon::AgentMetadata out;
  for (const Field& f : fields(r, seed, servo, has_servo, has_start, start, agent_text)) {
    if (!f.omitted || !f.omitted()) out.emplace_back(f.key, f.get());
  }
  return out;
}

std::optional<TaskRecord> from_metadata(const qcon::AgentMetadata& metadata, const std::string& source) {
  std::map<std::string, std::string> values;
  for (const auto& [k, v] : metadata) {
    if (k.rfind("brio.", 0) == 0) values[k] = v;
  }
  if (values.empty()) return std::nullopt;
  TaskRecord r;
  r.spec = default_run_spec();
  // records from before adaptive steps lack the field: they ran fixed steps, whatever the default is now
  r.spec.physics.max_time_step = 0.0;
  // ... and from before the leave margin: their areas ended at the rectangle
  r.spec.task.leave_margin = 0.0;
  // ... and from before the wall hold: a ball against a wall beyond the rectangle had left
  r.spec.task.wall_hold = 0.0;
  // ... and from before restarts: their runs never started again
  r.spec.restart_after = 0;
  std::uint64_t seed = 0;
  double servo = 0.0;
  bool has_servo = false, has_start = false;
  Vec2 start(0.0, 0.0);
  std::string agent_text;
  for (const Field& f : fields(r, seed, servo, has_servo, has_start, start, agent_text)) {
    const auto it = values.find(f.key);
    if (it == values.end() && f.added_later) continue;
    if (it == values.end()) throw InputError("", source + ": the task record lacks '" + f.key + "' (damaged file?)");
    if (!f.set(it->second)) {
      throw InputError("", source + ": the task record's '" + f.key + "' has the invalid value '" + it->second + "'");
    }
  }
  r.spec.seed = seed;
  r.spec.servo_rate = has_servo ? std::optional<double>(servo) : std::nullopt;
  r.spec.task.start = has_start ? std::optional<Vec2>(start) : std::nullopt;
  // a record's values pass the checks the flags, the URDF and PhysicsParams pass, with the same bounds
  const auto refuse = [&source](const std::string& what) {
    throw InputError("", source + ": the task record holds a value its flag or file would refuse: " + what);
  };
  try {
    validate_spec(r.spec);
    validate_mechanism(r.mechanism);
  } catch (const InputError& e) {
    refuse(e.input() + ": " + e.detail());
  } catch (const brio::Error& e) {
    refuse(e.what());
  } catch (const qcon::Error& e) {
    refuse(e.what());
  }
  return r;
}

void save_trained_agent(const std::filesystem::path& path, const qcon::QconAgent& agent, const TaskRecord& record) {
  qcon::save_agent(agent, path, to_metadata(record));
}

ReplayAgent load_replay_agent(const std::filesystem::path& path, const ReplayOverrides& overrides) {
  if (qcon::load_agent_file_kind(path) != qcon::AgentFileKind::qcon) {
    throw InputError("agent", path.string() + ": a committee file, not a single QCON agent");
  }
  qcon::AgentFile file = qcon::load_agent_file(path);
  for (const auto& [key, value] : file.metadata) {
    if (key.rfind("brio.board.", 0) == 0) {
      throw InputError("agent", path.string() +
                                    ": a whole-board agent (the flat learner), not one of an "
                                    "area or the two holes task: brio play plays it");
    }
  }
  const std::optional<TaskRecord> record = from_metadata(file.metadata, path.string());
  ReplayAgent out{std::move(file.agent), default_run_spec(), nullptr, record.has_value(), {}};
  BoardMechanism mechanism;
  if (record) {
    out.spec = record->spec;
    mechanism = record->mechanism;
  } else {
    out.warnings.push_back(path.string() + ": an agent file of format version " + std::to_string(file.version) +
                           " without a task record: its task is unknown, so it plays under the defaults (and the "
                           "options given)");
    mechanism = load_board_mechanism(default_board_urdf_path());
  }
  out.spec.agent = out.agent.config();
  if (overrides.maze) out.spec.maze = *overrides.maze;
  if (overrides.area) out.spec.task.area = *overrides.area;
  if (!overrides.urdf.empty()) mechanism = load_board_mechanism(resolve_mechanism_path(overrides.urdf));
  const std::optional<double> recorded_servo = out.spec.servo_rate;
  apply_settings(out.spec, overrides.settings);
  const Maze maze = load_maze_by_name(out.spec.maze);
  if (record && maze_hash(maze) != record->maze_hash) {
    const std::string what = path.string() + ": the maze '" + out.spec.maze + "' (" + maze.name() + ", hash " +
                             maze_hash(maze) + ") is not the one the agent was trained on ('" + record->maze_name +
                             "', hash " + record->maze_hash + ")";
    if (!overrides.maze) throw InputError("recorded maze", what);
    out.warnings.push_back(what + ": playing on it as asked");
  }
  if (out.spec.task.area >= static_cast<int>(maze.areas().size())) {
    const std::string what = "maze '" + maze.name() + "' has " + std::to_string(maze.areas().size()) +
                             " areas (0-based), no area " + std::to_string(out.spec.task.area);
    // an area asked for is the asker's; a recorded one is the file's
    if (overrides.area) throw InputError("area", what);
    throw InputError("recorded area", path.string() + ": the area it was trained on is not there: " + what);
  }
  // the recorded mechanism already carries its servo rate; a --set servo= override replaces it
  if (out.spec.servo_rate != recorded_servo || !overrides.urdf.empty() || !record) {
    mechanism = with_servo_rate(mechanism, out.spec.servo_rate);
  }
  out.model = make_model(maze, mechanism, out.spec.physics);
  return out;
}

}  // namespace brio::learning
