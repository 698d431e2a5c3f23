// Agent files: exact round trips of agents and committees, identical behaviour after loading, and a clear error
// for truncated, corrupt, wrong-version and wrong-shape files.
#include "check.hpp"

#include <qcon/qcon.hpp>

#include <algorithm>
#include <bit>
#include <filesystem>
#include <limits>
#include <string>

namespace {

qcon::QconAgent trained_agent(qcon::QconConfig c, std::uint64_t seed) {
  qcon::QconAgent agent(c, seed);
  qcon::Rng rng(seed);
  qcon::Transition t;
  t.state = Eigen::VectorXd(c.state_size);
  t.next_state = Eigen::VectorXd(c.state_size);
  for (int i = 0; i < 300; ++i) {
    for (int k = 0; k < c.state_size; ++k) {
      t.state[k] = rng.uniform(-1, 1);
      t.next_state[k] = rng.uniform(-1, 1);
    }
    t.action = agent.explore(t.state, rng);
    t.reward = rng.uniform(-1, 1);
    t.terminal = i % 17 == 0;
    agent.learn(t);
    if (i % 30 == 29) agent.end_trial();
  }
  return agent;
}

bool same_state(const qcon::QconAgent& a, const qcon::QconAgent& b) {
  const auto& x = a.state();
  const auto& y = b.state();
  if (x.nets.size() != y.nets.size() || x.target_nets.size() != y.target_nets.size() ||
      x.averaged_nets.size() != y.averaged_nets.size())
    return false;
  for (std::size_t i = 0; i < x.nets.size(); ++i) {
    if (!(x.nets[i] == y.nets[i])) return false;
  }
  for (std::size_t i = 0; i < x.target_nets.size(); ++i) {
    if (!(x.target_nets[i] == y.target_nets[i])) return false;
  }
  for (std::size_t i = 0; i < x.averaged_nets.size(); ++i) {
    if (!(x.averaged_nets[i] == y.averaged_nets[i])) return false;
  }
  return x.trial == y.trial && x.updates == y.updates;
}

// the same Q values bit for bit and the same exploring choices from the same generator
bool acts_identically(qcon::QconAgent& a, qcon::QconAgent& b) {
  qcon::Rng states(5), ra(6), rb(6);
  for (int i = 0; i < 200; ++i) {
    Eigen::VectorXd s(a.state_size());
    for (Eigen::Index k = 0; k < s.size(); ++k) s[k] = states.uniform(-2, 2);
    const Eigen::VectorXd qa = a.q_values(s);
    const Eigen::VectorXd qb = b.q_values(s);
    for (Eigen::Index k = 0; k < qa.size(); ++k) {
      if (std::bit_cast<std::uint64_t>(qa[k]) != std::bit_cast<std::uint64_t>(qb[k])) return false;
    }
    if (a.explore(s, ra) != b.explore(s, rb) || a.greedy(s) != b.greedy(s)) return false;
  }
  return true;
}

std::vector<qcon::QconConfig> configs() {
  std::vector<qcon::QconConfig> out;
  out.emplace_back();  // the thesis's defaults: 6 inputs, 4 nets of 6-10-1, Lin's units
  qcon::QconConfig b;
  b.state_size = 3;
  b.action_count = 5;
  b.hidden = {7, 4};
  b.architecture = qcon::Architecture::single_net;
  b.hidden_activation = qcon::Activation::logistic;
  b.slope = 1.3;
  b.output_activation = qcon::Activation::symmetric;
  b.exploration = qcon::Exploration::epsilon_persistent;
  b.epsilon = 0.07;
  b.persistence = 37;
  b.schedule.kind = qcon::ScheduleKind::exponential;
  b.schedule.factor = 0.995;
  b.target.enabled = true;
  b.target.sync_interval = 50;
  b.double_q = true;
  b.replay.enabled = true;
  b.replay.backwards = false;
  out.push_back(b);
  qcon::QconConfig c;
  c.state_size = 2;
  c.action_count = 2;
  c.hidden.clear();  // no hidden layer: a linear Q function
  c.learning_rate = 0.3333333333333333;
  out.push_back(c);
  // one net valuing afterstates, with uniform replay
  qcon::QconConfig d;
  d.state_size = 3;
  d.action_count = 2;
  d.architecture = qcon::Architecture::afterstate;
  d.afterstate.offsets = {{0.0, 0.1, -0.3}, {0.0, -0.1, 1.0 / 3.0}};
  d.afterstate.ranges = {{2, -1.5, 2.5}, {1, -3.0, 3.0}};
  d.replay.enabled = true;
  d.replay.kind = qcon::ReplayKind::uniform;
  d.replay.capacity = 77;
  d.replay.updates = 3;
  d.replay.ending_updates = 2;  // the fourth value of its replay-kind line
  d.learning_rate_schedule = qcon::TemperatureSchedule{qcon::ScheduleKind::exponential, 0.05, 0.01, 0.0, 0.9};
  d.policy_average.enabled = true;  // greedy play from the averaged nets, which the file must keep
  d.policy_average.rate = 0.01;
  out.push_back(d);
  qcon::QconConfig e = d;  // the bias-corrected average: a fourth value on its line
  e.policy_average.corrected = true;
  out.push_back(e);
  return out;
}

TEST_CASE(agents_round_trip) {
  for (const qcon::QconConfig& c : configs()) {
    qcon::QconAgent agent = trained_agent(c, 3);
    const std::string text = qcon::format_agent(agent);
    qcon::QconAgent loaded = qcon::parse_agent(text, "memory");
    CHECK(same_state(agent, loaded));
    CHECK(qcon::format_agent(loaded) == text);
    CHECK(loaded.config().policy_average.corrected == c.policy_average.corrected);
    CHECK(loaded.config().hidden == c.hidden && loaded.config().architecture == c.architecture &&
          loaded.config().double_q == c.double_q && loaded.config().slope == c.slope);
    CHECK(loaded.config().afterstate.offsets == c.afterstate.offsets &&
          loaded.config().afterstate.ranges.size() == c.afterstate.ranges.size());
    for (std::size_t i = 0; i < c.afterstate.ranges.size(); ++i) {
      const qcon::InputRange &a = loaded.config().afterstate.ranges[i], &b = c.afterstate.ranges[i];
      CHECK(a.input == b.input && a.lower == b.lower && a.upper == b.upper);
    }
    CHECK(loaded.config().exploration == c.exploration && loaded.config().persistence == c.persistence);
    CHECK(loaded.config().replay.kind == c.replay.kind && loaded.config().replay.capacity == c.replay.capacity &&
          loaded.config().replay.updates == c.replay.updates);
    CHECK(loaded.config().learning_rate_schedule.has_value() == c.learning_rate_schedule.has_value());
    CHECK(loaded.learning_rate() == agent.learning_rate());
    CHECK(acts_identically(agent, loaded));
  }
  // files on disk
  const auto dir = std::filesystem::temp_directory_path() / "qcon_test_agent_file";
  std::filesystem::create_directories(dir);
  qcon::QconAgent agent = trained_agent(configs()[0], 9);
  qcon::save_agent(agent, dir / "a.qcon");
  qcon::QconAgent loaded = qcon::load_agent(dir / "a.qcon");
  CHECK(same_state(agent, loaded));
  CHECK(qcon::load_agent_file_kind(dir / "a.qcon") == qcon::AgentFileKind::qcon);
  CHECK_THROWS(qcon::Error, qcon::save_agent(agent, dir / "missing" / "a.qcon"));
  CHECK(!std::filesystem::exists(dir / "missing"));
  CHECK_THROWS(qcon::Error, qcon::load_agent(dir / "none.qcon"));
  std::filesystem::remove_all(dir);
}

TEST_CASE(committees_round_trip) {
  qcon::QconConfig c;
  c.state_size = 3;
  c.action_count = 2;
  std::vector<qcon::QconAgent> agents{trained_agent(c, 1), trained_agent(c, 2)};
  qcon::Region b;
  b.name = "left";
  b.dims = {0, 1};
  b.lo = Eigen::Vector2d(-1.0, -0.1);
  b.hi = Eigen::Vector2d(0.0, 0.1);
  qcon::Region p;
  p.name = "corner";
  p.kind = qcon::RegionKind::polygon;
  p.dims = {1, 2};
  p.vertices = {{0.0, 0.0}, {0.3, 0.0}, {0.1, 0.7}};
  p.priority = 3;
  // the box's agent sees the state in its own frame (an origin 0.1 to the right of it, not a round number)
  b.origin = Eigen::Vector3d(-0.5, 1.0 / 3.0, 0.0);
  qcon::Committee committee(agents, {b, p}, 1);
  const std::string text = qcon::format_committee(committee);
  qcon::Committee loaded = qcon::parse_committee(text, "memory");
  CHECK(qcon::format_committee(loaded) == text);
  CHECK(loaded.fallback() == 1);
  CHECK(loaded.regions()[1].priority == 3 && loaded.regions()[1].vertices.size() == 3);
  CHECK(loaded.regions()[0].origin == b.origin && loaded.regions()[1].origin.size() == 0);
  // a damaged origin line is refused
  std::string short_origin = text;
  const auto at = short_origin.find("origin -0.5 ");
  CHECK(at != std::string::npos);
  if (at != std::string::npos) {
    short_origin.replace(at, std::string("origin -0.5 ").size(), "origin ");
    CHECK_THROWS(qcon::Error, qcon::parse_committee(short_origin, "memory"));
  }
  for (int i = 0; i < 2; ++i)
    CHECK(same_state(committee.agents()[static_cast<std::size_t>(i)], loaded.agents()[static_cast<std::size_t>(i)]));
  qcon::Rng states(4);
  bool same = true;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d s(states.uniform(-1, 1), states.uniform(-1, 1), states.uniform(-1, 1));
    same = same && committee.select(s) == loaded.select(s) && committee.greedy(s) == loaded.greedy(s);
  }
  CHECK(same);
  CHECK_THROWS(qcon::Error, qcon::parse_agent(text, "memory"));  // a committee is not one agent
  CHECK_THROWS(qcon::Error, qcon::parse_committee(qcon::format_agent(agents[0]), "memory"));
}

