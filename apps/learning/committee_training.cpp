#include "committee_training.hpp"

#include "board_play.hpp"
#include "labyrinth_environment.hpp"
#include "parallel_for.hpp"
#include "parameters.hpp"
#include "usage_error.hpp"

#include <brio/data_files.hpp>
#include <qcon/agent_file.hpp>
#include <qcon/episode.hpp>
#include <qcon/random.hpp>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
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
  task.handover_check = nullptr;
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

CommitteeRun train_committee(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                             const CommitteeOptions& options,
                             const std::function<void(long long, long long)>& progress) {
  const int n = static_cast<int>(maze.areas().size());
  const int jobs = options.jobs, handover_rounds = options.handover_rounds, seeds = options.area_seeds;
  const bool check_handovers = options.check_handovers;
  if (n == 0) throw app::UsageError("--all-areas: maze '" + maze.name() + "' has no areas (brio maze regions)");
  if (handover_rounds < 0) throw app::UsageError("--handover-rounds: expected 0 or more");
  if (options.polish_rounds < 0 || options.polish_rounds > 100) {
    throw app::UsageError("--polish-rounds: expected 0 to 100");
  }
  if (seeds < 1 || seeds > 100) throw app::UsageError("--area-seeds: expected 1 to 100");
  if (options.handover_check_actions < 1 || options.handover_check_actions > 100000) {
    throw app::UsageError("--handover-check-actions: expected 1 to 100000");
  }
  if (options.play_actions < 1 || options.play_actions > 1000000) {
    throw app::UsageError("--handover-play-actions: expected 1 to 1000000");
  }
  std::vector<RunResult> results(static_cast<std::size_t>(n));
  std::vector<std::vector<TaskStart>> handed(static_cast<std::size_t>(n));  // the starts each area is handed
  long long trials_done = 0;
  std::mutex mutex;
  std::exception_ptr failure;
  // trials the bar runs to: every area once (twice when hand-overs are checked), then every round's retraining
  const long long total =
      static_cast<long long>(n) * seeds * spec.max_trials * ((check_handovers ? 2 : 1) + handover_rounds);
  const ModelPtr model = make_run_model(maze, urdf_mechanism, spec);
  RunSpec whole = spec;
  whole.task.area = -1;
  // the spec area k trains with in round number: a fresh seed each round (so that one unlucky seed does not fail an
  // area every round), the states it was handed among its starts
  auto area_spec = [&](int k, int number) {
    RunSpec s = spec;
    s.task.area = k;
    s.task.handed_over = handed[static_cast<std::size_t>(k)];
    s.seed = area_seed(spec.seed, k) + static_cast<std::uint64_t>(number) * static_cast<std::uint64_t>(n);
    return s;
  };
  // the test of area k's hand-overs by the next area's policy, when hand-overs are checked and that policy passed
  // its last evaluation (a weak one would fail every area before it)
  auto with_check = [&](RunSpec s) {
    const int k = s.task.area;
    if (!check_handovers || k + 1 >= n || !results[static_cast<std::size_t>(k) + 1].agent) return s;
    const RunResult& after = results[static_cast<std::size_t>(k) + 1];
    RunSpec next = spec;
    next.task.area = k + 1;
    if (agent_passes(next, after))
      s.task.handover_check = successor_check(model, next, *after.agent, options.handover_check_actions);
    return s;
  };
  // one seed's run of a spec: candidate j of its seeds, judged on the area's fresh starts when there are several
  auto train_seed = [&](const RunSpec& base, int j) {
    RunSpec s = base;
    s.seed = base.seed + static_cast<std::uint64_t>(j) * area_seed_stride;
    long long last = 0;
    RunResult r = run_training(maze, urdf_mechanism, s, [&](long long trial) {
      if (!progress) return;
      std::lock_guard<std::mutex> lock(mutex);
      trials_done += trial - last;
      last = trial;
      progress(std::min(trials_done, total), total);
    });
    if (seeds > 1) {
      LabyrinthEnvironment judge(model, evaluation_task(s));
      r.seed_successes = fresh_successes(judge, s, *r.agent, area_seed_starts, keep_judging_seed(base.seed));
      r.actions += judge.actions();
      r.physics_steps += static_cast<long long>(judge.task().simulation().solver_steps());
    }
    return r;
  };
  // of one spec's seed runs (in seed order), run chosen, counting the work of all and listing every seed tried
  auto keep_run = [&](std::vector<RunResult>& out, std::size_t chosen) {
    long long actions = 0, steps = 0;
    std::vector<std::pair<std::uint64_t, int>> tried;
    for (const RunResult& r : out) {
      actions += r.actions;
      steps += r.physics_steps;
      if (seeds > 1) tried.emplace_back(r.seed, r.seed_successes);
    }
    out[chosen].actions = actions;
    out[chosen].physics_steps = steps;
    out[chosen].seed_candidates = std::move(tried);
    return std::move(out[chosen]);
  };
  // of one spec's seed runs, the most successful on the area's fresh starts (the first on a tie)
  auto pick = [&](std::vector<RunResult>& out) {
    std::size_t chosen = 0;
    for (std::size_t j = 1; j < out.size(); ++j) {
      if (out[j].seed_successes > out[chosen].seed_successes) chosen = j;
    }
    return keep_run(out, chosen);
  };
  // every spec's seed runs from scratch, jobs runs at a time, in spec then seed order
  auto train_candidates = [&](const std::vector<RunSpec>& specs) {
    const auto per = static_cast<std::size_t>(seeds);
    std::vector<RunResult> out(specs.size() * per);
    parallel_for(out.size(), jobs, [&](std::size_t i, int) {
      RunResult r = train_seed(specs[i / per], static_cast<int>(i % per));
      std::lock_guard<std::mutex> lock(mutex);
      out[i] = std::move(r);
    });
    return out;
  };
  // every spec trained from its seeds, the picked run of each in the order of the specs
  auto train_all = [&](const std::vector<RunSpec>& specs) {
    const auto per = static_cast<std::size_t>(seeds);
    std::vector<RunResult> out = train_candidates(specs);
    std::vector<RunResult> best;
    for (std::size_t i = 0; i < specs.size(); ++i) {
      std::vector<RunResult> runs(std::make_move_iterator(out.begin() + static_cast<std::ptrdiff_t>(i * per)),
                                  std::make_move_iterator(out.begin() + static_cast<std::ptrdiff_t>((i + 1) * per)));
      best.push_back(pick(runs));
    }
    return best;
  };
  // one round: the areas asked for trained from scratch
  auto round = [&](int number, const std::vector<bool>& train) {
    std::vector<RunSpec> specs;
    for (int k = 0; k < n; ++k) {
      if (train[static_cast<std::size_t>(k)]) specs.push_back(with_check(area_spec(k, number)));
    }
    std::vector<RunResult> trained = train_all(specs);
    for (std::size_t i = 0; i < specs.size(); ++i) {
      results[static_cast<std::size_t>(specs[i].task.area)] = std::move(trained[i]);
    }
  };
  // the committee as it stands plays the board
  auto play_episodes = [&](std::uint64_t number) {
    std::vector<qcon::QconAgent> agents;
    for (auto& r : results) agents.push_back(*r.agent);
    BoardPlayConfig config;
    config.seed = area_seed(spec.seed, n) ^ 0x4a4d0e7a4a4d0e7aull ^ number;
    config.max_actions = options.play_actions;
    const qcon::Committee committee(std::move(agents), area_regions(maze, whole.task));
    return play_board(model, whole, committee, config, handover_episodes, jobs);
  };
  // the states every area took control in during a play, kept as starts for its next retraining
  auto keep_handed = [&](const std::vector<BoardEpisode>& episodes) {
    for (const BoardEpisode& e : episodes) {
      for (std::size_t i = 0; i < e.areas.size(); ++i) {
        const TaskStart& t = e.taken[i];
        if (ball_fits(maze, t.position, spec.physics.ball_radius)) {
          handed[static_cast<std::size_t>(e.areas[i])].push_back(t);
        }
      }
    }
  };
  // a play of the committee as it stands: where it loses the ball, its hand-over states kept
  auto play = [&](std::uint64_t number) {
    const std::vector<BoardEpisode> episodes = play_episodes(number);
    keep_handed(episodes);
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
  // wall seconds since the last call
  auto lap = [last = std::chrono::steady_clock::now()]() mutable {
    const auto t = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(t - last).count();
    last = t;
    return s;
  };
  if (check_handovers) {
    // every area trains with the test of its hand-overs by the next area's policy, and the tested run is kept if it
    // passed its last evaluation, else the area's untested run. Area k's tested runs need area k + 1's kept QCON,
    // so they form a chain from the last area to the first and go first; the untested runs are needed only for the
    // last area, for an area whose successor is not tested, and for a tested run that failed, and they fill the
    // cores meanwhile, nearest the chain first. The results are those of the areas one after another.
    struct Job {
      int area;
      bool tested;
      int seed;
    };
    const auto count = static_cast<std::size_t>(n);
    std::vector<std::vector<RunResult>> plain_runs(count, std::vector<RunResult>(static_cast<std::size_t>(seeds)));
    std::vector<std::vector<RunResult>> tested_runs = plain_runs;
    std::vector<RunSpec> tested_specs(count);
    // runs still to come per area; for the tested ones -1 while it is not known whether the area is tested
    std::vector<int> plain_left(count, seeds), tested_left(count, -1);
    // whether an area's untested runs are known to be needed, its tested runs' pick, and whether it is kept
    std::vector<bool> plain_needed(count, false), kept(count, false);
    std::vector<std::optional<RunResult>> tested_pick(count);
    tested_left[count - 1] = 0;
    tested_specs[count - 1] = area_spec(n - 1, 0);
    // runs known to be needed, and untested runs that may be
    std::deque<Job> needed, spare;
    for (int k = n - 1; k >= 0; --k) {
      for (int j = 0; j < seeds; ++j) spare.push_back({k, false, j});
    }
    int finished = 0;
    std::condition_variable wake;
    // with the lock held: area k's untested runs not yet started move to the needed ones
    auto need_plain = [&](int k) {
      if (plain_needed[static_cast<std::size_t>(k)]) return;
      plain_needed[static_cast<std::size_t>(k)] = true;
      const auto moved =
          std::stable_partition(spare.begin(), spare.end(), [k](const Job& job) { return job.area != k; });
      needed.insert(needed.begin(), moved, spare.end());
      spare.erase(moved, spare.end());
    };
    // with the lock held: area k is kept once the runs it needs are in, and then area k - 1's tested runs can start
    auto settle = [&](int k) {
      for (; k >= 0; --k) {
        const auto a = static_cast<std::size_t>(k);
        if (kept[a] || tested_left[a] != 0) return;
        if (tested_specs[a].task.handover_check && !plain_needed[a]) {
          if (!tested_pick[a]) tested_pick[a] = pick(tested_runs[a]);
          if (agent_passes(tested_specs[a], *tested_pick[a])) {
            results[a] = std::move(*tested_pick[a]);
          } else {
            need_plain(k);
          }
        } else {
          need_plain(k);
        }
        if (plain_needed[a]) {
          if (plain_left[a] != 0) return;
          results[a] = pick(plain_runs[a]);
        }
        // the untested runs of a kept tested area are not needed: those not started are dropped
        std::erase_if(spare, [k](const Job& job) { return job.area == k; });
        kept[a] = true;
        ++finished;
        if (k == 0) return;
        tested_specs[a - 1] = with_check(area_spec(k - 1, 0));
        if (tested_specs[a - 1].task.handover_check) {
          tested_left[a - 1] = seeds;
          for (int j = seeds - 1; j >= 0; --j) needed.push_front({k - 1, true, j});
          return;
        }
        tested_left[a - 1] = 0;
      }
    };
    settle(n - 1);
    auto worker = [&] {
      std::unique_lock<std::mutex> lock(mutex);
      for (;;) {
        wake.wait(lock, [&] { return !needed.empty() || !spare.empty() || finished == n || failure; });
        if (failure || finished == n) return;
        std::deque<Job>& from = needed.empty() ? spare : needed;
        const Job job = from.front();
        from.pop_front();
        const auto a = static_cast<std::size_t>(job.area);
        const RunSpec run_spec = job.tested ? tested_specs[a] : area_spec(job.area, 0);
        lock.unlock();
        RunResult r;
        try {
          r = train_seed(run_spec, job.seed);
        } catch (...) {
          lock.lock();
          if (!failure) failure = std::current_exception();
          wake.notify_all();
          return;
        }
        lock.lock();
        (job.tested ? tested_runs : plain_runs)[a][static_cast<std::size_t>(job.seed)] = std::move(r);
        --(job.tested ? tested_left : plain_left)[a];
        settle(job.area);
        wake.notify_all();
      }
    };
    std::vector<std::thread> threads;
    for (int t = 0; t < std::max(1, jobs); ++t) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
  } else {
    round(0, std::vector<bool>(static_cast<std::size_t>(n), true));
  }
  std::vector<HandoverRound> rounds;
  int kept_round = 0;
  // polish rounds follow the hand-over rounds: none without them
  const int polish_rounds = handover_rounds > 0 ? options.polish_rounds : 0;
  if (handover_rounds + polish_rounds > 0) {
    // each round retrains, from scratch, the areas that lost the ball, with the states they took control in as half
    // of their starts, and keeps a retrained area only if it then passes on at least as large a share of the
    // episodes it takes control in; a round can still hand the next areas balls they lose, so the committee kept
    // is the one of the round that reached the goal most often, and (from best) every round starts from it.
    // Polish rounds follow: each retrains only the area that loses the most balls in the best committee's play,
    // and the committee it makes is kept only if it reaches the goal more often
    const double first_training = lap();
    BoardSummary now = play(0);
    rounds.push_back({0, -1, {}, {}, now.goals, now.mean_progress, false, {}, first_training, lap()});
    std::vector<RunResult> best = results;
    BoardSummary best_play = now;
    int from = 0;
    for (int number = 1; number <= handover_rounds + polish_rounds; ++number) {
      const bool polish = number > handover_rounds;
      if ((polish || options.rounds_from_best) && from != kept_round) {
        results = best;
        now = best_play;
        from = kept_round;
      }
      std::vector<bool> lost = losing(now);
      if (std::none_of(lost.begin(), lost.end(), [](bool b) { return b; })) break;
      std::size_t worst = 0;
      if (polish) {
        // the area that lost the most balls (the first on a tie)
        for (std::size_t k = 1; k < lost.size(); ++k) {
          const int dropped = now.area_entered[k] - now.area_passed[k];
          if (dropped > now.area_entered[worst] - now.area_passed[worst]) worst = k;
        }
        lost.assign(lost.size(), false);
        lost[worst] = true;
      }
      const std::vector<RunResult> before = results;
      HandoverRound record{number, from, {}, {}, 0, 0.0, polish, {}, 0.0, 0.0};
      BoardSummary after;
      lap();
      if (polish && options.polish_pick_board && seeds > 1) {
        // every seed's run of the worst area plays the board in the committee (the same episodes for each), and
        // the one reaching the goal most often (then the most progress; the first on a tie) is kept
        std::vector<RunResult> candidates = train_candidates({with_check(area_spec(static_cast<int>(worst), number))});
        record.train_seconds = lap();
        std::vector<BoardEpisode> chosen_episodes;
        std::size_t chosen = 0;
        for (std::size_t j = 0; j < candidates.size(); ++j) {
          results[worst] = candidates[j];
          std::vector<BoardEpisode> episodes = play_episodes(static_cast<std::uint64_t>(number) * 2 - 1);
          const BoardSummary tried = summarise(episodes, n);
          record.candidate_goals.push_back(tried.goals);
          if (j == 0 || tried.goals > after.goals ||
              (tried.goals == after.goals && tried.mean_progress > after.mean_progress)) {
            after = tried;
            chosen = j;
            chosen_episodes = std::move(episodes);
          }
        }
        results[worst] = keep_run(candidates, chosen);
        // the kept committee's hand-over states, as a round's play keeps them
        keep_handed(chosen_episodes);
      } else {
        round(number, lost);
        record.train_seconds = lap();
        after = play(static_cast<std::uint64_t>(number) * 2 - 1);
      }
      for (std::size_t k = 0; k < lost.size(); ++k) {
        if (!lost[k]) continue;
        record.retrained.push_back(static_cast<int>(k));
        if (!polish && pass_rate(after, k) < std::max(0.0, pass_rate(now, k))) {
          results[k] = before[k];
          record.reverted.push_back(static_cast<int>(k));
        }
      }
      now = record.reverted.empty() ? after : play(static_cast<std::uint64_t>(number) * 2);
      record.play_seconds = lap();
      record.goals = now.goals;
      record.mean_progress = now.mean_progress;
      from = number;
      const HandoverRound& kept = rounds[static_cast<std::size_t>(kept_round)];
      if (record.goals > kept.goals || (record.goals == kept.goals && record.mean_progress > kept.mean_progress)) {
        kept_round = number;
        best = results;
        best_play = now;
      }
      rounds.push_back(std::move(record));
    }
    results = std::move(best);
  }
  std::vector<qcon::QconAgent> agents;
  for (auto& r : results) agents.push_back(std::move(*r.agent));
  qcon::Committee committee(std::move(agents), area_regions(maze, whole.task));
  return {std::move(results), std::move(committee), std::move(rounds), kept_round};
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
