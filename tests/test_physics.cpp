// Physics against mechanics: the rolling law, rest, seams, holes, walls, energy, determinism, servos (the adaptive
// steps against the fixed one: test_adaptive_steps.cpp).
#include "check.hpp"
#include "physics_fixture.hpp"

#include <brio/brio.hpp>

#include <algorithm>
#include <array>
#include <functional>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <numbers>
#include <vector>

namespace {

using namespace physics_test;
// 1. a solid sphere rolling without slipping accelerates at 5/7 g sin(theta)
TEST_CASE(rolling_law) {
  const brio::Maze maze(open_board());
  const brio::BoardMechanism mech;
  for (double angle_deg : {1.0, 2.0, 3.0}) {
    for (int axis = 0; axis < 2; ++axis) {
      brio::Simulation sim(maze, mech, physics);
      // pitch > 0 sends the ball towards +x, roll > 0 towards -y
      const brio::Vec2 start = axis == 0 ? brio::Vec2(0.02, 0.1155) : brio::Vec2(0.138, 0.21);
      sim.reset({start, {0, 0}}, axis == 0 ? 0.0 : angle_deg * deg, axis == 0 ? angle_deg * deg : 0.0);
      std::vector<double> t, x;
      for (const auto end = steps_for(0.7); sim.state().steps < end;) {
        advance(sim, end);
        const auto b = sim.ball();
        t.push_back(sim.state().time);
        x.push_back(axis == 0 ? b.position.x() : -b.position.y());
      }
      CHECK(sim.state().event == brio::Event::none);
      const double expected = 5.0 / 7.0 * g * std::sin(angle_deg * deg);
      const double measured = fitted_acceleration(t, x);
      std::printf("rolling law: %.0f deg about %s: a = %.5f m/s^2, 5/7 g sin = %.5f (%.2f %%)\n", angle_deg,
                  axis == 0 ? "y" : "x", measured, expected, 100.0 * (measured - expected) / expected);
      CHECK_NEAR(measured, expected, 0.02 * expected);
    }
  }
}

// 2. a ball at rest on a level board stays put
TEST_CASE(rest_on_level_board) {
  const brio::Maze maze(open_board());
  brio::Simulation sim(maze, brio::BoardMechanism{}, physics);
  const auto before = sim.ball().position;
  double worst = 0.0;
  for (const auto end = steps_for(10.0); sim.state().steps < end;) {
    advance(sim, end);
    worst = std::max(worst, (sim.ball().position - before).norm());
  }
  std::printf("rest: largest displacement over 10 s = %.3g m\n", worst);
  CHECK(worst < 1e-4);
}

// 3. rolling over the floor between holes and across every grid cell: no vertical bumps
TEST_CASE(no_bumps_at_seams) {
  brio::MazeDef d = open_board();
  // a row of holes beside the ball's line: each hole edge passes 1 mm from the point under the ball centre
  for (int i = 0; i < 8; ++i) d.holes.push_back({{0.03 + 0.03 * i, 0.1155 + 0.0085}, 0.0075});
  const brio::Maze maze(d);
  brio::Simulation sim(maze, brio::BoardMechanism{}, physics);
  sim.reset({{0.015, 0.1155}, {0.5, 0.0}});
  double worst_vz = 0.0, worst_dz = 0.0;
  while (sim.ball().position.x() < 0.26 && sim.state().time < 1.0) {
    CHECK(advance(sim, steps_for(1.0)) == brio::Event::none);
    const auto b = sim.ball();
    worst_vz = std::max(worst_vz, std::abs(b.velocity.z()));
    worst_dz = std::max(worst_dz, std::abs(b.position.z() - r));
  }
  std::printf("seams: |vz| <= %.3g m/s, |z - r| <= %.3g m over %.3f s\n", worst_vz, worst_dz, sim.state().time);
  CHECK(sim.ball().position.x() >= 0.26);
  CHECK(worst_vz < 1e-4);
  CHECK(worst_dz < 1e-5);
}

// 4. slow balls fall into holes; fast ones fly over
TEST_CASE(holes_catch_slow_balls_only) {
  brio::MazeDef d = open_board();
  const double R = 0.0075;
  d.holes = {{{0.05, 0.05}, R}, {{0.12, 0.1155}, R}, {{0.2, 0.18}, R}};
  const brio::Maze maze(d);
  const brio::Vec2 hole = d.holes[1].centre;

  // once the centre passes the near edge the ball is in free flight (for v^2 > g r it cannot follow the rim);
  // it is lost if its centre sinks below the floor (z = 0) before it meets the far rim, which happens at
  // x = R - r from the hole centre: flight 2R - r in sqrt(2 r / g) seconds
  const double falls_below = (2 * R - r) / std::sqrt(2 * r / g);
  // it surely crosses if it has sunk by at most r/4 when it meets the far rim (contact normal 49 deg up)
  const double z_hit = 0.75 * r;
  const double flight = 2 * R - std::sqrt(r * r - z_hit * z_hit);
  const double crosses_above = flight * std::sqrt(2 * g / (r - z_hit));
  std::printf("holes: falls below %.3f m/s, crosses above %.3f m/s (centre line)\n", falls_below, crosses_above);

  for (double v : {0.02, 0.05, 0.5 * falls_below}) {
    brio::Simulation sim(maze, brio::BoardMechanism{}, physics);
    sim.reset({hole - brio::Vec2(0.03, 0.0), {v, 0.0}});
    const auto e = sim.run_for(5.0);
    std::printf("holes: %.3f m/s on the centre line -> %s %d\n", v, brio::to_string(e), sim.state().hole);
    CHECK(e == brio::Event::hole);
    CHECK(sim.state().hole == 1);
  }
  for (double v : {1.25 * crosses_above, 2.0 * crosses_above}) {
    brio::Simulation sim(maze, brio::BoardMechanism{}, physics);
    sim.reset({hole - brio::Vec2(0.03, 0.0), {v, 0.0}});
    while (sim.ball().position.x() < hole.x() + 0.03 && advance(sim, steps_for(5.0)) == brio::Event::none) {}
    std::printf("holes: %.3f m/s on the centre line -> %s, x = %.4f\n", v, brio::to_string(sim.state().event),
                sim.ball().position.x());
    CHECK(sim.state().event == brio::Event::none);
    CHECK(sim.ball().position.x() > hole.x() + R);
  }

  // skimming the edge: the centre passes 0.9 R from the hole centre, within R - 0.9 R = 0.75 mm of the rim.
  // crossing the 2 sqrt(R^2 - (0.9 R)^2) chord at 0.4 m/s takes t = 16 ms; even pulled sideways at the full g the
  // ball moves in by at most g t^2 / 2 = 1.3 mm, so its centre stays supported by the rim, well above z = 0
  const double offset = 0.9 * R;
  const double chord = 2 * std::sqrt(R * R - offset * offset);
  const double v_skim = 0.4;
  const double inward = 0.5 * g * (chord / v_skim) * (chord / v_skim);
  const double rim_gap = R - (offset - inward);
  CHECK(rim_gap < r);  // the derivation's premise: the rim still holds the ball
  {
    brio::Simulation sim(maze, brio::BoardMechanism{}, physics);
    sim.reset({hole - brio::Vec2(0.03, offset), {v_skim, 0.0}});
    while (sim.ball().position.x() < hole.x() + 0.03 && advance(sim, steps_for(5.0)) == brio::Event::none) {}
    std::printf("holes: skimming at %.2f m/s -> %s\n", v_skim, brio::to_string(sim.state().event));
    CHECK(sim.state().event == brio::Event::none);
  }
  {
    brio::Simulation sim(maze, brio::BoardMechanism{}, physics);
    sim.reset({hole - brio::Vec2(0.03, offset), {0.02, 0.0}});
    const auto e = sim.run_for(5.0);
    std::printf("holes: skimming at 0.02 m/s -> %s\n", brio::to_string(e));
    CHECK(e == brio::Event::hole);
  }
}

// 5. walls stop the fastest ball the board can produce and bounce it back with the set restitution
TEST_CASE(walls_hold_and_bounce) {
  const brio::BoardMechanism mech;
  // steepest slope: both joints at their limits; the floor normal's z is cos(roll) cos(pitch)
  const double theta = std::acos(std::cos(mech.roll.upper) * std::cos(mech.pitch.upper));
  const double diagonal = std::hypot(0.276, 0.231);
  // energy: (7/10) m v^2 = m g L sin(theta) for a ball rolling from rest down the longest straight run
  const double v_max = std::sqrt(10.0 / 7.0 * g * diagonal * std::sin(theta));
  std::printf("walls: steepest slope %.2f deg, highest reachable speed %.3f m/s\n", theta / deg, v_max);

  brio::MazeDef d = open_board();
  d.walls.push_back({{0.2, 0.03}, {0.2, 0.2}, 0.005, 0.012});
  const brio::Maze maze(d);
  for (double speed : {0.5 * v_max, v_max, 1.5 * v_max}) {
    for (double angle : {0.0, 30.0, 60.0}) {
      brio::Simulation sim(maze, mech, physics);
      const brio::Vec2 dir(std::cos(angle * deg), std::sin(angle * deg));
      const brio::Vec2 start = brio::Vec2(0.2, 0.1155) - dir * 0.05;
      sim.reset({start, dir * speed});
      const double incoming = speed * dir.x();
      double rebound = 0.0;
      double closest = 1.0;
      bool touched = false;
      for (const auto end = steps_for(0.4); sim.state().steps < end;) {
        if (advance(sim, end) != brio::Event::none) break;
        const auto b = sim.ball();
        closest = std::min(closest, 0.2 - 0.0025 - b.position.x());
        if (b.position.x() > 0.2 - 0.0025 - r - 1e-4) touched = true;
        // the rebound: the normal velocity just after the impact, before floor friction turns it around
        if (touched && b.velocity.x() < 0.0) rebound = std::max(rebound, -b.velocity.x());
        if (touched && b.position.x() < 0.2 - 0.0025 - r - 0.002) break;
      }
      const double e = rebound / incoming;
      std::printf("walls: %.3f m/s at %2.0f deg: closest gap %+.5f m, restitution %.3f\n", speed, angle, closest, e);
      CHECK(sim.state().event == brio::Event::none);
      CHECK(touched);
      CHECK(closest > r - 0.0005);  // never deeper than half a millimetre into the wall
      CHECK(sim.ball().position.x() < 0.2);
      CHECK_NEAR(e, physics.wall_restitution, 0.05);
    }
  }
}

// 6. with the board held still, the ball's mechanical energy can only decrease; the one gain the contact
// solver may add is pushing the ball back out of the floor after a landing, worth at most m g times the deepest
// penetration beyond the resting depth (the surface layer)
TEST_CASE(energy_never_grows) {
  const brio::Maze maze(walled_board_without_holes());
  brio::Simulation sim(maze, brio::BoardMechanism{}, physics);
  sim.reset({maze.start(), {0.3, -0.2}}, 3.0 * deg, -2.0 * deg);
  const double m = physics.ball_mass();
  const double initial = sim.ball_energy();
  double running_min = initial;
  double worst_rise = 0.0;
  double highest = initial;
  double deepest = 0.0;  // m below the resting height z = r
  for (const auto end = steps_for(100.0); sim.state().steps < end;) {
    if (advance(sim, end) != brio::Event::none) break;
    const double e = sim.ball_energy();
    worst_rise = std::max(worst_rise, e - running_min);
    running_min = std::min(running_min, e);
    highest = std::max(highest, e);
    deepest = std::max(deepest, r - sim.ball().position.z());
  }
  const double allowed = m * g * std::max(0.0, deepest - physics.surface_layer);
  std::printf(
      "energy: %.3g J at the start, %.3g J after %.0f s; largest rise over the running minimum %.3g J, "
      "deepest floor penetration %.3g m (allowed rise %.3g J)\n",
      initial, sim.ball_energy(), sim.state().time, worst_rise, deepest, allowed);
  CHECK(sim.state().event == brio::Event::none);
  CHECK(sim.state().time > 99.9);
  CHECK(deepest < 1e-4);  // the contacts hold the ball within a tenth of a millimetre of the surface
  CHECK(worst_rise <= allowed);
  CHECK(highest <= initial + allowed);
  CHECK(sim.ball_energy() < initial);
}

std::uint64_t hash_state(const brio::SimState& s) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* p, std::size_t n) {
    const auto* bytes = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  };
  const double values[] = {s.time,
                           s.ball_position.x(),
                           s.ball_position.y(),
                           s.ball_position.z(),
                           s.ball_orientation.w(),
                           s.ball_orientation.x(),
                           s.ball_orientation.y(),
                           s.ball_orientation.z(),
                           s.ball_velocity.x(),
                           s.ball_velocity.y(),
                           s.ball_velocity.z(),
                           s.ball_angular_velocity.x(),
                           s.ball_angular_velocity.y(),
                           s.ball_angular_velocity.z(),
                           s.roll,
                           s.pitch};
  mix(values, sizeof values);
  mix(&s.steps, sizeof s.steps);
  return h;
}