// the message names the source and a line, and holds the phrase
void expect_error(const std::string& text, const std::string& phrase) {
  try {
    qcon::parse_agent(text, "bad.qcon");
    test::fail(__FILE__, __LINE__, "accepted a bad agent file, expected '" + phrase + "'");
  } catch (const qcon::Error& e) {
    const std::string what = e.what();
    if (what.rfind("bad.qcon:", 0) != 0 || what.find(phrase) == std::string::npos) {
      test::fail(__FILE__, __LINE__, "expected 'bad.qcon:LINE:' and '" + phrase + "', got: " + what);
    }
  }
}

std::string replace_line(const std::string& text, const std::string& start, const std::string& with) {
  const auto at = text.find("\n" + start);
  const auto end = text.find('\n', at + 1);
  return text.substr(0, at + 1) + with + text.substr(end);
}

TEST_CASE(bad_files_are_refused) {
  const std::string good = qcon::format_agent(trained_agent(configs()[0], 2));
  expect_error("", "ends early");
  const std::string after = qcon::format_agent(trained_agent(configs()[3], 2));
  expect_error(replace_line("\n" + after, "afterstate-range 2", "afterstate-range 2 3 1").substr(1), "lower <= upper");
  expect_error(replace_line("\n" + after, "afterstate-range 1", "afterstate-range 2 0 1").substr(1), "given twice");
  expect_error(replace_line("\n" + after, "afterstate-offset 1", "afterstate-offset 0 0 0 0").substr(1),
               "expected action 1");
  expect_error(replace_line("\n" + after, "replay-kind", "replay-kind random 10 1").substr(1),
               "expected lessons or uniform");
  expect_error(replace_line("\n" + after, "replay-kind", "replay-kind uniform 77 3 0").substr(1),
               "replay ending updates");
  expect_error(replace_line("\n" + after, "replay-kind", "replay-kind lessons 77 3 2").substr(1),
               "ending updates need uniform replay");
  expect_error(replace_line("\n" + after, "replay-kind", "replay-kind uniform 77 3 2 1").substr(1), "3 or 4 values");
  // without ending updates the line keeps its three values, as every file written before them
  CHECK(good.find("\nreplay-kind lessons 100000 4\n") != std::string::npos);
  CHECK(after.find("\nreplay-kind uniform 77 3 2\n") != std::string::npos);
  const std::string corrected = qcon::format_agent(trained_agent(configs().back(), 2));
  CHECK(corrected.find("\npolicy-average on 0.01 corrected\n") != std::string::npos);
  CHECK(after.find("\npolicy-average on 0.01\n") != std::string::npos);  // uncorrected: two values, as before
  expect_error(replace_line("\n" + corrected, "policy-average", "policy-average on 0.01 biased").substr(1),
               "expected 'corrected' after the rate");
  expect_error(replace_line("\n" + corrected, "policy-average", "policy-average on 0.01 corrected x").substr(1),
               "2 or 3 values");
  expect_error(replace_line("\n" + good, "persistence", "persistence 0").substr(1), "persistence");
  const std::string persistent = qcon::format_agent(trained_agent(configs()[1], 2));
  expect_error(replace_line("\n" + persistent, "persistence", "").substr(1), "persistence");
  expect_error("hello\n", "expected a 'qcon-agent' line");
  expect_error(replace_line("\n" + good, "qcon-agent", "qcon-agent 4").substr(1), "unsupported agent format version");
  // truncated anywhere: never accepted, never a crash
  int refused = 0, cuts = 0;
  for (std::size_t cut = 0; cut + 1 < good.size(); cut += 97) {
    ++cuts;
    try {
      qcon::parse_agent(good.substr(0, cut), "bad.qcon");
    } catch (const qcon::Error&) {
      ++refused;
    }
  }
  CHECK(refused == cuts);
  expect_error(good.substr(0, good.size() - 4), "checksum: expected 16 hex digits, got '");
  expect_error(good.substr(0, good.find("checksum ")), "ends early");
  // a weight line cut short inside the file
  const auto weights = good.find("net 1 layer 0 weights");
  const auto weights_end = good.find('\n', weights);
  expect_error(good.substr(0, weights_end - 30) + good.substr(weights_end), "truncated or corrupt");
  // corrupt numbers and values
  std::string corrupt = good;
  corrupt.replace(good.find(' ', weights + 30), 1, " x");
  expect_error(corrupt, "expected a number");
  expect_error(replace_line(good, "learning-rate", "learning-rate nan"), "finite");
  expect_error(replace_line(good, "metadata", "metadata 1\nmeta bad%zz x"), "key 'bad%zz'");
  expect_error(replace_line(good, "metadata", "metadata 1\nmeta k v%4"), "two hex digits");
  expect_error(replace_line(good, "metadata", "metadata 1\nmeta k v%G1"), "two hex digits");
  expect_error(replace_line(good, "metadata", "metadata 2\nmeta k v"), "expected a 'meta' line");
  expect_error(replace_line(good, "learning-rate", "learning-rate -1"), "learning_rate");
  expect_error(replace_line(good, "hidden-activation", "hidden-activation relu"), "unknown value 'relu'");
  expect_error(replace_line(good, "architecture", "architecture big-net"), "unknown value");
  // the config says another shape than the weights have
  expect_error(replace_line(good, "hidden", "hidden 12"), "wrong shape");
  expect_error(replace_line(good, "state-size", "state-size 5"), "wrong shape");
  expect_error(replace_line(good, "actions", "actions 3"), "expected a 'end-agent' line");
  expect_error(good + "extra\n", "unexpected text after 'end'");
  expect_error(std::string("qcon-agent 1\0kind qcon\n", 23), "NUL");
}

}  // namespace

