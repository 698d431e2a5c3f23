#pragma once
// who plays a whole board (a committee file with its recorded board, or the path-following rule on a maze) and the
// report of its episodes as brio play --json prints it and the Python module's brio.play returns it

#include "board_play.hpp"
#include "run_spec.hpp"

#include <nlohmann/json.hpp>
#include <qcon/committee.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace brio::learning {

// the committee of a file (its recorded spec and board) or, without one, the path-following rule
struct BoardPlayer {
  RunSpec spec;
  ModelPtr model;
  std::optional<qcon::Committee> committee;
  std::vector<std::string> warnings;
};

// the committee in agent (a committee file) on its recorded board, or maze instead when given; with agent empty, the
// path-following rule on maze (default classic) under the default set; settings NAME=VALUE override either
BoardPlayer load_board_player(const std::string& agent, const std::string& maze,
                              const std::vector<std::string>& settings);

// how an episode ended in the report's words: "goal", "hole", "timeout" or the end's own name
const char* board_end_name(const BoardEpisode& episode);

// the report of episodes played by player with seed (agent: the committee file's name as given, empty for the rule):
// maze, player, seed, counts, times, holes, each area's record and every episode (docs/cli.md, brio play --json)
nlohmann::json board_play_json(const BoardPlayer& player, const std::string& agent, std::uint64_t seed,
                               const BoardSummary& summary, const std::vector<BoardEpisode>& episodes);

}  // namespace brio::learning
