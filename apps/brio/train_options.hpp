#pragma once
// brio train's options, shared by its three parts: one QCON (train_command.cpp), a committee of one QCON per area
// (train_all_areas.cpp) and one QCON over the whole board (train_whole_board.cpp)

#include "cli_support.hpp"

#include "board_play.hpp"
#include "committee_training.hpp"
#include "default_sets.hpp"

#include <brio/board_mechanism.hpp>
#include <brio/maze.hpp>

#include <map>
#include <string>
#include <vector>

namespace brio::cli {

struct TrainOptions {
  learning::RunSpec spec = learning::default_run_spec();
  std::map<std::string, std::string> flags;  // --NAME VALUE for the table's parameters
  std::vector<std::string> settings;         // NAME=VALUE pairs, applied in order after the flags
  std::string out, log, urdf, curve, measure = "stable", learner = "lasting", checkpoint, resume, run_dir;
  int checkpoint_every = 50;
  bool overwrite_checkpoint = false;
  bool json = false;
  bool keep_going = false;
  bool random_start = false;
  int random_trials = 0;
  bool all_areas = false;
  bool whole_board = false;
  int jobs = 0;
  int handover_rounds = learning::CommitteeOptions{}.handover_rounds;
  std::string handover_check = "on";
  std::string handover_from = "last";
  int polish_rounds = learning::CommitteeOptions{}.polish_rounds;
  int speed_rounds = learning::CommitteeOptions{}.speed_rounds;
  std::string polish_pick = learning::CommitteeOptions{}.polish_pick_board ? "board" : "area";
  int committees = 1;
  int area_seeds = 1;
  int handover_check_actions = learning::default_handover_check_actions;
  int handover_play_actions = learning::BoardPlayConfig{}.max_actions;
  CLI::App* command = nullptr;
};

// brio train --all-areas: one QCON per area of the maze, in parallel, saved as one committee file
int run_all_areas(TrainOptions& o, const Maze& maze, const BoardMechanism& mechanism);
// brio train --whole-board: one QCON over the whole board (the flat learner), saved with its board task
int run_whole_board(TrainOptions& o, const Maze& maze, const BoardMechanism& mechanism);

}  // namespace brio::cli
