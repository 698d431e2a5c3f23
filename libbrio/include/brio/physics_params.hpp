#pragma once
/// @file physics_params.hpp  Every physical constant of the simulation, in one documented place (SI units).

namespace brio {

/// Physical and numerical parameters of a simulation; defaults are the documented physical values.
struct PhysicsParams {
  double gravity = 9.81;             ///< gravitational acceleration (m/s^2), the value behind DESIGN's 5/7 g sin(theta)
  double time_step = 0.001;          ///< physics step (s): every step under the fixed scheme, the finest one else
  double max_time_step = 0.01;       ///< longest adaptive step (s), a whole multiple of time_step; 0: fixed steps
  double ball_radius = 0.00635;      ///< steel ball radius (m): 12.7 mm (1/2 inch) diameter, as BRIO's ball
  double ball_density = 7850.0;      ///< steel density (kg/m^3); gives 8.4 g for the default radius
  double floor_friction = 0.4;       ///< Coulomb friction coefficient of steel on lacquered wood (-)
  double wall_friction = 0.2;        ///< Coulomb friction coefficient between ball and wall sides (-)
  double wall_restitution = 0.5;     ///< coefficient of restitution of a wall impact (-)
  double bounce_threshold = 0.005;   ///< normal impact speed below which a wall contact does not bounce (m/s)
  double rolling_resistance = 1e-4;  ///< rolling resistance coefficient c_rr (-): resisting torque c_rr * N * r
  double floor_thickness = 0.006;    ///< board thickness, the depth of each hole's bore (m)
  double contact_erp = 0.2;          ///< fraction of contact penetration corrected per step (-)
  double contact_cfm = 1e-9;         ///< contact constraint force mixing (softness, m/N per step)
  double surface_layer = 1e-5;       ///< penetration depth allowed without correction (m), stops resting jitter
  double max_speed = 5.0;            ///< ball speeds above this (m/s) are reported as an unstable state

  /// The finest time_step validate() accepts (s): at most 100000 solver steps per simulated second.
  static constexpr double min_time_step = 1e-5;

  /// Throws brio::Error naming the first field that is not finite or out of its physical range.
  void validate() const;
  /// How many steps of time_step the longest adaptive step spans (1: the fixed scheme).
  int max_steps_per_step() const noexcept;
  /// Ball mass (kg) from radius and density.
  double ball_mass() const noexcept;
};

/// The longest time step (s) at most max_step that divides period into whole steps: period / ceil(period /
/// max_step), so that 1/55 s gets 19 steps of 0.957 ms under the default 1 ms. Throws brio::Error unless both are
/// finite and positive.
double time_step_dividing(double period, double max_step);

/// physics with its time_step made the longest at most its own that divides period (s), and its max_time_step the
/// largest whole multiple of the new step at most its own (0, fixed steps, stays 0), so that actions of period are
/// whole steps; throws brio::Error as time_step_dividing does.
PhysicsParams with_steps_dividing(PhysicsParams physics, double period);

}  // namespace brio
