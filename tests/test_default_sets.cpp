// the default set of each kind of task (apps/learning/default_sets.hpp): every value reads back as it is written,
// a flag changes its own value and no other, the help texts state the sets' values, and each choice cites evidence
// that exists
#include "check.hpp"

#include "default_sets.hpp"
#include "parameters.hpp"
#include "task_record.hpp"
#include "text_values.hpp"

#include <qcon/agent_file.hpp>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

using namespace brio::learning;

namespace {

struct Set {
  TaskKind kind;
  Learner learner;
  const char* name;
};

const std::vector<Set> sets = {
    {TaskKind::two_holes, Learner::lasting, "two holes"},
    {TaskKind::area, Learner::lasting, "area"},
    {TaskKind::board, Learner::lasting, "board"},
    {TaskKind::two_holes, Learner::thesis, "two holes, thesis learner"},
    {TaskKind::area, Learner::thesis, "area, thesis learner"},
};

// everything a run of spec writes about its settings: the task record and the agent's own configuration
std::string written(const RunSpec& spec) {
  TaskRecord record;
  record.spec = spec;
  std::string out;
  for (const auto& [key, value] : to_metadata(record)) out += key + "=" + value + "\n";
  return out + qcon::format_agent(qcon::QconAgent(run_agent_config(spec, brio::BoardMechanism{}), 1));
}

std::string where(const Set& set, const Parameter& p) { return std::string(set.name) + ", " + p.name; }

// true for texts naming the same value: equal, or equal numbers ("0.000003" and "3e-06")
bool same_value(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const auto x = brio::app::parse_finite(a);
  const auto y = brio::app::parse_finite(b);
  if (x && y) return *x == *y;
  // KIND:NUMBER (corrected:0.000003 against corrected:3e-06)
  const auto ka = a.rfind(':'), kb = b.rfind(':');
  return ka != std::string::npos && kb != std::string::npos && a.substr(0, ka) == b.substr(0, kb) &&
         same_value(a.substr(ka + 1), b.substr(kb + 1));
}

// the value a help text states after label ("default", "areas", "the thesis learner"), its trailing punctuation cut
std::string stated(const std::string& help, const std::string& label) {
  std::smatch m;
  if (!std::regex_search(help, m, std::regex("[(;] ?" + label + " ([^ ;,)]+)"))) return "";
  std::string v = m[1].str();
  while (!v.empty() && v.back() == ':') v.pop_back();
  return v;
}

}  // namespace

TEST_CASE(kinds_follow_the_options) {
  CHECK(task_kind(-1, false) == TaskKind::two_holes);
  CHECK(task_kind(0, false) == TaskKind::area);
  CHECK(task_kind(3, false) == TaskKind::area);
  CHECK(task_kind(-1, true) == TaskKind::board);
  CHECK(task_kind(0, true) == TaskKind::board);
  // a board trains each of its areas with the area set
  CHECK(written(default_run_spec(TaskKind::board)) == written(default_run_spec(TaskKind::area)));
  CHECK(written(default_run_spec(TaskKind::area)) != written(default_run_spec(TaskKind::two_holes)));
}

TEST_CASE(every_value_reads_back) {
  for (const Set& set : sets) {
    const RunSpec spec = default_run_spec(set.kind, set.learner);
    const std::string before = written(spec);
    for (const Parameter& p : parameters()) {
      RunSpec again = spec;
      apply_parameter(again, p.name, p.value(spec));
      if (written(again) != before) ::test::fail(__FILE__, __LINE__, where(set, p) + "=" + p.value(spec));
    }
  }
}

TEST_CASE(a_flag_changes_its_own_value_only) {
  for (const Set& set : sets) {
    const RunSpec spec = default_run_spec(set.kind, set.learner);
    for (const Parameter& p : parameters()) {
      if (same_value(p.value(spec), p.example)) continue;
      RunSpec changed = spec;
      apply_parameter(changed, p.name, p.example);
      if (p.value(changed) == p.value(spec)) ::test::fail(__FILE__, __LINE__, where(set, p) + ": value unchanged");
      for (const Parameter& q : parameters()) {
        // the temperature is the schedule's first and last value, a part of it
        const bool overlap =
            (p.name == "temperature" && q.name == "schedule") || (p.name == "schedule" && q.name == "temperature");
        if (q.name == p.name || overlap) continue;
        if (q.value(changed) != q.value(spec)) {
          ::test::fail(__FILE__, __LINE__,
                       where(set, p) + "=" + p.example + " changed " + q.name + ": " + q.value(spec) + " -> " +
                           q.value(changed));
        }
      }
    }
  }
}

