// the Python module's native part, brio._brio: it converts between NumPy and Python values and the learning layer's
// types and does nothing else (every behaviour lives in libbrio, libqcon and apps/learning; docs/python.md)
#include "board_play.hpp"
#include "board_play_report.hpp"
#include "committee_training.hpp"
#include "default_sets.hpp"
#include "parameters.hpp"
#include "training.hpp"
#include "gym_environment.hpp"
#include "learning_errors.hpp"
#include "task_record.hpp"
#include "work_pool.hpp"

#include <brio/data_files.hpp>
#include <brio/version.hpp>

#ifdef BRIO_PYTHON_RENDER
#include "board_frames.hpp"
#endif

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace py = pybind11;
using namespace brio::learning;

namespace {

// NAME: DETAIL with the name as a Python keyword spells it (start-speed -> start_speed)
std::string python_message(const InputError& e) {
  std::string name = e.input();
  std::replace(name.begin(), name.end(), '-', '_');
  return name.empty() ? e.detail() : name + ": " + e.detail();
}

brio::BoardObservation observation_named(const std::string& name) {
  if (auto o = brio::board_observation_from_string(name)) return *o;
  throw InputError("observation", "expected 'cyberrunner' or 'thesis', got '" + name + "'");
}

brio::BoardActions actions_named(const std::string& name) {
  if (auto a = brio::board_actions_from_string(name)) return *a;
  throw InputError("actions", "expected 'rate' or 'discrete', got '" + name + "'");
}

GymTask task_named(const std::string& name) {
  if (name == "two-holes") return GymTask::two_holes;
  if (name == "area") return GymTask::area;
  if (name == "board") return GymTask::board;
  throw InputError("task", "expected 'two-holes', 'area' or 'board', got '" + name + "'");
}

// the spec from the Python layer's keyword arguments (brio/envs.py checks their types)
GymSpec make_spec(const std::string& task, const std::string& maze, int area, const std::vector<std::string>& settings,
                  const std::string& observation, const std::string& actions, double control_period,
                  double path_point_spacing, double progress_reward, double hole_reward, double goal_reward,
                  double step_reward, double shortcut_jump, double start_noise, std::optional<int> max_episode_steps,
                  bool evaluation, const std::string& urdf) {
  GymSpec spec;
  spec.evaluation = evaluation;
  spec.urdf = urdf;
  spec.task = task_named(task);
  spec.maze = maze;
  spec.area = area;
  spec.settings = settings;
  spec.board.observation = observation_named(observation);
  spec.board.actions = actions_named(actions);
  spec.board.control_period = control_period;
  spec.board.path_point_spacing = path_point_spacing;
  spec.board.progress_reward = progress_reward;
  spec.board.hole_reward = hole_reward;
  spec.board.goal_reward = goal_reward;
  spec.board.step_reward = step_reward;
  spec.board.shortcut_jump = shortcut_jump;
  spec.board.start_noise = start_noise;
  if (max_episode_steps && *max_episode_steps < 1) {
    throw InputError("max_episode_steps", "expected 1 or more, got " + std::to_string(*max_episode_steps));
  }
  spec.max_episode_steps = max_episode_steps;
  return spec;
}

py::array_t<double> vector_of(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

// a Python integer as a double for the environment's own check (exact up to 2^53, far past 0 to 3); one too large
// for 64 bits is refused here with its own text
double integer_value(const py::handle& value) {
  int overflow = 0;
  const long long a = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
  if (overflow != 0) {
    throw py::value_error("action: expected a whole number 0 to 3, got " + py::repr(value).cast<std::string>());
  }
  if (a == -1 && PyErr_Occurred()) throw py::error_already_set();
  return static_cast<double>(a);
}

// one discrete action from a Python int, a NumPy integer or a one-element integer array
double discrete_action(const py::handle& action) {
  if (py::isinstance<py::bool_>(action)) throw py::type_error("action: expected an integer 0 to 3, got a bool");
  if (py::isinstance<py::int_>(action)) return integer_value(action);
  if (py::isinstance<py::array>(action)) {
    const auto arr = py::reinterpret_borrow<py::array>(action);
    if (arr.size() != 1) {
      throw py::value_error("action: expected one integer 0 to 3, got an array of " + std::to_string(arr.size()));
    }
    const char kind = arr.dtype().kind();
    if (kind != 'i' && kind != 'u') {
      throw py::type_error("action: expected an integer 0 to 3, got an array of dtype " +
                           py::str(arr.dtype()).cast<std::string>());
    }
    return integer_value(arr.attr("item")());
  }
  if (py::hasattr(action, "__index__")) return integer_value(action.attr("__index__")());
  throw py::type_error("action: expected an integer 0 to 3, got " +
                       py::str(action.get_type().attr("__name__")).cast<std::string>());
}

// a numeric NumPy array (or anything that converts to one) of shape, as doubles, C-ordered
py::array_t<double, py::array::c_style> numeric_array(const py::handle& value, const char* name,
                                                      const std::vector<py::ssize_t>& shape) {
  py::array arr = py::array::ensure(value);
  if (!arr) throw py::type_error(std::string(name) + ": expected a numeric array");
  const char kind = arr.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::type_error(std::string(name) + ": expected a numeric array, got dtype " +
                         py::str(arr.dtype()).cast<std::string>());
  }
  bool same = arr.ndim() == static_cast<py::ssize_t>(shape.size());
  for (std::size_t k = 0; same && k < shape.size(); ++k) same = arr.shape(static_cast<py::ssize_t>(k)) == shape[k];
  if (!same) {
    std::string want = "(", got = "(";
    for (std::size_t k = 0; k < shape.size(); ++k)
      want += std::to_string(shape[k]) + (shape.size() == 1 ? "," : k + 1 < shape.size() ? ", " : "");
    for (py::ssize_t k = 0; k < arr.ndim(); ++k)
      got += std::to_string(arr.shape(k)) + (arr.ndim() == 1 ? "," : k + 1 < arr.ndim() ? ", " : "");
    throw py::value_error(std::string(name) + ": expected shape " + want + "), got " + got + ")");
  }
  return py::array_t<double, py::array::c_style>::ensure(arr);
}

// a Python callable called with the GIL held from the C++ thread that trains; its exception (KeyboardInterrupt
// among them, through the signal check) stops the training
template <typename... Args>
std::function<void(Args...)> python_callback(const py::object& f) {
  return [f](Args... args) {
    py::gil_scoped_acquire hold;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!f.is_none()) f(args...);
  };
}

