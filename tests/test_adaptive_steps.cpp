// The adaptive steps (the default) against the fixed 1 ms step: rolls, jolted rolls and parked balls end alike.
#include "check.hpp"
#include "physics_fixture.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace physics_test;

// under the adaptive scheme: 1000 short rolls on classic from random places, speeds and tilts end as they do at
// the fixed step (the same hole, goal or none, and a wall touched or not) in at least 99 % of them; jolted, the
// commands also move by 0.1 deg about each axis every 50 ms (the learning task's actions, which lift the floor into
// the ball and make it hop), in at least 98 % (docs/physics.md: the fixed step itself, its start nudged by 1 um,
// ends alike in about 99 %); both print that nudged reference beside
void adaptive_matches_fixed(bool jolted) {
  if (physics.max_steps_per_step() <= 1) return;
  const brio::Maze maze = brio::load_maze_by_name("classic");
  brio::PhysicsParams fixed = physics;
  fixed.max_time_step = 0.0;
  std::uint64_t seed = 20261215;
  auto uniform = [&seed] {  // splitmix64
    std::uint64_t z = (seed += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  const brio::Vec2 field = maze.field();
  // the ball's least distance to a wall or the frame (m, surface to surface)
  auto wall_gap = [&](const brio::Vec2& p) {
    double gap = std::min({p.x(), p.y(), field.x() - p.x(), field.y() - p.y()}) - r;
    for (const brio::Wall& w : maze.walls()) gap = std::min(gap, brio::distance_to_wall(w, p) - r);
    return gap;
  };
  struct Outcome {
    brio::Event event;
    int hole;
    bool touched;
    std::uint64_t solver_steps;
  };
  const std::uint64_t action = steps_for(0.05);
  auto roll = [&](const brio::PhysicsParams& p, const brio::BallStart& start, double roll_cmd, double pitch_cmd,
                  std::uint64_t jolts) {
    brio::Simulation sim(maze, brio::BoardMechanism{}, p);
    sim.reset(start);
    sim.command(roll_cmd, pitch_cmd);
    bool touched = false;
    for (const auto end = steps_for(1.0); sim.state().steps < end;) {
      const std::uint64_t next = jolted ? std::min(end, (sim.state().steps / action + 1) * action) : end;
      if (sim.step_at_most(next - sim.state().steps) != brio::Event::none) break;
      if (jolted && sim.state().steps == next && next < end) {
        // one bit of jolts per axis and action: the sign of its 0.1 deg offset
        const auto k = 2 * (sim.state().steps / action);
        roll_cmd += ((jolts >> (k % 64)) & 1 ? 0.1 : -0.1) * deg;
        pitch_cmd += ((jolts >> ((k + 1) % 64)) & 1 ? 0.1 : -0.1) * deg;
        sim.command(roll_cmd, pitch_cmd);
      }
      const auto b = sim.ball();
      touched = touched || wall_gap({b.position.x(), b.position.y()}) < 1e-4;
    }
    return Outcome{sim.state().event, sim.state().hole, touched, sim.solver_steps()};
  };
  int nudged_same = 0;
  int rolls = 0, same = 0, touching = 0, holes = 0;
  std::uint64_t fixed_steps = 0, adaptive_steps = 0;
  while (rolls < 1000) {
    const brio::Vec2 at(r + uniform() * (field.x() - 2 * r), r + uniform() * (field.y() - 2 * r));
    bool free = wall_gap(at) > 0.0005;
    for (const brio::Hole& h : maze.holes()) free = free && (at - h.centre).norm() > h.radius + 0.001;
    if (maze.goal()) free = free && (at - maze.goal()->centre).norm() > maze.goal()->radius;
    if (!free) continue;
    const double speed = 0.3 * uniform(), angle = 2.0 * std::numbers::pi * uniform();
    const brio::BallStart start{at, {speed * std::cos(angle), speed * std::sin(angle)}};
    const double roll_cmd = (4.0 * uniform() - 2.0) * deg, pitch_cmd = (4.0 * uniform() - 2.0) * deg;
    const std::uint64_t jolts =
        jolted ? static_cast<std::uint64_t>(uniform() * 0x1.0p53) * 2048u + static_cast<std::uint64_t>(rolls & 2047)
               : 0;
    const Outcome a = roll(fixed, start, roll_cmd, pitch_cmd, jolts);
    const Outcome b = roll(physics, start, roll_cmd, pitch_cmd, jolts);
    brio::BallStart nudged = start;
    nudged.position.x() += 1e-6;
    const Outcome c = roll(fixed, nudged, roll_cmd, pitch_cmd, jolts);
    nudged_same += a.event == c.event && a.hole == c.hole && a.touched == c.touched;
    ++rolls;
    same += a.event == b.event && a.hole == b.hole && a.touched == b.touched;
    touching += a.touched;
    holes += a.event == brio::Event::hole;
    fixed_steps += a.solver_steps;
    adaptive_steps += b.solver_steps;
  }
  std::printf(
      "adaptive against fixed%s: %d of %d rolls end alike (%d fall into a hole, %d touch a wall at the fixed step); "
      "%.2f solver steps per 50 ms action against %.2f; the fixed step nudged by 1 um: %d alike\n",
      jolted ? " (jolted)" : "", same, rolls, holes, touching,
      50.0 * static_cast<double>(adaptive_steps) / static_cast<double>(fixed_steps), 50.0, nudged_same);
  CHECK(same >= (jolted ? 980 : 990));
  CHECK(adaptive_steps < fixed_steps);
}

// for 20 starts at rest: how far apart (as a share of the distance the fixed step's ball rolled) the adaptive
// scheme's ball and the fixed step's end after 2 s on the open floor (classic without walls and holes), the tilt
// (roll, pitch) of start k jolted by a random 0.1 deg either way about each axis every 50 ms, as the task's actions
// do (the floor lifted into the ball and dropped from under it): the median and the largest share
struct GapShares {
  double median, worst;
};
GapShares jolted_gaps(std::uint64_t seed, const std::function<brio::Vec2(int)>& start,
                      const std::function<std::array<double, 2>(int)>& tilt) {
  brio::MazeDef open = walled_board_without_holes();
  open.walls.clear();
  const brio::Maze maze(open);
  brio::PhysicsParams fixed = physics;
  fixed.max_time_step = 0.0;
  auto bit = [&seed] {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return (seed >> 62) & 1 ? 1 : -1;
  };
  std::vector<double> shares;
  for (int k = 0; k < 20; ++k) {
    const brio::Vec2 at = start(k);
    const auto [roll, pitch] = tilt(k);
    std::vector<int> signs;
    for (int i = 0; i < 80; ++i) signs.push_back(bit());
    auto run = [&](const brio::PhysicsParams& p) {
      brio::Simulation sim(maze, brio::BoardMechanism{}, p);
      sim.reset({at, {0.0, 0.0}});
      const std::uint64_t action = steps_for(0.05);
      for (std::size_t a = 0; a < 40; ++a) {
        sim.command(roll + signs[2 * a] * 0.1 * deg, pitch + signs[2 * a + 1] * 0.1 * deg);
        const std::uint64_t end = sim.state().steps + action;
        while (sim.state().steps < end) sim.step_at_most(end - sim.state().steps);
      }
      return sim.ball();
    };
    const brio::BallOnBoard f = run(fixed), v = run(physics);
    shares.push_back((f.position - v.position).norm() / (brio::Vec2(f.position.x(), f.position.y()) - at).norm());
  }
  std::sort(shares.begin(), shares.end());
  return {0.5 * (shares[9] + shares[10]), shares.back()};
}

// under the adaptive scheme: a jolted ball on the open floor (tilt (0.5, -0.3) deg) ends within 1 % of the distance
// it rolled from the fixed step's ball
TEST_CASE(adaptive_rolls_end_as_fixed) { adaptive_matches_fixed(false); }

TEST_CASE(adaptive_jolted_rolls_end_as_fixed) { adaptive_matches_fixed(true); }

TEST_CASE(jolted_ball_follows_fixed) {
  if (physics.max_steps_per_step() <= 1) return;
  const auto shares = jolted_gaps(
      7, [](int k) { return brio::Vec2(0.04 + 0.01 * k, 0.05 + 0.007 * k); },
      [](int) {
        return std::array<double, 2>{0.5 * deg, -0.3 * deg};
      });
  std::printf(
      "jolted on the open floor: after 2 s the balls are apart by %.3f %% of the distance rolled in the "
      "median, %.2f %% at most\n",
      100.0 * shares.median, 100.0 * shares.worst);
  CHECK(shares.worst <= 0.01);
}

// under the adaptive scheme: a jolted ball parked against the frame's wall (pressed into it by a 1 deg pitch) and
// rolling along it (a 0.3 deg roll either way) ends within 1 % of the distance it rolled from the fixed step's ball,
// and in the median within 0.1 % (docs/physics.md: long steps for a ball sliding along a wall at up to 5 cm/s, which
// moved a learning result, gave 0.17 % here; the rules kept give about 0.03 %)
TEST_CASE(parked_ball_follows_fixed) {
  if (physics.max_steps_per_step() <= 1) return;
  const double wall_x = brio::Maze(walled_board_without_holes()).field().x();
  const auto shares = jolted_gaps(
      11, [wall_x](int k) { return brio::Vec2(wall_x - r - 0.0005, 0.04 + 0.005 * k); },
      [](int k) {
        return std::array<double, 2>{(k % 2 ? 0.3 : -0.3) * deg, 1.0 * deg};
      });
  std::printf(
      "parked against a wall: after 2 s the balls are apart by %.3f %% of the distance rolled in the median, "
      "%.2f %% at most\n",
      100.0 * shares.median, 100.0 * shares.worst);
  CHECK(shares.worst <= 0.01);
  CHECK(shares.median <= 0.001);
}

}  // namespace

TEST_MAIN("test_adaptive_steps")
