#pragma once
/// @file schedule.hpp  Temperature schedules for Boltzmann exploration, as a function of the trial number.

#include <optional>
#include <string_view>

namespace qcon {

/// How the temperature falls from trial to trial.
enum class ScheduleKind {
  linear,       ///< T(k) = max(end, start - step * k): the thesis's annealing (from 1 to 0.0002)
  exponential,  ///< T(k) = max(end, start * factor^k)
  constant      ///< T(k) = start
};

/// The file and CLI name: "linear", "exponential", "constant".
std::string_view to_string(ScheduleKind k) noexcept;
/// The kind named name, or nullopt.
std::optional<ScheduleKind> schedule_from_string(std::string_view name) noexcept;

/// A temperature schedule; trial k counts from 0 (the first trial runs at start).
struct TemperatureSchedule {
  ScheduleKind kind = ScheduleKind::linear;  ///< shape of the decay
  double start = 1.0;                        ///< temperature of trial 0 (> 0)
  double end = 0.0002;                       ///< floor the temperature never goes below (> 0, <= start)
  double step = 0.001;                       ///< linear: decrease per trial (>= 0)
  double factor = 0.99;                      ///< exponential: ratio between successive trials, in (0, 1]

  /// Throws qcon::Error naming the first invalid field.
  void validate() const;
  /// The temperature of trial k (>= 0).
  double temperature(long long trial) const;
};

}  // namespace qcon
