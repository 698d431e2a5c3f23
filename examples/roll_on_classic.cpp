// Rolls the ball from the start of the classic board with the board tilted towards +x and prints where it goes.
#include <brio/brio.hpp>

#include <cstdio>
#include <numbers>

int main() {
  try {
    const brio::Maze maze = brio::load_maze_by_name("classic");
    const brio::BoardMechanism board = brio::load_board_mechanism(brio::default_board_urdf_path());
    brio::Simulation sim(maze, board);
    sim.command(0.0, 1.0 * std::numbers::pi / 180.0);  // pitch the board by 1 degree
    for (int i = 0; i < 20 && sim.run_for(0.25) == brio::Event::none; ++i) {
      const auto b = sim.ball();
      std::printf("t = %5.2f s  ball at (%.4f, %.4f) m\n", sim.state().time, b.position.x(), b.position.y());
    }
    std::printf("event: %s\n", brio::to_string(sim.state().event));
    return 0;
  } catch (const brio::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
