#include "qcon/agent_file.hpp"

#include "qcon/error.hpp"
#include "agent_text.hpp"
#include "text_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <sstream>

namespace qcon {
namespace {

using detail::exact;
using detail::Line;
using detail::TextReader;

constexpr long long max_count = std::numeric_limits<int>::max();

}  // namespace

// FNV-1a 64 of text, as 16 lower-case hex digits
std::string detail::fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  static const char* hex = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) out[static_cast<std::size_t>(i)] = hex[h & 15];
  return out;
}

namespace {

using detail::fnv1a64;

// the bound on weights as a plain number
std::string bound_text() {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", max_abs_weight);
  return b;
}

// finite and within the file's bound
bool writable(const Eigen::MatrixXd& m) { return m.allFinite() && m.cwiseAbs().maxCoeff() <= max_abs_weight; }

void require_writable(const Eigen::MatrixXd& m, const std::string& where) {
  if (!writable(m)) {
    throw Error("agent file: " + where + " holds a value that is not finite or beyond +-" + bound_text() +
                ": such a net cannot be saved (did learning diverge?)");
  }
}

void put_matrix(std::ostringstream& out, const std::string& prefix, const Eigen::MatrixXd& m) {
  require_writable(m, prefix);
  out << prefix << " weights " << m.rows() << ' ' << m.cols();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) out << ' ' << exact(m(r, c));
  }
  out << '\n';
}

void put_vector(std::ostringstream& out, const std::string& prefix, const Eigen::VectorXd& v) {
  require_writable(v, prefix);
  out << prefix << " biases " << v.size();
  for (Eigen::Index i = 0; i < v.size(); ++i) out << ' ' << exact(v[i]);
  out << '\n';
}

void put_nets(std::ostringstream& out, const char* keyword, const std::vector<NetParams>& nets) {
  for (std::size_t n = 0; n < nets.size(); ++n) {
    for (std::size_t l = 0; l < nets[n].weights.size(); ++l) {
      const std::string prefix = std::string(keyword) + ' ' + std::to_string(n) + " layer " + std::to_string(l);
      put_matrix(out, prefix, nets[n].weights[l]);
      put_vector(out, prefix, nets[n].biases[l]);
    }
  }
}

}  // namespace