// a scripted knob sequence on the classic board
std::uint64_t scripted_run(const brio::Maze& maze, std::uint64_t steps) {
  brio::Simulation sim(maze, brio::BoardMechanism{}, physics);
  while (sim.state().steps < steps) {
    const std::uint64_t i = sim.state().steps;
    if (i % 250 == 0) {
      const double k = static_cast<double>(i);
      sim.command(2.0 * deg * std::sin(k * 0.01), 2.0 * deg * std::cos(k * 0.007));
    }
    if (advance(sim, std::min(steps, i - i % 250 + 250)) != brio::Event::none) break;
  }
  return hash_state(sim.state());
}

TEST_CASE(deterministic) {
  const brio::Maze maze = brio::load_maze_by_name("classic");
  const auto a = scripted_run(maze, 5000);
  const auto b = scripted_run(maze, 5000);
  CHECK(a == b);

  // restoring a saved state continues bit for bit
  brio::Simulation one(maze, brio::BoardMechanism{}, physics);
  one.command(1.5 * deg, -1.0 * deg);
  one.run_for(0.5);
  const brio::SimState saved = one.state();
  one.run_for(0.5);
  brio::Simulation two(maze, brio::BoardMechanism{}, physics);
  two.set_state(saved);
  two.run_for(0.5);
  CHECK(hash_state(one.state()) == hash_state(two.state()));
  CHECK(one.state().time == two.state().time);
}