// the spec brio train --set ... runs: the default set of its kind and learner, the typed values, then the settings
RunSpec training_spec(const std::string& maze, int area, bool all_areas, std::uint64_t seed, long long trials,
                      const std::string& learner, const std::vector<std::string>& settings) {
  RunSpec spec = default_run_spec(task_kind(area, all_areas), learner_from_string(learner));
  spec.maze = maze.empty() ? (area >= 0 || all_areas ? "classic" : "two-holes") : maze;
  spec.task.area = all_areas ? 0 : area;
  spec.seed = seed;
  spec.max_trials = trials;
  spec.max_steps = RunSpec{}.max_steps;
  spec.evaluation_starts = RunSpec{}.evaluation_starts;
  apply_settings(spec, settings);
  validate_run_limits(spec);
  return spec;
}

py::object known(long long v) { return v >= 0 ? py::object(py::int_(v)) : py::object(py::none()); }

py::tuple step_result(const GymStep& st, py::array_t<double> obs) {
  return py::make_tuple(std::move(obs), st.reward, st.terminated, st.truncated, std::string(st.end), st.hole);
}

// the actions of a vector of environments as a count x action_size block of doubles
py::array_t<double, py::array::c_style> vector_actions(const GymVectorEnvironment& v, const py::handle& actions) {
  const GymEnvironment& e = v.env(0);
  if (e.discrete()) {
    py::array arr = py::array::ensure(actions);
    if (!arr) throw py::type_error("actions: expected an integer array");
    const char kind = arr.dtype().kind();
    if (kind != 'i' && kind != 'u') {
      throw py::type_error("actions: expected integers 0 to 3, got dtype " + py::str(arr.dtype()).cast<std::string>());
    }
    return numeric_array(arr, "actions", {v.count()});
  }
  return numeric_array(actions, "actions", {v.count(), e.action_size()});
}

