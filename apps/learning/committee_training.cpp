#include "committee_training.hpp"

#include "board_play.hpp"
#include "parameters.hpp"
#include "usage_error.hpp"

#include <brio/data_files.hpp>
#include <qcon/agent_file.hpp>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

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
    r.lo = Eigen::Vector2d(k * (a.min - field_centre));
    r.hi = Eigen::Vector2d(k * (a.max - field_centre));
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

CommitteeRun train_committee(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec, int jobs,
                             const std::function<void(long long, long long)>& progress, int handover_rounds) {
  const int n = static_cast<int>(maze.areas().size());
  if (n == 0) throw app::UsageError("--all-areas: maze '" + maze.name() + "' has no areas (brio maze regions)");
  if (handover_rounds < 0) throw app::UsageError("--handover-rounds: expected 0 or more");
  std::vector<RunResult> results(static_cast<std::size_t>(n));
  std::vector<std::vector<TaskStart>> handed(static_cast<std::size_t>(n));  // the starts each area is handed
  std::vector<long long> done(static_cast<std::size_t>(n), 0);
  std::mutex mutex;
  std::exception_ptr failure;
  const long long total = static_cast<long long>(n) * spec.max_trials * (1 + handover_rounds);
  const ModelPtr model = make_run_model(maze, urdf_mechanism, spec);
  RunSpec whole = spec;
  whole.task.area = -1;
  // one round: the areas asked for trained from scratch, jobs at a time, with the states they were handed among
  // their starts
  auto round = [&](int number, const std::vector<bool>& train) {
    std::atomic<int> next{0};
    auto worker = [&] {
      for (int k = next++; k < n; k = next++) {
        if (!train[static_cast<std::size_t>(k)]) continue;
        try {
          RunSpec s = spec;
          s.task.area = k;
          s.task.handed_over = handed[static_cast<std::size_t>(k)];
          // each round's retraining from a fresh seed, so that one unlucky seed does not fail an area every round
          s.seed = area_seed(spec.seed, k) + static_cast<std::uint64_t>(number) * static_cast<std::uint64_t>(n);
          RunResult r = run_training(maze, urdf_mechanism, s, [&](long long trial) {
            if (!progress) return;
            std::lock_guard<std::mutex> lock(mutex);
            done[static_cast<std::size_t>(k)] = number * spec.max_trials + trial;
            long long sum = 0;
            for (long long d : done) sum += d;
            progress(sum, total);
          });
          std::lock_guard<std::mutex> lock(mutex);
          results[static_cast<std::size_t>(k)] = std::move(r);
        } catch (...) {
          std::lock_guard<std::mutex> lock(mutex);
          if (!failure) failure = std::current_exception();
          next = n;
        }
      }
    };
    std::vector<std::thread> threads;
    for (int t = 0; t < std::max(1, std::min(jobs, n)); ++t) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
  };
  // the committee as it stands plays the board: where it loses the ball, and the states every area took control
  // in, kept as starts for its next retraining
  auto play = [&](std::uint64_t number) {
    std::vector<qcon::QconAgent> agents;
    for (auto& r : results) agents.push_back(*r.agent);
    BoardPlayConfig config;
    config.seed = area_seed(spec.seed, n) ^ 0x4a4d0e7a4a4d0e7aull ^ number;
    const qcon::Committee committee(std::move(agents), area_regions(maze, whole.task));
    const std::vector<BoardEpisode> episodes = play_board(model, whole, committee, config, handover_episodes);
    for (const BoardEpisode& e : episodes) {
      for (std::size_t i = 0; i < e.areas.size(); ++i) {
        const TaskStart& t = e.taken[i];
        if (ball_fits(maze, t.position, spec.physics.ball_radius)) {
          handed[static_cast<std::size_t>(e.areas[i])].push_back(t);
        }
      }
    }
    return summarise(episodes, n);
  };
  // areas that took control of the ball and did not all pass it on through their subgoal
  const auto losing = [n](const BoardSummary& s) {
    std::vector<bool> lost(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < lost.size(); ++k) lost[k] = s.area_passed[k] < s.area_entered[k];
    return lost;
  };
  const auto pass_rate = [](const BoardSummary& s, std::size_t k) {
    return s.area_entered[k] > 0 ? static_cast<double>(s.area_passed[k]) / s.area_entered[k] : -1.0;
  };
  round(0, std::vector<bool>(static_cast<std::size_t>(n), true));
  if (handover_rounds > 0) {
    // each round retrains, from scratch, the areas that lost the ball, with the states they took control in as half
    // of their starts, and keeps a retrained area only if it then passes on at least as large a share of the
    // episodes it takes control in
    BoardSummary now = play(0);
    for (int number = 1; number <= handover_rounds; ++number) {
      const std::vector<bool> lost = losing(now);
      if (std::none_of(lost.begin(), lost.end(), [](bool b) { return b; })) break;
      const std::vector<RunResult> before = results;
      round(number, lost);
      const BoardSummary after = play(static_cast<std::uint64_t>(number) * 2 - 1);
      bool reverted = false;
      for (std::size_t k = 0; k < lost.size(); ++k) {
        if (lost[k] && pass_rate(after, k) < std::max(0.0, pass_rate(now, k))) {
          results[k] = before[k];
          reverted = true;
        }
      }
      now = reverted ? play(static_cast<std::uint64_t>(number) * 2) : after;
    }
  }
  std::vector<qcon::QconAgent> agents;
  for (auto& r : results) agents.push_back(std::move(*r.agent));
  qcon::Committee committee(std::move(agents), area_regions(maze, whole.task));
  return {std::move(results), std::move(committee)};
}

