#pragma once
// what the physics tests share: the physics under test (main may set its time steps), steps and boards

#include <brio/brio.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace physics_test {

inline constexpr double deg = std::numbers::pi / 180.0;
// the physics under test; main() may set another time step (the learning runs' coarser one)
inline brio::PhysicsParams physics{};
inline const double g = physics.gravity;
inline const double r = physics.ball_radius;

// the number of time steps that make up the given simulated time (s)
inline std::uint64_t steps_for(double seconds) {
  return static_cast<std::uint64_t>(std::llround(seconds / physics.time_step));
}

// one step of the scheme under test (fixed, or adaptive when main() sets a longest step), never past time step end
inline brio::Event advance(brio::Simulation& sim, std::uint64_t end) {
  return sim.step_at_most(end - sim.state().steps);
}

inline brio::MazeDef open_board() {
  brio::MazeDef d;
  d.name = "open";
  d.field = {0.276, 0.231};
  d.start = {0.138, 0.1155};
  return d;
}

// least-squares fit of x(t) = c0 + c1 t + c2 t^2, returns the acceleration 2 c2
inline double fitted_acceleration(const std::vector<double>& t, const std::vector<double>& x) {
  double s[5] = {0, 0, 0, 0, 0}, b[3] = {0, 0, 0};
  for (std::size_t i = 0; i < t.size(); ++i) {
    double p = 1.0;
    for (int k = 0; k < 5; ++k) {
      s[k] += p;
      if (k < 3) b[k] += p * x[i];
      p *= t[i];
    }
  }
  Eigen::Matrix3d A;
  A << s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4];
  const Eigen::Vector3d c = A.ldlt().solve(Eigen::Vector3d(b[0], b[1], b[2]));
  return 2.0 * c[2];
}

// classic without its holes and goal: walls and frame only
inline brio::MazeDef walled_board_without_holes() {
  brio::MazeDef d = brio::load_maze_by_name("classic").def();
  d.holes.clear();
  d.goal.reset();
  return d;
}

}  // namespace physics_test
