#include "play_log.hpp"

#include <cstdio>

namespace brio::learning {

std::string play_log_header() { return "episode,action,chosen,x_m,y_m,roll_rad,pitch_rad,end\n"; }

std::string play_log_row(const GreedyPlay& play) {
  const Simulation& sim = play.task().simulation();
  const BallOnBoard b = sim.ball();
  const char* end = play.end() != TaskEnd::none ? to_string(play.end()) : play.ended() ? "cut_off" : "none";
  char row[320];
  std::snprintf(row, sizeof row, "%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%s\n", play.episode(), play.actions(),
                play.chosen_action(), b.position.x(), b.position.y(), sim.state().roll, sim.state().pitch, end);
  return row;
}

}  // namespace brio::learning