void detail::put_agent(std::ostringstream& out, const QconAgent& agent) {
  const QconConfig& c = agent.config();
  out << "agent\n";
  out << "state-size " << c.state_size << '\n';
  out << "actions " << c.action_count << '\n';
  out << "hidden";
  for (int h : c.hidden) out << ' ' << h;
  out << '\n';
  out << "hidden-activation " << to_string(c.hidden_activation) << '\n';
  out << "output-activation " << to_string(c.output_activation) << '\n';
  out << "slope " << exact(c.slope) << '\n';
  out << "init-range " << exact(c.init_range) << '\n';
  out << "learning-rate " << exact(c.learning_rate) << '\n';
  if (c.learning_rate_schedule) {
    const TemperatureSchedule& a = *c.learning_rate_schedule;
    out << "learning-rate-schedule " << to_string(a.kind) << ' ' << exact(a.start) << ' ' << exact(a.end) << ' '
        << exact(a.step) << ' ' << exact(a.factor) << '\n';
  }
  out << "discount " << exact(c.discount) << '\n';
  out << "architecture " << to_string(c.architecture) << '\n';
  if (c.architecture == Architecture::afterstate) {
    for (std::size_t a = 0; a < c.afterstate.offsets.size(); ++a) {
      out << "afterstate-offset " << a;
      for (double v : c.afterstate.offsets[a]) out << ' ' << exact(v);
      out << '\n';
    }
    out << "afterstate-ranges " << c.afterstate.ranges.size() << '\n';
    for (const InputRange& r : c.afterstate.ranges)
      out << "afterstate-range " << r.input << ' ' << exact(r.lower) << ' ' << exact(r.upper) << '\n';
  }
  out << "exploration " << to_string(c.exploration) << '\n';
  out << "epsilon " << exact(c.epsilon) << '\n';
  out << "persistence " << c.persistence << '\n';
  out << "schedule " << to_string(c.schedule.kind) << ' ' << exact(c.schedule.start) << ' ' << exact(c.schedule.end)
      << ' ' << exact(c.schedule.step) << ' ' << exact(c.schedule.factor) << '\n';
  out << "replay " << (c.replay.enabled ? "on" : "off") << ' ' << c.replay.lessons << ' ' << c.replay.passes << ' '
      << (c.replay.backwards ? "backwards" : "forwards") << '\n';
  out << "replay-kind " << to_string(c.replay.kind) << ' ' << c.replay.capacity << ' ' << c.replay.updates;
  // written since ending updates were added, and only when there are any
  if (c.replay.ending_updates > 0) out << ' ' << c.replay.ending_updates;
  out << '\n';
  out << "target " << (c.target.enabled ? "on" : "off") << ' ' << c.target.sync_interval << '\n';
  out << "double-q " << (c.double_q ? "on" : "off") << '\n';
  out << "advantage-scale " << exact(c.advantage_scale) << '\n';
  out << "policy-average " << (c.policy_average.enabled ? "on" : "off") << ' ' << exact(c.policy_average.rate);
  // written since the bias correction was added, and only when it is on
  if (c.policy_average.corrected) out << " corrected";
  out << '\n';
  out << "trial " << agent.state().trial << '\n';
  out << "updates " << agent.state().updates << '\n';
  put_nets(out, "net", agent.state().nets);
  put_nets(out, "target-net", agent.state().target_nets);
  put_nets(out, "averaged-net", agent.state().averaged_nets);
  out << "end-agent\n";
}

namespace {

bool key_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
}

}  // namespace

