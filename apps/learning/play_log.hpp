#pragma once
// the per-action log of greedy plays (brio eval --log, brio-view --log): the same columns and digits from both, so
// two replays of one agent can be compared byte for byte

#include "greedy_play.hpp"

#include <string>

namespace brio::learning {

// "episode,action,chosen,x_m,y_m,roll_rad,pitch_rad,end"
std::string play_log_header();
// the row after the play's latest action: the action's index, the action chosen, the ball (board frame) and the
// board angles in exact digits, and how the episode ended so far (none, hole, subgoal, ..., cut_off)
std::string play_log_row(const GreedyPlay& play);

}  // namespace brio::learning