void save_trained_committee(const std::filesystem::path& path, const qcon::Committee& committee,
                            const TaskRecord& record) {
  qcon::save_committee(committee, path, to_metadata(record));
}

ReplayCommittee load_replay_committee(const std::filesystem::path& path, const ReplayOverrides& overrides) {
  if (qcon::load_agent_file_kind(path) != qcon::AgentFileKind::committee) {
    throw app::UsageError(path.string() +
                          ": one QCON agent, not a committee; play it on its own area with brio eval, or train a "
                          "committee with brio train --all-areas");
  }
  qcon::CommitteeFile file = qcon::load_committee_file(path);
  const std::optional<TaskRecord> record = from_metadata(file.metadata, path.string());
  if (!record) throw app::UsageError(path.string() + ": a committee without a brio task record: its board is unknown");
  ReplayCommittee out{std::move(file.committee), record->spec, nullptr, {}};
  BoardMechanism mechanism = record->mechanism;
  if (overrides.maze) out.spec.maze = *overrides.maze;
  if (!overrides.urdf.empty()) mechanism = load_board_mechanism(overrides.urdf);
  const std::optional<double> recorded_servo = out.spec.servo_rate;
  apply_settings(out.spec, overrides.settings);
  out.spec.task.area = -1;
  const Maze maze = load_maze_by_name(out.spec.maze);
  if (maze_hash(maze) != record->maze_hash) {
    const std::string what = path.string() + ": the maze '" + out.spec.maze + "' (" + maze.name() + ", hash " +
                             maze_hash(maze) + ") is not the one the committee was trained on ('" + record->maze_name +
                             "', hash " + record->maze_hash + ")";
    if (!overrides.maze) throw app::UsageError(what + "; pass --maze to play it on this maze anyway");
    out.warnings.push_back(what + ": playing on it as asked");
  }
  if (out.spec.servo_rate != recorded_servo || !overrides.urdf.empty()) {
    mechanism = with_servo_rate(mechanism, out.spec.servo_rate);
  }
  out.model = make_model(maze, mechanism, out.spec.physics);
  return out;
}

}  // namespace brio::learning
