#include "whole_board.hpp"

#include "learning_errors.hpp"
#include "parameters.hpp"
#include "task_record.hpp"
#include "text_values.hpp"

#include <brio/data_files.hpp>
#include <brio/error.hpp>
#include <brio/maze_format.hpp>
#include <brio/maze_path.hpp>
#include <qcon/error.hpp>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <map>

namespace brio::learning {
namespace {

// on top of the area set: what the whole board needs that an area does not
const std::vector<DefaultChoice> whole_board_choice_list = {
    {"architecture", "single-net",
     "docs/learning.md, The flat learner: the cyberrunner observation holds the plate angles, not the motor "
     "commands, so there is no afterstate model of the actions"},
    {"teacher", "0", "docs/learning.md, The flat learner: the path-following rule's lessons act on an area's task"},
    {"progress-reward", "26",
     "docs/learning.md, The flat learner: the whole path is worth as much as classic's 26 areas' stretches together"},
    {"restart", "off", "as the area set's: one run, no fresh nets"},
    {"alpha", "0.01",
     "study S29: easy, choice seeds 1-2: at the area set's 0.04 no greedy episode reached the goal (0 of 100 each), "
     "at 0.01 15 and 22 of 100"},
    {"keep", "best:3:30",
     "study S29: easy, choice seed 1: the greedy policy comes and goes; the best of the final agent and the 3 best "
     "evaluations' reached the goal in 72 of 100 against the final agent's 15"},
};

constexpr int evaluation_max_steps_default = 9600;

// the recorded fields of a board task: key, value as text, and how the text is read back (false: invalid)
struct BoardField {
  std::string key;
  std::function<std::string()> get;
  std::function<bool(const std::string&)> set;
};

std::vector<BoardField> board_fields(BoardTaskConfig& c) {
  const auto real = [](std::string key, double& v) {
    return BoardField{std::move(key), [&v] { return app::shortest_text(v); },
                      [&v](const std::string& t) {
                        const auto x = app::parse_finite(t);
                        if (x) v = *x;
                        return x.has_value();
                      }};
  };
  std::vector<BoardField> f;
  f.push_back(real("brio.board.control_period", c.control_period));
  f.push_back({"brio.board.observation", [&c] { return std::string(to_string(c.observation)); },
               [&c](const std::string& t) {
                 const auto o = board_observation_from_string(t);
                 if (o) c.observation = *o;
                 return o.has_value();
               }});
  f.push_back({"brio.board.actions", [&c] { return std::string(to_string(c.actions)); },
               [&c](const std::string& t) {
                 const auto a = board_actions_from_string(t);
                 if (a) c.actions = *a;
                 return a.has_value();
               }});
  f.push_back(real("brio.board.action_step_deg", c.action_step_deg));
  f.push_back(real("brio.board.path_point_spacing", c.path_point_spacing));
  f.push_back(real("brio.board.progress_reward", c.progress_reward));
  f.push_back(real("brio.board.hole_reward", c.hole_reward));
  f.push_back(real("brio.board.goal_reward", c.goal_reward));
  f.push_back(real("brio.board.step_reward", c.step_reward));
  f.push_back(real("brio.board.shortcut_jump", c.shortcut_jump));
  f.push_back(real("brio.board.path_reach", c.path_reach));
  f.push_back(real("brio.board.path_back", c.path_back));
  f.push_back(real("brio.board.start_noise", c.start_noise));
  f.push_back({"brio.board.max_steps", [&c] { return std::to_string(c.max_steps); },
               [&c](const std::string& t) {
                 int x = 0;
                 const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
                 if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) return false;
                 c.max_steps = x;
                 return true;
               }});
  return f;
}

// the run's divergence in the learning layer's terms: the trial, the seed and what keeps it finite
InstabilityError diverged(const std::string& what, long long trial, const RunSpec& spec) {
  return InstabilityError("whole board: " + what + " in trial " + std::to_string(trial) + " of seed " +
                          std::to_string(spec.seed) + " (learning rate alpha " +
                          app::shortest_text(spec.agent.learning_rate) + "; a lower alpha keeps it finite)");
}

// an evaluation's agent kept for keep=best
struct Candidate {
  long long after = 0;
  int goals = 0;
  qcon::QconState state;
};

// keep=best: the final agent and the candidates judged on the same fresh episodes; the most goals wins, then the
// latest
void keep_best(WholeBoardResult& r, const std::vector<Candidate>& candidates, const ModelPtr& model,
               const RunSpec& spec, const BoardTaskConfig& task) {
  const std::uint64_t seed = keep_judging_seed(spec.seed);
  const auto goals_of = [&](qcon::QconAgent& agent) {
    int goals = 0;
    for (const auto& e : play_whole_board(model, task, agent, seed, spec.keep_starts)) goals += e.end == BoardEnd::goal;
    return goals;
  };
  r.kept_after = r.trials;
  r.kept_goals = goals_of(*r.agent);
  r.judged.push_back({r.trials, r.kept_goals});
  for (const Candidate& c : candidates) {
    auto agent = std::make_unique<qcon::QconAgent>(r.agent->config(), c.state);
    const int goals = goals_of(*agent);
    r.judged.push_back({c.after, goals});
    if (goals > r.kept_goals || (goals == r.kept_goals && c.after > r.kept_after)) {
      r.kept_after = c.after;
      r.kept_goals = goals;
      r.agent = std::move(agent);
    }
  }
}

}  // namespace

