// A deterministic mutational fuzzer for every reader of user files: mazes, URDFs, agents and committees, sweep
// records and (where the viewer is built) traces. Each starts from valid files, applies seeded random mutations
// (bit flips, bytes that matter to the formats, cut, repeated and deleted ranges, absurd numbers) and requires that
// the reader either accepts the input or throws the project's own error type, with a message; anything else (a
// crash, a sanitizer report, std::out_of_range, std::bad_alloc, a JSON library's error) fails, and the input is
// saved for replay. Run under ASan and UBSan in CI (.ci/run).
#include "check.hpp"

#include <brio/board_mechanism.hpp>
#include <brio/data_files.hpp>
#include <brio/error.hpp>
#include <brio/maze_format.hpp>
#include <qcon/qcon.hpp>

#include "default_sets.hpp"
#include "run_checkpoint.hpp"
#include "sweep_records.hpp"
#include "task_record.hpp"
#include "learning_errors.hpp"
#include "usage_error.hpp"
#ifdef BRIO_FUZZ_TRACES
#include "episodes.hpp"
#endif

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace {

// splitmix64: the fuzzer's own seeded generator
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

const std::vector<std::string> tokens{
    "0",    "-0",   "nan",  "inf", "-inf", "1e308", "-1e308", "1e-320", "1e999", "99999999999999999999",
    "-1",   "0x10", "",     " ",   "\t",   "\n",    "#",      ",",      "%",     "%zz",
    "\xff", "\xc3", "\r\n", "\0"};

std::string mutate(std::string text, Rng& rng) {
  const std::size_t count = 1 + rng.below(4);
  for (std::size_t m = 0; m < count; ++m) {
    const std::size_t at = rng.below(text.size() + 1);
    switch (rng.below(7)) {
      case 0:  // flip one bit
        if (at < text.size()) text[at] = static_cast<char>(text[at] ^ (1 << rng.below(8)));
        break;
      case 1:  // a byte that matters to the formats
        if (at < text.size()) text[at] = "0123456789-.e,\n #%\0"[rng.below(19)];
        break;
      case 2: {  // an absurd or special token
        const std::string& t = tokens[rng.below(tokens.size())];
        text.insert(at, t.empty() ? std::string(1, '\0') : t);
        break;
      }
      case 3:  // cut the rest
        text.resize(at);
        break;
      case 4: {  // delete a range
        const std::size_t n = rng.below(std::min<std::size_t>(64, text.size() - std::min(at, text.size()) + 1));
        if (at < text.size()) text.erase(at, n);
        break;
      }
      case 5: {  // repeat a range (a line twice, a block twice)
        if (at < text.size()) {
          const std::size_t n = rng.below(std::min<std::size_t>(200, text.size() - at) + 1);
          text.insert(at, text.substr(at, n));
        }
        break;
      }
      default: {  // a whole line replaced by another line of the file
        const std::size_t a = text.rfind('\n', at);
        const std::size_t b = text.find('\n', at);
        const std::size_t c = rng.below(text.size() + 1);
        const std::size_t d = text.rfind('\n', c), e = text.find('\n', c);
        if (a != std::string::npos && b != std::string::npos && d != std::string::npos && e != std::string::npos &&
            a < b && d < e) {
          const std::string other = text.substr(d, e - d);
          text.replace(a, b - a, other);
        }
        break;
      }
    }
  }
  return text;
}

int failures_saved = 0;

// runs the reader on many mutations of each seed; the reader may throw only the project's errors
void fuzz(const std::string& name, const std::vector<std::string>& seeds, int rounds,
          const std::function<void(const std::string&)>& read) {
  Rng rng{0x5eed0000ull + std::hash<std::string>{}(name) % 1000};
  int accepted = 0, refused = 0;
  for (int i = 0; i < rounds; ++i) {
    const std::string input = mutate(seeds[static_cast<std::size_t>(i) % seeds.size()], rng);
    std::string unexpected;
    try {
      read(input);
      ++accepted;
    } catch (const brio::Error& e) {
      ++refused;
      if (std::string(e.what()).empty()) unexpected = "an empty brio::Error";
    } catch (const qcon::Error& e) {
      ++refused;
      if (std::string(e.what()).empty()) unexpected = "an empty qcon::Error";
    } catch (const brio::learning::InputError& e) {
      ++refused;
      if (std::string(e.what()).empty()) unexpected = "an empty learning::InputError";
    } catch (const brio::app::UsageError& e) {
      ++refused;
      if (std::string(e.what()).empty()) unexpected = "an empty UsageError";
    } catch (const std::exception& e) {
      unexpected = std::string("a stray exception: ") + e.what();
    }
    if (!unexpected.empty()) {
      const auto saved = std::filesystem::temp_directory_path() /
                         ("brio-fuzz-" + name + "-" + std::to_string(failures_saved++) + ".input");
      std::ofstream(saved, std::ios::binary) << input;
      test::fail(__FILE__, __LINE__,
                 name + " round " + std::to_string(i) + ": " + unexpected + " (input saved to " + saved.string() + ")");
    }
  }
  std::printf("%-10s %6d inputs: %6d accepted, %6d refused with the project's error\n", name.c_str(), rounds, accepted,
              refused);
  // the mutations must reach past the first line: some inputs are accepted, most are refused
  CHECK(refused > rounds / 4);
}

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// a temporary file for readers that take a path
std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("brio-fuzz-" + std::to_string(::getpid()) + "-" + name);
}