// a per-trial variation changes the simulation in place exactly as a world built with the varied physics would
// behave, leaves the shared model alone, and is not cumulative; a floor made slippery enough lets the ball slide
// at g (sin - mu cos), faster than the rolling 5/7 g sin
TEST_CASE(variation_is_physics) {
  const brio::ModelPtr model = brio::make_model(brio::load_maze_by_name("classic"), brio::BoardMechanism{}, physics);
  brio::PhysicsParams varied = physics;
  varied.floor_friction *= 0.7;
  varied.rolling_resistance *= 0.7;
  varied.ball_density *= 1.3;
  auto run = [](brio::Simulation& sim) {
    sim.reset({sim.maze().start(), {0.0, 0.0}}, 0.0, 0.0);
    sim.command(1.5 * deg, -1.0 * deg);
    sim.run_for(1.0);
    return hash_state(sim.state());
  };
  brio::Simulation in_place(model);
  in_place.set_variation({0.5, 2.0});
  in_place.set_variation({0.7, 1.3});  // replaces the first, does not compound it
  brio::Simulation rebuilt(model->maze(), model->mechanism(), varied);
  CHECK(run(in_place) == run(rebuilt));
  CHECK(in_place.params().ball_density == varied.ball_density);
  CHECK(model->physics().ball_density == physics.ball_density);
  in_place.set_variation({});
  brio::Simulation plain(model);
  CHECK(run(in_place) == run(plain));
  CHECK_THROWS(brio::Error, in_place.set_variation({0.0, 1.0}));
  CHECK_THROWS(brio::Error, in_place.set_variation({1.0, -1.0}));

  const brio::Maze open{open_board()};
  const double tilt = 3.0 * deg;
  brio::Simulation slide(open, brio::BoardMechanism{}, physics);
  const double mu = 0.01 * physics.floor_friction;
  slide.set_variation({0.01, 1.0});
  slide.reset({open.start(), {0.0, 0.0}}, 0.0, tilt);
  const double t = 0.3;
  slide.run_for(t);
  const double a = 2.0 * (slide.ball().position.x() - open.start().x()) / (t * t);
  const double expected = g * (std::sin(tilt) - mu * std::cos(tilt));
  std::printf("slipping ball: a = %.4f m/s^2, g (sin - mu cos) = %.4f, rolling 5/7 g sin = %.4f\n", a, expected,
              5.0 / 7.0 * g * std::sin(tilt));
  CHECK(std::abs(a - expected) < 0.02 * expected);
}

