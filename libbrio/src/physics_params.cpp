#include "brio/physics_params.hpp"

#include "brio/error.hpp"
#include "number_text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace brio {
namespace {

void require(const char* field, double value, double lo, double hi, bool lo_open) {
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!ok) {
    throw Error(std::string("physics parameter ") + field + " = " + detail::number_text(value) + " is out of range " +
                (lo_open ? "(" : "[") + detail::number_text(lo) + ", " + detail::number_text(hi) + "]");
  }
}

}  // namespace

void PhysicsParams::validate() const {
  require("gravity", gravity, 0.0, 100.0, true);
  // the finest step bounds the solver's work: at most 1 / min_time_step solver steps per simulated second
  if (std::isfinite(time_step) && time_step > 0.0 && time_step < min_time_step) {
    throw Error("physics parameter time_step = " + detail::number_text(time_step) + " s is finer than " +
                detail::number_text(min_time_step) + " s, the bound of " +
                std::to_string(std::llround(1.0 / min_time_step)) + " solver steps per simulated second");
  }
  require("time_step", time_step, 0.0, 0.02, true);
  const double ratio = max_time_step / time_step;
  if (max_time_step != 0.0 &&
      (!(max_time_step >= time_step && max_time_step <= 0.02) || std::abs(ratio - std::round(ratio)) > 1e-6 * ratio)) {
    throw Error("physics parameter max_time_step = " + detail::number_text(max_time_step) +
                " is not a whole number of steps of time_step = " + detail::number_text(time_step) +
                " up to 0.02 s (0 selects fixed steps)");
  }
  require("ball_radius", ball_radius, 0.0, 0.05, true);
  require("ball_density", ball_density, 0.0, 30000.0, true);
  require("floor_friction", floor_friction, 0.0, 10.0, false);
  require("wall_friction", wall_friction, 0.0, 10.0, false);
  require("wall_restitution", wall_restitution, 0.0, 1.0, false);
  require("bounce_threshold", bounce_threshold, 0.0, 1.0, false);
  require("rolling_resistance", rolling_resistance, 0.0, 0.1, false);
  require("floor_thickness", floor_thickness, 0.0, 0.1, true);
  require("contact_erp", contact_erp, 0.0, 1.0, true);
  require("contact_cfm", contact_cfm, 0.0, 1.0, false);
  require("surface_layer", surface_layer, 0.0, 0.001, false);
  require("max_speed", max_speed, 0.0, 100.0, true);
}

int PhysicsParams::max_steps_per_step() const noexcept {
  if (!(max_time_step > time_step)) return 1;
  return static_cast<int>(std::lround(max_time_step / time_step));
}

double PhysicsParams::ball_mass() const noexcept {
  return ball_density * 4.0 / 3.0 * std::numbers::pi * ball_radius * ball_radius * ball_radius;
}

double time_step_dividing(double period, double max_step) {
  if (!std::isfinite(period) || period <= 0.0 || !std::isfinite(max_step) || max_step <= 0.0) {
    throw Error("time step: the period " + detail::number_text(period) + " s and the longest step " +
                detail::number_text(max_step) + " s must be finite and positive");
  }
  // the ratio rounded first, so that a period already a whole number of steps (up to rounding) keeps its count
  const double ratio = period / max_step;
  const double steps = std::abs(ratio - std::round(ratio)) <= 1e-9 * ratio ? std::round(ratio) : std::ceil(ratio);
  return period / std::max(1.0, steps);
}

PhysicsParams with_steps_dividing(PhysicsParams physics, double period) {
  const double step = time_step_dividing(period, physics.time_step);
  if (physics.max_time_step > 0.0) {
    physics.max_time_step = step * std::max(1.0, std::floor(physics.max_time_step / step * (1.0 + 1e-12)));
  }
  physics.time_step = step;
  return physics;
}

}  // namespace brio