std::vector<DefaultChoice> whole_board_choices() { return whole_board_choice_list; }

RunSpec default_whole_board_spec() {
  RunSpec spec = default_run_spec(TaskKind::area, Learner::lasting);
  for (const DefaultChoice& c : whole_board_choice_list) apply_parameter(spec, c.parameter, c.value);
  spec.agent.state_size = board_cyberrunner_size;
  spec.max_steps = evaluation_max_steps_default;
  spec.evaluate_every = 50;
  spec.evaluation_starts = 5;
  return spec;
}

BoardTaskConfig whole_board_task(const RunSpec& spec, const Maze& maze, int max_steps) {
  BoardTaskConfig c;
  c.control_period = spec.task.action_period;
  c.observation = BoardObservation::cyberrunner;
  c.actions = BoardActions::discrete;
  c.action_step_deg = spec.task.action_step_deg;
  c.hole_reward = spec.task.rewards.hole;
  c.goal_reward = spec.task.rewards.subgoal;
  c.step_reward = spec.task.rewards.step;
  const double length = MazePath(maze.path()).length();
  c.progress_reward = length > 0.0 ? spec.task.rewards.progress / length : 0.0;
  c.max_steps = max_steps;
  c.validate();
  return c;
}

WholeBoardEnvironment::WholeBoardEnvironment(ModelPtr model, const BoardTaskConfig& config)
    : task_(std::move(model), config) {
  const Vec2 field = task_.model()->maze().field();
  half_x_ = field.x() / 2.0;
  half_y_ = field.y() / 2.0;
  pitch_scale_ = std::max(std::abs(task_.model()->mechanism().pitch.upper), 1e-6);
  roll_scale_ = std::max(std::abs(task_.model()->mechanism().roll.upper), 1e-6);
  point_scale_ = board_path_points * config.path_point_spacing;
}

Eigen::VectorXd WholeBoardEnvironment::observed() const {
  Eigen::VectorXd raw(task_.observation_size());
  task_.observe(raw.data());
  if (task_.config().observation != BoardObservation::cyberrunner) return raw;
  Eigen::VectorXd v = raw;
  v[0] = (raw[0] - half_x_) / half_x_;
  v[1] = (raw[1] - half_y_) / half_y_;
  v[2] = raw[2] / 0.5;
  v[3] = raw[3] / 0.5;
  v[4] = raw[4] / pitch_scale_;
  v[5] = raw[5] / roll_scale_;
  for (int k = 6; k < 6 + 2 * board_path_points; ++k) v[k] = raw[k] / point_scale_;
  v[board_cyberrunner_size - 1] = 2.0 * raw[board_cyberrunner_size - 1] - 1.0;
  return v;
}

Eigen::VectorXd WholeBoardEnvironment::reset(qcon::Rng& rng) { return reset_with_seed(rng.next()); }

Eigen::VectorXd WholeBoardEnvironment::reset_with_seed(std::uint64_t seed) {
  task_.reset(seed);
  return observed();
}

