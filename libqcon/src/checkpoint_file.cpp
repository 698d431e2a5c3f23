#include "qcon/checkpoint_file.hpp"

#include "agent_text.hpp"
#include "qcon/error.hpp"
#include "text_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace qcon {
namespace {

using detail::exact;
using detail::Line;
using detail::TextReader;

constexpr long long max_ll = std::numeric_limits<long long>::max();

void put_words(std::ostringstream& out, const char* keyword, const std::array<std::uint64_t, 4>& words) {
  out << keyword;
  char hex[20];
  for (const std::uint64_t w : words) {
    std::snprintf(hex, sizeof hex, " %016llx", static_cast<unsigned long long>(w));
    out << hex;
  }
  out << '\n';
}

std::array<std::uint64_t, 4> read_words(TextReader& in, const char* keyword) {
  const Line& line = in.expect(keyword, 4);
  std::array<std::uint64_t, 4> words{};
  bool zero = true;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string_view t = line.tokens[i + 1];
    if (t.size() != 16 || t.find_first_not_of("0123456789abcdef") != std::string_view::npos) {
      in.fail(line.number,
              std::string(keyword) + ": expected four words of 16 hex digits, got '" + std::string(t) + "'");
    }
    words[i] = std::stoull(std::string(t), nullptr, 16);
    zero = zero && words[i] == 0;
  }
  if (zero) in.fail(line.number, std::string(keyword) + ": an all-zero generator state is not one a generator reaches");
  return words;
}

void put_step(std::ostringstream& out, const Transition& t) {
  out << "step " << t.action << ' ' << exact(t.reward) << ' ' << (t.terminal ? 1 : 0);
  for (Eigen::Index i = 0; i < t.state.size(); ++i) out << ' ' << exact(t.state[i]);
  for (Eigen::Index i = 0; i < t.next_state.size(); ++i) out << ' ' << exact(t.next_state[i]);
  out << '\n';
}

Transition read_step(TextReader& in, int state_size, int actions) {
  const Line& line = in.expect("step", 3 + 2 * state_size);
  Transition t;
  t.action = static_cast<int>(in.integer(line, 1, "step action", 0, actions - 1));
  t.reward = in.number(line, 2, "step reward");
  t.terminal = in.integer(line, 3, "step terminal (0 or 1)", 0, 1) == 1;
  t.state.resize(state_size);
  t.next_state.resize(state_size);
  for (int i = 0; i < state_size; ++i) {
    t.state[i] = in.number(line, static_cast<std::size_t>(4 + i), "step state value");
    t.next_state[i] = in.number(line, static_cast<std::size_t>(4 + state_size + i), "step next state value");
  }
  return t;
}

// a checkpoint is large: its checksum is checked first, so that damage or a cut is named as such, not as the
// first line it happens to break
void check_whole(std::string_view text, const std::string& source) {
  const auto last = text.size() >= 2 ? text.rfind('\n', text.size() - 2) : std::string_view::npos;
  const std::string_view line = last == std::string_view::npos ? text : text.substr(last + 1);
  const auto number =
      1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.size() - line.size()), '\n');
  const std::string_view prefix = "checksum fnv1a-64 ";
  if (text.empty() || text.back() != '\n' || line.size() != prefix.size() + 17 ||
      line.substr(0, prefix.size()) != prefix) {
    throw Error(source + ":" + std::to_string(number) +
                ": error: the checkpoint does not end with its checksum line: it was cut short or damaged");
  }
  const std::string actual = detail::fnv1a64(text.substr(0, text.size() - line.size()));
  if (line.substr(prefix.size(), 16) != actual) {
    throw Error(source + ":" + std::to_string(number) + ": error: checksum: the content hashes to " + actual +
                ", not " + std::string(line.substr(prefix.size(), 16)) +
                ": the file was changed or damaged after it was written");
  }
}

}  // namespace