TEST_CASE(help_texts_state_the_sets_values) {
  const RunSpec two_holes = default_run_spec(TaskKind::two_holes, Learner::lasting);
  const RunSpec area = default_run_spec(TaskKind::area, Learner::lasting);
  const RunSpec thesis = default_run_spec(TaskKind::two_holes, Learner::thesis);
  for (const Parameter& p : parameters()) {
    const std::string d = stated(p.help, "default");
    if (!d.empty() && !same_value(d, p.value(two_holes))) {
      ::test::fail(__FILE__, __LINE__, p.name + ": help says default " + d + ", the set has " + p.value(two_holes));
    }
    const std::string a = stated(p.help, "areas");
    if (!a.empty() && !same_value(a, p.value(area))) {
      ::test::fail(__FILE__, __LINE__, p.name + ": help says areas " + a + ", the set has " + p.value(area));
    }
    // an area value of its own is stated
    if (a.empty() && p.value(area) != p.value(two_holes)) {
      ::test::fail(__FILE__, __LINE__, p.name + ": help does not state the area set's " + p.value(area));
    }
    const std::string t = stated(p.help, "the thesis learner");
    if (!t.empty() && !same_value(t, p.value(thesis))) {
      ::test::fail(__FILE__, __LINE__,
                   p.name + ": help says the thesis learner " + t + ", the set has " + p.value(thesis));
    }
    if (t.empty() && p.value(thesis) != p.value(two_holes)) {
      ::test::fail(__FILE__, __LINE__, p.name + ": help does not state the thesis learner's " + p.value(thesis));
    }
  }
}

TEST_CASE(choices_cite_evidence_that_exists) {
  const std::filesystem::path root = BRIO_SOURCE_DIR;
  for (const Set& set : sets) {
    std::vector<DefaultChoice> choices = learner_choices(set.learner);
    for (const DefaultChoice& c : default_choices(set.kind, set.learner)) choices.push_back(c);
    for (const DefaultChoice& c : choices) {
      CHECK(find_parameter(c.parameter) != nullptr);
      std::smatch m;
      if (std::regex_search(c.evidence, m, std::regex("study (S?[0-9]+[a-z0-9]*)"))) {
        bool found = false;
        for (const auto& e : std::filesystem::directory_iterator(root / "docs" / "results")) {
          found = found || e.path().filename().string().rfind("study-" + m[1].str() + "-", 0) == 0;
        }
        if (!found) ::test::fail(__FILE__, __LINE__, c.parameter + ": no docs/results/study-" + m[1].str() + "-*.md");
      } else if (std::regex_search(c.evidence, m, std::regex("(docs/[a-z/]+\\.md)"))) {
        if (!std::filesystem::exists(root / m[1].str()))
          ::test::fail(__FILE__, __LINE__, c.parameter + ": " + m[1].str());
      } else if (c.evidence.rfind("thesis ", 0) != 0) {
        ::test::fail(__FILE__, __LINE__,
                     c.parameter + ": evidence names no study, doc or thesis section: " + c.evidence);
      }
    }
  }
}

// the thesis learner is the thesis's Table 4.3 (alpha 0.2, "lambda" 0.8 as its discount, H = 10, Boltzmann
// selection with T from 1) and §4.1's one net per action, under every kind of task
TEST_CASE(thesis_learner_is_table_4_3) {
  for (const TaskKind kind : {TaskKind::two_holes, TaskKind::area, TaskKind::board}) {
    const qcon::QconConfig a = default_run_spec(kind, Learner::thesis).agent;
    CHECK_NEAR(a.learning_rate, 0.2, 0.0);
    CHECK_NEAR(a.discount, 0.8, 0.0);
    CHECK(a.hidden == std::vector<int>{10});
    CHECK(a.exploration == qcon::Exploration::boltzmann);
    CHECK_NEAR(a.schedule.start, 1.0, 0.0);
    CHECK(a.architecture == qcon::Architecture::net_per_action);
    CHECK(!a.replay.enabled && !a.target.enabled && !a.policy_average.enabled);
  }
}

// a learner's set lays the same agent on any spec: what a run had set before (another learner, a --set) is gone
TEST_CASE(a_learner_replaces_the_other) {
  for (const Learner learner : {Learner::lasting, Learner::thesis}) {
    const Learner other = learner == Learner::lasting ? Learner::thesis : Learner::lasting;
    RunSpec from_other = default_run_spec(TaskKind::two_holes, other);
    apply_parameter(from_other, "alpha-schedule", "exponential:0.01:0.002:0.995");
    use_learner(from_other, learner);
    const RunSpec direct = default_run_spec(TaskKind::two_holes, learner);
    CHECK(written(from_other) == written(direct));
  }
}

TEST_MAIN("test_default_sets")
