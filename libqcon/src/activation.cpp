#include "qcon/activation.hpp"

#include <array>
#include <cmath>
#include <utility>

namespace qcon {
namespace {

constexpr std::array<std::pair<Activation, std::string_view>, 5> names{{{Activation::lin, "lin"},
                                                                        {Activation::logistic, "logistic"},
                                                                        {Activation::symmetric, "symmetric"},
                                                                        {Activation::tanh, "tanh"},
                                                                        {Activation::linear, "linear"}}};

}  // namespace

std::string_view to_string(Activation a) noexcept {
  for (const auto& [value, name] : names) {
    if (value == a) return name;
  }
  return "unknown";
}

std::optional<Activation> activation_from_string(std::string_view name) noexcept {
  for (const auto& [value, n] : names) {
    if (n == name) return value;
  }
  return std::nullopt;
}

double activate(Activation a, double x, double slope) noexcept {
  switch (a) {
    case Activation::lin: return 1.0 / (1.0 + std::exp(-x)) - 0.5;
    case Activation::logistic: return 1.0 / (1.0 + std::exp(-slope * x));
    case Activation::symmetric: return std::tanh(0.5 * x);  // (1-e^-x)/(1+e^-x), without overflow
    case Activation::tanh: return std::tanh(x);
    case Activation::linear: return x;
  }
  return x;
}

double derivative_from_output(Activation a, double y, double slope) noexcept {
  switch (a) {
    case Activation::lin: return (0.5 + y) * (0.5 - y);
    case Activation::logistic: return slope * y * (1.0 - y);
    case Activation::symmetric: return 0.5 * (1.0 - y * y);
    case Activation::tanh: return 1.0 - y * y;
    case Activation::linear: return 1.0;
  }
  return 1.0;
}

}  // namespace qcon
