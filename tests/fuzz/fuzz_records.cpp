// libFuzzer target: the reader of sweep records (journals and shard parts, docs/cluster.md) accepts an input or
// refuses it with learning::InputError; the first byte picks whether each row's check is made to match its plan
// line first, so that mutations reach the rows' fields behind the checks
#include "learning_errors.hpp"
#include "sweep_records.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

namespace {

// the records with every row's last field replaced by the check of the row before it (when the plan parses)
std::string rechecked(const std::string& text) {
  const auto first = text.find('\n'), second = text.find('\n', first + 1);
  if (first == std::string::npos || second == std::string::npos || text.compare(first + 1, 7, "# plan ") != 0) {
    return text;
  }
  brio::learning::SweepIdentity id;
  id.plan = nlohmann::json::parse(text.substr(first + 8, second - first - 8), nullptr, false);
  if (id.plan.is_discarded()) return text;
  std::string out;
  std::size_t at = 0;
  for (int line = 1; at <= text.size(); ++line) {
    const auto end = text.find('\n', at);
    std::string row = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
    const auto comma = row.rfind(',');
    if (line > 4 && comma != std::string::npos) {
      row = row.substr(0, comma) + "," + brio::learning::record_check(id, row.substr(0, comma));
    }
    out += row;
    if (end == std::string::npos) break;
    out += '\n';
    at = end + 1;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  static const auto file = std::filesystem::temp_directory_path() / ("brio-fuzz-records-" + std::to_string(::getpid()));
  std::ofstream(file, std::ios::binary | std::ios::trunc) << (data[0] % 2 ? rechecked(text) : text);
  try {
    (void)brio::learning::read_records(file, data[0] % 4 >= 2);
  } catch (const brio::learning::InputError&) {}
  return 0;
}
