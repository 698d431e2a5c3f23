#include "committee_stages.hpp"

#include <algorithm>

namespace brio::learning {
namespace {

// areas that took control of the ball and did not all pass it on through their subgoal
std::vector<bool> losing(const BoardSummary& s) {
  std::vector<bool> lost(s.area_entered.size());
  for (std::size_t k = 0; k < lost.size(); ++k) lost[k] = s.area_passed[k] < s.area_entered[k];
  return lost;
}

// the share of the episodes area k took control in that it passed on (-1 when it took none)
double pass_rate(const BoardSummary& s, std::size_t k) {
  return s.area_entered[k] > 0 ? static_cast<double>(s.area_passed[k]) / s.area_entered[k] : -1.0;
}

// the area that lost the most balls (the first on a tie)
std::size_t worst_area(const BoardSummary& s) {
  std::size_t worst = 0;
  for (std::size_t k = 1; k < s.area_entered.size(); ++k) {
    if (s.area_entered[k] - s.area_passed[k] > s.area_entered[worst] - s.area_passed[worst]) worst = k;
  }
  return worst;
}

// a play of the committee as it stands: where it loses the ball, its hand-over states kept
BoardSummary play_and_keep(AreaTrainer& t, CommitteeSoFar& c, std::uint64_t number) {
  const std::vector<BoardEpisode> episodes = t.play(c.areas, number);
  t.keep_handed(episodes, c.handed);
  return summarise(episodes, t.areas());
}

// the areas asked for trained again from scratch, with the states they were handed among their starts
void retrain(AreaTrainer& t, CommitteeSoFar& c, int number, const std::vector<bool>& train) {
  std::vector<RunSpec> specs;
  for (int k = 0; k < t.areas(); ++k) {
    if (train[static_cast<std::size_t>(k)]) specs.push_back(t.with_check(t.area_spec(k, number, c.handed), c.areas));
  }
  std::vector<RunResult> trained = t.train_all(specs);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    c.areas[static_cast<std::size_t>(specs[i].task.area)] = std::move(trained[i]);
  }
}

// a polish round that picks by the board: every seed's run of the worst area plays the board in the committee (the
// same episodes for each), and the one reaching the goal most often (then the most progress; the first on a tie) is
// kept, with its play's hand-over states; the play of the kept committee
BoardSummary polish_by_board(AreaTrainer& t, CommitteeSoFar& c, int number, std::size_t worst, HandoverRound& record,
                             Lap& lap) {
  std::vector<RunResult> candidates =
      t.train_candidates({t.with_check(t.area_spec(static_cast<int>(worst), number, c.handed), c.areas)});
  record.train_seconds = lap();
  BoardSummary after;
  std::vector<BoardEpisode> chosen_episodes;
  std::size_t chosen = 0;
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    c.areas[worst] = candidates[j];
    std::vector<BoardEpisode> episodes = t.play(c.areas, static_cast<std::uint64_t>(number) * 2 - 1);
    const BoardSummary tried = summarise(episodes, t.areas());
    record.candidate_goals.push_back(tried.goals);
    if (j == 0 || tried.goals > after.goals ||
        (tried.goals == after.goals && tried.mean_progress > after.mean_progress)) {
      after = tried;
      chosen = j;
      chosen_episodes = std::move(episodes);
    }
  }
  c.areas[worst] = t.keep_run(candidates, chosen);
  t.keep_handed(chosen_episodes, c.handed);
  return after;
}

// one round: a hand-over round retrains every area that lost the ball and puts back the previous QCON of an area
// that then passes on a smaller share; a polish round retrains only the worst area and keeps it; the round's record
HandoverRound one_round(AreaTrainer& t, CommitteeSoFar& c, int number, bool polish, std::vector<bool> lost, Lap& lap) {
  const CommitteeOptions& o = t.options();
  const std::size_t worst = worst_area(c.play);
  if (polish) {
    lost.assign(lost.size(), false);
    lost[worst] = true;
  }
  const std::vector<RunResult> before = c.areas;
  HandoverRound record{.number = number, .from = c.from, .polish = polish};
  BoardSummary after;
  lap();
  if (polish && o.polish_pick_board && o.area_seeds > 1) {
    after = polish_by_board(t, c, number, worst, record, lap);
  } else {
    retrain(t, c, number, lost);
    record.train_seconds = lap();
    after = play_and_keep(t, c, static_cast<std::uint64_t>(number) * 2 - 1);
  }
  for (std::size_t k = 0; k < lost.size(); ++k) {
    if (!lost[k]) continue;
    record.retrained.push_back(static_cast<int>(k));
    if (!polish && pass_rate(after, k) < std::max(0.0, pass_rate(c.play, k))) {
      c.areas[k] = before[k];
      record.reverted.push_back(static_cast<int>(k));
    }
  }
  c.play = record.reverted.empty() ? after : play_and_keep(t, c, static_cast<std::uint64_t>(number) * 2);
  record.play_seconds = lap();
  record.goals = c.play.goals;
  record.mean_progress = c.play.mean_progress;
  return record;
}

