#include "gym_environment.hpp"

#include "default_sets.hpp"
#include "learning_errors.hpp"
#include "parameters.hpp"
#include "text_values.hpp"

#include <brio/data_files.hpp>
#include <brio/error.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace brio::learning {
namespace {

// the parameters that set the board's physics and mechanism; the learners' and the areas' own mean nothing there
const std::set<std::string, std::less<>> board_settings{"servo", "rolling", "step", "max-step"};

std::string setting_name(const std::string& setting) { return setting.substr(0, setting.find('=')); }

}  // namespace

GymEnvironment::GymEnvironment(const GymSpec& spec) {
  const BoardMechanism urdf = load_board_mechanism(resolve_mechanism_path(spec.urdf));
  if (spec.task == GymTask::board) {
    if (spec.evaluation) throw InputError("evaluation", "the board has one start; evaluation starts are for areas");
    for (const std::string& s : spec.settings) {
      if (!board_settings.contains(setting_name(s))) {
        throw InputError(setting_name(s), "the board task takes only servo, rolling, step and max-step settings");
      }
    }
    spec_ = default_run_spec(TaskKind::board);
    spec_.maze = spec.maze.empty() ? "classic" : spec.maze;
    apply_settings(spec_, spec.settings);
    // the control period in whole physics steps: the time step shortened to divide it unless it was set
    if (!sets_parameter(spec.settings, "step")) {
      try {
        spec_.physics = with_steps_dividing(spec_.physics, spec.board.control_period);
      } catch (const Error& e) {
        throw InputError("control_period", e.what());
      }
    }
    model_ = make_run_model(load_maze_by_name(spec_.maze), urdf, spec_);
    BoardTaskConfig config = spec.board;
    if (spec.max_episode_steps) config.max_steps = *spec.max_episode_steps;
    board_ = std::make_unique<BoardTask>(model_, config);
    observation_size_ = board_->observation_size();
    discrete_ = config.actions == BoardActions::discrete;
    max_steps_ = config.max_steps;
    std::tie(low_, high_) = board_->observation_bounds();
    return;
  }
  const bool area = spec.task == GymTask::area;
  spec_ = default_run_spec(area ? TaskKind::area : TaskKind::two_holes);
  spec_.maze = !spec.maze.empty() ? spec.maze : area ? "classic" : "two-holes";
  spec_.task.area = area ? spec.area : -1;
  if (area && spec.area < 0)
    throw InputError("area", "expected an area index of 0 or more, got " + std::to_string(spec.area));
  apply_settings(spec_, spec.settings);
  if (spec.max_episode_steps) {
    spec_.max_steps = *spec.max_episode_steps;
    validate_run_limits(spec_);
  }
  const Maze maze = load_maze_by_name(spec_.maze);
  require_area(maze, spec_.task.area);
  resolve_inputs(spec_, maze, false);
  if (spec.evaluation) spec_.task = evaluation_task(spec_);
  model_ = make_run_model(maze, urdf, spec_);
  set_up_task();
}

GymEnvironment::GymEnvironment(RunSpec spec, ModelPtr model) : spec_(std::move(spec)), model_(std::move(model)) {
  set_up_task();
}

void GymEnvironment::set_up_task() {
  task_ = std::make_unique<LearningTask>(model_, spec_.task);
  observation_size_ = task_->input_count();
  discrete_ = true;
  max_steps_ = spec_.max_steps;
  std::tie(low_, high_) = task_->observation_bounds();
}

double GymEnvironment::control_period() const noexcept {
  return board_ ? board_->config().control_period : task_->config().action_period;
}

void GymEnvironment::reset(std::optional<std::uint64_t> seed, double* obs) {
  if (seed) episodes_ = qcon::Rng(*seed);
  const std::uint64_t episode_seed = episodes_.next();
  steps_ = 0;
  needs_reset_ = false;
  if (board_) {
    board_->reset(episode_seed);
    board_->observe(obs);
    return;
  }
  write_task_observation(task_->reset(episode_seed), obs);
}

GymStep GymEnvironment::step(const double* action, double* obs) {
  if (needs_reset_) {
    throw InputError("action", steps_ == 0 ? "step before the first reset: call reset() first"
                                           : "step after the episode ended: call reset() first");
  }
  GymStep out;
  if (const auto problem = action_problem(action)) throw InputError("action", *problem);
  if (discrete_) {
    const double a = action[0];
    if (board_) {
      const BoardStep st = board_->step(static_cast<int>(a));
      out = {st.reward, st.terminated(), st.truncated(), to_string(st.end), st.hole};
    } else {
      const TaskStep st = task_->step(static_cast<int>(a));
      out = {st.reward, st.end != TaskEnd::none, false, to_string(st.end), st.hole};
      write_task_observation(st.state, obs);
    }
  } else {
    const BoardStep st = board_->step(action[0], action[1]);
    out = {st.reward, st.terminated(), st.truncated(), to_string(st.end), st.hole};
  }
  ++steps_;
  if (!out.terminated && steps_ >= max_steps_) {
    out.truncated = true;
    if (out.end == "none") out.end = "timeout";
  }
  needs_reset_ = out.terminated || out.truncated;
  if (board_) board_->observe(obs);
  return out;
}