// one environment: brio.envs' native part
void bind_environment(py::module_& m) {
  py::class_<GymEnvironment>(m, "Environment")
      .def(py::init([](const std::string& task, const std::string& maze, int area,
                       const std::vector<std::string>& settings, const std::string& observation,
                       const std::string& actions, double control_period, double path_point_spacing,
                       double progress_reward, double hole_reward, double goal_reward, double step_reward,
                       double shortcut_jump, double start_noise, std::optional<int> max_episode_steps, bool evaluation,
                       const std::string& urdf) {
             return std::make_unique<GymEnvironment>(make_spec(task, maze, area, settings, observation, actions,
                                                               control_period, path_point_spacing, progress_reward,
                                                               hole_reward, goal_reward, step_reward, shortcut_jump,
                                                               start_noise, max_episode_steps, evaluation, urdf));
           }),
           py::arg("task"), py::arg("maze"), py::arg("area"), py::arg("settings"), py::arg("observation"),
           py::arg("actions"), py::arg("control_period"), py::arg("path_point_spacing"), py::arg("progress_reward"),
           py::arg("hole_reward"), py::arg("goal_reward"), py::arg("step_reward"), py::arg("shortcut_jump"),
           py::arg("start_noise"), py::arg("max_episode_steps"), py::arg("evaluation"), py::arg("urdf"))
      .def_property_readonly("observation_size", &GymEnvironment::observation_size)
      .def_property_readonly("discrete", &GymEnvironment::discrete)
      .def_property_readonly("action_count", &GymEnvironment::action_count)
      .def_property_readonly("action_size", &GymEnvironment::action_size)
      .def_property_readonly("observation_low", [](const GymEnvironment& e) { return vector_of(e.observation_low()); })
      .def_property_readonly("observation_high",
                             [](const GymEnvironment& e) { return vector_of(e.observation_high()); })
      .def_property_readonly("control_period", &GymEnvironment::control_period)
      .def_property_readonly("max_episode_steps", &GymEnvironment::max_episode_steps)
      .def_property_readonly("episode_steps", &GymEnvironment::episode_steps)
      .def_property_readonly("needs_reset", &GymEnvironment::needs_reset)
      .def_property_readonly("progress", &GymEnvironment::progress)
      .def_property_readonly("along", &GymEnvironment::along)
      .def_property_readonly("path_length", &GymEnvironment::path_length)
      .def_property_readonly("time", [](const GymEnvironment& e) { return e.simulation().state().time; })
      .def_property_readonly("ball_state", &GymEnvironment::ball_state)
      .def_property_readonly("maze", [](const GymEnvironment& e) { return e.model()->maze().name(); })
      .def(
          "reset",
          [](GymEnvironment& e, std::optional<std::uint64_t> seed) {
            py::array_t<double> obs(e.observation_size());
            e.reset(seed, obs.mutable_data());
            return obs;
          },
          py::arg("seed"))
      .def("step", [](GymEnvironment& e, const py::handle& action) {
        py::array_t<double> obs(e.observation_size());
        if (e.discrete()) {
          const double a = discrete_action(action);
          const GymStep st = e.step(&a, obs.mutable_data());
          return step_result(st, std::move(obs));
        }
        const auto arr = numeric_array(action, "action", {e.action_size()});
        const GymStep st = e.step(arr.data(), obs.mutable_data());
        return step_result(st, std::move(obs));
      });
}

