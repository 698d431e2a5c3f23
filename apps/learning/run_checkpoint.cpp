#include "run_checkpoint.hpp"

#include "learning_errors.hpp"
#include "text_values.hpp"

#include <qcon/agent_file.hpp>

#include <charconv>
#include <limits>
#include <map>
#include <optional>
#include <type_traits>

namespace brio::learning {
namespace {

// the configuration part of an agent's text (everything before its schedule position and nets)
std::string config_text(const qcon::QconConfig& config) {
  const std::string text = qcon::format_agent(qcon::QconAgent(config, 1));
  const auto from = text.find("\nagent\n");
  const auto to = text.find("\ntrial ");
  return text.substr(from + 1, to - from);
}

std::string real(double v) { return app::shortest_text(v); }

// reads the token at index of a row as T (a whole number or a double), naming the row otherwise
class RowReader {
public:
  RowReader(const std::vector<std::string>& row, std::size_t index, const std::string& source)
      : row_(row), index_(index), source_(source) {}
  template <class T>
  T get(std::size_t at) const {
    if (at >= row_.size()) fail("has " + std::to_string(row_.size()) + " values, expected more");
    T v{};
    const std::string& t = row_[at];
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size()) fail("value '" + t + "' is not a number");
    return v;
  }
  // the token at index as T, which must lie in [lo, hi] (a double must also be finite)
  template <class T>
  T get(std::size_t at, T lo, T hi) const {
    const T v = get<T>(at);
    if (v < lo) fail("value " + row_[at] + " is below " + text(lo));
    if (v > hi) fail("value " + row_[at] + " is above " + text(hi));
    if (!(v == v)) fail("value " + row_[at] + " is not a number");
    return v;
  }
  void expect_size(std::size_t n) const {
    if (row_.size() != n) fail("has " + std::to_string(row_.size()) + " values, expected " + std::to_string(n));
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("", source_ + ": checkpoint payload row " + std::to_string(index_ + 1) + " (" +
                             (row_.empty() ? std::string("empty") : row_[0]) + ") " + what);
  }

private:
  template <class T>
  static std::string text(T v) {
    if constexpr (std::is_floating_point_v<T>) {
      return app::shortest_text(v);
    } else {
      return std::to_string(v);
    }
  }
  const std::vector<std::string>& row_;
  std::size_t index_;
  const std::string& source_;
};

}  // namespace

qcon::AgentMetadata checkpoint_identity(const TaskRecord& record, const qcon::QconConfig& agent_config) {
  qcon::AgentMetadata m = to_metadata(record);
  m.emplace_back("brio.run.teacher_every", std::to_string(record.spec.teacher_every));
  m.emplace_back("brio.run.teacher_rule", to_string(record.spec.teacher_rule));
  m.emplace_back("brio.checkpoint.agent_config", config_text(agent_config));
  return m;
}

void require_same_run(const qcon::AgentMetadata& saved, const qcon::AgentMetadata& now, const std::string& source,
                      long long trials_done, long long max_trials) {
  std::map<std::string, std::string> there(saved.begin(), saved.end());
  for (const auto& [key, value] : now) {
    if (key == "brio.run.max_trials") continue;
    const auto it = there.find(key);
    if (it == there.end()) {
      throw InputError("checkpoint",
                       source + ": the checkpoint does not record '" + key + "' (not a brio train checkpoint?)");
    }
    if (it->second != value) {
      const bool long_text = value.find('\n') != std::string::npos;
      throw InputError("checkpoint",
                       source + ": the checkpoint is of another run: " + key +
                           (long_text ? " differs" : " is '" + it->second + "' there and '" + value + "' here") +
                           "; resume with the options the run was started with");
    }
  }
  if (trials_done >= max_trials) {
    throw InputError("checkpoint", source + ": the checkpoint has done " + std::to_string(trials_done) +
                                       " trials, so a budget of " + std::to_string(max_trials) +
                                       " trials leaves none to run");
  }
}

std::size_t checkpoint_bytes_bound(const RunSpec& spec, const qcon::QconConfig& agent) {
  // a row's token takes at most 24 characters and a separator: 32 with a margin
  constexpr double token = 32.0;
  const auto trials = static_cast<double>(spec.max_trials);
  const double rows = trials * (8.0 + 9.0) * token + RunLimits::max_evaluation_starts * 7.0 * token;
  const double metadata = 1 << 20;
  const double bound = static_cast<double>(qcon::checkpoint_bytes_bound(agent, spec.max_steps)) + rows + metadata;
  return bound >= static_cast<double>(qcon::max_checkpoint_file_bytes) ? qcon::max_checkpoint_file_bytes
                                                                       : static_cast<std::size_t>(bound);
}

qcon::CheckpointPayload progress_payload(const RunResult& r, const RunCounters& c) {
  qcon::CheckpointPayload p;
  p.push_back({"counters", std::to_string(c.training_actions), std::to_string(c.evaluation_actions),
               std::to_string(c.solver_warnings), std::to_string(c.passing_since), std::to_string(r.stable_learned),
               std::to_string(c.physics_steps)});
  for (const TrialRow& row : r.rows) {
    p.push_back({"trial", std::to_string(row.trial), std::to_string(row.steps),
                 std::to_string(static_cast<int>(row.end)), real(row.total_reward), real(row.temperature),
                 std::to_string(row.evaluation)});
  }
  for (const CurvePoint& k : r.curve) {
    p.push_back({"curve", std::to_string(k.trial), std::to_string(k.starts), std::to_string(k.hole_plays),
                 real(k.hole_mean_steps), std::to_string(k.success_plays), real(k.success_mean_steps),
                 std::to_string(k.other_plays), real(k.other_mean_steps)});
  }
  for (const long long trial : r.restarts) p.push_back({"restart", std::to_string(trial)});
  for (const qcon::TrialInfo& play : r.last_evaluation) {
    p.push_back({"play", std::to_string(play.trial), std::to_string(play.steps), real(play.total_reward),
                 play.terminal ? "1" : "0", std::to_string(play.reason)});
  }
  return p;
}