void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

// the text with its last line "checksum fnv1a-64 H" made to match the bytes before it (when it has one)
std::string resealed(const std::string& text) {
  const auto last = text.rfind("checksum fnv1a-64 ");
  if (last == std::string::npos) return text;
  const std::string body = text.substr(0, last);
  return body + "checksum fnv1a-64 " + brio::learning::fnv1a64_hex(body) + "\n";
}

// a records file of format 3 with every row's check made to match its plan line and row (when the plan parses)
std::string records_resealed(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t end = text.find('\n', at);
    lines.push_back(text.substr(at, end == std::string::npos ? std::string::npos : end - at));
    if (end == std::string::npos) break;
    at = end + 1;
  }
  if (lines.size() < 5 || lines[1].rfind("# plan ", 0) != 0) return text;
  brio::learning::SweepIdentity id;
  id.plan = nlohmann::json::parse(lines[1].substr(7), nullptr, false);
  if (id.plan.is_discarded()) return text;
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string line = lines[i];
    const auto comma = line.rfind(',');
    if (i >= 4 && comma != std::string::npos)
      line = line.substr(0, comma) + "," + brio::learning::record_check(id, line.substr(0, comma));
    out += line + (i + 1 < lines.size() ? "\n" : "");
  }
  return out;
}

}  // namespace

// mutations per seed and reader (the executable's argument; 4000 by default)
int rounds = 4000;

TEST_CASE(mazes) {
  const auto data = brio::data_directory();
  std::vector<std::string> mazes;
  for (const char* m : {"two-holes", "easy", "classic"})
    mazes.push_back(file_text(data / "mazes" / (std::string(m) + ".maze")));
  mazes.push_back(file_text(std::filesystem::path(BRIO_TEST_DATA_DIR) / "two-areas.maze"));
  fuzz("maze", mazes, rounds, [](const std::string& t) { (void)brio::parse_maze(t, "fuzz.maze"); });
}

TEST_CASE(urdfs) {
  const std::string urdf = file_text(brio::default_board_urdf_path());
  fuzz("urdf", {urdf}, rounds / 4, [](const std::string& t) { (void)brio::parse_board_urdf(t, "fuzz.urdf"); });
}

TEST_CASE(agents_and_committees) {
  qcon::QconConfig c;
  c.state_size = 3;
  c.action_count = 2;
  c.hidden = {4};
  qcon::QconConfig after = c;
  after.architecture = qcon::Architecture::afterstate;
  after.afterstate.offsets = {{0.1, 0, 0}, {-0.1, 0, 0}};
  after.afterstate.ranges = {{0, -1, 1}};
  after.target.enabled = true;
  const qcon::QconAgent a(c, 1), b(after, 2);
  qcon::Region all;
  all.name = "all";
  all.dims = {0};
  all.lo = Eigen::VectorXd::Constant(1, -10.0);
  all.hi = Eigen::VectorXd::Constant(1, 10.0);
  const std::vector<std::string> agents{qcon::format_agent(a, {{"brio.maze", "two-holes"}}), qcon::format_agent(b)};
  fuzz("agent", agents, rounds, [](const std::string& t) { (void)qcon::parse_agent_file(t, "fuzz.qcon"); });
  fuzz("committee", {qcon::format_committee(qcon::Committee({a}, {all}, -1))}, rounds / 2,
       [](const std::string& t) { (void)qcon::parse_committee_file(t, "fuzz.qcon"); });
}

