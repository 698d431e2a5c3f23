#include "committee_training.hpp"

#include "board_play.hpp"
#include "committee_stages.hpp"
#include "labyrinth_environment.hpp"
#include "parameters.hpp"
#include "learning_errors.hpp"

#include <brio/data_files.hpp>
#include <brio/error.hpp>
#include <qcon/agent_file.hpp>
#include <qcon/episode.hpp>
#include <qcon/random.hpp>

#include <algorithm>
#include <optional>

namespace brio::learning {

std::uint64_t area_seed(std::uint64_t seed, int area) noexcept { return seed + static_cast<std::uint64_t>(area); }

std::vector<qcon::Region> area_regions(const Maze& maze, const TaskConfig& task) {
  const double k = task.state_scale;
  const Vec2 field_centre = maze.field() / 2.0;
  std::vector<qcon::Region> regions;
  for (std::size_t i = 0; i < maze.areas().size(); ++i) {
    const Area& a = maze.areas()[i];
    qcon::Region r;
    r.name = a.name;
    r.kind = qcon::RegionKind::box;
    r.dims = {0, 1};
    // as far as the area's task keeps the ball (its leave margin), so that play hands over where training ended
    const Vec2 margin(task.leave_margin, task.leave_margin);
    r.lo = Eigen::Vector2d(k * (a.min - margin - field_centre));
    r.hi = Eigen::Vector2d(k * (a.max + margin - field_centre));
    // later areas win where areas overlap (a plain select); play hands over along the order (select_from)
    r.priority = static_cast<int>(i);
    const Vec2 shift = k * ((a.min + a.max) / 2.0 - field_centre);
    r.origin = Eigen::VectorXd::Zero(LearningTask::input_count_for(task));
    r.origin[0] = shift.x();
    r.origin[1] = shift.y();
    regions.push_back(std::move(r));
  }
  return regions;
}

std::function<bool(const TaskStart&)> successor_check(const ModelPtr& model, const RunSpec& successor,
                                                      const qcon::QconAgent& agent, int actions) {
  TaskConfig task = successor.task;
  task.random_start = true;
  task.handed_over_share = 1.0;
  const double radius = successor.physics.ball_radius;
  return [model, task, greedy = qcon::QconAgent(agent), radius, actions](const TaskStart& there) mutable {
    // a ball pressed into a wall (contacts overlap a little) cannot be set down there: not tested, it passes
    if (!ball_fits(model->maze(), there.position, radius)) return true;
    TaskConfig t = task;
    t.handed_over = {there};
    LabyrinthEnvironment env(model, t);
    qcon::Rng starts(0x5eed0f5acc3550ull);
    const qcon::TrialInfo play = qcon::play_greedy(env, greedy, actions, starts);
    return !play.terminal || static_cast<TaskEnd>(play.reason) == TaskEnd::subgoal;
  };
}

void validate(const CommitteeOptions& o) {
  const auto require = [](bool ok, const char* field, const char* expected) {
    if (!ok) throw InputError(field, expected);
  };
  require(o.handover_rounds >= 0, "handover_rounds", "expected 0 or more");
  require(o.polish_rounds >= 0 && o.polish_rounds <= 100, "polish_rounds", "expected 0 to 100");
  require(o.speed_rounds >= 0 && o.speed_rounds <= 100, "speed_rounds", "expected 0 to 100");
  require(o.area_seeds >= 1 && o.area_seeds <= 100, "area_seeds", "expected 1 to 100");
  require(o.handover_check_actions >= 1 && o.handover_check_actions <= 100000, "handover_check_actions",
          "expected 1 to 100000");
  require(o.play_actions >= 1 && o.play_actions <= 1000000, "play_actions", "expected 1 to 1000000");
}

CommitteeRun train_committee(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                             const CommitteeOptions& options,
                             const std::function<void(long long, long long)>& progress) {
  if (maze.areas().empty()) throw brio::Error("maze '" + maze.name() + "' has no areas to train a committee on");
  validate(options);
  AreaTrainer trainer(maze, urdf_mechanism, spec, options, progress);
  Lap lap;
  std::vector<RunResult> first = first_training(trainer);
  CommitteeSoFar c = improve_by_rounds(trainer, std::move(first), lap);
  std::vector<qcon::QconAgent> agents;
  for (auto& r : c.areas) agents.push_back(std::move(*r.agent));
  qcon::Committee committee = trainer.committee_of(std::move(agents));
  return {std::move(c.areas), std::move(committee), std::move(c.rounds), c.kept_round, std::move(c.best_play)};
}

std::vector<WeakArea> weak_areas(const CommitteeRun& run, const RunSpec& spec) {
  std::vector<WeakArea> weak;
  const BoardSummary& play = run.kept_play;
  for (std::size_t k = 0; k < run.areas.size(); ++k) {
    RunSpec area = spec;
    area.task.area = static_cast<int>(k);
    WeakArea w{static_cast<int>(k), 0, 0, last_evaluation_successes(area, run.areas[k]),
               static_cast<int>(run.areas[k].last_evaluation.size())};
    if (k < play.area_entered.size()) {
      w.took = play.area_entered[k];
      w.lost = play.area_entered[k] - play.area_passed[k];
    }
    // the stable measure's share: stable_pass of evaluation_starts
    const bool evaluation_short = static_cast<long long>(w.evaluation_successes) * spec.evaluation_starts <
                                  static_cast<long long>(spec.stable_pass) * w.evaluation_starts;
    if (w.lost > 0 || evaluation_short) weak.push_back(w);
  }
  return weak;
}

BoardSummary judge_committee(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                             const qcon::Committee& committee, int max_actions, int jobs) {
  RunSpec whole = spec;
  whole.task.area = -1;
  BoardPlayConfig config;
  config.seed = spec.seed ^ 0x6a09e667f3bcc909ull;
  config.max_actions = max_actions;
  const std::vector<BoardEpisode> episodes =
      play_board(make_run_model(maze, urdf_mechanism, spec), whole, committee, config, judging_episodes, jobs);
  return summarise(episodes, static_cast<int>(maze.areas().size()));
}

void save_trained_committee(const std::filesystem::path& path, const qcon::Committee& committee,
                            const TaskRecord& record) {
  qcon::save_committee(committee, path, to_metadata(record));
}

bool is_committee_file(const std::filesystem::path& path) {
  return qcon::load_agent_file_kind(path) == qcon::AgentFileKind::committee;
}

ReplayCommittee load_replay_committee(const std::filesystem::path& path, const ReplayOverrides& overrides) {
  if (qcon::load_agent_file_kind(path) != qcon::AgentFileKind::committee) {
    throw InputError("committee", path.string() + ": one QCON agent, not a committee");
  }
  qcon::CommitteeFile file = qcon::load_committee_file(path);
  const std::optional<TaskRecord> record = from_metadata(file.metadata, path.string());
  if (!record)
    throw InputError("committee record",
                     path.string() + ": a committee without a brio task record: its board is unknown");
  ReplayCommittee out{std::move(file.committee), record->spec, nullptr, {}};
  BoardMechanism mechanism = record->mechanism;
  if (overrides.maze) out.spec.maze = *overrides.maze;
  if (!overrides.urdf.empty()) mechanism = load_board_mechanism(resolve_mechanism_path(overrides.urdf));
  const std::optional<double> recorded_servo = out.spec.servo_rate;
  apply_settings(out.spec, overrides.settings);
  out.spec.task.area = -1;
  const Maze maze = load_maze_by_name(out.spec.maze);
  if (maze_hash(maze) != record->maze_hash) {
    const std::string what = path.string() + ": the maze '" + out.spec.maze + "' (" + maze.name() + ", hash " +
                             maze_hash(maze) + ") is not the one the committee was trained on ('" + record->maze_name +
                             "', hash " + record->maze_hash + ")";
    if (!overrides.maze) throw InputError("recorded maze", what);
    out.warnings.push_back(what + ": playing on it as asked");
  }
  if (out.spec.servo_rate != recorded_servo || !overrides.urdf.empty()) {
    mechanism = with_servo_rate(mechanism, out.spec.servo_rate);
  }
  out.model = make_model(maze, mechanism, out.spec.physics);
  return out;
}

}  // namespace brio::learning