// metadata is stored and returned as it was given, whatever its bytes; version 1 files (no metadata) still load
TEST_CASE(metadata_round_trips_and_old_files_load) {
  const qcon::QconAgent agent = trained_agent(configs()[0], 3);
  const qcon::AgentMetadata meta{{"brio.maze", "my maze #1 (100% wood)"},
                                 {"empty", ""},
                                 {"odd.bytes", std::string("tab\there\nnewline \xc3\xa9 %41", 24)},
                                 {"Key-2_x", "plain"}};
  const std::string text = qcon::format_agent(agent, meta);
  const qcon::AgentFile back = qcon::parse_agent_file(text, "memory");
  CHECK(back.metadata == meta);
  CHECK(back.version == 3);
  CHECK(qcon::format_agent(back.agent, back.metadata) == text);
  // the same agent written by version 1: no metadata block
  std::string old = text;
  old.replace(old.find("qcon-agent 3"), 12, "qcon-agent 1");
  old.erase(old.find("checksum "));
  const auto from = old.find("metadata ");
  old.erase(from, old.find("agent\n", from) - from);
  const qcon::AgentFile v1 = qcon::parse_agent_file(old, "old.qcon");
  CHECK(v1.version == 1);
  CHECK(v1.metadata.empty());
  CHECK(qcon::format_agent(v1.agent) == qcon::format_agent(agent));
  // ... and one written before policy averaging: no policy-average line, read as off
  std::string before_average = old;
  const auto line = before_average.find("policy-average off");
  CHECK(line != std::string::npos);
  before_average.erase(line, before_average.find('\n', line) + 1 - line);
  const qcon::AgentFile unaveraged = qcon::parse_agent_file(before_average, "old.qcon");
  CHECK(!unaveraged.agent.config().policy_average.enabled);
  CHECK(qcon::format_agent(unaveraged.agent) == qcon::format_agent(agent));
  // keys the format cannot hold are refused on writing
  CHECK_THROWS(qcon::Error, qcon::format_agent(agent, {{"has space", "x"}}));
  CHECK_THROWS(qcon::Error, qcon::format_agent(agent, {{"", "x"}}));
  CHECK_THROWS(qcon::Error, qcon::format_agent(agent, {{std::string(65, 'k'), "x"}}));
  // a committee carries metadata too
  qcon::Region all;
  all.name = "all";
  all.dims = {0};
  all.lo = Eigen::VectorXd::Constant(1, -10.0);
  all.hi = Eigen::VectorXd::Constant(1, 10.0);
  const qcon::CommitteeFile c =
      qcon::parse_committee_file(qcon::format_committee(qcon::Committee({agent}, {all}, -1), meta), "memory");
  CHECK(c.metadata == meta);
}