TEST_CASE(checkpoints) {
  qcon::QconConfig c;
  c.state_size = 3;
  c.action_count = 2;
  c.hidden = {4};
  // checkpoints: the checksum is checked first, so half the mutations get a fresh checksum to reach the content
  std::vector<std::string> checkpoints;
  for (const qcon::ReplayKind kind : {qcon::ReplayKind::uniform, qcon::ReplayKind::lessons}) {
    qcon::QconConfig r = c;
    r.replay.enabled = true;
    r.replay.kind = kind;
    r.replay.capacity = 4;
    r.replay.lessons = 2;
    r.replay.ending_updates = kind == qcon::ReplayKind::uniform ? 1 : 0;  // and its endings section
    qcon::QconAgent learner(r, 3);
    qcon::Transition t{Eigen::Vector3d(0.1, -0.2, 0.3), 1, -0.5, Eigen::Vector3d(0.2, -0.1, 0.25), false};
    for (int i = 0; i < 6; ++i) {
      t.terminal = i == 5;
      learner.learn(t);
      if (i % 3 == 2) learner.end_trial();
    }
    checkpoints.push_back(qcon::format_checkpoint({2, 6, 1, -1, {1, 2, 3, 4}}, learner, {{"brio.seed", "3"}},
                                                  {{"counters", "1", "2"}, {"trial", "1", "600", "0"}}));
  }
  fuzz("checkpoint", checkpoints, rounds,
       [](const std::string& t) { (void)qcon::parse_checkpoint((t.size() & 1) != 0 ? resealed(t) : t, "fuzz.ckpt"); });
}

// brio's own checkpoint rows behind a valid checksum: every counter and index range-checked (issue 41)
TEST_CASE(brio_checkpoints) {
  using namespace brio::learning;
  RunResult r;
  RunCounters counters;
  for (int t = 1; t <= 3; ++t) {
    r.rows.push_back({t, 30 + t, brio::TaskEnd::hole, -1.0, 0.9, -1});
    counters.training_actions += 30 + t;
  }
  r.curve.push_back({3, 10, 6, 30.5, 4, 600.0, 0, 0.0});
  r.last_evaluation.push_back({0, 29, -1.0, true, 1});
  counters.evaluation_actions = 2000;
  counters.physics_steps = 40000;
  qcon::QconConfig c;
  c.state_size = 3;
  c.action_count = 2;
  c.hidden = {4};
  qcon::QconAgent agent(c, 3);
  for (int t = 0; t < 3; ++t) agent.end_trial();
  const std::string text =
      qcon::format_checkpoint({3, 96, 1, -1, {1, 2, 3, 4}}, agent, {{"brio.seed", "3"}}, progress_payload(r, counters));
  fuzz("brio-ckpt", {text}, rounds, [](const std::string& t) {
    const qcon::TrainingCheckpoint k = qcon::parse_checkpoint((t.size() & 3) != 0 ? resealed(t) : t, "fuzz.ckpt");
    RunResult back;
    RunCounters back_counters;
    restore_progress(k.payload, "fuzz.ckpt", back, back_counters);
  });
}

// agent files with brio's task record behind a valid checksum: every recorded value checked as its flag's
TEST_CASE(task_records) {
  using namespace brio::learning;
  const RunSpec spec = default_run_spec(TaskKind::two_holes, Learner::lasting);
  const brio::Maze maze = brio::load_maze_by_name(spec.maze);
  const brio::BoardMechanism mechanism = brio::load_board_mechanism(brio::default_board_urdf_path());
  qcon::QconConfig c;
  c.state_size = 3;
  c.action_count = 2;
  c.hidden = {2};
  const std::string text =
      qcon::format_agent(qcon::QconAgent(c, 1), to_metadata(make_task_record(spec, maze, mechanism)));
  fuzz("record", {text}, rounds, [](const std::string& t) {
    const qcon::AgentFile file = qcon::parse_agent_file((t.size() & 3) != 0 ? resealed(t) : t, "fuzz.qcon");
    (void)from_metadata(file.metadata, "fuzz.qcon");
  });
}