qcon::StepResult WholeBoardEnvironment::step(int action) {
  last_ = task_.step(action);
  ++actions_;
  // a cut-off (timeout) is not terminal: the state keeps its value
  return {observed(), last_.reward, last_.terminated(), last_.terminated() ? static_cast<int>(last_.end) : 0};
}

std::string WholeBoardEnvironment::reason_name(int reason) const { return to_string(static_cast<BoardEnd>(reason)); }

WholeBoardResult train_whole_board(const ModelPtr& model, const RunSpec& spec, const BoardTaskConfig& task,
                                   const std::function<void(long long)>& progress) {
  // learning trials are cut off by the trainer at spec.max_steps, before the task's own cut-off
  BoardTaskConfig learning = task;
  learning.max_steps = std::max(task.max_steps, spec.max_steps + 1);
  WholeBoardEnvironment env(model, learning);
  WholeBoardEnvironment evaluation(model, learning);
  qcon::QconConfig agent_config = spec.agent;
  agent_config.state_size = env.state_size();
  agent_config.action_count = env.action_count();
  WholeBoardResult r;
  r.agent = std::make_unique<qcon::QconAgent>(agent_config, spec.seed);
  qcon::TrainerConfig trainer;
  trainer.trials = spec.max_trials;
  trainer.max_steps = spec.max_steps;
  trainer.seed = spec.seed;
  trainer.evaluation.every = spec.evaluate_every;
  trainer.evaluation.starts = std::max(1, spec.evaluation_starts);
  trainer.evaluation.seed = evaluation_seed(spec.seed);
  trainer.evaluation.success = [](const qcon::TrialInfo& play) {
    return play.terminal && static_cast<BoardEnd>(play.reason) == BoardEnd::goal;
  };
  qcon::TrainerCallbacks callbacks;
  std::vector<Candidate> candidates;
  if (spec.keep_candidates > 0) {
    callbacks.on_evaluation = [&](const qcon::EvaluationInfo& e) {
      candidates.push_back({e.after_trials, e.passed, r.agent->state()});
      // the C with the most goals, the latest first on a tie
      std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        return a.goals != b.goals ? a.goals > b.goals : a.after > b.after;
      });
      if (candidates.size() > static_cast<std::size_t>(spec.keep_candidates)) candidates.pop_back();
    };
  }
  callbacks.on_trial = [&](const qcon::TrialInfo& t) {
    r.best_trial_progress = std::max(r.best_trial_progress, env.task().progress());
    if (r.first_goal_trial < 0 && t.terminal && static_cast<BoardEnd>(t.reason) == BoardEnd::goal) {
      r.first_goal_trial = t.trial + 1;
    }
    if (progress) progress(t.trial + 1);
  };
  // nets beyond what an agent file holds have diverged, though their Q values may still be finite
  long long ended = 0;
  bool unsavable = false;
  callbacks.stop = [&](const qcon::TrialInfo& t) {
    ended = t.trial + 1;
    unsavable = !qcon::state_writable(r.agent->state());
    return unsavable;
  };
  qcon::TrainingSummary summary;
  try {
    summary = qcon::train(env, *r.agent, trainer, callbacks, &evaluation);
  } catch (const qcon::Divergence& e) {
    throw diverged(e.what(), ended + 1, spec);
  }
  if (unsavable) throw diverged("the nets' weights are beyond +-1e6 (learning diverged)", ended, spec);
  r.trials = summary.trials;
  r.actions = env.actions();
  r.evaluation_actions = evaluation.actions();
  r.evaluations = summary.evaluations;
  if (spec.keep_candidates > 0) keep_best(r, candidates, model, spec, task);
  return r;
}

std::vector<WholeBoardEpisode> play_whole_board(const ModelPtr& model, const BoardTaskConfig& task,
                                                qcon::QconAgent& agent, std::uint64_t seed, int episodes,
                                                const std::function<void(int)>& finished) {
  WholeBoardEnvironment env(model, task);
  if (agent.config().state_size != env.state_size() || agent.config().action_count != env.action_count()) {
    throw InputError("agent", "its nets take " + std::to_string(agent.config().state_size) + " inputs and " +
                                  std::to_string(agent.config().action_count) + " actions, the whole board " +
                                  std::to_string(env.state_size()) + " and " + std::to_string(env.action_count()));
  }
  std::vector<WholeBoardEpisode> out;
  for (int k = 0; k < episodes; ++k) {
    Eigen::VectorXd s = env.reset_with_seed(seed + static_cast<std::uint64_t>(k));
    WholeBoardEpisode e;
    while (!env.task().ended()) {
      s = env.step(agent.greedy(s)).state;
      if (env.last_step().hole >= 0) e.hole = env.last_step().hole;
    }
    e.end = env.task().end();
    e.steps = env.task().steps();
    e.time_s = e.steps * task.control_period;
    e.progress = env.task().progress();
    out.push_back(e);
    if (finished) finished(k + 1);
  }
  return out;
}

