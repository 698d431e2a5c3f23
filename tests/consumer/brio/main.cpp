// rolls the ball on the installed classic maze for a fraction of a second and checks it moved the way the board
// tilts; a learning task shares the same immutable model
#include <brio/brio.hpp>

#include <cstdio>

int main() {
  const brio::ModelPtr model =
      brio::make_model(brio::load_maze_by_name("classic"), brio::load_board_mechanism(brio::default_board_urdf_path()));
  brio::Simulation sim(model);
  const brio::Vec2 start = model->maze().start();
  sim.reset({start, {0.0, 0.0}}, 0.0, 0.01);
  sim.run_for(0.2);
  const double moved = sim.ball().position.x() - start.x();
  brio::LearningTask task(model, brio::TaskConfig{});
  const brio::TaskState s = task.reset(1);
  std::printf("brio %s from %s: ball moved %.4f m towards +x; a task on the same model starts at x = %.3f\n",
              brio::version(), brio::data_directory().c_str(), moved, s[0]);
  return moved > 0.001 && sim.state().event == brio::Event::none && model.use_count() >= 3 ? 0 : 1;
}
