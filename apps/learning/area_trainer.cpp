#include "committee_stages.hpp"

#include "labyrinth_environment.hpp"
#include "work_pool.hpp"

#include <algorithm>
#include <iterator>

namespace brio::learning {

AreaTrainer::AreaTrainer(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                         const CommitteeOptions& options, const std::function<void(long long, long long)>& progress)
    : maze_(maze),
      mechanism_(urdf_mechanism),
      spec_(spec),
      options_(options),
      progress_(progress),
      areas_(static_cast<int>(maze.areas().size())),
      model_(make_run_model(maze, urdf_mechanism, spec)),
      whole_(spec) {
  whole_.task.area = -1;
  // trials the bar runs to: every area once (twice when hand-overs are checked), then every round's retraining
  total_ = static_cast<long long>(areas_) * options.area_seeds * spec.max_trials *
           ((options.check_handovers ? 2 : 1) + options.handover_rounds);
}

RunSpec AreaTrainer::area_spec(int k, int number, const std::vector<std::vector<TaskStart>>& handed) const {
  RunSpec s = spec_;
  s.task.area = k;
  s.task.handed_over = handed[static_cast<std::size_t>(k)];
  s.seed = area_seed(spec_.seed, k) + static_cast<std::uint64_t>(number) * static_cast<std::uint64_t>(areas_);
  return s;
}

RunSpec AreaTrainer::with_check(RunSpec s, const std::vector<RunResult>& areas) const {
  const int k = s.task.area;
  if (!options_.check_handovers || k + 1 >= areas_ || !areas[static_cast<std::size_t>(k) + 1].agent) return s;
  const RunResult& after = areas[static_cast<std::size_t>(k) + 1];
  RunSpec next = spec_;
  next.task.area = k + 1;
  if (agent_passes(next, after)) {
    s.handover_check = successor_check(model_, next, *after.agent, options_.handover_check_actions);
  }
  return s;
}

RunResult AreaTrainer::train_seed(const RunSpec& base, int j) {
  RunSpec s = base;
  s.seed = base.seed + static_cast<std::uint64_t>(j) * area_seed_stride;
  long long last = 0;
  RunResult r = run_training(maze_, mechanism_, s, [&](long long trial) {
    if (!progress_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    done_ += trial - last;
    last = trial;
    progress_(std::min(done_, total_), total_);
  });
  if (options_.area_seeds > 1) {
    LabyrinthEnvironment judge(model_, evaluation_task(s), s.handover_check);
    r.seed_successes = fresh_successes(judge, s, *r.agent, area_seed_starts, keep_judging_seed(base.seed));
    r.actions += judge.actions();
    r.physics_steps += static_cast<long long>(judge.task().simulation().solver_steps());
  }
  return r;
}

RunResult AreaTrainer::keep_run(std::vector<RunResult>& runs, std::size_t chosen) const {
  long long actions = 0, steps = 0;
  std::vector<std::pair<std::uint64_t, int>> tried;
  for (const RunResult& r : runs) {
    actions += r.actions;
    steps += r.physics_steps;
    if (options_.area_seeds > 1) tried.emplace_back(r.seed, r.seed_successes);
  }
  runs[chosen].actions = actions;
  runs[chosen].physics_steps = steps;
  runs[chosen].seed_candidates = std::move(tried);
  return std::move(runs[chosen]);
}

RunResult AreaTrainer::pick(std::vector<RunResult>& runs) const {
  std::size_t chosen = 0;
  for (std::size_t j = 1; j < runs.size(); ++j) {
    if (runs[j].seed_successes > runs[chosen].seed_successes) chosen = j;
  }
  return keep_run(runs, chosen);
}

std::vector<RunResult> AreaTrainer::train_candidates(const std::vector<RunSpec>& specs) {
  const auto per = static_cast<std::size_t>(options_.area_seeds);
  std::vector<RunResult> out(specs.size() * per);
  std::mutex mutex;
  parallel_for(out.size(), options_.jobs, [&](std::size_t i, int) {
    RunResult r = train_seed(specs[i / per], static_cast<int>(i % per));
    std::lock_guard<std::mutex> lock(mutex);
    out[i] = std::move(r);
  });
  return out;
}

std::vector<RunResult> AreaTrainer::train_all(const std::vector<RunSpec>& specs) {
  const auto per = static_cast<std::size_t>(options_.area_seeds);
  std::vector<RunResult> out = train_candidates(specs);
  std::vector<RunResult> best;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    std::vector<RunResult> runs(std::make_move_iterator(out.begin() + static_cast<std::ptrdiff_t>(i * per)),
                                std::make_move_iterator(out.begin() + static_cast<std::ptrdiff_t>((i + 1) * per)));
    best.push_back(pick(runs));
  }
  return best;
}

qcon::Committee AreaTrainer::committee_of(std::vector<qcon::QconAgent> agents) const {
  return qcon::Committee(std::move(agents), area_regions(maze_, whole_.task));
}

std::vector<BoardEpisode> AreaTrainer::play(const std::vector<RunResult>& areas, std::uint64_t number) const {
  std::vector<qcon::QconAgent> agents;
  for (const RunResult& r : areas) agents.push_back(*r.agent);
  BoardPlayConfig config;
  config.seed = area_seed(spec_.seed, areas_) ^ 0x4a4d0e7a4a4d0e7aull ^ number;
  config.max_actions = options_.play_actions;
  const qcon::Committee committee = committee_of(std::move(agents));
  return play_board(model_, whole_, committee, config, handover_episodes, options_.jobs);
}

void AreaTrainer::keep_handed(const std::vector<BoardEpisode>& episodes,
                              std::vector<std::vector<TaskStart>>& handed) const {
  for (const BoardEpisode& e : episodes) {
    for (std::size_t i = 0; i < e.areas.size(); ++i) {
      const TaskStart& t = e.taken[i];
      if (ball_fits(maze_, t.position, spec_.physics.ball_radius)) {
        handed[static_cast<std::size_t>(e.areas[i])].push_back(t);
      }
    }
  }
}

double Lap::operator()() {
  const auto t = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(t - last_).count();
  last_ = t;
  return s;
}

}  // namespace brio::learning
