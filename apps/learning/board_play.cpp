#include "board_play.hpp"

#include "work_pool.hpp"

#include <brio/error.hpp>
#include <brio/maze_areas.hpp>
#include <brio/path_follower.hpp>
#include <qcon/selection.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>

namespace brio::learning {

BoardPlay::BoardPlay(ModelPtr model, const RunSpec& spec, std::optional<qcon::Committee> committee,
                     const BoardPlayConfig& config)
    : model_(std::move(model)),
      spec_(spec),
      committee_(std::move(committee)),
      config_(config),
      noise_(config.seed),
      progress_(MazePath(model_->maze().path())),
      tracker_(model_->maze(), config.shortcut) {
  // the committee's QCONs see what they were trained on; the whole field itself has no stretch of path
  inputs_ = spec_.task.inputs;
  spec_.task.area = -1;
  spec_.task.random_start = false;
  spec_.task.inputs = StateInputs::thesis;
  if (config_.max_actions < 1) throw Error("play: max_actions must be >= 1");
  if (!std::isfinite(config_.start_noise) || config_.start_noise < 0.0 || config_.start_noise > 0.1) {
    throw Error("play: start_noise must be in [0, 0.1] m");
  }
  const MazePath path(model_->maze().path());
  for (const Area& a : model_->maze().areas()) {
    const auto along = area_stretch(path, a);
    subgoal_along_.push_back(along ? along->second : path.nearest(a.subgoal));
    stretches_.push_back(along);
  }
  if (committee_) {
    TaskConfig trained = spec.task;
    trained.inputs = inputs_;
    const int inputs = LearningTask::input_count_for(trained);
    if (committee_->state_size() != inputs ||
        committee_->action_count() != static_cast<int>(LearningTask::actions.size())) {
      throw Error("play: the committee's agents take " + std::to_string(committee_->state_size()) + " inputs and " +
                  std::to_string(committee_->action_count()) + " actions; the labyrinth task with inputs=" +
                  to_string(inputs_) + " has " + std::to_string(inputs) + " and 4");
    }
    if (inputs_ == StateInputs::path) {
      for (std::size_t k = 0; k < stretches_.size(); ++k) {
        if (!stretches_[k]) {
          throw Error("play: the committee sees path inputs, but area " + model_->maze().areas()[k].name +
                      " of maze '" + model_->maze().name() + "' has no stretch of path");
        }
      }
    }
    observation_.resize(inputs);
    if (committee_->regions().size() != model_->maze().areas().size()) {
      throw Error("play: the committee has " + std::to_string(committee_->regions().size()) + " areas, the maze '" +
                  model_->maze().name() + "' " + std::to_string(model_->maze().areas().size()));
    }
  }
  begin();
}

EpisodeStart draw_episode_start(const Maze& maze, double ball_radius, double start_noise, qcon::Rng& noise) {
  EpisodeStart out;
  out.position = maze.start();
  for (int attempt = 0; attempt < 100; ++attempt) {
    const double u = 1.0 - noise.uniform(), v = noise.uniform();
    const double r = std::sqrt(-2.0 * std::log(u)) * start_noise;
    const Vec2 p = maze.start() + r * Vec2(std::cos(2.0 * std::numbers::pi * v), std::sin(2.0 * std::numbers::pi * v));
    bool free = true;
    for (const Wall& w : maze.walls()) free = free && distance_to_wall(w, p) >= ball_radius;
    for (const Hole& h : maze.holes()) free = free && (p - h.centre).norm() > h.radius + ball_radius;
    free = free && p.x() >= ball_radius && p.y() >= ball_radius && p.x() <= maze.field().x() - ball_radius &&
           p.y() <= maze.field().y() - ball_radius;
    if (free) {
      out.position = p;
      break;
    }
  }
  out.reset_seed = noise.next();
  return out;
}

void BoardPlay::begin() {
  // the start: the maze's, moved by Gaussian noise (Box-Muller from the episodes' generator), kept free
  begin(draw_episode_start(model_->maze(), spec_.physics.ball_radius, config_.start_noise, noise_),
        episode_number_ + 1);
}

void BoardPlay::begin(const EpisodeStart& from, int number) {
  episode_number_ = number;
  const Vec2 start = from.position;
  TaskConfig t = spec_.task;
  t.start = start;
  task_ = std::make_unique<LearningTask>(model_, t);
  state_ = task_->reset(from.reset_seed);
  progress_.reset();
  progress_.update(start);
  tracker_.reset(start);
  episode_ = BoardEpisode{};
  if (committee_) episode_.area_time_s.assign(model_->maze().areas().size(), 0.0);
  ended_ = false;
  area_ = committee_ ? 0 : -1;
  if (committee_) take_control(0);
  chosen_ = -1;
  q_ = {};
}

const Eigen::VectorXd& BoardPlay::observation(int area) {
  observation_.head(LearningTask::state_size) =
      Eigen::Map<const Eigen::VectorXd>(state_.data(), LearningTask::state_size);
  if (inputs_ == StateInputs::path) {
    // the area's path inputs, its stretch's nearest point taken from the ball's progress along the whole path
    const auto& stretch = *stretches_[static_cast<std::size_t>(area)];
    const double along = std::clamp(progress_.current(), stretch.first, stretch.second);
    const auto p = task_->simulation().ball().position;
    const PathInputs in =
        path_inputs(model_->maze(), progress_.path(), stretch, along, Vec2(p.x(), p.y()), spec_.task.state_scale);
    observation_.tail(static_cast<Eigen::Index>(in.size())) =
        Eigen::Map<const Eigen::VectorXd>(in.data(), static_cast<Eigen::Index>(in.size()));
  }
  return observation_;
}

void BoardPlay::choose_area() {
  const Maze& maze = model_->maze();
  const int n = static_cast<int>(maze.areas().size());
  const auto p = task_->simulation().ball().position;
  const Vec2 ball(p.x(), p.y());
  const Eigen::VectorXd& s = observation(area_);
  int next = area_;
  // at its subgoal (within its radius, or past it along the path, as the area's task counts it) an area hands over
  // to the next; elsewhere the area the ball is in, nearest in order
  const Vec2& subgoal = maze.areas()[static_cast<std::size_t>(area_)].subgoal;
  const bool at_subgoal = reaches_subgoal(spec_.task, task_->simulation(), subgoal,
                                          progress_.current() >= subgoal_along_[static_cast<std::size_t>(area_)]);
  if (area_ + 1 < n && at_subgoal && next_area_takes(maze, spec_.task, area_, ball, spec_.physics.ball_radius)) {
    episode_.passed.push_back(area_);
    next = area_ + 1;
  } else if (spec_.task.wall_hold > 0.0 &&
             area_holds(maze, maze.areas()[static_cast<std::size_t>(area_)], ball, spec_.physics.ball_radius,
                        spec_.task.leave_margin, spec_.task.wall_hold)) {
    // a ball pressed against a wall just beyond the area's rectangle stays with it, as in its training
    next = area_;
  } else {
    next = committee_->select_from(s, area_).value_or(area_);
  }
  if (next != area_) take_control(next);
  area_ = next;
}

void BoardPlay::take_control(int area) {
  const Simulation& sim = task_->simulation();
  const BallOnBoard b = sim.ball();
  episode_.areas.push_back(area);
  episode_.taken.push_back({Vec2(b.position.x(), b.position.y()), Vec2(b.velocity.x(), b.velocity.y()),
                            sim.state().roll_command, sim.state().pitch_command});
}

bool BoardPlay::step() {
  if (ended_) return false;
  if (committee_) {
    choose_area();
    const Eigen::VectorXd& s = observation(area_);
    const Eigen::VectorXd q = committee_->q_values_by(area_, s);
    for (std::size_t a = 0; a < q_.size(); ++a) q_[a] = q[static_cast<Eigen::Index>(a)];
    // the greedy action of those Q values, as greedy_by would choose it, without evaluating the nets again
    chosen_ = qcon::select_greedy(q);
  } else {
    chosen_ = follow_path(*task_, model_->maze(), state_);
  }
  const TaskStep st = task_->step(chosen_);
  state_ = st.state;
  ++episode_.actions;
  const auto p = task_->simulation().ball().position;
  episode_.progress = progress_.update({p.x(), p.y()});
  episode_.time_s = episode_.actions * spec_.task.action_period;
  if (committee_) episode_.area_time_s[static_cast<std::size_t>(area_)] += spec_.task.action_period;
  episode_.shortcut = tracker_.update({p.x(), p.y()}, st.end == TaskEnd::subgoal).shortcut;
  if (episode_.shortcut) {
    episode_.end = TaskEnd::none;
    ended_ = true;
  } else if (st.end != TaskEnd::none || episode_.actions >= config_.max_actions) {
    episode_.end = st.end;
    episode_.hole = st.hole;
    if (st.end == TaskEnd::subgoal) {
      episode_.progress = 1.0;
      if (committee_) episode_.passed.push_back(area_);
    }
    ended_ = true;
  }
  return !ended_;
}

std::vector<BoardEpisode> play_board(ModelPtr model, const RunSpec& spec, std::optional<qcon::Committee> committee,
                                     const BoardPlayConfig& config, int episodes, int jobs, const BoardStepHook& step,
                                     const std::function<void(int)>& done) {
  // the starts in order, as one play beginning episode after episode draws them
  std::vector<EpisodeStart> starts;
  qcon::Rng noise(config.seed);
  for (int e = 0; e < episodes; ++e) {
    starts.push_back(draw_episode_start(model->maze(), spec.physics.ball_radius, config.start_noise, noise));
  }
  std::vector<BoardEpisode> out(static_cast<std::size_t>(std::max(episodes, 0)));
  // one play per thread, begun anew for each of its episodes
  std::vector<std::optional<BoardPlay>> plays(static_cast<std::size_t>(std::max(jobs, 1)));
  int finished = 0;
  std::mutex mutex;
  parallel_for(out.size(), jobs, [&](std::size_t e, int thread) {
    std::optional<BoardPlay>& play = plays[static_cast<std::size_t>(thread)];
    if (!play) play.emplace(model, spec, committee, config);
    play->begin(starts[e], static_cast<int>(e) + 1);
    bool going = true;
    while (going) {
      going = play->step();
      if (step) step(static_cast<int>(e), *play);
    }
    std::lock_guard<std::mutex> lock(mutex);
    out[e] = play->episode();
    if (done) done(++finished);
  });
  return out;
}

BoardSummary summarise(const std::vector<BoardEpisode>& episodes, int areas) {
  BoardSummary s;
  s.episodes = static_cast<int>(episodes.size());
  s.area_entered.assign(static_cast<std::size_t>(std::max(areas, 0)), 0);
  s.area_passed.assign(s.area_entered.size(), 0);
  s.area_mean_time_s.assign(s.area_entered.size(), 0.0);
  std::map<int, int> holes;
  double time_sum = 0.0, progress_sum = 0.0;
  for (const BoardEpisode& e : episodes) {
    progress_sum += e.progress;
    if (e.shortcut) {
      ++s.shortcuts;
    } else if (e.end == TaskEnd::subgoal) {
      ++s.goals;
      time_sum += e.time_s;
      s.best_goal_time_s = s.goals == 1 ? e.time_s : std::min(s.best_goal_time_s, e.time_s);
    } else if (e.end == TaskEnd::hole) {
      ++holes[e.hole];
    } else if (e.end == TaskEnd::none) {
      ++s.timeouts;
    } else {
      ++s.other_ends;
    }
    std::vector<bool> entered(s.area_entered.size(), false), passed(s.area_entered.size(), false);
    for (int a : e.areas) {
      if (a >= 0 && a < areas) entered[static_cast<std::size_t>(a)] = true;
    }
    for (int a : e.passed) {
      if (a >= 0 && a < areas) passed[static_cast<std::size_t>(a)] = true;
    }
    for (std::size_t a = 0; a < entered.size(); ++a) {
      s.area_entered[a] += entered[a] ? 1 : 0;
      s.area_passed[a] += passed[a] ? 1 : 0;
      if (a < e.area_time_s.size()) s.area_mean_time_s[a] += e.area_time_s[a];
    }
  }
  for (std::size_t a = 0; a < s.area_mean_time_s.size(); ++a) {
    if (s.area_entered[a] > 0) s.area_mean_time_s[a] /= s.area_entered[a];
  }
  if (s.episodes > 0) {
    s.success_rate = static_cast<double>(s.goals) / s.episodes;
    s.mean_progress = progress_sum / s.episodes;
  }
  if (s.goals > 0) s.mean_goal_time_s = time_sum / s.goals;
  for (const auto& [hole, count] : holes) s.holes.emplace_back(hole, count);
  std::stable_sort(s.holes.begin(), s.holes.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return s;
}

}  // namespace brio::learning