// the area of the best committee that held the ball longest on average among those not in skip (-1 when none)
int slowest_area(const BoardSummary& s, const std::vector<bool>& skip) {
  int slowest = -1;
  for (std::size_t k = 0; k < s.area_mean_time_s.size(); ++k) {
    if (skip[k] || s.area_entered[k] == 0) continue;
    if (slowest < 0 || s.area_mean_time_s[k] > s.area_mean_time_s[static_cast<std::size_t>(slowest)]) {
      slowest = static_cast<int>(k);
    }
  }
  return slowest;
}

// speed rounds, when the best committee reached the goal in every judged episode: its slowest area not yet tried
// since the last kept round is trained again, and the board played by both committees on the same episodes; the new
// one is kept when it reaches the goal no less often there and its mean time to the goal is less
void speed_rounds(AreaTrainer& t, CommitteeSoFar& c, Lap& lap) {
  if (c.best_play.goals < c.best_play.episodes) return;
  std::vector<bool> tried(static_cast<std::size_t>(t.areas()), false);
  for (int r = 0; r < t.options().speed_rounds; ++r) {
    const int slow = slowest_area(c.best_play, tried);
    if (slow < 0) return;
    tried[static_cast<std::size_t>(slow)] = true;
    const int number = static_cast<int>(c.rounds.size());
    c.areas = c.best;
    HandoverRound record{.number = number, .from = c.kept_round, .retrained = {slow}, .speed = true};
    lap();
    std::vector<bool> train(tried.size(), false);
    train[static_cast<std::size_t>(slow)] = true;
    retrain(t, c, number, train);
    record.train_seconds = lap();
    const std::uint64_t seed = static_cast<std::uint64_t>(number) * 2 - 1;
    const BoardSummary before = summarise(t.play(c.best, seed), t.areas());
    const std::vector<BoardEpisode> episodes = t.play(c.areas, seed);
    const BoardSummary after = summarise(episodes, t.areas());
    record.play_seconds = lap();
    record.goals = after.goals;
    record.mean_progress = after.mean_progress;
    record.candidate_goals = {before.goals, after.goals};
    record.candidate_mean_goal_time_s = {before.mean_goal_time_s, after.mean_goal_time_s};
    if (after.goals >= before.goals && after.mean_goal_time_s < before.mean_goal_time_s) {
      t.keep_handed(episodes, c.handed);
      c.best = c.areas;
      c.best_play = after;
      c.kept_round = number;
      tried.assign(tried.size(), false);
    } else {
      record.reverted.push_back(slow);
    }
    c.rounds.push_back(std::move(record));
  }
}

}  // namespace

CommitteeSoFar improve_by_rounds(AreaTrainer& t, std::vector<RunResult> first, Lap& lap) {
  const CommitteeOptions& o = t.options();
  CommitteeSoFar c;
  c.areas = std::move(first);
  c.handed.resize(static_cast<std::size_t>(t.areas()));
  // polish rounds follow the hand-over rounds: none without them
  const int polish_rounds = o.handover_rounds > 0 ? o.polish_rounds : 0;
  if (o.handover_rounds + polish_rounds == 0) return c;
  const double first_training = lap();
  c.play = play_and_keep(t, c, 0);
  const double first_play = lap();
  c.rounds.push_back({.number = 0,
                      .from = -1,
                      .goals = c.play.goals,
                      .mean_progress = c.play.mean_progress,
                      .train_seconds = first_training,
                      .play_seconds = first_play});
  c.best = c.areas;
  c.best_play = c.play;
  for (int number = 1; number <= o.handover_rounds + polish_rounds; ++number) {
    const bool polish = number > o.handover_rounds;
    // a round can still hand the next areas balls they lose: polish rounds (and, from best, every round) start
    // from the best committee so far
    if ((polish || o.rounds_from_best) && c.from != c.kept_round) {
      c.areas = c.best;
      c.play = c.best_play;
      c.from = c.kept_round;
    }
    const std::vector<bool> lost = losing(c.play);
    if (std::none_of(lost.begin(), lost.end(), [](bool b) { return b; })) break;
    HandoverRound record = one_round(t, c, number, polish, lost, lap);
    c.from = number;
    const HandoverRound& kept = c.rounds[static_cast<std::size_t>(c.kept_round)];
    if (record.goals > kept.goals || (record.goals == kept.goals && record.mean_progress > kept.mean_progress)) {
      c.kept_round = number;
      c.best = c.areas;
      c.best_play = c.play;
    }
    c.rounds.push_back(std::move(record));
  }
  speed_rounds(t, c, lap);
  c.areas = std::move(c.best);
  return c;
}

}  // namespace brio::learning
