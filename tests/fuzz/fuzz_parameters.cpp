// libFuzzer target: the learning parameters' parser (brio sweep/train --set NAME=VALUE, and every --NAME VALUE
// flag) accepts a setting or refuses it with the apps' UsageError; one input is a list of settings, one per line
#include "parameters.hpp"
#include "default_sets.hpp"
#include "learning_errors.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> settings;
  std::size_t from = 0;
  while (from <= text.size() && settings.size() < 16) {
    const auto end = std::min(text.find('\n', from), text.size());
    settings.push_back(text.substr(from, end - from));
    from = end + 1;
  }
  brio::learning::RunSpec spec = brio::learning::default_run_spec();
  try {
    brio::learning::apply_settings(spec, settings);
  } catch (const brio::learning::InputError&) {}
  return 0;
}