// N environments stepped together: brio.vector's native part
void bind_vector_environment(py::module_& m) {
  py::class_<GymVectorEnvironment>(m, "VectorEnvironment")
      .def(py::init([](const std::string& task, const std::string& maze, int area,
                       const std::vector<std::string>& settings, const std::string& observation,
                       const std::string& actions, double control_period, double path_point_spacing,
                       double progress_reward, double hole_reward, double goal_reward, double step_reward,
                       double shortcut_jump, double start_noise, std::optional<int> max_episode_steps, bool evaluation,
                       const std::string& urdf, int count, int threads) {
             return std::make_unique<GymVectorEnvironment>(
                 make_spec(task, maze, area, settings, observation, actions, control_period, path_point_spacing,
                           progress_reward, hole_reward, goal_reward, step_reward, shortcut_jump, start_noise,
                           max_episode_steps, evaluation, urdf),
                 count, threads);
           }),
           py::arg("task"), py::arg("maze"), py::arg("area"), py::arg("settings"), py::arg("observation"),
           py::arg("actions"), py::arg("control_period"), py::arg("path_point_spacing"), py::arg("progress_reward"),
           py::arg("hole_reward"), py::arg("goal_reward"), py::arg("step_reward"), py::arg("shortcut_jump"),
           py::arg("start_noise"), py::arg("max_episode_steps"), py::arg("evaluation"), py::arg("urdf"),
           py::arg("count"), py::arg("threads"))
      .def_property_readonly("count", &GymVectorEnvironment::count)
      .def(
          "env", [](const GymVectorEnvironment& v, int i) -> const GymEnvironment& { return v.env(i); },
          py::return_value_policy::reference_internal)
      .def(
          "reset",
          [](GymVectorEnvironment& v, std::optional<std::vector<std::uint64_t>> seeds) {
            py::array_t<double> obs({v.count(), v.env(0).observation_size()});
            v.reset(seeds ? &*seeds : nullptr, obs.mutable_data());
            return obs;
          },
          py::arg("seeds"))
      .def("step", [](GymVectorEnvironment& v, const py::handle& actions) {
        const auto a = vector_actions(v, actions);
        const int n = v.count(), size = v.env(0).observation_size();
        py::array_t<double> obs({n, size}), final_obs({n, size});
        py::array_t<double> rewards(n);
        py::array_t<bool> terminated(n), truncated(n);
        std::vector<GymStep> steps;
        {
          py::gil_scoped_release release;
          v.step(a.data(), obs.mutable_data(), rewards.mutable_data(), terminated.mutable_data(),
                 truncated.mutable_data(), final_obs.mutable_data(), steps);
        }
        py::list ends(n);
        py::array_t<int> holes(n);
        for (int i = 0; i < n; ++i) {
          ends[static_cast<std::size_t>(i)] = std::string(steps[static_cast<std::size_t>(i)].end);
          holes.mutable_data()[i] = steps[static_cast<std::size_t>(i)].hole;
        }
        return py::make_tuple(obs, rewards, terminated, truncated, final_obs, ends, holes);
      });
}

// who plays and how, for brio.play and brio.CommitteePlay: the player of agent (or the path rule) on a maze with a
// path and goal, the episodes' seed, start noise and cut-off checked
std::pair<BoardPlayer, BoardPlayConfig> board_play_setup(const std::string& agent, const std::string& maze,
                                                         std::uint64_t seed, double start_noise, int max_actions,
                                                         const std::vector<std::string>& settings) {
  if (!(start_noise >= 0.0 && start_noise <= 0.1)) {
    throw InputError("start_noise", "expected 0 to 0.1 m, got " + std::to_string(start_noise));
  }
  if (max_actions < 1 || max_actions > 1000000) {
    throw InputError("max_actions", "expected 1 to 1000000, got " + std::to_string(max_actions));
  }
  BoardPlayer player = load_board_player(agent, maze, settings);
  if (player.model->maze().path().size() < 2 || !player.model->maze().goal()) {
    throw InputError("maze", "maze '" + player.model->maze().name() + "' has no marked path and goal to play to");
  }
  BoardPlayConfig config;
  config.seed = seed;
  config.start_noise = start_noise;
  config.max_actions = max_actions;
  return {std::move(player), config};
}