void restore_progress(const qcon::CheckpointPayload& payload, const std::string& source, RunResult& r, RunCounters& c) {
  // every count read back lies in the range a run can reach: no negative counts, no evaluation of more starts than
  // a run may play, and the counters agree with the rows they sum (checked below)
  constexpr long long most = std::numeric_limits<long long>::max() / 4;
  constexpr double huge = std::numeric_limits<double>::max();
  const int starts = RunLimits::max_evaluation_starts;
  const int end_count = static_cast<int>(TaskEnd::unstable);
  std::optional<std::size_t> counters_row;
  for (std::size_t i = 0; i < payload.size(); ++i) {
    const auto& row = payload[i];
    const RowReader in(row, i, source);
    const std::string kind = row.empty() ? "" : row[0];
    if (kind == "counters") {
      if (counters_row) in.fail("repeats the counters of row " + std::to_string(*counters_row + 1));
      // the seventh field, the solver steps, came with the adaptive scheme; older checkpoints have six
      if (row.size() != 7) in.expect_size(6);
      c.physics_steps = row.size() == 7 ? in.get<long long>(6, 0LL, most) : -1;
      c.training_actions = in.get<long long>(1, 0LL, most);
      c.evaluation_actions = in.get<long long>(2, 0LL, most);
      c.solver_warnings = in.get<unsigned long long>(3);
      c.passing_since = in.get<long long>(4, -1LL, most);
      r.stable_learned = in.get<long long>(5, -1LL, most);
      counters_row = i;
    } else if (kind == "trial") {
      in.expect_size(7);
      TrialRow t;
      t.trial = in.get<long long>(1);
      t.steps = in.get<int>(2, 0, RunLimits::max_steps);
      t.end = static_cast<TaskEnd>(in.get<int>(3, 0, end_count));
      t.total_reward = in.get<double>(4, -huge, huge);
      t.temperature = in.get<double>(5, 0.0, huge);
      t.evaluation = in.get<int>(6, -1, starts);
      if (t.trial != static_cast<long long>(r.rows.size()) + 1) in.fail("is out of order");
      r.rows.push_back(t);
    } else if (kind == "curve") {
      in.expect_size(9);
      CurvePoint k;
      k.trial = in.get<long long>(1, 0LL, static_cast<long long>(r.rows.size()));
      k.starts = in.get<int>(2, 1, starts);
      k.hole_plays = in.get<int>(3, 0, k.starts);
      k.hole_mean_steps = in.get<double>(4, 0.0, RunLimits::max_steps);
      k.success_plays = in.get<int>(5, 0, k.starts);
      k.success_mean_steps = in.get<double>(6, 0.0, RunLimits::max_steps);
      k.other_plays = in.get<int>(7, 0, k.starts);
      k.other_mean_steps = in.get<double>(8, 0.0, RunLimits::max_steps);
      if (k.hole_plays + k.success_plays + k.other_plays != k.starts) {
        in.fail("counts " + std::to_string(k.hole_plays + k.success_plays + k.other_plays) + " plays of " +
                std::to_string(k.starts) + " starts");
      }
      if (!r.curve.empty() && k.trial <= r.curve.back().trial) in.fail("is out of order");
      r.curve.push_back(k);
    } else if (kind == "restart") {
      in.expect_size(2);
      const long long after = in.get<long long>(1, 1LL, static_cast<long long>(r.rows.size()));
      if (!r.restarts.empty() && after <= r.restarts.back()) in.fail("is out of order");
      r.restarts.push_back(after);
    } else if (kind == "play") {
      in.expect_size(6);
      qcon::TrialInfo play;
      play.trial = in.get<long long>(1, 0LL, starts - 1);
      play.steps = in.get<int>(2, 0, RunLimits::max_steps);
      play.total_reward = in.get<double>(3, -huge, huge);
      play.terminal = in.get<int>(4, 0, 1) != 0;
      play.reason = in.get<int>(5, 0, end_count);
      r.last_evaluation.push_back(play);
    } else {
      in.fail("is of an unknown kind");
    }
  }
  if (!counters_row)
    throw InputError("", source + ": the checkpoint holds no brio run progress (not a brio train checkpoint?)");
  const RowReader counters(payload[*counters_row], *counters_row, source);
  const auto trials = static_cast<long long>(r.rows.size());
  long long trial_actions = 0;
  for (const TrialRow& t : r.rows) trial_actions += t.steps;
  if (c.training_actions != trial_actions) {
    counters.fail("count " + std::to_string(c.training_actions) + " training actions where the trial rows hold " +
                  std::to_string(trial_actions));
  }
  if (c.physics_steps >= 0 && c.physics_steps < c.training_actions + c.evaluation_actions) {
    counters.fail("count fewer solver steps (" + std::to_string(c.physics_steps) + ") than actions (" +
                  std::to_string(c.training_actions + c.evaluation_actions) + ")");
  }
  if (c.passing_since > trials || r.stable_learned > trials) {
    counters.fail("name a trial after the " + std::to_string(trials) + " trials the rows hold");
  }
  if (r.last_evaluation.size() > static_cast<std::size_t>(starts)) {
    counters.fail("come with " + std::to_string(r.last_evaluation.size()) + " plays of one evaluation");
  }
}

}  // namespace brio::learning
