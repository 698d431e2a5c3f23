#pragma once
/// @file agent_file.hpp  Saving and loading whole agents and committees (docs/agent-format.md).

#include <qcon/committee.hpp>
#include <qcon/qcon_agent.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace qcon {

/// The agent file format version written ("qcon-agent 3": a checksum line after "end"); versions 1 (no metadata)
/// and 2 (no checksum) still load.
inline constexpr int agent_format_version = 3;
/// Largest magnitude of a weight or bias an agent file may hold, written or read: trained nets stay orders of
/// magnitude below it (docs/agent-format.md), so a larger one is a corrupt or hand-made file.
inline constexpr double max_abs_weight = 1e6;
/// Largest agent file accepted (bytes).
inline constexpr std::size_t max_agent_file_bytes = std::size_t{256} << 20;

/// What an agent file holds.
enum class AgentFileKind { qcon, committee };

/// Opaque key/value pairs stored with an agent, in order; qcon keeps them and never reads them. Keys are 1 to 64
/// characters of [A-Za-z0-9._-], values any text of at most 64 KiB.
using AgentMetadata = std::vector<std::pair<std::string, std::string>>;

/// Throws qcon::Error naming the first key or value that cannot be stored.
void validate_metadata(const AgentMetadata& metadata);

/// An agent file's content: the agent, its metadata and the format version it was read from.
struct AgentFile {
  QconAgent agent;                     ///< the agent
  AgentMetadata metadata;              ///< the metadata (empty for version 1 files)
  int version = agent_format_version;  ///< the file's format version
};

/// A committee file's content.
struct CommitteeFile {
  Committee committee;                 ///< the committee
  AgentMetadata metadata;              ///< the metadata (empty for version 1 files)
  int version = agent_format_version;  ///< the file's format version
};

/// True when every net of state (trained, target and averaged) can be written to an agent file: every weight and
/// bias finite and within +-max_abs_weight.
bool state_writable(const QconState& state);

/// The text of one agent: config, schedule position, every net's weights (exact: loading gives back the same bits),
/// and the metadata.
std::string format_agent(const QconAgent& agent, const AgentMetadata& metadata = {});
/// The text of a committee: its regions, fallback, every agent, and the metadata.
std::string format_committee(const Committee& committee, const AgentMetadata& metadata = {});

/// Which kind of agent the text holds; throws qcon::Error "SOURCE:LINE: error: ..." on a bad header.
AgentFileKind agent_file_kind(std::string_view text, const std::string& source);
/// Parses a single agent; throws qcon::Error naming source and line (truncated, corrupt, wrong version or shape).
QconAgent parse_agent(std::string_view text, const std::string& source);
/// Parses a committee; throws qcon::Error naming source and line.
Committee parse_committee(std::string_view text, const std::string& source);
/// Parses a single agent with its metadata.
AgentFile parse_agent_file(std::string_view text, const std::string& source);
/// Parses a committee with its metadata.
CommitteeFile parse_committee_file(std::string_view text, const std::string& source);

/// Writes format_agent atomically (temporary file, then rename).
void save_agent(const QconAgent& agent, const std::filesystem::path& path, const AgentMetadata& metadata = {});
/// Writes format_committee atomically.
void save_committee(const Committee& committee, const std::filesystem::path& path, const AgentMetadata& metadata = {});
/// Reads and parses a single-agent file.
QconAgent load_agent(const std::filesystem::path& path);
/// Reads and parses a committee file.
Committee load_committee(const std::filesystem::path& path);
/// Reads and parses a single-agent file with its metadata.
AgentFile load_agent_file(const std::filesystem::path& path);
/// Reads and parses a committee file with its metadata.
CommitteeFile load_committee_file(const std::filesystem::path& path);
/// Reads the header of a file and says which kind it holds.
AgentFileKind load_agent_file_kind(const std::filesystem::path& path);

}  // namespace qcon
