#pragma once
/// @file agent_file.hpp  Saving and loading whole agents and committees (docs/agent-format.md).

#include <qcon/committee.hpp>
#include <qcon/qcon_agent.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace qcon {

/// The agent file format version written and read ("qcon-agent 1").
inline constexpr int agent_format_version = 1;
/// Largest agent file accepted (bytes).
inline constexpr std::size_t max_agent_file_bytes = std::size_t{256} << 20;

/// What an agent file holds.
enum class AgentFileKind { qcon, committee };

/// The text of one agent: config, schedule position, every net's weights (exact: loading gives back the same bits).
std::string format_agent(const QconAgent& agent);
/// The text of a committee: its regions, fallback and every agent.
std::string format_committee(const Committee& committee);

/// Which kind of agent the text holds; throws qcon::Error "SOURCE:LINE: error: ..." on a bad header.
AgentFileKind agent_file_kind(std::string_view text, const std::string& source);
/// Parses a single agent; throws qcon::Error naming source and line (truncated, corrupt, wrong version or shape).
QconAgent parse_agent(std::string_view text, const std::string& source);
/// Parses a committee; throws qcon::Error naming source and line.
Committee parse_committee(std::string_view text, const std::string& source);

/// Writes format_agent atomically (temporary file, then rename).
void save_agent(const QconAgent& agent, const std::filesystem::path& path);
/// Writes format_committee atomically.
void save_committee(const Committee& committee, const std::filesystem::path& path);
/// Reads and parses a single-agent file.
QconAgent load_agent(const std::filesystem::path& path);
/// Reads and parses a committee file.
Committee load_committee(const std::filesystem::path& path);
/// Reads the header of a file and says which kind it holds.
AgentFileKind load_agent_file_kind(const std::filesystem::path& path);

}  // namespace qcon
