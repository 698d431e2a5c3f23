#pragma once
/// @file checkpoint_file.hpp  A training run's complete state between two trials, saved and loaded exactly, so that a
/// killed run continues bit for bit (docs/agent-format.md, "Checkpoints").

#include <qcon/agent_file.hpp>
#include <qcon/qcon_agent.hpp>
#include <qcon/trainer.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace qcon {

/// The checkpoint file format version written ("qcon-checkpoint 1").
inline constexpr int checkpoint_format_version = 1;
/// Largest checkpoint file accepted (bytes): a full replay memory of 10^7 transitions fits.
inline constexpr std::size_t max_checkpoint_file_bytes = std::size_t{8} << 30;

/// The most bytes the qcon part of a checkpoint of an agent with config can take (bytes): nets, target and averaged
/// nets, replay memories full, lessons of at most max_lesson_steps transitions each; the application's payload and
/// metadata are its own to add. A reader bounds a file by it before reading, so a huge file is refused, not parsed.
std::size_t checkpoint_bytes_bound(const QconConfig& config, long long max_lesson_steps);

/// What an application keeps of its own progress in a checkpoint (its log rows, its measures): rows of tokens, each
/// token any text; qcon keeps them in order and never reads them.
using CheckpointPayload = std::vector<std::vector<std::string>>;

/// Everything a checkpoint holds: the trainer's position, the agent with its memories, and the application's part.
struct TrainingCheckpoint {
  TrainerProgress progress;   ///< where train() stands (TrainerConfig::resume)
  QconAgent agent;            ///< config, nets, target nets, schedule position, updates, replay memories
  AgentMetadata metadata;     ///< what the run is (for the application to check on resume)
  CheckpointPayload payload;  ///< the application's own progress
};

/// The checkpoint of a run at progress (between trials) as text: every number exact, a checksum last; throws
/// qcon::Error when the agent's trial count is not the progress's (its trials since its learner_start) or a net
/// cannot be saved.
std::string format_checkpoint(const TrainerProgress& progress, const QconAgent& agent, const AgentMetadata& metadata,
                              const CheckpointPayload& payload);
/// Parses a checkpoint; throws qcon::Error "SOURCE:LINE: error: ..." (truncated, corrupt, wrong version or shape).
TrainingCheckpoint parse_checkpoint(std::string_view text, const std::string& source);
/// Writes format_checkpoint atomically and durably (temporary file, fsync, rename, fsync of the folder).
void save_checkpoint(const std::filesystem::path& path, const TrainerProgress& progress, const QconAgent& agent,
                     const AgentMetadata& metadata, const CheckpointPayload& payload);
/// Reads and parses a checkpoint file.
TrainingCheckpoint load_checkpoint(const std::filesystem::path& path);

}  // namespace qcon
