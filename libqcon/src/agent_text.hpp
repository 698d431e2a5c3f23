#pragma once
// the pieces of qcon's text files that agent, committee and checkpoint files share

#include "qcon/agent_file.hpp"
#include "text_reader.hpp"

#include <sstream>
#include <string>
#include <string_view>

namespace qcon::detail {

// FNV-1a 64 of text, as 16 lower-case hex digits
std::string fnv1a64(std::string_view text);
// a value as one token: bytes that are blanks, controls, '%', '#' or not ASCII written as %XX ("%" when empty)
std::string encode_token(const std::string& value);
// the value encode_token wrote as token index of line; fails naming what on a bad escape
std::string decode_token(const TextReader& in, const Line& line, std::size_t index, const std::string& what);
// the agent's lines, "agent" to "end-agent": config, schedule position and every net, exact
void put_agent(std::ostringstream& out, const QconAgent& agent);
// reads the lines put_agent writes; fails naming the line
QconAgent read_agent(TextReader& in);
// "metadata N" and one "meta KEY VALUE" line per entry (values %-encoded to one token)
std::string metadata_lines(const AgentMetadata& metadata);
// reads the lines metadata_lines writes
AgentMetadata read_metadata(TextReader& in);
// the text with its checksum line: FNV-1a 64 of every byte before it
std::string with_checksum(std::string text);
// the checksum line of text, which must be its last
void expect_checksum(TextReader& in, std::string_view text);

}  // namespace qcon::detail