std::optional<std::string> GymEnvironment::action_problem(const double* action) const {
  if (discrete_) {
    const double a = action[0];
    if (!(a >= 0.0 && a <= 3.0) || a != std::floor(a))
      return "expected a whole number 0 to 3, got " + app::shortest_text(a);
    return std::nullopt;
  }
  for (int k = 0; k < 2; ++k) {
    if (!(action[k] >= -1.0 && action[k] <= 1.0)) {
      return "expected rate commands in [-1, 1], got " + app::shortest_text(action[k]) + " at index " +
             std::to_string(k);
    }
  }
  return std::nullopt;
}

void GymEnvironment::write_task_observation(const TaskState& s, double* obs) const {
  std::copy(s.begin(), s.end(), obs);
  if (task_->config().inputs == StateInputs::path) {
    const PathInputs& p = task_->observed_path_inputs();
    std::copy(p.begin(), p.end(), obs + LearningTask::state_size);
  }
}

std::array<double, 6> GymEnvironment::ball_state() const {
  const Simulation& sim = simulation();
  const BallOnBoard b = sim.ball();
  return {b.position.x(), b.position.y(), b.velocity.x(), b.velocity.y(), sim.state().pitch, sim.state().roll};
}

double GymEnvironment::progress() const noexcept { return board_ ? board_->progress() : 0.0; }

const Simulation& GymEnvironment::simulation() const { return board_ ? board_->simulation() : task_->simulation(); }

GymVectorEnvironment::GymVectorEnvironment(const GymSpec& spec, int count, int threads) {
  if (count < 1 || count > 65536) {
    throw InputError("num_envs", "expected 1 to 65536 environments, got " + std::to_string(count));
  }
  envs_.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) envs_.push_back(std::make_unique<GymEnvironment>(spec));
  threads_ = std::min(threads_for(threads), count);
  // the calling thread steps one share itself; the pool's threads the others
  if (threads_ > 1) pool_ = std::make_unique<WorkPool>(threads_ - 1);
}

void GymVectorEnvironment::reset(const std::vector<std::uint64_t>* seeds, double* obs) {
  if (seeds && seeds->size() != envs_.size()) {
    throw InputError("seed",
                     "expected " + std::to_string(envs_.size()) + " seeds, got " + std::to_string(seeds->size()));
  }
  const auto n = static_cast<std::size_t>(envs_.front()->observation_size());
  for (std::size_t i = 0; i < envs_.size(); ++i) {
    envs_[i]->reset(seeds ? std::optional<std::uint64_t>((*seeds)[i]) : std::nullopt, obs + i * n);
  }
}

void GymVectorEnvironment::step(const double* actions, double* obs, double* rewards, bool* terminated, bool* truncated,
                                double* final_obs, std::vector<GymStep>& steps) {
  const std::size_t count = envs_.size();
  const auto n = static_cast<std::size_t>(envs_.front()->observation_size());
  const auto m = static_cast<std::size_t>(envs_.front()->action_size());
  // every action checked first, so that a bad one steps no environment
  for (std::size_t i = 0; i < count; ++i) {
    if (const auto problem = envs_[i]->action_problem(actions + i * m)) {
      throw InputError("actions", "environment " + std::to_string(i) + ": " + *problem);
    }
  }
  steps.resize(count);
  auto run = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      GymEnvironment& env = *envs_[i];
      const GymStep st = env.step(actions + i * m, obs + i * n);
      steps[i] = st;
      rewards[i] = st.reward;
      terminated[i] = st.terminated;
      truncated[i] = st.truncated;
      if (st.terminated || st.truncated) {
        std::copy(obs + i * n, obs + (i + 1) * n, final_obs + i * n);
        env.reset(std::nullopt, obs + i * n);
      }
    }
  };
  const auto share = [&](int t) { return count * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads_); };
  for (int t = 1; t < threads_; ++t) {
    pool_->submit([&, t](int) { run(share(t), share(t + 1)); });
  }
  std::exception_ptr failure;
  try {
    run(0, share(1));
  } catch (...) {
    failure = std::current_exception();
  }
  if (pool_) pool_->wait();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace brio::learning