std::string format_checkpoint(const TrainerProgress& p, const QconAgent& agent, const AgentMetadata& metadata,
                              const CheckpointPayload& payload) {
  if (p.learner_start < 0 || p.learner_start > p.trials || p.trials - p.learner_start != agent.state().trial) {
    throw Error("checkpoint: the trainer has done " + std::to_string(p.trials) + " trials, " +
                std::to_string(p.trials - p.learner_start) + " of them with this learner, but the agent " +
                std::to_string(agent.state().trial));
  }
  const QconMemory memory = agent.memory();
  std::ostringstream out;
  out << "qcon-checkpoint " << checkpoint_format_version << "\n# docs/agent-format.md\n";
  out << detail::metadata_lines(metadata);
  out << "trainer " << p.trials << ' ' << p.steps << ' ' << p.first_success_trial << ' ' << p.all_passed_after;
  // written since learners could start again within a run, and only when this one did
  if (p.learner_start > 0) out << ' ' << p.learner_start;
  out << '\n';
  put_words(out, "trainer-rng", p.rng);
  detail::put_agent(out, agent);
  put_words(out, "replay-rng", memory.replay_rng);
  out << "lessons " << memory.lessons.size() << '\n';
  for (const auto& lesson : memory.lessons) {
    out << "lesson " << lesson.size() << '\n';
    for (const Transition& t : lesson) put_step(out, t);
  }
  out << "transitions " << memory.transitions.size() << ' ' << memory.transitions_next << '\n';
  for (const Transition& t : memory.transitions) put_step(out, t);
  if (agent.config().replay.ending_updates > 0) {
    out << "endings " << memory.endings.size() << ' ' << memory.endings_next << '\n';
    for (const Transition& t : memory.endings) put_step(out, t);
  }
  out << "payload " << payload.size() << '\n';
  for (const auto& row : payload) {
    out << "row";
    for (const std::string& token : row) out << ' ' << detail::encode_token(token);
    out << '\n';
  }
  out << "end\n";
  return detail::with_checksum(out.str());
}

TrainingCheckpoint parse_checkpoint(std::string_view text, const std::string& source) {
  check_whole(text, source);
  TextReader in(text, source);
  const Line& h = in.expect("qcon-checkpoint", 1);
  if (h.tokens[1] != std::to_string(checkpoint_format_version)) {
    in.fail(h.number, "unsupported checkpoint format version '" + std::string(h.tokens[1]) + "'; this build reads " +
                          std::to_string(checkpoint_format_version));
  }
  AgentMetadata metadata = detail::read_metadata(in);
  TrainerProgress p;
  const Line& t = in.expect("trainer");
  if (t.tokens.size() != 5 && t.tokens.size() != 6) {
    in.fail(t.number, "'trainer' takes 4 or 5 values, got " + std::to_string(t.tokens.size() - 1));
  }
  p.trials = in.integer(t, 1, "trainer trials", 0, max_ll);
  p.steps = in.integer(t, 2, "trainer steps", 0, max_ll);
  p.first_success_trial = in.integer(t, 3, "trainer first success trial", -1, p.trials);
  p.all_passed_after = in.integer(t, 4, "trainer all passed after", -1, p.trials);
  if (t.tokens.size() == 6) p.learner_start = in.integer(t, 5, "trainer learner start", 1, p.trials);
  p.rng = read_words(in, "trainer-rng");
  const int agent_line = in.last().number + 1;
  QconAgent agent = detail::read_agent(in);
  if (agent.state().trial != p.trials - p.learner_start) {
    in.fail(agent_line, "the agent has ended " + std::to_string(agent.state().trial) + " trials, the trainer " +
                            std::to_string(p.trials - p.learner_start) + " with it (a checkpoint of two moments)");
  }
  const QconConfig& c = agent.config();
  QconMemory m;
  m.replay_rng = read_words(in, "replay-rng");
  const long long lessons = in.integer(in.expect("lessons", 1), 1, "lessons", 0, c.replay.lessons);
  for (long long k = 0; k < lessons; ++k) {
    const long long steps = in.integer(in.expect("lesson", 1), 1, "lesson steps", 1, 100000000);
    std::vector<Transition> lesson;
    for (long long i = 0; i < steps; ++i) lesson.push_back(read_step(in, c.state_size, c.action_count));
    m.lessons.push_back(std::move(lesson));
  }
  const Line& tr = in.expect("transitions", 2);
  const long long kept = in.integer(tr, 1, "transitions", 0, c.replay.capacity);
  m.transitions_next = static_cast<std::size_t>(in.integer(tr, 2, "transitions next slot", 0, c.replay.capacity - 1));
  m.transitions.reserve(static_cast<std::size_t>(kept));
  for (long long i = 0; i < kept; ++i) m.transitions.push_back(read_step(in, c.state_size, c.action_count));
  if (c.replay.ending_updates > 0) {
    const Line& en = in.expect("endings", 2);
    const long long endings = in.integer(en, 1, "endings", 0, c.replay.capacity);
    m.endings_next = static_cast<std::size_t>(in.integer(en, 2, "endings next slot", 0, c.replay.capacity - 1));
    for (long long i = 0; i < endings; ++i) m.endings.push_back(read_step(in, c.state_size, c.action_count));
  }
  try {
    agent.restore_memory(std::move(m));
  } catch (const Error& e) {
    in.fail(tr.number, e.what());
  }
  const long long rows = in.integer(in.expect("payload", 1), 1, "payload rows", 0, max_ll);
  CheckpointPayload payload;
  for (long long r = 0; r < rows; ++r) {
    const Line& row = in.expect("row");
    std::vector<std::string> tokens;
    for (std::size_t i = 1; i < row.tokens.size(); ++i) tokens.push_back(detail::decode_token(in, row, i, "row"));
    payload.push_back(std::move(tokens));
  }
  in.expect("end", 0);
  detail::expect_checksum(in, text);
  return {p, std::move(agent), std::move(metadata), std::move(payload)};
}