TEST_CASE(sweep_records) {
  const std::string records =
      "# brio sweep records 1\n"
      "# plan {\"area\":-1,\"brio\":\"0.1.0\",\"curves\":true,\"learner\":\"lasting\",\"mazes\":{\"two-holes\":"
      "\"92988437be745417\"},\"measure\":\"stable\",\"param\":\"alpha\",\"runs\":2,\"seed\":1,\"settings\":[],"
      "\"steps\":600,\"trials\":40,\"urdf\":\"14ea3c753644b6ce\",\"values\":[\"0.01\",\"0.02\"]}\n"
      "# shard 1/1\n"
      "param,value,run,seed,first_full_trial,greedy_learned_trial,trials,actions,physics_steps,stable_learned_trial,"
      "curve\n"
      "alpha,0.01,0,1,8,10,40,31191,1559550,,10:10:0:0:10:600:0:0;20:10:1:23.399999999999999:9:600:0:0\n"
      "alpha,0.01,1,2,9,10,40,36516,1825800,,\n";
  // today's format: a row's check behind it, made to match for three mutations in four so they reach the rows
  brio::learning::SweepIdentity id;
  id.plan = nlohmann::json::parse(
      "{\"area\":-1,\"brio\":\"0.1.0\",\"curves\":false,\"learner\":\"lasting\",\"mazes\":{\"two-holes\":"
      "\"92988437be745417\"},\"measure\":\"stable\",\"param\":\"alpha\",\"runs\":2,\"seed\":1,\"settings\":[],"
      "\"steps\":600,\"trials\":40,\"urdf\":\"14ea3c753644b6ce\",\"values\":[\"0.01\",\"0.02\"]}");
  std::string journal = brio::learning::records_header(id, {1, 1});
  for (const char* row : {"alpha,0.01,0,1,8,10,40,31191,1559550,,,", "alpha,0.02,1,2,3,,7,316,15800,,7,912"}) {
    journal += std::string(row) + "," + brio::learning::record_check(id, row) + "\n";
  }
  std::string part = brio::learning::records_header(id, {2, 3});
  part += std::string("alpha,0.01,1,2,9,10,40,36516,1825800,,,") + "," +
          brio::learning::record_check(id, "alpha,0.01,1,2,9,10,40,36516,1825800,,,") + "\n";
  const auto records_file = scratch("records.csv");
  fuzz("records", {records, journal, part}, rounds, [&](const std::string& t) {
    write_file(records_file, (t.size() & 3) != 0 ? records_resealed(t) : t);
    (void)brio::learning::read_records(records_file, (t.size() & 1) != 0);
  });
  std::filesystem::remove(records_file);
}

#ifdef BRIO_FUZZ_TRACES
TEST_CASE(traces) {
  const std::string trace =
      "time_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,roll_deg,pitch_deg,event\n"
      "0.000000,0.05,0.05,0.00635,0,0,0,0,0,none\n"
      "0.010000,0.0500412,0.05,0.00635,0.00823,0,0,0,0.6,none\n"
      "0.020000,0.0501646,0.05,0.00635,0.0165,0,-1e-05,0,1.2,hole\n";
  brio::view::TraceBounds bounds;
  bounds.field_x = 0.3;
  bounds.field_y = 0.2;
  bounds.frame = 0.01;
  bounds.max_speed = 5.0;
  const auto trace_file = scratch("trace.csv");
  fuzz("trace", {trace}, rounds, [&](const std::string& t) {
    write_file(trace_file, t);
    (void)brio::view::TraceReplay(trace_file, bounds);
  });
  std::filesystem::remove(trace_file);
}
#endif

int main(int argc, char** argv) {
  const test::Options options = test::options(argc, argv);
  if (!options.args.empty()) rounds = std::atoi(options.args[0].c_str());
  return test::run_cases("test_fuzz_parsers", options);
}