// whole-board play: brio.play
void bind_play(py::module_& m) {
  m.def(
      "play",
      [](const std::string& agent, const std::string& maze, int episodes, std::uint64_t seed, double start_noise,
         int max_actions, const std::vector<std::string>& settings, int jobs) {
        if (episodes < 1 || episodes > 100000) {
          throw InputError("episodes", "expected 1 to 100000, got " + std::to_string(episodes));
        }
        if (jobs < 0 || jobs > 1024)
          throw InputError("jobs", "expected 0 (every core) to 1024, got " + std::to_string(jobs));
        const auto [player, config] = board_play_setup(agent, maze, seed, start_noise, max_actions, settings);
        std::vector<BoardEpisode> played;
        {
          py::gil_scoped_release release;
          played = play_board(player.model, player.spec, player.committee, config, episodes, threads_for(jobs));
        }
        const int areas = player.committee ? static_cast<int>(player.model->maze().areas().size()) : 0;
        return board_play_json(player, agent, seed, summarise(played, areas), played).dump();
      },
      py::arg("agent"), py::arg("maze"), py::arg("episodes"), py::arg("seed"), py::arg("start_noise"),
      py::arg("max_actions"), py::arg("settings"), py::arg("jobs"));
}

// a committee (or the path-following rule) playing a board action by action: brio.CommitteePlay's native part
void bind_committee_play(py::module_& m) {
  py::class_<BoardPlay>(m, "CommitteePlay")
      .def(py::init([](const std::string& agent, const std::string& maze, std::uint64_t seed, double start_noise,
                       int max_actions, const std::vector<std::string>& settings) {
             const auto [player, config] = board_play_setup(agent, maze, seed, start_noise, max_actions, settings);
             return std::make_unique<BoardPlay>(player.model, player.spec, player.committee, config);
           }),
           py::arg("agent"), py::arg("maze"), py::arg("seed"), py::arg("start_noise"), py::arg("max_actions"),
           py::arg("settings"))
      .def("begin", py::overload_cast<>(&BoardPlay::begin))
      .def("step", &BoardPlay::step)
      .def_property_readonly("ended", &BoardPlay::ended)
      .def_property_readonly("episode_number", &BoardPlay::episode_number)
      .def_property_readonly("area", &BoardPlay::active_area)
      .def_property_readonly("action", &BoardPlay::chosen_action)
      .def_property_readonly("q_values", &BoardPlay::q_values)
      .def_property_readonly("actions", [](const BoardPlay& p) { return p.episode().actions; })
      .def_property_readonly("time", [](const BoardPlay& p) { return p.episode().time_s; })
      .def_property_readonly("progress", [](const BoardPlay& p) { return p.episode().progress; })
      .def_property_readonly("end", [](const BoardPlay& p) { return std::string(board_end_name(p.episode())); })
      .def_property_readonly("hole",
                             [](const BoardPlay& p) { return p.episode().hole >= 0 ? p.episode().hole + 1 : -1; })
      .def_property_readonly("ball_state", [](const BoardPlay& p) {
        const brio::Simulation& sim = p.task().simulation();
        const brio::BallOnBoard b = sim.ball();
        return std::array<double, 6>{b.position.x(), b.position.y(),    b.velocity.x(),
                                     b.velocity.y(), sim.state().pitch, sim.state().roll};
      });
}

