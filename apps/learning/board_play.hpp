#pragma once
// playing a whole board from its start to its goal: a committee of area QCONs (the area the ball is in in charge,
// handing over at each subgoal) or the path-following rule, one action at a time (viewers) or whole episodes
// (brio play), with the game's own score: how far along the marked path the ball came

#include "run_spec.hpp"

#include <brio/learning_task.hpp>
#include <brio/maze_path.hpp>
#include <qcon/committee.hpp>
#include <qcon/random.hpp>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace brio::learning {

// how the episodes of a whole-board play are set up
struct BoardPlayConfig {
  std::uint64_t seed = 1;      // seeds the episodes' start noise
  double start_noise = 0.001;  // standard deviation of the start position along each axis (m)
  int max_actions = 4800;      // actions before an episode is cut off (4800 at 50 ms: 240 s; classic's committee
                               // takes about 63 s, docs/results.md section S12)
  ShortcutRule shortcut;       // an action whose path point jumps more than shortcut.jump ahead ends the episode as
                               // a shortcut (CyberRunner's 0.057 m, per action whatever the action period)
};

// one start-to-goal episode
struct BoardEpisode {
  TaskEnd end = TaskEnd::none;      // subgoal: the goal was reached; none: cut off at max_actions or a shortcut
  bool shortcut = false;            // ended by a shortcut (config.shortcut): not a success, whatever came after
  int hole = -1;                    // the hole it ended in (0-based), -1 if none
  int actions = 0;                  // actions taken
  double time_s = 0.0;              // simulated time to the end (s)
  double progress = 0.0;            // the farthest point reached along the path, as a fraction of its length
  std::vector<int> areas;           // the areas that took control, in order (committee plays)
  std::vector<TaskStart> taken;     // the ball and motor commands as each of them took control
  std::vector<int> passed;          // the areas left through their subgoal (the last: through the goal)
  std::vector<double> area_time_s;  // per area of the maze: simulated time it was in control (s; committee plays)
};

// where an episode starts: the ball's position on the board (m, board frame) and the seed of its reset
struct EpisodeStart {
  Vec2 position = Vec2::Zero();
  std::uint64_t reset_seed = 0;
};

// the next episode's start from the episodes' generator: maze's start moved by Gaussian noise of standard deviation
// start_noise (m) per axis, kept where a ball of radius ball_radius (m) is free (else the start itself)
EpisodeStart draw_episode_start(const Maze& maze, double ball_radius, double start_noise, qcon::Rng& noise);

// one play of a whole board, action by action
class BoardPlay {
public:
  // plays model's board under spec's task (the whole field) with committee, or with the path-following rule when
  // committee is empty, its first episode begun; throws brio::Error when the committee does not fit the task
  BoardPlay(ModelPtr model, const RunSpec& spec, std::optional<qcon::Committee> committee,
            const BoardPlayConfig& config);
  // starts the next episode from the maze's start, moved by the start noise
  void begin();
  // starts episode number (1-based) from start, as begin() would have for that episode
  void begin(const EpisodeStart& start, int number);
  // takes one action; false once the episode has ended (goal, hole, off the board, max_actions)
  bool step();
  bool ended() const noexcept { return ended_; }
  // 1-based number of the current episode
  int episode_number() const noexcept { return episode_number_; }
  // the episode so far
  const BoardEpisode& episode() const noexcept { return episode_; }
  // the area in charge (-1 for the path-following rule)
  int active_area() const noexcept { return area_; }
  // the Q values the active area's QCON gave the last state, and the action taken
  const std::array<double, 4>& q_values() const noexcept { return q_; }
  int chosen_action() const noexcept { return chosen_; }
  const LearningTask& task() const { return *task_; }
  const RunSpec& spec() const noexcept { return spec_; }
  const BoardPlayConfig& config() const noexcept { return config_; }
  bool plays_committee() const noexcept { return committee_.has_value(); }

private:
  void choose_area();
  void take_control(int area);
  // what area's QCON sees now: the state in the committee's frame, then that area's path inputs if it takes them
  const Eigen::VectorXd& observation(int area);

  ModelPtr model_;
  RunSpec spec_;
  std::optional<qcon::Committee> committee_;
  BoardPlayConfig config_;
  qcon::Rng noise_;
  std::unique_ptr<LearningTask> task_;
  PathProgress progress_;
  PathTracker tracker_;                // the shortcut rule's path point
  std::vector<double> subgoal_along_;  // arc length (m) of each area's subgoal along the path
  std::vector<std::optional<std::pair<double, double>>> stretches_;  // each area's stretch of path (m)
  StateInputs inputs_ = StateInputs::thesis;                         // what the committee's QCONs see
  TaskState state_{};
  Eigen::VectorXd observation_;
  BoardEpisode episode_;
  int episode_number_ = 0;
  bool ended_ = true;
  int area_ = -1;
  std::array<double, 4> q_{};
  int chosen_ = -1;
};

// called after every action of episode (0-based) with its play, from the thread playing it
using BoardStepHook = std::function<void(int episode, const BoardPlay& play)>;

// plays episodes whole, jobs at a time (each episode the same whatever jobs: its start is drawn in order first);
// step, if given, sees every action, and done(episodes finished) is called as they finish (under a lock)
std::vector<BoardEpisode> play_board(ModelPtr model, const RunSpec& spec, std::optional<qcon::Committee> committee,
                                     const BoardPlayConfig& config, int episodes, int jobs = 1,
                                     const BoardStepHook& step = {}, const std::function<void(int)>& done = {});

// over the episodes: successes, times, the holes that caught the ball, and each area's record
struct BoardSummary {
  int episodes = 0;
  int goals = 0;
  double success_rate = 0.0;
  double mean_goal_time_s = 0.0;  // over the episodes that reached the goal (0 when none)
  double best_goal_time_s = 0.0;
  double mean_progress = 0.0;
  std::vector<std::pair<int, int>> holes;  // (hole, episodes it ended), most first
  std::vector<int> area_entered;           // per area: episodes in which it took control
  std::vector<int> area_passed;            // per area: episodes in which the ball left it through its subgoal
  std::vector<double> area_mean_time_s;    // per area: mean time in control over the episodes it entered (s)
  int timeouts = 0;
  int shortcuts = 0;   // episodes ended by a shortcut
  int other_ends = 0;  // off the board or unstable
};
BoardSummary summarise(const std::vector<BoardEpisode>& episodes, int areas);

}  // namespace brio::learning