// the board follows a command at the servo rate from the URDF
TEST_CASE(servo_is_rate_limited) {
  const brio::Maze maze(open_board());
  const brio::BoardMechanism mech;
  brio::Simulation sim(maze, mech, physics);
  sim.command(10.0 * deg, -3.0 * deg);                                    // beyond the limit: clamped to +3 deg
  const double expected_time = mech.roll.upper / mech.roll.max_velocity;  // 3 deg at 60 deg/s = 0.05 s
  double reached = -1.0;
  for (const auto end = steps_for(0.2); sim.state().steps < end;) {
    advance(sim, end);
    if (reached < 0 && sim.state().roll >= mech.roll.upper) reached = sim.state().time;
    CHECK(sim.state().roll <= mech.roll.upper);
  }
  CHECK_NEAR(reached, expected_time, physics.time_step);
  CHECK_NEAR(sim.state().pitch, mech.pitch.lower, 1e-15);
  // a ball on a board that starts tilting picks up the motion through its contact, not by teleport
  CHECK(sim.ball().velocity.norm() > 0.0);
}

// a ball leaving the board or going unstable is reported, never propagated
TEST_CASE(failures_are_reported) {
  brio::MazeDef d = open_board();
  const brio::Maze maze(d);
  brio::PhysicsParams p = physics;
  p.max_speed = 0.1;
  brio::Simulation sim(maze, brio::BoardMechanism{}, p);
  sim.reset({{0.1, 0.1}, {0.2, 0.0}});
  CHECK(sim.step() == brio::Event::unstable);
  CHECK(sim.state().ball_position.allFinite());
  CHECK(sim.step() == brio::Event::unstable);

  brio::PhysicsParams bad = physics;
  bad.time_step = -1.0;
  CHECK_THROWS(brio::Error, brio::Simulation(maze, brio::BoardMechanism{}, bad));
  brio::Simulation ok(maze, brio::BoardMechanism{}, physics);
  CHECK_THROWS(brio::Error, ok.reset({{0.001, 0.1}, {0, 0}}));  // overlaps the frame
  {
    brio::MazeDef holed = open_board();
    holed.holes.push_back({{0.05, 0.05}, 0.0075});
    const brio::Maze holed_maze(holed);
    brio::Simulation in_hole(holed_maze, brio::BoardMechanism{}, physics);
    CHECK_THROWS(brio::Error, in_hole.reset({{0.052, 0.05}, {0, 0}}));  // inside hole 1
    in_hole.reset({{0.05, 0.0576}, {0, 0}});                            // beside it
  }
  CHECK_THROWS(brio::Error, ok.command(std::nan(""), 0.0));
  CHECK_THROWS(brio::Error, ok.step_at_most(0));
  {
    brio::PhysicsParams odd = physics;
    odd.max_time_step = 1.5 * physics.time_step;  // not a whole number of time steps
    CHECK_THROWS(brio::Error, brio::Simulation(maze, brio::BoardMechanism{}, odd));
  }

  // goal
  d.goal = brio::Goal{{0.2, 0.1155}, 0.01};
  const brio::Maze with_goal(d);
  brio::Simulation to_goal(with_goal, brio::BoardMechanism{}, physics);
  to_goal.reset({{0.1, 0.1155}, {0.3, 0.0}});
  CHECK(to_goal.run_for(2.0) == brio::Event::goal);
}

}  // namespace