// agent files: brio.Agent's native part
void bind_agents(py::module_& m) {
  py::class_<ReplayAgent>(m, "Agent")
      .def(py::init([](const std::string& path, const std::vector<std::string>& settings) {
             ReplayOverrides overrides;
             overrides.settings = settings;
             return std::make_unique<ReplayAgent>(load_replay_agent(path, overrides));
           }),
           py::arg("path"), py::arg("settings"))
      .def_property_readonly("state_size", [](const ReplayAgent& a) { return a.agent.state_size(); })
      .def_property_readonly("maze", [](const ReplayAgent& a) { return a.model->maze().name(); })
      .def_property_readonly("area", [](const ReplayAgent& a) { return a.spec.task.area; })
      .def_property_readonly("warnings", [](const ReplayAgent& a) { return a.warnings; })
      .def("q_values",
           [](ReplayAgent& a, const py::handle& obs) {
             const auto o = numeric_array(obs, "observation", {a.agent.state_size()});
             const Eigen::VectorXd q = a.agent.q_values(Eigen::Map<const Eigen::VectorXd>(o.data(), o.size()));
             py::array_t<double> out(q.size());
             std::copy(q.data(), q.data() + q.size(), out.mutable_data());
             return out;
           })
      .def("act",
           [](ReplayAgent& a, const py::handle& obs) {
             const auto o = numeric_array(obs, "observation", {a.agent.state_size()});
             return a.agent.greedy(Eigen::Map<const Eigen::VectorXd>(o.data(), o.size()));
           })
      .def_property_readonly("seed", [](const ReplayAgent& a) { return a.spec.seed; })
      .def(
          "environment",
          [](const ReplayAgent& a, bool evaluation) {
            RunSpec spec = a.spec;
            if (evaluation) spec.task = evaluation_task(spec);
            return std::make_unique<GymEnvironment>(spec, a.model);
          },
          py::arg("evaluation"));
}

// training: brio.train and brio.train_committee
void bind_training(py::module_& m) {
  m.def("evaluation_seed", &evaluation_seed, py::arg("seed"));

  m.def(
      "train",
      [](const std::string& maze_name, int area, std::uint64_t seed, long long trials, const std::string& learner,
         const std::vector<std::string>& settings, const std::string& out, const py::object& progress) {
        RunSpec spec = training_spec(maze_name, area, false, seed, trials, learner, settings);
        const brio::Maze maze = brio::load_maze_by_name(spec.maze);
        require_area(maze, spec.task.area);
        resolve_inputs(spec, maze, false);
        const brio::BoardMechanism urdf = brio::load_board_mechanism(brio::default_board_urdf_path());
        RunResult r;
        {
          py::gil_scoped_release release;
          r = run_training(maze, urdf, spec, python_callback<long long>(progress));
        }
        if (!out.empty()) save_trained_agent(out, *r.agent, make_task_record(spec, maze, urdf));
        py::dict d;
        d["maze"] = maze.name();
        d["area"] = spec.task.area;
        d["seed"] = spec.seed;
        d["trials"] = r.trials;
        d["first_full_trial"] = known(r.first_full_trial);
        d["stable_learned_trial"] = known(r.stable_learned);
        const auto best = best_evaluation(r);
        d["best_evaluation"] =
            best ? py::object(py::dict(py::arg("after_trials") = best->after_trials,
                                       py::arg("successes") = best->passed, py::arg("starts") = spec.evaluation_starts))
                 : py::object(py::none());
        if (spec.restart_after > 0) d["restarts"] = py::cast(r.restarts);
        d["actions"] = r.actions;
        d["physics_steps"] = r.physics_steps;
        if (!out.empty()) d["agent"] = out;
        return d;
      },
      py::arg("maze"), py::arg("area"), py::arg("seed"), py::arg("trials"), py::arg("learner"), py::arg("settings"),
      py::arg("out"), py::arg("progress"));

  m.def(
      "train_committee",
      [](const std::string& maze_name, std::uint64_t seed, long long trials, const std::vector<std::string>& settings,
         const std::string& out, int jobs, int handover_rounds, int polish_rounds, const py::object& progress) {
        RunSpec spec = training_spec(maze_name, 0, true, seed, trials, "lasting", settings);
        const brio::Maze maze = brio::load_maze_by_name(spec.maze);
        resolve_inputs(spec, maze, true);
        const brio::BoardMechanism urdf = brio::load_board_mechanism(brio::default_board_urdf_path());
        CommitteeOptions options;
        options.jobs = threads_for(jobs);
        options.handover_rounds = handover_rounds;
        options.polish_rounds = polish_rounds;
        validate(options);
        std::optional<CommitteeRun> trained;
        {
          py::gil_scoped_release release;
          trained.emplace(train_committee(maze, urdf, spec, options, python_callback<long long, long long>(progress)));
        }
        const CommitteeRun& run = *trained;
        RunSpec whole = spec;
        whole.task.area = -1;
        save_trained_committee(out, run.committee, make_task_record(whole, maze, urdf));
        py::list areas;
        for (const RunResult& r : run.areas) {
          areas.append(
              py::dict(py::arg("trials") = r.trials, py::arg("stable_learned_trial") = known(r.stable_learned)));
        }
        return py::dict(py::arg("maze") = maze.name(), py::arg("seed") = spec.seed, py::arg("areas") = areas,
                        py::arg("kept_round") = run.kept_round, py::arg("kept_play_goals") = run.kept_play.goals,
                        py::arg("kept_play_episodes") = run.kept_play.episodes, py::arg("committee") = out);
      },
      py::arg("maze"), py::arg("seed"), py::arg("trials"), py::arg("settings"), py::arg("out"), py::arg("jobs"),
      py::arg("handover_rounds"), py::arg("polish_rounds"), py::arg("progress"));
}

