#include "default_sets.hpp"

#include "committee_training.hpp"
#include "parameters.hpp"

#include <brio/learning_task.hpp>

#include <algorithm>

namespace brio::learning {
namespace {

// what both learners share: the thesis's annealing, raised floor, and plain Q-learning
const std::vector<DefaultChoice> learner_common_choices = {
    {"schedule", "exponential:1:0.1:0.91",
     "thesis §4.2.3, The Temperature T: from 1 by 'a factor 0.09' per trial, read as T <- 0.91 T; the floor 0.1, "
     "not Table 4.3's 0.0002: study 2, the temperature's floor"},
    {"advantage", "1", "thesis §4.1: Q-learning"},
};

// the thesis's learner: its Table 4.3 and Lin's QCON as §4.1 uses it
const std::vector<DefaultChoice> thesis_learner_choices = {
    {"alpha", "0.2", "thesis Table 4.3"},
    {"hidden", "10", "thesis Table 4.3 and Table 4.2"},
    {"gamma", "0.8", "thesis Table 4.3 and §4.2.3, The Discount Factor"},
    {"activation", "lin", "thesis §4.2.3, The Activation Function: Lin's variation of the sigmoid"},
    {"explore", "boltzmann", "thesis Table 4.3: stochastic selection, e^(Q/T)"},
    {"architecture", "net-per-action", "thesis §4.1: one net per discrete action"},
};

// the lasting learner, the default: chosen on seeds 1-5 (averaging on 1-10), reported on seeds 11-30
const std::vector<DefaultChoice> lasting_learner_choices = {
    {"alpha", "0.01", "study S3: a candidate that mostly lasts"},
    {"hidden", "40", "study S3"},
    {"gamma", "0.95", "study S3"},
    {"activation", "tanh", "study S3"},
    {"explore", "epsilon-greedy:0.05", "study S3"},
    {"architecture", "afterstate", "study S3: one net valuing the state each action commands"},
    {"replay", "uniform:100000:4", "study S3: updates on transitions drawn from the last 100000"},
    {"target", "1000", "study S3: target nets copied every 1000 updates"},
    {"average", "corrected:0.000003",
     "study S3, under the rising rule: greedy play from nets averaged over ~140 trials; bias-corrected in study "
     "S23, so that it does not follow the initial nets for hundreds of trials"},
    {"restart", "100", "study S23: a run whose evaluations have not passed for 100 trials starts again"},
};

// the thesis's two holes task: -1 in a hole and nothing else (thesis section 4.2.3, "The Reward Function")
const std::vector<DefaultChoice> two_holes_choices = {
    {"reward", "-1/0", "thesis §4.2.3, the reward function"},
};

// an area's task, whichever learner trains it
const std::vector<DefaultChoice> area_task_choices = {
    {"reward", "-0.5/0", "thesis Table 4.3: -0.5 in a hole, +1 at the subgoal"},
    {"leave-reward", "-0.5", "docs/learning.md, Areas: rolling out of the area is as bad as a hole"},
    {"progress-reward", "1", "docs/learning.md, Areas: the whole stretch of path is worth 1 on the way"},
    {"leave-margin", "0", "study S10: 3 mm cost classic's committee every goal; the area ends at its rectangle"},
    {"wall-hold", "0", "study S11: a 3 mm hold did not help classic's committee"},
    {"start", "random", "thesis §4.3: trials start anywhere in the area"},
    {"start-speed", "0.1", "study S7: starts roll as fast as learnt areas hand over"},
    {"start-tilt", "1", "study S7: starts tilted as far as learnt areas hand over"},
    {"handover", "0.1:1", "study S7: a subgoal counts only as slow and level as the next area's starts"},
    {"handover-inside", "on", "study S12: a subgoal counts only inside the next area"},
    {"handover-stop", "0.002", "study S12: a subgoal counts only for a ball that braking stops clear of holes"},
    {"start-stop", "0.005",
     "study S25: random starts only where braking keeps the ball clear of holes, as a hand-over's; classic's a2"},
    {"inputs", "auto", "study S7: the path inputs, chosen on seeds 1-10"},
};

// the lasting learner on an area
const std::vector<DefaultChoice> area_lasting_choices = {
    {"replay", "uniform:100000:64", "study S7: 16 times the updates per action, on classic's a1 and a2, seeds 1-10"},
    {"alpha", "0.04", "study S7: 4 times the rate, on classic's a1 and a2, seeds 1-10"},
    {"explore", "epsilon-persistent:0.05:100", "study S7: exploration in runs of one tilt"},
    {"average", "0.00001", "study S7: greedy play from nets averaged over about the last 100 trials"},
    {"restart", "off", "study S23: chosen on two holes; the committee's areas train as the shipped agents did"},
    {"period", "0.025", "study S20: chosen on the format example's areas, reported on seeds 31-50"},
    {"gamma", "0.985", "study S20: chosen on the format example's areas, reported on seeds 31-50"},
    {"teacher", "10", "study S20: a lesson from the path-following rule every 10th trial"},
};

const char* learner_name(Learner learner) { return learner == Learner::lasting ? "lasting" : "thesis"; }

// the column of one default set in the tables: kind and learner
struct SetColumn {
  TaskKind kind;
  Learner learner;
  std::string title;
};

const std::vector<SetColumn>& columns() {
  static const std::vector<SetColumn> c = {
      {TaskKind::two_holes, Learner::lasting, "two holes"},
      {TaskKind::area, Learner::lasting, "area, board"},
      {TaskKind::two_holes, Learner::thesis, "two holes, --learner thesis"},
      {TaskKind::area, Learner::thesis, "area, --learner thesis"},
  };
  return c;
}

// the committee's own defaults on a board (brio train --all-areas), beside the area set its areas train with
std::vector<DefaultChoice> board_choices() {
  const CommitteeOptions o;
  return {
      {"--handover-rounds", std::to_string(o.handover_rounds), "study S13: rounds that play to 240 s, the best kept"},
      {"--polish-rounds", std::to_string(o.polish_rounds), "study S15: the weakest area retrained alone"},
      {"--speed-rounds", std::to_string(o.speed_rounds), "study S27: off, a choice-seed screen only"},
      {"--handover-check", o.check_handovers ? "on" : "off", "study S8: hand-overs checked by the next area"},
      {"--handover-check-actions", std::to_string(o.handover_check_actions),
       "study S8: 1 s of the next policy; 120 actions did worse in study S11"},
      {"--area-seeds", std::to_string(o.area_seeds), "one run per area; study S10 measures 3"},
  };
}

std::string escaped_cell(std::string text) {
  for (std::size_t i = 0; (i = text.find('|', i)) != std::string::npos; i += 2) text.replace(i, 1, "\\|");
  return text;
}

}  // namespace

const char* to_string(TaskKind kind) noexcept {
  switch (kind) {
    case TaskKind::two_holes: return "two-holes";
    case TaskKind::area: return "area";
    case TaskKind::board: return "board";
  }
  return "two-holes";
}

TaskKind task_kind(int area, bool all_areas) noexcept {
  if (all_areas) return TaskKind::board;
  return area >= 0 ? TaskKind::area : TaskKind::two_holes;
}

std::vector<DefaultChoice> learner_choices(Learner learner) {
  std::vector<DefaultChoice> out = learner_common_choices;
  const auto& own = learner == Learner::thesis ? thesis_learner_choices : lasting_learner_choices;
  out.insert(out.end(), own.begin(), own.end());
  return out;
}

std::vector<DefaultChoice> default_choices(TaskKind kind, Learner learner) {
  if (kind == TaskKind::two_holes) return two_holes_choices;
  std::vector<DefaultChoice> out = area_task_choices;
  if (learner == Learner::lasting) out.insert(out.end(), area_lasting_choices.begin(), area_lasting_choices.end());
  return out;
}

void use_learner(RunSpec& spec, Learner learner) {
  reset_learner(spec);
  for (const DefaultChoice& c : learner_choices(learner)) apply_parameter(spec, c.parameter, c.value);
}

RunSpec default_run_spec(TaskKind kind, Learner learner) {
  RunSpec spec;
  use_learner(spec, learner);
  spec.agent.state_size = LearningTask::state_size;
  spec.agent.action_count = static_cast<int>(LearningTask::actions.size());
  for (const DefaultChoice& c : two_holes_choices) apply_parameter(spec, c.parameter, c.value);
  if (kind == TaskKind::two_holes) return spec;
  for (const DefaultChoice& c : default_choices(kind, learner)) apply_parameter(spec, c.parameter, c.value);
  return spec;
}

std::string default_sets_help() {
  std::string out = "Default sets (the value each kind of task starts from; a flag changes only its own):\n";
  std::vector<std::vector<std::string>> rows{{"parameter"}};
  std::vector<RunSpec> specs;
  for (const SetColumn& c : columns()) {
    specs.push_back(default_run_spec(c.kind, c.learner));
    rows[0].push_back(c.title);
  }
  for (const Parameter& p : parameters()) {
    rows.push_back({p.name});
    for (const RunSpec& s : specs) rows.back().push_back(p.value(s));
  }
  // columns padded to their widest cell
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  for (const auto& row : rows) {
    std::string line = " ";
    for (std::size_t i = 0; i < row.size(); ++i) line += " " + row[i] + std::string(width[i] - row[i].size() + 1, ' ');
    while (line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  out += "Choices of each set, with the evidence they were made on:\n";
  for (const Learner learner : {Learner::lasting, Learner::thesis}) {
    out += std::string("  the ") + learner_name(learner) + " learner, under every kind of task:\n";
    for (const DefaultChoice& d : learner_choices(learner)) {
      out += "    " + d.parameter + "=" + d.value + "  (" + d.evidence + ")\n";
    }
  }
  for (const SetColumn& c : columns()) {
    out += "  " + c.title + ":\n";
    for (const DefaultChoice& d : default_choices(c.kind, c.learner)) {
      out += "    " + d.parameter + "=" + d.value + "  (" + d.evidence + ")\n";
    }
  }
  out += "  board (brio train --all-areas), beside the area set:\n";
  for (const DefaultChoice& d : board_choices())
    out += "    " + d.parameter + " " + d.value + "  (" + d.evidence + ")\n";
  return out;
}

std::string default_sets_markdown() {
  std::string out =
      "The default set of each kind of task (`apps/learning/default_sets.cpp`): a run of `brio train` or `brio "
      "sweep` starts from its kind's column (two holes without `--area`, an area with `--area K`, a board with "
      "`--all-areas`, whose areas each train with the area set), and a flag or `--set` changes the one value it "
      "names. Below the values, each set's choices with the evidence they were made on.\n\n| parameter |";
  std::string rule = "|---|";
  std::vector<RunSpec> specs;
  for (const SetColumn& c : columns()) {
    specs.push_back(default_run_spec(c.kind, c.learner));
    out += " " + c.title + " |";
    rule += "---|";
  }
  out += "\n" + rule + "\n";
  for (const Parameter& p : parameters()) {
    out += "| `" + p.name + "` |";
    for (const RunSpec& s : specs) out += " `" + escaped_cell(p.value(s)) + "` |";
    out += "\n";
  }
  out += "\n| set | choice | evidence |\n|---|---|---|\n";
  for (const Learner learner : {Learner::lasting, Learner::thesis}) {
    for (const DefaultChoice& d : learner_choices(learner)) {
      out += "| the " + std::string(learner_name(learner)) + " learner | `" + d.parameter + "=" +
             escaped_cell(d.value) + "` | " + d.evidence + " |\n";
    }
  }
  for (const Learner learner : {Learner::lasting, Learner::thesis}) {
    for (const TaskKind kind : {TaskKind::two_holes, TaskKind::area}) {
      for (const DefaultChoice& d : default_choices(kind, learner)) {
        out += "| " + std::string(to_string(kind)) + ", " + learner_name(learner) + " | `" + d.parameter + "=" +
               escaped_cell(d.value) + "` | " + d.evidence + " |\n";
      }
    }
  }
  for (const DefaultChoice& d : board_choices()) {
    out += "| board | `" + d.parameter + " " + d.value + "` | " + d.evidence + " |\n";
  }
  return out;
}

}  // namespace brio::learning