// usage: test_physics [--case NAME] [TIME_STEP_S [MAX_STEP_S]]; without arguments the defaults (adaptive steps of 1 to 10 ms); a
// longest step of 0 runs every test under the fixed step; under the adaptive scheme it is also checked against the
// fixed one
int main(int argc, char** argv) {
  const test::Options options = test::options(argc, argv);
  for (std::size_t i = 0; i < std::min<std::size_t>(options.args.size(), 2); ++i) {
    const char* text = options.args[i].c_str();
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    (i == 0 ? physics.time_step : physics.max_time_step) = v;
    const bool fixed_steps = i == 1 && v == 0.0;
    if (end == text || *end != '\0' || !(fixed_steps || (v > 0.0 && v <= 0.02))) {
      std::fprintf(stderr, "test_physics: a time step must be in (0, 0.02] s (a longest step 0: fixed), got '%s'\n",
                   text);
      return 2;
    }
  }
  try {
    physics.validate();
  } catch (const brio::Error& e) {
    std::fprintf(stderr, "test_physics: %s\n", e.what());
    return 2;
  }
  if (!options.list) {
    std::printf("test_physics: time step %g s, %s\n", physics.time_step,
                physics.max_steps_per_step() > 1
                    ? ("adaptive up to " + std::to_string(physics.max_time_step) + " s").c_str()
                    : "fixed");
  }
  return test::run_cases("test_physics", options);
}
