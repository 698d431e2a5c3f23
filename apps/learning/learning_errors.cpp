#include "learning_errors.hpp"

#include <brio/error.hpp>
#include <qcon/error.hpp>

#include <utility>

namespace brio::learning {

InputError::InputError(std::string input, std::string detail)
    : std::runtime_error(input.empty() ? detail : input + ": " + detail),
      input_(std::move(input)),
      detail_(std::move(detail)) {}

std::string named_by(const InputError& e, std::span<const InputName> names) {
  for (const InputName& n : names) {
    if (e.input() != n.input) continue;
    std::string text = n.flag.empty() ? e.detail() : std::string(n.flag) + ": " + e.detail();
    if (!n.hint.empty()) text += "; " + std::string(n.hint);
    return text;
  }
  return e.what();
}

bool is_bad_input(const std::exception& e) noexcept {
  return dynamic_cast<const InputError*>(&e) || dynamic_cast<const Error*>(&e) || dynamic_cast<const qcon::Error*>(&e);
}

}  // namespace brio::learning