std::size_t checkpoint_bytes_bound(const QconConfig& config, long long max_lesson_steps) {
  // a number takes at most 24 characters written exactly (sign, 17 digits, point, exponent) and a separator: 32
  constexpr double number = 32.0;
  const double inputs = config.state_size + 64.0;  // an afterstate net's inputs and a margin
  double weights = 0.0, fan_in = inputs;
  for (const int h : config.hidden) {
    weights += (fan_in + 1.0) * h;
    fan_in = h;
  }
  weights += fan_in + 1.0;
  const double nets = std::max(1, config.action_count);
  // every weight of the net, its target and its average, and a prefix per layer line
  const double net_bytes = 3.0 * nets * (weights * number + 64.0 * (static_cast<double>(config.hidden.size()) + 1.0));
  const double step = 16.0 + (3.0 + 2.0 * config.state_size) * number;
  const ReplayConfig& r = config.replay;
  double memories = 0.0;
  if (r.enabled && r.kind == ReplayKind::uniform) memories = 2.0 * std::max(r.capacity, 0) * step;  // and endings
  if (r.enabled && r.kind == ReplayKind::lessons) {
    memories = std::max(r.lessons, 0) * static_cast<double>(std::max(max_lesson_steps, 0LL)) * step;
  }
  const double bound = (1 << 20) + net_bytes + memories;
  return bound >= static_cast<double>(max_checkpoint_file_bytes) ? max_checkpoint_file_bytes
                                                                 : static_cast<std::size_t>(bound);
}

void save_checkpoint(const std::filesystem::path& path, const TrainerProgress& progress, const QconAgent& agent,
                     const AgentMetadata& metadata, const CheckpointPayload& payload) {
  detail::write_atomically(path, format_checkpoint(progress, agent, metadata, payload));
}

TrainingCheckpoint load_checkpoint(const std::filesystem::path& path) {
  return parse_checkpoint(detail::read_bounded(path, max_checkpoint_file_bytes), path.string());
}

}  // namespace qcon
