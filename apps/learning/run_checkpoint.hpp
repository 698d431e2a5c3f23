#pragma once
// a training run's checkpoints (brio train --checkpoint, --resume): what identifies the run, and the run's own
// progress (its log, curve, measures and counters) kept in them beside qcon's state (docs/learning.md)

#include "run_result.hpp"
#include "task_record.hpp"

#include <qcon/checkpoint_file.hpp>

#include <string>

namespace brio::learning {

// what a run is: its task record, its teacher and its agent's whole configuration; a checkpoint made by one run
// resumes only a run with the same identity
qcon::AgentMetadata checkpoint_identity(const TaskRecord& record, const qcon::QconConfig& agent_config);

// throws InputError naming source and the first field in which saved (a checkpoint's) and now (this command's)
// differ; the trial cap may differ but must leave trials to run after the checkpoint's trials_done
void require_same_run(const qcon::AgentMetadata& saved, const qcon::AgentMetadata& now, const std::string& source,
                      long long trials_done, long long max_trials);

// the counters of a run that live in its environments
struct RunCounters {
  long long training_actions = 0;
  long long evaluation_actions = 0;
  unsigned long long solver_warnings = 0;
  long long physics_steps = 0;   // solver steps; -1 from a checkpoint of a version that did not count them
  long long passing_since = -1;  // the stable measure: the first evaluation of the current passing run, -1 if none
};

// the most bytes a checkpoint of a run of spec with agent can take: qcon's part and the progress rows of max_trials
// trials with their curve and last evaluation, and the metadata
std::size_t checkpoint_bytes_bound(const RunSpec& spec, const qcon::QconConfig& agent);

// the run's progress as checkpoint rows
qcon::CheckpointPayload progress_payload(const RunResult& result, const RunCounters& counters);
// the progress back from rows progress_payload made; throws InputError naming source and the row otherwise
void restore_progress(const qcon::CheckpointPayload& payload, const std::string& source, RunResult& result,
                      RunCounters& counters);

}  // namespace brio::learning
