#include "qcon/schedule.hpp"

#include "qcon/error.hpp"

#include <algorithm>
#include <cmath>

namespace qcon {

std::string_view to_string(ScheduleKind k) noexcept {
  switch (k) {
    case ScheduleKind::linear: return "linear";
    case ScheduleKind::exponential: return "exponential";
    case ScheduleKind::constant: return "constant";
  }
  return "unknown";
}

std::optional<ScheduleKind> schedule_from_string(std::string_view name) noexcept {
  if (name == "linear") return ScheduleKind::linear;
  if (name == "exponential") return ScheduleKind::exponential;
  if (name == "constant") return ScheduleKind::constant;
  return std::nullopt;
}

void TemperatureSchedule::validate() const {
  if (!std::isfinite(start) || start <= 0.0) throw Error("temperature schedule: start must be > 0");
  if (!std::isfinite(end) || end <= 0.0 || end > start) throw Error("temperature schedule: end must be in (0, start]");
  if (!std::isfinite(step) || step < 0.0) throw Error("temperature schedule: step must be >= 0");
  if (!std::isfinite(factor) || factor <= 0.0 || factor > 1.0) {
    throw Error("temperature schedule: factor must be in (0, 1]");
  }
}

double TemperatureSchedule::temperature(long long trial) const {
  const double k = static_cast<double>(std::max(0LL, trial));
  switch (kind) {
    case ScheduleKind::linear: return std::max(end, start - step * k);
    case ScheduleKind::exponential: return std::max(end, start * std::pow(factor, k));
    case ScheduleKind::constant: return start;
  }
  return start;
}

}  // namespace qcon
