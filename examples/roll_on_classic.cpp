// Rolls the ball from the start of the classic board, the board tilted by 1 degree about each axis so that the ball
// runs down the open floor towards -x and -y, and prints where it goes until it falls into a hole.
#include <brio/brio.hpp>

#include <cstdio>
#include <numbers>

int main() {
  try {
    const brio::Maze maze = brio::load_maze_by_name("classic");
    const brio::BoardMechanism board = brio::load_board_mechanism(brio::default_board_urdf_path());
    brio::Simulation sim(maze, board);
    constexpr double deg = std::numbers::pi / 180.0;
    // positive roll sends the ball towards -y, negative pitch towards -x (docs/cli.md, "Overview": signs)
    sim.command(1.0 * deg, -1.0 * deg);
    const brio::Vec2 start = maze.start();
    for (int i = 0; i < 50 && sim.run_for(0.1) == brio::Event::none; ++i) {
      const auto b = sim.ball();
      const double rolled = (b.position.head<2>() - start).norm();
      std::printf("t = %4.1f s  ball at (%.4f, %.4f) m, %5.1f mm from the start, %4.0f mm/s\n", sim.state().time,
                  b.position.x(), b.position.y(), 1000.0 * rolled, 1000.0 * b.velocity.head<2>().norm());
    }
    const brio::SimState& s = sim.state();
    std::printf("after %.2f s: %s", s.time, brio::to_string(s.event));
    if (s.event == brio::Event::hole) std::printf(" %d", s.hole + 1);
    std::printf("\n");
    return 0;
  } catch (const brio::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
