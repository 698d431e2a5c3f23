#pragma once
/// @file activation.hpp  Unit activation functions and their derivatives, written in terms of the unit's output.

#include <optional>
#include <string>
#include <string_view>

namespace qcon {

/// A unit's squashing function f(x).
enum class Activation {
  lin,        ///< Lin's f(x) = 1/(1+e^-x) - 0.5, range (-0.5, 0.5): the thesis's choice
  logistic,   ///< f(x) = 1/(1+e^(-c x)) with slope c, range (0, 1)
  symmetric,  ///< f(x) = (1-e^-x)/(1+e^-x), range (-1, 1)
  tanh,       ///< f(x) = tanh(x), range (-1, 1)
  linear      ///< f(x) = x (for output units)
};

/// The file and CLI name of an activation: "lin", "logistic", "symmetric", "tanh", "linear".
std::string_view to_string(Activation a) noexcept;

/// The activation named name, or nullopt when the name is unknown.
std::optional<Activation> activation_from_string(std::string_view name) noexcept;

/// f(x) for activation a; slope is c of the logistic and ignored by the others.
double activate(Activation a, double x, double slope) noexcept;

/// f'(x) expressed through the output y = f(x) (every activation here allows it).
double derivative_from_output(Activation a, double y, double slope) noexcept;

}  // namespace qcon
