// libFuzzer target: qcon's readers of agent, committee and checkpoint files accept an input or refuse it with
// qcon::Error; the first byte picks the reader, and a fresh checksum lets mutations reach the content: an agent's
// brio task record (every value checked as its flag's) and a checkpoint's brio progress rows (range-checked)
#include "learning_errors.hpp"
#include "run_checkpoint.hpp"
#include "task_record.hpp"

#include <qcon/agent_file.hpp>
#include <qcon/checkpoint_file.hpp>
#include <qcon/error.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

namespace {

// the text with its last checksum line replaced by the right one
std::string rechecksummed(std::string text) {
  const auto at = text.rfind("checksum fnv1a-64 ");
  if (at == std::string::npos) return text;
  text.resize(at);
  return text + "checksum fnv1a-64 " + brio::learning::fnv1a64_hex(text) + "\n";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 4) {
      case 0: (void)qcon::parse_agent_file(text, "fuzz.qcon"); break;
      case 1: (void)qcon::parse_committee_file(text, "fuzz.qcon"); break;
      case 2: {
        const qcon::AgentFile file = qcon::parse_agent_file(rechecksummed(text), "fuzz.qcon");
        (void)brio::learning::from_metadata(file.metadata, "fuzz.qcon");
        break;
      }
      default: {
        const qcon::TrainingCheckpoint k = qcon::parse_checkpoint(rechecksummed(text), "fuzz.ckpt");
        brio::learning::RunResult result;
        brio::learning::RunCounters counters;
        brio::learning::restore_progress(k.payload, "fuzz.ckpt", result, counters);
        break;
      }
    }
  } catch (const qcon::Error&) {
  } catch (const brio::learning::InputError&) {}
  return 0;
}