// a changed byte anywhere is caught by the checksum, weights beyond the bound are refused on reading and writing,
// and version 2 files (no checksum) still load
TEST_CASE(checksums_and_weight_bounds) {
  const qcon::QconAgent agent = trained_agent(configs()[0], 4);
  const std::string good = qcon::format_agent(agent, {{"k", "v"}});
  const std::size_t checksum_line = static_cast<std::size_t>(std::count(good.begin(), good.end(), '\n'));
  // flip one digit of a weight: still a valid number, so only the checksum can tell
  std::string flipped = good;
  const auto at = flipped.find_first_of("123456789", flipped.find("net 1 layer 0 weights") + 30);
  flipped[at] = flipped[at] == '9' ? '8' : static_cast<char>(flipped[at] + 1);
  expect_error(flipped, ":" + std::to_string(checksum_line) + ": error: checksum: the content hashes to");
  std::string meta_changed = good;
  meta_changed.replace(meta_changed.find("meta k v"), 8, "meta k w");
  expect_error(meta_changed, "the file was changed or damaged");
  expect_error(good.substr(0, good.find("checksum ")), "expected a 'checksum' line");
  expect_error(replace_line("\n" + good, "checksum", "checksum md5 0123456789abcdef").substr(1), "expected 'fnv1a-64'");
  expect_error(good + "extra\n", "unexpected text after 'end' and its checksum");
  // version 2: no checksum line; loads as it did
  std::string v2 = good.substr(0, good.find("checksum "));
  v2.replace(v2.find("qcon-agent 3"), 12, "qcon-agent 2");
  const qcon::AgentFile old = qcon::parse_agent_file(v2, "v2.qcon");
  CHECK(old.version == 2);
  CHECK(same_state(old.agent, agent));
  // absurd weights and biases: refused with file and line, whatever the checksum says
  std::string huge = good;
  const auto w = huge.find("net 0 layer 0 weights");
  const auto first = huge.find(' ', huge.find(' ', huge.find("weights", w) + 8) + 1) + 1;  // after ROWS COLS
  huge.replace(first, huge.find(' ', first) - first, "1e300");
  expect_error(huge, "net 0 layer 0: weight 1e300 is beyond +-1000000");
  std::string big_bias = good;
  const auto b = big_bias.find(' ', big_bias.find(' ', big_bias.find("net 0 layer 0 biases") + 21) + 1) + 1;
  big_bias.replace(b, big_bias.find_first_of(" \n", b) - b, "-2e6");
  expect_error(big_bias, "net 0 layer 0: bias -2e6 is beyond +-1000000");
  // an agent with such a weight cannot be written, so no file is left that cannot be read back
  qcon::QconState state = agent.state();
  state.nets[0].weights[0](0, 0) = 1e7;
  CHECK_THROWS(qcon::Error, qcon::format_agent(qcon::QconAgent(agent.config(), state)));
  state.nets[0].weights[0](0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS(qcon::Error, qcon::format_agent(qcon::QconAgent(agent.config(), state)));
  // committees carry the checksum too
  qcon::Region all;
  all.name = "all";
  all.dims = {0};
  all.lo = Eigen::VectorXd::Constant(1, -10.0);
  all.hi = Eigen::VectorXd::Constant(1, 10.0);
  std::string committee = qcon::format_committee(qcon::Committee({agent}, {all}, -1));
  committee.replace(committee.find("lo -10"), 6, "lo -11");
  CHECK_THROWS(qcon::Error, qcon::parse_committee(committee, "memory"));
}

TEST_MAIN("test_agent_file")
