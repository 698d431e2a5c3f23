#include "board_play_report.hpp"

#include "committee_training.hpp"
#include "default_sets.hpp"
#include "parameters.hpp"

#include <brio/data_files.hpp>

namespace brio::learning {

BoardPlayer load_board_player(const std::string& agent, const std::string& maze,
                              const std::vector<std::string>& settings) {
  BoardPlayer p;
  if (!agent.empty()) {
    ReplayOverrides overrides;
    if (!maze.empty()) overrides.maze = maze;
    overrides.settings = settings;
    ReplayCommittee c = load_replay_committee(agent, overrides);
    p.spec = c.spec;
    p.model = c.model;
    p.committee = std::move(c.committee);
    p.warnings = c.warnings;
    return p;
  }
  p.spec = default_run_spec();
  p.spec.maze = maze.empty() ? "classic" : maze;
  apply_settings(p.spec, settings);
  const Maze m = load_maze_by_name(p.spec.maze);
  p.model = make_run_model(m, load_board_mechanism(default_board_urdf_path()), p.spec);
  return p;
}

const char* board_end_name(const BoardEpisode& episode) {
  if (episode.shortcut) return "shortcut";
  switch (episode.end) {
    case TaskEnd::subgoal: return "goal";
    case TaskEnd::hole: return "hole";
    case TaskEnd::none: return "timeout";
    default: return to_string(episode.end);
  }
}

nlohmann::json board_play_json(const BoardPlayer& player, const std::string& agent, std::uint64_t seed,
                               const BoardSummary& s, const std::vector<BoardEpisode>& episodes) {
  const int areas = player.committee ? static_cast<int>(player.model->maze().areas().size()) : 0;
  nlohmann::json j;
  j["maze"] = player.model->maze().name();
  j["player"] = player.committee ? "committee" : "follow-path";
  if (!agent.empty()) j["agent"] = agent;
  j["seed"] = seed;
  j["episodes"] = s.episodes;
  j["goals"] = s.goals;
  j["success_rate"] = s.success_rate;
  j["mean_goal_time_s"] = s.goals ? nlohmann::json(s.mean_goal_time_s) : nlohmann::json(nullptr);
  j["best_goal_time_s"] = s.goals ? nlohmann::json(s.best_goal_time_s) : nlohmann::json(nullptr);
  j["mean_progress"] = s.mean_progress;
  j["timeouts"] = s.timeouts;
  j["shortcuts"] = s.shortcuts;
  j["shortcut_jump_m"] = BoardPlayConfig{}.shortcut.jump;
  j["other_ends"] = s.other_ends;
  nlohmann::json holes = nlohmann::json::array();
  for (const auto& [hole, count] : s.holes) holes.push_back({{"hole", hole + 1}, {"episodes", count}});
  j["holes"] = holes;
  nlohmann::json per_area = nlohmann::json::array();
  for (int a = 0; a < areas; ++a) {
    const auto k = static_cast<std::size_t>(a);
    per_area.push_back(
        {{"area", a},
         {"name", player.model->maze().areas()[k].name},
         {"entered", s.area_entered[k]},
         {"passed", s.area_passed[k]},
         {"pass_rate", s.area_entered[k] ? nlohmann::json(static_cast<double>(s.area_passed[k]) / s.area_entered[k])
                                         : nlohmann::json(nullptr)},
         {"mean_time_s", s.area_entered[k] ? nlohmann::json(s.area_mean_time_s[k]) : nlohmann::json(nullptr)}});
  }
  j["areas"] = per_area;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& e : episodes) {
    list.push_back({{"end", board_end_name(e)},
                    {"hole", e.hole >= 0 ? nlohmann::json(e.hole + 1) : nlohmann::json(nullptr)},
                    {"time_s", e.time_s},
                    {"progress", e.progress}});
  }
  j["episode_list"] = list;
  return j;
}

}  // namespace brio::learning
