#pragma once
// a sweep's records file: what a shard writes for `brio sweep merge` and what a journal keeps for resuming: a
// header naming the sweep's plan, then the runs CSV's rows (docs/cluster.md)

#include "sweep.hpp"

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace brio::learning {

// which runs a records file may hold: cell k belongs to shard K of N when k % N == K - 1
struct Shard {
  int index = 1;  // K, 1-based
  int count = 1;  // N
  bool holds(std::size_t cell) const { return static_cast<int>(cell % static_cast<std::size_t>(count)) == index - 1; }
};

// parses "K/N" (1 <= K <= N <= 100000); throws InputError naming --shard
Shard parse_shard(const std::string& text);

// what a sweep's results depend on: param, values, runs, seed, trials, steps, area, settings, measure, learner,
// curves, the mazes' and the URDF's hashes and brio's version
struct SweepIdentity {
  nlohmann::json plan;
  std::string param() const { return plan.at("param").get<std::string>(); }
  std::vector<std::string> values() const { return plan.at("values").get<std::vector<std::string>>(); }
  int runs() const { return plan.at("runs").get<int>(); }
  std::uint64_t seed() const { return plan.at("seed").get<std::uint64_t>(); }
  long long trials() const { return plan.at("trials").get<long long>(); }
  bool stable() const { return plan.at("measure").get<std::string>() == "stable"; }
  bool curves() const { return plan.at("curves").get<bool>(); }
};

// FNV-1a 64 of a file's bytes as 16 hex digits; throws InputError naming the path when it cannot be read
std::string file_hash(const std::filesystem::path& path);

// the first field in which two plans differ, described for a message ("values: [..] against [..]"); empty if equal
std::string plan_difference(const nlohmann::json& a, const nlohmann::json& b);

// the records header: three comment lines (format, plan, shard) and the CSV column line
std::string records_header(const SweepIdentity& id, const Shard& shard);
// the column line of a records file of format (1 to 3): the runs CSV's columns, curve with curves, check from 3
std::string records_columns(const SweepIdentity& id, int format);
// a row's check: FNV-1a 64 (16 hex digits) of the plan line and the row's text before its check
std::string record_check(const SweepIdentity& id, std::string_view row);
// one run as a records row: the runs CSV's row, then its learning curve when the plan has curves, then its check
std::string record_row(const SweepIdentity& id, const SweepCell& cell);

// one run read back from a records file
struct RecordedRun {
  std::size_t cell = 0;  // its index in the plan (value-major)
  int line = 0;          // 1-based line in its file
  SweepCell result;
};

// the records format brio writes: 3; formats 1 (no diverged_trial and diverged_updates columns) and 2 (no check
// column), read still, are written again in format 3 when a journal of theirs is resumed
inline constexpr int records_format = 3;

// one records row (no newline) of a file of format (1 to 3) checked against its check and the plan; throws
// InputError naming path, line and field
RecordedRun parse_record_row(const SweepIdentity& id, const std::string& row, const std::filesystem::path& path,
                             int line, int format = records_format);

struct RecordsFile {
  int format = records_format;  // of its first line
  SweepIdentity id;
  Shard shard;
  std::vector<RecordedRun> runs;   // in file order
  std::size_t complete_bytes = 0;  // bytes up to the last complete line (a killed writer may leave a torn one)
};

// reads a records file, checking every row against the plan it names; a last line without its newline is dropped
// when torn_tail_allowed (a journal whose writer was killed) and refused otherwise; throws InputError naming the
// file, line and field
RecordsFile read_records(const std::filesystem::path& path, bool torn_tail_allowed);

// makes path ready for appending finished runs (brio::append_file_durably, one records row each): a new journal is
// created with the header (atomically); an existing one is cut to its complete_bytes, dropping a row torn by a
// killed writer, and one of an older format (as read_records found it) is written again in format 3 first (its rows
// kept, atomically); throws brio::Error naming the file
void start_journal(const std::filesystem::path& path, const SweepIdentity& id, const Shard& shard, bool exists,
                   std::size_t complete_bytes, int format);

}  // namespace brio::learning
