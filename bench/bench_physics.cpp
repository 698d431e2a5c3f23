// Physics speed: steps per second on the classic board at a 1 ms step, against a bare ODE scene (one ball on a
// plane with 26 boxes in a dSimpleSpace; also with brio's rolling-resistance rows) and ODE's floor (one ball on a
// plane, nothing else) measured in the same run, and start-up time (maze + URDF + scene).
#include <brio/brio.hpp>

#include <ode/ode.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

namespace {

using clock_type = std::chrono::steady_clock;
constexpr double deg = std::numbers::pi / 180.0;

double seconds_since(clock_type::time_point start) {
  return std::chrono::duration<double>(clock_type::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// the ball rolls around classic under a slowly turning tilt; a run restarts at the start after any event
double brio_steps_per_second(const brio::Maze& maze, const brio::BoardMechanism& mech, int steps) {
  brio::PhysicsParams fixed;
  fixed.max_time_step = 0.0;
  brio::Simulation sim(maze, mech, fixed);
  const auto start = clock_type::now();
  for (int i = 0; i < steps; ++i) {
    if (i % 100 == 0) {
      const double t = i * 1e-3;
      sim.command(2.5 * deg * std::sin(0.9 * t), 2.5 * deg * std::cos(0.7 * t));
    }
    if (sim.step() != brio::Event::none) sim.reset({maze.start(), {0.0, 0.0}});
  }
  return steps / seconds_since(start);
}

// the same roll under the default adaptive steps (1 to 10 ms), the same commands every 0.1 s: simulated seconds per
// wall-clock second
double brio_adaptive_seconds_per_second(const brio::Maze& maze, const brio::BoardMechanism& mech, int steps) {
  brio::Simulation sim(maze, mech);
  const auto start = clock_type::now();
  for (int i = 0; i < steps; i += 100) {
    const double t = i * 1e-3;
    sim.command(2.5 * deg * std::sin(0.9 * t), 2.5 * deg * std::cos(0.7 * t));
    if (sim.run_for(0.1) != brio::Event::none) sim.reset({maze.start(), {0.0, 0.0}});
  }
  return steps * 1e-3 / seconds_since(start);
}

// a steel ball of 12.7 mm at rest at the origin, its sphere geom in space (or none); returns the geom
dGeomID make_ball(dWorldID world, dSpaceID space) {
  dBodyID ball = dBodyCreate(world);
  dMass m;
  dMassSetSphere(&m, 7850.0, 0.00635);
  dBodySetMass(ball, &m);
  dGeomID sphere = dCreateSphere(space, 0.00635);
  dGeomSetBody(sphere, ball);
  dBodySetPosition(ball, 0.0, 0.0, 0.00635);
  return sphere;
}

// puts a bench ball back at rest at the origin, before it rolls out of the scene
void restart_ball(dBodyID ball) {
  dBodySetPosition(ball, 0.0, 0.0, 0.00635);
  dBodySetLinearVel(ball, 0, 0, 0);
  dBodySetAngularVel(ball, 0, 0, 0);
}

dWorldID bare_world;
dJointGroupID bare_contacts;
bool bare_rolling = false;

void bare_near(void*, dGeomID a, dGeomID b) {
  dContact c[4];
  const int n = dCollide(a, b, 4, &c[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    c[i].surface.mode = dContactApprox1 | dContactBounce;
    if (bare_rolling) {
      // brio's floor rows: rolling resistance c_rr r about both tangents and the normal
      c[i].surface.mode |= dContactRolling;
      c[i].surface.rho = c[i].surface.rho2 = c[i].surface.rhoN = brio::PhysicsParams{}.rolling_resistance * 0.00635;
    }
    c[i].surface.mu = 0.4;
    c[i].surface.bounce = 0.5;
    c[i].surface.bounce_vel = 0.005;
    dJointAttach(dJointCreateContact(bare_world, bare_contacts, &c[i]), dGeomGetBody(a), dGeomGetBody(b));
  }
}

// the reference: one steel ball rolling on a plane among 26 static boxes, dSimpleSpace, dWorldStep; with rolling,
// its contacts carry brio's three rolling-resistance rows
double bare_ode_steps_per_second(int steps, bool rolling) {
  bare_rolling = rolling;
  bare_world = dWorldCreate();
  bare_contacts = dJointGroupCreate(0);
  dWorldSetGravity(bare_world, std::sin(2.0 * deg) * 9.81, 0.0, -9.81);
  dSpaceID space = dSimpleSpaceCreate(nullptr);
  // static geoms collide only with the ball, never with each other
  constexpr unsigned static_bits = 1, ball_bits = 2;
  auto make_static = [&](dGeomID g) {
    dGeomSetCategoryBits(g, static_bits);
    dGeomSetCollideBits(g, ball_bits);
  };
  make_static(dCreatePlane(space, 0, 0, 1, 0));
  for (int i = 0; i < 26; ++i) {
    dGeomID box = dCreateBox(space, 0.05, 0.005, 0.012);
    dGeomSetPosition(box, 0.02 + 0.01 * i, (i % 2 ? 0.02 : -0.02), 0.006);
    make_static(box);
  }
  dGeomID sphere = make_ball(bare_world, space);
  dBodyID ball = dGeomGetBody(sphere);
  dGeomSetCategoryBits(sphere, ball_bits);
  dGeomSetCollideBits(sphere, static_bits);
  const auto start = clock_type::now();
  for (int i = 0; i < steps; ++i) {
    dSpaceCollide(space, nullptr, &bare_near);
    dWorldStep(bare_world, 0.001);
    dJointGroupEmpty(bare_contacts);
    if (i % 2000 == 1999) restart_ball(ball);
  }
  const double rate = steps / seconds_since(start);
  dSpaceDestroy(space);
  dJointGroupDestroy(bare_contacts);
  dWorldDestroy(bare_world);
  return rate;
}

// the floor of any one-ball ODE step: a ball rolling down a 2 degree plane, its one contact found directly
double lone_ball_steps_per_second(int steps) {
  dWorldID world = dWorldCreate();
  dJointGroupID contacts = dJointGroupCreate(0);
  dWorldSetGravity(world, std::sin(2.0 * deg) * 9.81, 0.0, -9.81);
  dGeomID plane = dCreatePlane(nullptr, 0, 0, 1, 0);
  dGeomID sphere = make_ball(world, nullptr);
  dBodyID ball = dGeomGetBody(sphere);
  const auto start = clock_type::now();
  for (int i = 0; i < steps; ++i) {
    dContact c{};
    if (dCollide(plane, sphere, 1, &c.geom, sizeof(dContact)) == 1) {
      c.surface.mode = dContactApprox1;
      c.surface.mu = 0.4;
      dJointAttach(dJointCreateContact(world, contacts, &c), nullptr, ball);
    }
    dWorldStep(world, 0.001);
    dJointGroupEmpty(contacts);
    if (i % 2000 == 1999) restart_ball(ball);
  }
  const double rate = steps / seconds_since(start);
  dGeomDestroy(sphere);
  dGeomDestroy(plane);
  dJointGroupDestroy(contacts);
  dWorldDestroy(world);
  return rate;
}

double startup_seconds() {
  const auto start = clock_type::now();
  const brio::Maze maze = brio::load_maze_by_name("classic");
  const brio::BoardMechanism mech = brio::load_board_mechanism(brio::default_board_urdf_path());
  brio::Simulation sim(maze, mech);
  sim.step();
  return seconds_since(start);
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 7;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 200000;
  if (repeats < 1 || steps < 1000) {
    std::fprintf(stderr, "usage: bench_physics [REPEATS >= 1] [STEPS >= 1000]\n");
    return 2;
  }
  dInitODE2(0);
  const brio::Maze maze = brio::load_maze_by_name("classic");
  const brio::BoardMechanism mech = brio::load_board_mechanism(brio::default_board_urdf_path());
  std::vector<double> brio_rates, bare_rates, rolling_rates, lone_rates, ratios, rolling_ratios, startups, adaptive,
      speedups;
  for (int r = 0; r < repeats; ++r) {
    // interleaved, so all see the same machine load
    const double b = brio_steps_per_second(maze, mech, steps);
    const double o = bare_ode_steps_per_second(steps, false);
    const double o_rolling = bare_ode_steps_per_second(steps, true);
    lone_rates.push_back(lone_ball_steps_per_second(steps));
    brio_rates.push_back(b);
    bare_rates.push_back(o);
    ratios.push_back(b / o);
    rolling_rates.push_back(o_rolling);
    rolling_ratios.push_back(b / o_rolling);
    adaptive.push_back(brio_adaptive_seconds_per_second(maze, mech, steps));
    speedups.push_back(adaptive.back() / (b * 1e-3));
  }
  for (int r = 0; r < 21; ++r) startups.push_back(startup_seconds());
  std::printf("brio classic, 1 ms step:        median %.0f steps/s (min %.0f, max %.0f) over %d runs of %d steps\n",
              median(brio_rates), *std::min_element(brio_rates.begin(), brio_rates.end()),
              *std::max_element(brio_rates.begin(), brio_rates.end()), repeats, steps);
  std::printf("bare ODE, ball + 26 boxes:      median %.0f steps/s\n", median(bare_rates));
  std::printf("bare ODE with rolling rows:     median %.0f steps/s\n", median(rolling_rates));
  std::printf("ODE floor, ball on a plane:     median %.0f steps/s\n", median(lone_rates));
  std::printf("ratio brio / bare (same run):   median %.2f\n", median(ratios));
  std::printf("ratio brio / bare with rolling: median %.2f\n", median(rolling_ratios));
  std::printf("brio classic, adaptive steps:   median %.0f simulated s per wall s (1 ms steps: %.0f; ratio %.2f)\n",
              median(adaptive), median(brio_rates) * 1e-3, median(speedups));
  std::printf("start-up (maze + URDF + scene): median %.2f ms over %zu runs\n", 1e3 * median(startups),
              startups.size());
  return 0;
}