std::string detail::encode_token(const std::string& v) {
  static const char* hex = "0123456789ABCDEF";
  std::string out = v.empty() ? "%" : "";
  for (const char ch : v) {
    const auto c = static_cast<unsigned char>(ch);
    if (c <= 0x20 || c >= 0x7f || c == '%' || c == '#') {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

namespace {

using detail::encode_token;

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string header(const char* kind, const AgentMetadata& metadata) {
  return "qcon-agent " + std::to_string(agent_format_version) + "\n# docs/agent-format.md\nkind " + kind + "\n" +
         detail::metadata_lines(metadata);
}

template <class Enum>
Enum read_enum(TextReader& in, const char* keyword, std::optional<Enum> (*from)(std::string_view),
               const char* expected) {
  const Line& line = in.expect(keyword, 1);
  const auto v = from(line.tokens[1]);
  if (!v)
    in.fail(line.number,
            std::string(keyword) + ": unknown value '" + std::string(line.tokens[1]) + "'; expected " + expected);
  return *v;
}

bool read_switch(TextReader& in, const Line& line, std::size_t index, const char* what) {
  const std::string_view t = line.tokens[index];
  if (t == "on") return true;
  if (t == "off") return false;
  in.fail(line.number, std::string(what) + ": expected 'on' or 'off', got '" + std::string(t) + "'");
}

// a weight or bias, finite and within +-max_abs_weight
double weight(const TextReader& in, const Line& line, std::size_t index, const std::string& where, const char* what) {
  const double v = in.number(line, index, std::string("a ") + what);
  if (std::abs(v) > max_abs_weight) {
    in.fail(line.number, where + ": " + what + " " + std::string(line.tokens[index]) + " is beyond +-" + bound_text() +
                             ", which no trained net comes near (a corrupt or hand-made file)");
  }
  return v;
}

// a schedule line: KEYWORD KIND START END STEP FACTOR
TemperatureSchedule read_schedule(TextReader& in, const char* keyword) {
  const Line& s = in.expect(keyword, 5);
  const std::string k(keyword);
  const auto kind = schedule_from_string(s.tokens[1]);
  if (!kind) in.fail(s.number, k + ": unknown kind '" + std::string(s.tokens[1]) + "'");
  TemperatureSchedule out;
  out.kind = *kind;
  out.start = in.number(s, 2, k + " start");
  out.end = in.number(s, 3, k + " end");
  out.step = in.number(s, 4, k + " step");
  out.factor = in.number(s, 5, k + " factor");
  return out;
}

NetParams read_net(TextReader& in, const char* keyword, std::size_t index, const NetShape& shape) {
  NetParams p;
  for (int l = 0; l < shape.layers(); ++l) {
    const auto rows = shape.sizes[static_cast<std::size_t>(l) + 1];
    const auto cols = shape.sizes[static_cast<std::size_t>(l)];
    const std::string where = std::string(keyword) + " " + std::to_string(index) + " layer " + std::to_string(l);
    const Line& w = in.expect(keyword);
    if (w.tokens.size() < 6 || w.tokens[1] != std::to_string(index) || w.tokens[2] != "layer" ||
        w.tokens[3] != std::to_string(l) || w.tokens[4] != "weights") {
      in.fail(w.number, "expected '" + where + " weights ROWS COLS ...'");
    }
    const long long r = in.integer(w, 5, "rows", 1, max_count);
    const long long c = in.integer(w, 6, "columns", 1, max_count);
    if (r != rows || c != cols) {
      in.fail(w.number, where + " is " + std::to_string(r) + " x " + std::to_string(c) + " but the config makes it " +
                            std::to_string(rows) + " x " + std::to_string(cols) + " (wrong shape)");
    }
    if (w.tokens.size() != static_cast<std::size_t>(7 + r * c)) {
      in.fail(w.number, where + ": expected " + std::to_string(r * c) + " weights, got " +
                            std::to_string(w.tokens.size() - 7) + " (truncated or corrupt)");
    }
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index i = 0; i < rows; ++i) {
      for (Eigen::Index j = 0; j < cols; ++j) {
        m(i, j) = weight(in, w, static_cast<std::size_t>(7 + i * cols + j), where, "weight");
      }
    }
    const Line& b = in.expect(keyword);
    if (b.tokens.size() < 6 || b.tokens[1] != std::to_string(index) || b.tokens[3] != std::to_string(l) ||
        b.tokens[4] != "biases") {
      in.fail(b.number, "expected '" + where + " biases COUNT ...'");
    }
    const long long n = in.integer(b, 5, "bias count", 1, max_count);
    if (n != rows || b.tokens.size() != static_cast<std::size_t>(6 + n)) {
      in.fail(b.number, where + ": expected " + std::to_string(rows) + " biases (wrong shape, truncated or corrupt)");
    }
    Eigen::VectorXd v(rows);
    for (Eigen::Index i = 0; i < rows; ++i) v[i] = weight(in, b, static_cast<std::size_t>(6 + i), where, "bias");
    p.weights.push_back(std::move(m));
    p.biases.push_back(std::move(v));
  }
  return p;
}

// "policy-average on|off RATE [corrected]": the bias correction is written only when on
PolicyAverageConfig read_policy_average(TextReader& in) {
  const Line& a = in.expect("policy-average");
  if (a.tokens.size() != 3 && a.tokens.size() != 4) {
    in.fail(a.number, "'policy-average' takes 2 or 3 values, got " + std::to_string(a.tokens.size() - 1));
  }
  PolicyAverageConfig p;
  p.enabled = read_switch(in, a, 1, "policy-average");
  p.rate = in.number(a, 2, "policy-average rate");
  if (a.tokens.size() == 4) {
    if (a.tokens[3] != "corrected") {
      in.fail(a.number, "policy-average: expected 'corrected' after the rate, got '" + std::string(a.tokens[3]) + "'");
    }
    p.corrected = true;
  }
  return p;
}

}  // namespace

QconAgent detail::read_agent(TextReader& in) {
  const Line& start = in.expect("agent", 0);
  QconConfig c;
  c.state_size = static_cast<int>(in.integer(in.expect("state-size", 1), 1, "state-size", 1, 4096));
  c.action_count = static_cast<int>(in.integer(in.expect("actions", 1), 1, "actions", 1, 1024));
  const Line& hidden = in.expect("hidden");
  if (hidden.tokens.size() > 9) in.fail(hidden.number, "at most 8 hidden layers");
  c.hidden.clear();
  for (std::size_t i = 1; i < hidden.tokens.size(); ++i) {
    c.hidden.push_back(static_cast<int>(in.integer(hidden, i, "a hidden layer size", 1, 4096)));
  }
  c.hidden_activation = read_enum<Activation>(in, "hidden-activation", activation_from_string,
                                              "lin, logistic, symmetric, tanh or linear");
  c.output_activation = read_enum<Activation>(in, "output-activation", activation_from_string,
                                              "lin, logistic, symmetric, tanh or linear");
  c.slope = in.number(in.expect("slope", 1), 1, "slope");
  c.init_range = in.number(in.expect("init-range", 1), 1, "init-range");
  c.learning_rate = in.number(in.expect("learning-rate", 1), 1, "learning-rate");
  // written only when the learning rate decays
  if (in.next_is("learning-rate-schedule")) c.learning_rate_schedule = read_schedule(in, "learning-rate-schedule");
  c.discount = in.number(in.expect("discount", 1), 1, "discount");
  c.architecture =
      read_enum<Architecture>(in, "architecture", architecture_from_string, "net-per-action, single-net or afterstate");
  if (c.architecture == Architecture::afterstate) {
    for (int a = 0; a < c.action_count; ++a) {
      const Line& o = in.expect("afterstate-offset", c.state_size + 1);
      if (in.integer(o, 1, "afterstate-offset action", 0, c.action_count - 1) != a) {
        in.fail(o.number, "afterstate-offset: expected action " + std::to_string(a));
      }
      std::vector<double> row;
      for (int i = 0; i < c.state_size; ++i)
        row.push_back(in.number(o, static_cast<std::size_t>(i) + 2, "afterstate offset"));
      c.afterstate.offsets.push_back(std::move(row));
    }
    const long long ranges = in.integer(in.expect("afterstate-ranges", 1), 1, "afterstate-ranges", 0, c.state_size);
    for (long long k = 0; k < ranges; ++k) {
      const Line& r = in.expect("afterstate-range", 3);
      InputRange range;
      range.input = static_cast<int>(in.integer(r, 1, "afterstate-range input", 0, c.state_size - 1));
      range.lower = in.number(r, 2, "afterstate-range lower");
      range.upper = in.number(r, 3, "afterstate-range upper");
      c.afterstate.ranges.push_back(range);
    }
  }
  c.exploration = read_enum<Exploration>(in, "exploration", exploration_from_string,
                                         "boltzmann, boltzmann-relative, epsilon-greedy, epsilon-annealed, "
                                         "epsilon-persistent or greedy");
  c.epsilon = in.number(in.expect("epsilon", 1), 1, "epsilon");
  // written since epsilon-persistent was added; older files cannot use it, so only they may lack the line
  if (in.next_is("persistence") || c.exploration == Exploration::epsilon_persistent)
    c.persistence = static_cast<int>(in.integer(in.expect("persistence", 1), 1, "persistence", 1, 10000));
  c.schedule = read_schedule(in, "schedule");
  {
    const Line& r = in.expect("replay", 4);
    c.replay.enabled = read_switch(in, r, 1, "replay");
    c.replay.lessons = static_cast<int>(in.integer(r, 2, "replay lessons", 1, 10000));
    c.replay.passes = static_cast<int>(in.integer(r, 3, "replay passes", 1, 100));
    if (r.tokens[4] != "backwards" && r.tokens[4] != "forwards")
      in.fail(r.number, "replay: expected backwards or forwards");
    c.replay.backwards = r.tokens[4] == "backwards";
  }
  // written since uniform replay was added; absent: Lin's lessons
  if (in.next_is("replay-kind")) {
    const Line& k = in.expect("replay-kind");
    // a fourth value, the ending updates, written since they were added and only when there are any
    if (k.tokens.size() != 4 && k.tokens.size() != 5) {
      in.fail(k.number, "'replay-kind' takes 3 or 4 values, got " + std::to_string(k.tokens.size() - 1));
    }
    const auto kind = replay_kind_from_string(k.tokens[1]);
    if (!kind) in.fail(k.number, "replay-kind: expected lessons or uniform, got '" + std::string(k.tokens[1]) + "'");
    c.replay.kind = *kind;
    c.replay.capacity = static_cast<int>(in.integer(k, 2, "replay capacity", 1, 10000000));
    c.replay.updates = static_cast<int>(in.integer(k, 3, "replay updates", 1, 64));
    if (k.tokens.size() == 5) {
      c.replay.ending_updates = static_cast<int>(in.integer(k, 4, "replay ending updates", 1, 64));
      if (c.replay.kind != ReplayKind::uniform) in.fail(k.number, "replay-kind: ending updates need uniform replay");
    }
  }
  {
    const Line& t = in.expect("target", 2);
    c.target.enabled = read_switch(in, t, 1, "target");
    c.target.sync_interval = static_cast<int>(in.integer(t, 2, "target sync interval", 1, max_count));
  }
  c.double_q = read_switch(in, in.expect("double-q", 1), 1, "double-q");
  // written since format 2; absent: Q-learning
  if (in.next_is("advantage-scale"))
    c.advantage_scale = in.number(in.expect("advantage-scale", 1), 1, "advantage-scale");
  // written since policy averaging was added (2026-12-15); absent: off
  if (in.next_is("policy-average")) c.policy_average = read_policy_average(in);
  try {
    c.validate();
  } catch (const Error& e) {
    in.fail(start.number, std::string("the agent's config is invalid: ") + e.what());
  }
  QconState state;
  state.trial = in.integer(in.expect("trial", 1), 1, "trial", 0, std::numeric_limits<long long>::max());
  state.updates = in.integer(in.expect("updates", 1), 1, "updates", 0, std::numeric_limits<long long>::max());
  const NetShape shape = c.net_shape();
  const std::size_t nets = c.net_count();
  for (std::size_t n = 0; n < nets; ++n) state.nets.push_back(read_net(in, "net", n, shape));
  if (c.target.enabled) {
    for (std::size_t n = 0; n < nets; ++n) state.target_nets.push_back(read_net(in, "target-net", n, shape));
  }
  if (c.policy_average.enabled) {
    for (std::size_t n = 0; n < nets; ++n) state.averaged_nets.push_back(read_net(in, "averaged-net", n, shape));
  }
  in.expect("end-agent", 0);
  try {
    return QconAgent(c, std::move(state));
  } catch (const Error& e) {
    in.fail(start.number, e.what());
  }
}

std::string detail::decode_token(const TextReader& in, const Line& line, std::size_t index, const std::string& what) {
  const std::string_view enc = line.tokens[index];
  std::string value;
  if (enc == "%") return value;
  for (std::size_t i = 0; i < enc.size(); ++i) {
    if (enc[i] != '%') {
      value += enc[i];
      continue;
    }
    if (i + 2 >= enc.size()) in.fail(line.number, what + ": '%' must be followed by two hex digits");
    const int a = hex_digit(enc[i + 1]), b = hex_digit(enc[i + 2]);
    if (a < 0 || b < 0) in.fail(line.number, what + ": '%' must be followed by two hex digits");
    value += static_cast<char>(a * 16 + b);
    i += 2;
  }
  return value;
}

std::string detail::metadata_lines(const AgentMetadata& metadata) {
  validate_metadata(metadata);
  std::string h = "metadata " + std::to_string(metadata.size()) + "\n";
  for (const auto& [k, v] : metadata) h += "meta " + k + " " + encode_token(v) + "\n";
  return h;
}

AgentMetadata detail::read_metadata(TextReader& in) {
  AgentMetadata metadata;
  const long long count = in.integer(in.expect("metadata", 1), 1, "metadata count", 0, 10000);
  for (long long i = 0; i < count; ++i) {
    const Line& m = in.expect("meta", 2);
    const std::string key(m.tokens[1]);
    if (key.size() > 64 || !std::all_of(key.begin(), key.end(), key_char)) {
      in.fail(m.number, "meta: key '" + key + "' must be 1 to 64 characters of A-Z a-z 0-9 . _ -");
    }
    metadata.emplace_back(key, detail::decode_token(in, m, 2, "meta " + key));
  }
  return metadata;
}

std::string detail::with_checksum(std::string text) { return text + "checksum fnv1a-64 " + fnv1a64(text) + "\n"; }

void detail::expect_checksum(TextReader& in, std::string_view text) {
  const Line& c = in.expect("checksum", 2);
  if (c.tokens[1] != "fnv1a-64") {
    in.fail(c.number, "checksum: expected 'fnv1a-64', got '" + std::string(c.tokens[1]) + "'");
  }
  if (c.tokens[2].size() != 16 || c.tokens[2].find_first_not_of("0123456789abcdef") != std::string_view::npos) {
    in.fail(c.number,
            "checksum: expected 16 hex digits, got '" + std::string(c.tokens[2]) + "' (truncated or corrupt)");
  }
  const auto at = static_cast<std::size_t>(c.tokens[0].data() - text.data());
  const std::string actual = fnv1a64(text.substr(0, at));
  if (c.tokens[2] != actual) {
    in.fail(c.number, "checksum: the content hashes to " + actual + ", not " + std::string(c.tokens[2]) +
                          ": the file was changed or damaged after it was written");
  }
  if (!in.at_end()) in.fail_here("unexpected text after 'end' and its checksum");
}

namespace {

using detail::read_agent;
using detail::with_checksum;

struct Header {
  AgentFileKind kind = AgentFileKind::qcon;
  int version = agent_format_version;
  AgentMetadata metadata;
};

Header read_header(TextReader& in) {
  Header out;
  const Line& h = in.expect("qcon-agent", 1);
  if (h.tokens[1] == "1") {
    out.version = 1;
  } else if (h.tokens[1] == "2") {
    out.version = 2;
  } else if (h.tokens[1] != std::to_string(agent_format_version)) {
    in.fail(h.number, "unsupported agent format version '" + std::string(h.tokens[1]) +
                          "'; this build reads versions 1 to " + std::to_string(agent_format_version));
  }
  const Line& k = in.expect("kind", 1);
  if (k.tokens[1] == "qcon") {
    out.kind = AgentFileKind::qcon;
  } else if (k.tokens[1] == "committee") {
    out.kind = AgentFileKind::committee;
  } else {
    in.fail(k.number, "kind: expected 'qcon' or 'committee', got '" + std::string(k.tokens[1]) + "'");
  }
  if (out.version == 1) return out;
  out.metadata = detail::read_metadata(in);
  return out;
}

// "end", then (since version 3) the checksum of every byte before the checksum line
void expect_end(TextReader& in, std::string_view text, int version) {
  in.expect("end", 0);
  if (version >= 3) {
    detail::expect_checksum(in, text);
  } else if (!in.at_end()) {
    in.fail_here("unexpected text after 'end'");
  }
}

Eigen::VectorXd read_values(TextReader& in, const char* keyword, std::size_t count) {
  const Line& line = in.expect(keyword, static_cast<int>(count));
  Eigen::VectorXd v(static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i) v[static_cast<Eigen::Index>(i)] = in.number(line, i + 1, keyword);
  return v;
}

}  // namespace

void validate_metadata(const AgentMetadata& metadata) {
  if (metadata.size() > 10000) throw Error("agent metadata: at most 10000 entries");
  for (const auto& [k, v] : metadata) {
    if (k.empty() || k.size() > 64 || !std::all_of(k.begin(), k.end(), key_char)) {
      throw Error("agent metadata: key '" + k + "' must be 1 to 64 characters of A-Z a-z 0-9 . _ -");
    }
    if (v.size() > 65536) throw Error("agent metadata: the value of '" + k + "' is longer than 64 KiB");
  }
}

bool state_writable(const QconState& state) {
  for (const auto* nets : {&state.nets, &state.target_nets, &state.averaged_nets}) {
    for (const NetParams& n : *nets) {
      for (const Eigen::MatrixXd& w : n.weights) {
        if (!writable(w)) return false;
      }
      for (const Eigen::VectorXd& b : n.biases) {
        if (!writable(b)) return false;
      }
    }
  }
  return true;
}

std::string format_agent(const QconAgent& agent, const AgentMetadata& metadata) {
  std::ostringstream out;
  out << header("qcon", metadata);
  detail::put_agent(out, agent);
  out << "end\n";
  return with_checksum(out.str());
}

std::string format_committee(const Committee& committee, const AgentMetadata& metadata) {
  std::ostringstream out;
  out << header("committee", metadata);
  out << "agents " << committee.agents().size() << '\n';
  out << "fallback " << committee.fallback() << '\n';
  for (const Region& r : committee.regions()) {
    out << "region " << r.name << ' ' << (r.kind == RegionKind::box ? "box" : "polygon") << ' ' << r.priority << '\n';
    out << "dims";
    for (int d : r.dims) out << ' ' << d;
    out << '\n';
    if (r.kind == RegionKind::box) {
      out << "lo";
      for (Eigen::Index i = 0; i < r.lo.size(); ++i) out << ' ' << exact(r.lo[i]);
      out << "\nhi";
      for (Eigen::Index i = 0; i < r.hi.size(); ++i) out << ' ' << exact(r.hi[i]);
      out << '\n';
    } else {
      out << "vertices " << r.vertices.size();
      for (const auto& v : r.vertices) out << ' ' << exact(v.x()) << ' ' << exact(v.y());
      out << '\n';
    }
    if (r.origin.size() != 0) {
      out << "origin";
      for (Eigen::Index i = 0; i < r.origin.size(); ++i) out << ' ' << exact(r.origin[i]);
      out << '\n';
    }
  }
  for (const QconAgent& a : committee.agents()) detail::put_agent(out, a);
  out << "end\n";
  return with_checksum(out.str());
}

AgentFileKind agent_file_kind(std::string_view text, const std::string& source) {
  TextReader in(text, source);
  return read_header(in).kind;
}

AgentFile parse_agent_file(std::string_view text, const std::string& source) {
  TextReader in(text, source);
  Header h = read_header(in);
  if (h.kind != AgentFileKind::qcon) in.fail(in.last().number, "the file holds a committee, not one agent");
  QconAgent agent = read_agent(in);
  expect_end(in, text, h.version);
  return {std::move(agent), std::move(h.metadata), h.version};
}

QconAgent parse_agent(std::string_view text, const std::string& source) {
  return std::move(parse_agent_file(text, source).agent);
}

Committee parse_committee(std::string_view text, const std::string& source) {
  return std::move(parse_committee_file(text, source).committee);
}

CommitteeFile parse_committee_file(std::string_view text, const std::string& source) {
  TextReader in(text, source);
  Header h = read_header(in);
  if (h.kind != AgentFileKind::committee) in.fail(in.last().number, "the file holds one agent, not a committee");
  const long long count = in.integer(in.expect("agents", 1), 1, "agents", 1, 100000);
  const Line& fallback_line = in.expect("fallback", 1);
  const int fallback = static_cast<int>(in.integer(fallback_line, 1, "fallback", -1, count - 1));
  std::vector<Region> regions;
  for (long long i = 0; i < count; ++i) {
    const Line& head = in.expect("region", 3);
    Region r;
    r.name = std::string(head.tokens[1]);
    if (head.tokens[2] == "box") {
      r.kind = RegionKind::box;
    } else if (head.tokens[2] == "polygon") {
      r.kind = RegionKind::polygon;
    } else {
      in.fail(head.number, "region kind: expected 'box' or 'polygon', got '" + std::string(head.tokens[2]) + "'");
    }
    r.priority = static_cast<int>(in.integer(head, 3, "priority", -1000000, 1000000));
    const Line& dims = in.expect("dims");
    if (dims.tokens.size() < 2 || dims.tokens.size() > 4097) in.fail(dims.number, "dims: expected 1 to 4096 indices");
    for (std::size_t k = 1; k < dims.tokens.size(); ++k) {
      r.dims.push_back(static_cast<int>(in.integer(dims, k, "a dimension", 0, 4095)));
    }
    if (r.kind == RegionKind::box) {
      r.lo = read_values(in, "lo", r.dims.size());
      r.hi = read_values(in, "hi", r.dims.size());
    } else {
      const Line& v = in.expect("vertices");
      const long long n = in.integer(v, 1, "vertex count", 3, 100000);
      if (v.tokens.size() != static_cast<std::size_t>(2 + 2 * n)) {
        in.fail(v.number, "vertices: expected " + std::to_string(2 * n) + " coordinates");
      }
      for (long long k = 0; k < n; ++k) {
        const auto at = static_cast<std::size_t>(2 + 2 * k);
        r.vertices.emplace_back(in.number(v, at, "a vertex x"), in.number(v, at + 1, "a vertex y"));
      }
    }
    // the agent's own frame, optional
    if (in.next_is("origin")) {
      const Line& o = in.expect("origin");
      if (o.tokens.size() < 2 || o.tokens.size() > 4097) in.fail(o.number, "origin: expected 1 to 4096 values");
      r.origin.resize(static_cast<Eigen::Index>(o.tokens.size() - 1));
      for (std::size_t k = 1; k < o.tokens.size(); ++k) {
        r.origin[static_cast<Eigen::Index>(k - 1)] = in.number(o, k, "an origin value");
      }
    }
    regions.push_back(std::move(r));
  }
  std::vector<QconAgent> agents;
  for (long long i = 0; i < count; ++i) agents.push_back(read_agent(in));
  expect_end(in, text, h.version);
  try {
    return {Committee(std::move(agents), std::move(regions), fallback), std::move(h.metadata), h.version};
  } catch (const Error& e) {
    in.fail(fallback_line.number, e.what());
  }
}

void save_agent(const QconAgent& agent, const std::filesystem::path& path, const AgentMetadata& metadata) {
  detail::write_atomically(path, format_agent(agent, metadata));
}

void save_committee(const Committee& committee, const std::filesystem::path& path, const AgentMetadata& metadata) {
  detail::write_atomically(path, format_committee(committee, metadata));
}

AgentFile load_agent_file(const std::filesystem::path& path) {
  return parse_agent_file(detail::read_bounded(path, max_agent_file_bytes), path.string());
}

CommitteeFile load_committee_file(const std::filesystem::path& path) {
  return parse_committee_file(detail::read_bounded(path, max_agent_file_bytes), path.string());
}

QconAgent load_agent(const std::filesystem::path& path) {
  return parse_agent(detail::read_bounded(path, max_agent_file_bytes), path.string());
}

Committee load_committee(const std::filesystem::path& path) {
  return parse_committee(detail::read_bounded(path, max_agent_file_bytes), path.string());
}

AgentFileKind load_agent_file_kind(const std::filesystem::path& path) {
  return agent_file_kind(detail::read_bounded(path, max_agent_file_bytes), path.string());
}

}  // namespace qcon