// render_mode="rgb_array": brio.render's native part, where the offscreen renderer was built
void bind_renderer(py::module_& m) {
#ifdef BRIO_PYTHON_RENDER
  m.attr("has_renderer") = true;
  py::class_<brio::view::BoardFrames>(m, "Renderer")
      .def(py::init([](const GymEnvironment& e, int width, int height) {
             return std::make_unique<brio::view::BoardFrames>(e.model()->maze().def(), e.model()->mechanism(), width,
                                                              height);
           }),
           py::arg("environment"), py::arg("width"), py::arg("height"))
      .def("frame",
           [](brio::view::BoardFrames& r, const GymEnvironment& e) {
             auto* pixels = new std::vector<std::uint8_t>(r.frame(e.simulation()));
             py::capsule owner(pixels, [](void* p) { delete static_cast<std::vector<std::uint8_t>*>(p); });
             return py::array_t<std::uint8_t>({r.height(), r.width(), 3}, pixels->data(), owner);
           })
      .def("patch", [](brio::view::BoardFrames& r, const GymEnvironment& e, double span) {
        auto* pixels = new std::vector<std::uint8_t>(r.patch_around_ball(e.simulation(), span));
        py::capsule owner(pixels, [](void* p) { delete static_cast<std::vector<std::uint8_t>*>(p); });
        return py::array_t<std::uint8_t>({r.height(), r.width()}, pixels->data(), owner);
      });
#else
  m.attr("has_renderer") = false;
#endif
}

}  // namespace

PYBIND11_MODULE(_brio, m) {
  m.doc() = "brio's native part: the labyrinth's environments, the vector environment, agents and board play";
  m.attr("version") = brio::version();

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, python_message(e).c_str());
    } catch (const InstabilityError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    } catch (const std::exception& e) {
      // the libraries' errors of bad input are ValueErrors; anything else goes on to pybind11's own translation
      if (!is_bad_input(e)) throw;
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  bind_environment(m);
  bind_vector_environment(m);
  bind_play(m);
  bind_agents(m);
  bind_committee_play(m);
  bind_training(m);
  bind_renderer(m);
}
