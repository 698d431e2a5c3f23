#pragma once
// what a trained agent was trained on, stored in its file's metadata (docs/agent-format.md), and loading an agent
// back with exactly that maze, task, physics and mechanism, with the user's explicit overrides

#include "run_spec.hpp"

#include <brio/maze.hpp>
#include <qcon/agent_file.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace brio::learning {

// everything needed to replay an agent exactly
struct TaskRecord {
  RunSpec spec;              // maze source (a built-in name or an absolute path), task, agent, physics, steps, seed
  std::string maze_name;     // the maze's own name
  std::string maze_hash;     // maze_hash() of the maze it was trained on
  BoardMechanism mechanism;  // the mechanism trained with (the servo rate applied)
  std::string brio_version;  // the brio that trained it
};

// FNV-1a 64 of bytes, as 16 lower-case hex digits
std::string fnv1a64_hex(std::string_view bytes);
// FNV-1a 64 of the maze's canonical text (format_maze), as 16 hex digits: equal mazes give equal hashes
std::string maze_hash(const Maze& maze);

// the record of a run of spec on maze with the URDF's mechanism
TaskRecord make_task_record(const RunSpec& spec, const Maze& maze, const BoardMechanism& urdf_mechanism);

// the record as agent metadata (keys "brio.*", values exact)
qcon::AgentMetadata to_metadata(const TaskRecord& record);
// the record back from metadata; nullopt when the metadata holds no brio record; throws InputError naming source
// and the key when it holds a broken one
std::optional<TaskRecord> from_metadata(const qcon::AgentMetadata& metadata, const std::string& source);

// writes agent with its task record atomically (docs/agent-format.md)
void save_trained_agent(const std::filesystem::path& path, const qcon::QconAgent& agent, const TaskRecord& record);

// what the user asks to change when replaying an agent
struct ReplayOverrides {
  std::optional<std::string> maze;    // another maze (then the hash check only warns)
  std::optional<int> area;            // another area
  std::vector<std::string> settings;  // NAME=VALUE of the parameter table, applied after the record
  std::string urdf;                   // another mechanism description (else the recorded mechanism)
};

// an agent ready to replay: the agent, the spec and model it plays under, and what the user should be told
struct ReplayAgent {
  qcon::QconAgent agent;
  RunSpec spec;                       // the record's (or the defaults for an old file), with the overrides
  ModelPtr model;                     // maze, mechanism and physics to play on
  bool recorded = false;              // the file held a task record
  std::vector<std::string> warnings;  // e.g. an old file whose task is unknown
};

// loads a single-agent file for replay; refuses (InputError) a committee, an agent whose recorded maze no longer
// matches its hash, and overrides the agent cannot play under
ReplayAgent load_replay_agent(const std::filesystem::path& path, const ReplayOverrides& overrides);

}  // namespace brio::learning
