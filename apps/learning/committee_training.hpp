#pragma once
// the whole labyrinth as the thesis split it: one QCON per area of the maze, each trained on its own (in parallel),
// put together as a qcon::Committee whose regions are the areas and whose members each see the state in their own
// area's frame; saved as one committee file with its task record, and loaded back for play

#include "board_play.hpp"
#include "run_spec.hpp"
#include "task_record.hpp"
#include "training.hpp"

#include <brio/maze.hpp>
#include <qcon/committee.hpp>

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace brio::learning {

// the seed area k's QCON trains with, from the run's seed
std::uint64_t area_seed(std::uint64_t seed, int area) noexcept;

// the committee's regions for maze's areas: boxes over the state's position (dims 0 and 1) in the frame of the
// whole field (task.area = -1), each with the origin that turns that state into the area's own
std::vector<qcon::Region> area_regions(const Maze& maze, const TaskConfig& task);

// one whole-board play of the hand-over rounds: the committee as it stood after round number (0: the first
// training), the round whose committee it started from, the areas it trained again and those of them it put
// back, and how the committee played
struct HandoverRound {
  int number = 0;
  int from = -1;                       // the round whose committee this one retrained (-1 for round 0)
  std::vector<int> retrained{};        // areas (0-based) trained again in this round
  std::vector<int> reverted{};         // of those, the areas whose previous QCON was put back
  int goals = 0;                       // of handover_episodes episodes
  double mean_progress = 0.0;          // along the path, as a fraction of its length
  bool polish = false;                 // a polish round: the best committee's worst area alone trained again
  bool speed = false;                  // a speed round: the best committee's slowest area alone trained again
  std::vector<int> candidate_goals{};  // polish rounds picking by the board: each seed's run's goals, in seed order;
                                       // speed rounds: the old and the new committee's goals on the same episodes
  std::vector<double> candidate_mean_goal_time_s{};  // speed rounds: their mean times to the goal there (s)
  double train_seconds = 0.0;  // wall time of the round's training (round 0: the first training), s
  double play_seconds = 0.0;   // wall time of the round's plays of the board, s
};

// every area trained: the runs in area order, the committee of their agents, the hand-over rounds' plays and the
// round whose committee was kept (the one with the most goals, then the most progress; the earliest on a tie)
struct CommitteeRun {
  std::vector<RunResult> areas;
  qcon::Committee committee;
  std::vector<HandoverRound> rounds;
  int kept_round = 0;
  BoardSummary kept_play;  // the kept round's handover_episodes plays of the board (none without rounds)
};

// an area that is weak in the committee: it lost balls it took in the kept committee's plays, or its last greedy
// evaluation passed fewer than the stable measure's share
struct WeakArea {
  int area = 0;
  int took = 0;  // of the kept play's episodes, those in which it took control of the ball
  int lost = 0;  // of those, the ones it did not pass on through its subgoal
  int evaluation_successes = 0;
  int evaluation_starts = 0;
};
// the weak areas of run, in area order (spec: the committee's spec, for the success of an area's plays)
std::vector<WeakArea> weak_areas(const CommitteeRun& run, const RunSpec& spec);

// whole-board episodes each hand-over round plays to find where the committee loses the ball
inline constexpr int handover_episodes = 100;

// with several seeds per area (--area-seeds K), the fresh greedy plays each seed's agent is judged on (the same
// starts for all of an area's seeds), and the seed of candidate j of a run of seed s: s + j * area_seed_stride
inline constexpr int area_seed_starts = 30;
inline constexpr std::uint64_t area_seed_stride = 0x9e3779b97f4a7c15ull;

// actions the next area's policy must keep the ball out of holes and in its area for, from a hand-over state,
// unless asked otherwise (--handover-check-actions)
inline constexpr int default_handover_check_actions = 20;

// how train_committee trains: areas at a time, hand-over rounds, whether hand-overs are checked, seeds per area
struct CommitteeOptions {
  int jobs = 1;
  int handover_rounds = 6;  // 3 until 2026-12-17 (docs/results.md section S13)
  bool check_handovers = true;
  int area_seeds = 1;
  int handover_check_actions = default_handover_check_actions;
  int play_actions = BoardPlayConfig{}.max_actions;  // the cut-off of the hand-over rounds' whole-board episodes
  int polish_rounds = 8;  // after the hand-over rounds (none without them): the best committee's worst area retrained
                          // alone (docs/results.md section S15)
  bool rounds_from_best = false;   // each round retrains the best committee so far, not the last (section S15)
  bool polish_pick_board = false;  // with area_seeds > 1: a polish round keeps the seed whose committee plays best,
                                   // not the one the area's own fresh starts favour
  int speed_rounds = 0;  // after those, if every judged episode reached the goal: the slowest area retrained alone,
                         // kept when the board then loses no goal and is faster (docs/results.md section S27)
};

// throws InputError for the first field of options out of its range, its input the field's name
// ("polish_rounds") and its detail what it expects ("expected 0 to 100"); the front end names its flag
void validate(const CommitteeOptions& options);

// trains one QCON per area of maze under spec (its task.area ignored), jobs areas at a time (with area_seeds K > 1,
// K runs of each area from seeds of their own, the one whose agent succeeds from the most of area_seed_starts fresh
// starts kept, the first on a tie); then, up to handover_rounds times, the committee plays handover_episodes episodes of the whole board, every area that took
// the ball and did not pass all of it on trains again from scratch with the states it took control in so far as
// half of its starts, and a retrained area is kept only if it then passes on at least as large a share; the
// committee kept is that of the round whose play reached the goal most often, and with rounds_from_best every round
// retrains that committee rather than the last round's (docs/learning.md, "Hand-over rounds");
// progress(done, total) is called with the trials done. The result does not depend on jobs.
CommitteeRun train_committee(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                             const CommitteeOptions& options,
                             const std::function<void(long long, long long)>& progress);

// a test of the states the area before successor hands the ball over in: successor's agent plays greedily from
// there under successor's task (without a check of its own) for up to actions actions, and the test passes unless
// the ball falls into a hole or leaves the area or the board in that time (reaching successor's subgoal passes)
std::function<bool(const TaskStart&)> successor_check(const ModelPtr& model, const RunSpec& successor,
                                                      const qcon::QconAgent& agent, int actions);

// the whole-board episodes a committee is judged on when several are trained (brio train --committees)
inline constexpr int judging_episodes = 100;

// a committee's play of judging_episodes episodes of the whole board (each cut off after max_actions) from start
// noise of its own (seeded by spec.seed, apart from brio play's and the hand-over rounds'), to choose among
// committees by goals, then progress; jobs episodes at a time
BoardSummary judge_committee(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                             const qcon::Committee& committee, int max_actions = BoardPlayConfig{}.max_actions,
                             int jobs = 1);

// writes the committee with the task record of the whole board (task.area = -1) atomically
void save_trained_committee(const std::filesystem::path& path, const qcon::Committee& committee,
                            const TaskRecord& record);

// a committee ready to play the whole board: the committee, the spec (task over the whole field), the model
struct ReplayCommittee {
  qcon::Committee committee;
  RunSpec spec;
  ModelPtr model;
  std::vector<std::string> warnings;
};

// whether path holds a committee (brio train --all-areas) rather than one agent; throws as qcon's readers do
bool is_committee_file(const std::filesystem::path& path);

// loads a committee file written by save_trained_committee; refuses (InputError) a single agent, a file without a
// task record, and a maze that is not the recorded one (unless overrides.maze asks for it)
ReplayCommittee load_replay_committee(const std::filesystem::path& path, const ReplayOverrides& overrides);

}  // namespace brio::learning
