#pragma once
// the default settings of each kind of task, one table per kind with the evidence each choice was made on: a run
// starts from its kind's set, and a flag or --set then changes the one value it names and never another

#include "run_spec.hpp"

#include <string>
#include <vector>

namespace brio::learning {

// the kinds of task a run trains, each with its own default set (brio parameters, docs/cli.md)
enum class TaskKind {
  two_holes,  // the whole field of a maze without a subgoal, the thesis's two holes task (no --area)
  area,       // one area of a maze, its subgoal the success (--area K)
  board,      // every area of a maze, one QCON each, as a committee from start to goal (--all-areas)
};

// "two-holes", "area" or "board"
const char* to_string(TaskKind kind) noexcept;
// the kind of task a run trains: board with all_areas, area for an area index >= 0, else two holes
TaskKind task_kind(int area, bool all_areas) noexcept;

// one choice of a default set: a parameter's value there, and where it was chosen
struct DefaultChoice {
  std::string parameter;  // a name of parameters()
  std::string value;      // its text, as --set NAME=VALUE takes it
  std::string evidence;   // the thesis's section or table, or the study of docs/results/ it was chosen on
};

// a learner's own set: the annealing both share, then its rate, units, discount, exploration, architecture, replay,
// target nets and averaging (the thesis's Table 4.3 for the thesis learner, study S3 for the lasting one)
std::vector<DefaultChoice> learner_choices(Learner learner);

// spec's agent reset (reset_learner) and set to learner's choices, every other field of spec left alone
void use_learner(RunSpec& spec, Learner learner);

// the choices kind makes on top of the learner's settings (use_learner) and the thesis's two holes rewards; a board
// trains each of its areas with the area set. Choices that tune the lasting learner are left out for the thesis one
std::vector<DefaultChoice> default_choices(TaskKind kind, Learner learner);

// the settings a run of kind starts from with learner: the learner's, then the kind's choices
RunSpec default_run_spec(TaskKind kind = TaskKind::two_holes, Learner learner = Learner::lasting);

// every parameter's value in the default sets as text: one line per parameter, a column per kind (brio parameters)
std::string default_sets_help();
// the same as a Markdown table, followed by each set's choices with their evidence (docs/cli.md)
std::string default_sets_markdown();

}  // namespace brio::learning
