// rolls the ball on the installed classic maze for a second and checks it moved the way the board tilts
#include <brio/brio.hpp>

#include <cstdio>

int main() {
  const brio::Maze maze = brio::load_maze_by_name("classic");
  brio::Simulation sim(maze, brio::load_board_mechanism(brio::default_board_urdf_path()));
  sim.reset({maze.start(), {0.0, 0.0}}, 0.0, 0.01);
  sim.run_for(0.2);
  const double moved = sim.ball().position.x() - maze.start().x();
  std::printf("brio %s from %s: ball moved %.4f m towards +x\n", brio::version(), brio::data_directory().c_str(),
              moved);
  return moved > 0.001 && sim.state().event == brio::Event::none ? 0 : 1;
}
