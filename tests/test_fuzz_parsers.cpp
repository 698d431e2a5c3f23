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
  fuzz("checkpoint", checkpoints, rounds, [](const std::string& t) {
    std::string input = t;
    const auto last = input.rfind("checksum fnv1a-64 ");
    if ((t.size() & 1) != 0 && last != std::string::npos) {
      input = input.substr(0, last);
      input += "checksum fnv1a-64 " + brio::learning::fnv1a64_hex(input) + "\n";
    }
    (void)qcon::parse_checkpoint(input, "fuzz.ckpt");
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
  const auto records_file = scratch("records.csv");
  fuzz("records", {records}, rounds, [&](const std::string& t) {
    write_file(records_file, t);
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