WholeBoardSummary summarise(const std::vector<WholeBoardEpisode>& episodes) {
  WholeBoardSummary s;
  double total = 0.0;
  for (const WholeBoardEpisode& e : episodes) {
    ++s.episodes;
    s.mean_progress += (e.progress - s.mean_progress) / s.episodes;
    switch (e.end) {
      case BoardEnd::goal:
        if (s.goals == 0 || e.time_s < s.best_goal_time_s) s.best_goal_time_s = e.time_s;
        ++s.goals;
        total += e.time_s;
        break;
      case BoardEnd::shortcut: ++s.shortcuts; break;
      case BoardEnd::hole:
        ++s.holes;
        ++s.by_hole[e.hole + 1];
        break;
      case BoardEnd::timeout: ++s.timeouts; break;
      default: ++s.other; break;
    }
  }
  if (s.goals) s.mean_goal_time_s = total / s.goals;
  return s;
}

qcon::AgentMetadata whole_board_metadata(const BoardTaskConfig& task) {
  BoardTaskConfig c = task;
  qcon::AgentMetadata out;
  for (const BoardField& f : board_fields(c)) out.emplace_back(f.key, f.get());
  return out;
}

std::optional<BoardTaskConfig> whole_board_from_metadata(const qcon::AgentMetadata& metadata,
                                                         const std::string& source) {
  std::map<std::string, std::string> values;
  for (const auto& [k, v] : metadata) {
    if (k.rfind("brio.board.", 0) == 0) values[k] = v;
  }
  if (values.empty()) return std::nullopt;
  BoardTaskConfig c;
  for (const BoardField& f : board_fields(c)) {
    const auto it = values.find(f.key);
    if (it == values.end()) throw InputError("", source + ": the board task record lacks '" + f.key + "'");
    if (!f.set(it->second)) {
      throw InputError("",
                       source + ": the board task record's '" + f.key + "' has the invalid value '" + it->second + "'");
    }
  }
  try {
    c.validate();
  } catch (const brio::Error& e) {
    throw InputError("", source + ": the board task record holds a value the task refuses: " + e.what());
  }
  return c;
}

std::optional<ReplayWholeBoard> load_replay_whole_board(const std::filesystem::path& path,
                                                        const std::optional<std::string>& maze) {
  if (qcon::load_agent_file_kind(path) != qcon::AgentFileKind::qcon) return std::nullopt;
  qcon::AgentFile file = qcon::load_agent_file(path);
  const std::optional<BoardTaskConfig> task = whole_board_from_metadata(file.metadata, path.string());
  if (!task) return std::nullopt;
  const std::optional<TaskRecord> record = from_metadata(file.metadata, path.string());
  if (!record) throw InputError("agent", path.string() + ": a board task without a brio task record");
  ReplayWholeBoard out{std::move(file.agent), nullptr, *task, {}};
  const Maze m = load_maze_by_name(maze.value_or(record->spec.maze));
  if (maze_hash(m) != record->maze_hash) {
    const std::string what = path.string() + ": the maze '" + maze.value_or(record->spec.maze) + "' (" + m.name() +
                             ", hash " + maze_hash(m) + ") is not the one the agent was trained on ('" +
                             record->maze_name + "', hash " + record->maze_hash + ")";
    if (!maze) throw InputError("recorded maze", what);
    out.warnings.push_back(what + ": playing on it as asked");
  }
  if (m.path().size() < 2 || !m.goal()) {
    throw InputError("maze", "maze '" + m.name() + "' has no marked path and goal to play to");
  }
  out.model = make_model(m, record->mechanism, record->spec.physics);
  return out;
}

}  // namespace brio::learning
