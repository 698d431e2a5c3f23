#pragma once
// everything one training run needs (maze, task, agent, physics, mechanism, limits, seed), the project's defaults,
// and the one seeding rule of greedy evaluations

#include "labyrinth_environment.hpp"

#include <brio/board_mechanism.hpp>
#include <brio/learning_task.hpp>
#include <brio/model.hpp>
#include <brio/path_speed_planner.hpp>
#include <qcon/qcon_agent.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace brio::learning {

// what "learnt" means for a run, and so when training stops (docs/learning.md)
enum class Measure {
  first_pass,  // the first greedy evaluation in which every start succeeds (the older, looser measure)
  stable,      // the first evaluation after which every evaluation of the next stable_window trials passes
};

// who plays a run's lessons (the teacher parameter's trials; docs/learning.md)
enum class TeacherRule {
  path,   // brio::follow_path: steer at a point just ahead on the marked path, the ball's velocity damped
  speed,  // brio::follow_speed_profile: the path-speed planner's law, braking into corners (teacher_planner)
};

struct RunSpec {
  std::string maze = "two-holes";  // file or built-in name
  TaskConfig task{};
  HandoverCheck handover_check;  // committee training: the next area's test of this area's hand-overs (none: all count)
  qcon::QconConfig agent{};
  PhysicsParams physics{};
  std::optional<double> servo_rate;  // servo rate (rad/s) for both joints; unset: the URDF's velocity limits
  long long max_trials = 1000;       // trial cap
  int max_steps = 600;               // actions per trial before it is cut off (the thesis: 600)
  int evaluate_every = 10;           // greedy evaluations every K trials once a trial has lasted max_steps
  int evaluation_starts = 10;        // greedy plays per evaluation, from random starts in the area
  double evaluation_span = 0.5;      // the evaluation starts come from this central fraction of the area
  std::uint64_t seed = 1;
  bool stop_when_learned = true;       // stop once the run has learnt by its measure
  bool divergence_is_outcome = false;  // a learner that diverges ends the run as a result (RunResult::diverged_trial),
                                       // not with an InstabilityError (sweeps)
  Measure measure = Measure::stable;
  int stable_pass = 9;      // stable: successes of evaluation_starts an evaluation needs
  int stable_window = 200;  // stable: trials after the learnt one whose every evaluation must pass
  int restart_after = 0;    // when no evaluation has passed (stable: stable_pass plays; first pass: all) for this many
                            // trials (counted from the start, the last restart or the last passing evaluation), start
                            // again with fresh nets, replay and exploration from seeds derived from seed, the trials
                            // counting on; 0: never
  bool curve = false;       // evaluate every evaluate_every trials for the whole run, every start played
  int teacher_every = 0;    // every K-th training trial (1st, K+1-th, ...) is played by the teacher; 0: none
  TeacherRule teacher_rule = TeacherRule::path;  // who plays the lessons
  bool path_inputs_where_possible = false;       // resolve_inputs gives inputs=path to areas with a stretch of path
  int keep_candidates = 0;  // 0: the agent as training ends is the run's agent; C: the best of it and the agents of
                            // the C best evaluations, played again from keep_starts fresh starts (keep=best)
  int keep_starts = 30;     // greedy plays from fresh starts that judge each kept candidate
};

// "path" or "speed" (the teacher-rule parameter and the checkpoint's record)
const char* to_string(TeacherRule rule) noexcept;
// the rule named name, or nullopt
std::optional<TeacherRule> teacher_rule_from_string(const std::string& name);
// the path-speed planner's setting the speed teacher plays for actions of action_step_deg: S27's best on classic at
// the largest action step it tried (0.1, 0.2, 0.3, 0.5, 1 deg) not above this one (0.1 deg's below 0.1)
PathSpeedPlannerConfig teacher_planner(double action_step_deg);

// "first-pass" or "stable" (the CLI's --measure and the task record)
const char* to_string(Measure measure) noexcept;
// the measure named name; throws InputError naming --measure otherwise
Measure measure_from_string(const std::string& name);

// true when greedy evaluations run from the first trials, all starts played (a curve, or the stable measure)
bool full_evaluations(const RunSpec& spec);

// the learner settings a run starts from (brio train --learner; docs/learning.md, "the two learners")
enum class Learner {
  lasting,  // the default: one net valuing afterstates, tanh units, uniform replay, target nets, epsilon-greedy
  thesis,   // the thesis's Table 4.3: one net per action, Lin's units, online updates, annealed Boltzmann
};

// the learner named name ("lasting" or "thesis"); throws InputError naming --learner otherwise
Learner learner_from_string(const std::string& name);

// the agent's fields no parameter sets (a linear output, epsilon 0.05), its optional parts (replay, a learning
// rate schedule, target nets, averaging) and the run's restarts back to their unset state, the ground a learner's default set is laid on
// (default_sets.hpp); every other field of spec is left alone
void reset_learner(RunSpec& spec);

// the bounds of a run's counts: what brio train's flags accept and what a task record may hold
struct RunLimits {
  static constexpr long long max_trials = 1000000;
  static constexpr int max_steps = 1000000;
  static constexpr int max_evaluation_starts = 1000;
  static constexpr int max_evaluate_every = 1000000;
  static constexpr int max_stable_window = 1000000;
  static constexpr int max_keep_candidates = 100;
  static constexpr int max_keep_starts = 10000;
};

// throws InputError naming the count ("trials", "steps", "evaluation starts", "evaluate every", "evaluation span",
// "stable pass", "stable window", "keep") that is outside RunLimits
void validate_run_limits(const RunSpec& spec);

// throws InputError naming --area when the maze has no area with index area (-1, the whole field, always exists)
void require_area(const Maze& maze, int area);

// once the maze is known: the path inputs for spec's area (with all_areas: for every area of maze) when
// path_inputs_where_possible and it has a stretch of path (every one of them has), else the inputs as set
void resolve_inputs(RunSpec& spec, const Maze& maze, bool all_areas);

// the mechanism with both servos at rate (rad/s; unset keeps the URDF's limits)
BoardMechanism with_servo_rate(BoardMechanism mechanism, std::optional<double> rate);

// the shared model a run of spec uses: the maze, the mechanism at the spec's servo rate, the spec's physics
ModelPtr make_run_model(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec);

// the afterstate model of the task's actions: each adds its motor offsets (action_step_deg times motor_scale) to
// the state's motor positions, clamped to the mechanism's joint limits, and leaves the ball's values alone
qcon::AfterstateConfig motor_afterstates(const BoardMechanism& mechanism, const TaskConfig& task);

// the agent configuration a run of spec trains: its state and action counts, and for the afterstate
// architecture the model of its actions on the run's mechanism
qcon::QconConfig run_agent_config(const RunSpec& spec, const BoardMechanism& run_mechanism);

// the task greedy evaluations play: random starts from the central evaluation_span of the area
TaskConfig evaluation_task(const RunSpec& spec);

// the one seeding rule: every greedy evaluation of a run with this seed (in training, brio eval and brio-view)
// draws its starts in order from a generator seeded with evaluation_seed(seed)
std::uint64_t evaluation_seed(std::uint64_t seed) noexcept;
// keep=best judges its candidates on the greedy plays of a run with this seed: brio eval --seed
// keep_judging_seed(seed) plays the same starts
std::uint64_t keep_judging_seed(std::uint64_t seed) noexcept;

}  // namespace brio::learning
