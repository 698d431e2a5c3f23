// brio plan: a whole board from its start to its goal by the path-speed planner (brio::PathSpeedPlanner), which
// knows the model: per episode how it ended and when, over episodes the goals, the times, the shortcuts and holes,
// beside the analytic floors of the path and the records on the real board; --search picks the planner's settings
// by playing the model with each of a grid of them.
#include "board_records.hpp"
#include "cli_support.hpp"
#include "whole_board.hpp"

#include <brio/data_files.hpp>
#include <brio/error.hpp>
#include <brio/maze_format.hpp>
#include <brio/model.hpp>
#include <brio/path_speed_planner.hpp>
#include <brio/rollout_planner.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>

namespace brio::cli {
namespace {

struct PlanOptions {
  std::string maze = "classic";
  std::string urdf;
  int episodes = 10;
  std::uint64_t seed = 1;
  double start_noise = 0.001;
  double control_rate = 55.0;
  std::string actions = "rate";
  double action_step = 0.1;
  PathSpeedPlannerConfig planner;
  bool search = false;
  int search_episodes = 5;
  bool rollouts = false;
  RolloutPlannerConfig rollout;
  bool json = false;
};

// one episode's end, and what its rollouts cost
struct PlannedEpisode : learning::WholeBoardEpisode {
  std::int64_t rollout_steps = 0;
  int unsafe_choices = 0;
};

struct PlanSummary : learning::WholeBoardSummary {
  std::int64_t steps = 0, rollout_steps = 0;  // control steps played, and played ahead in rollouts
  int unsafe_choices = 0;                     // rollout choices that found no candidate keeping the ball
};

BoardTaskConfig task_config(const PlanOptions& o) {
  BoardTaskConfig c;
  c.control_period = 1.0 / o.control_rate;
  c.start_noise = o.start_noise;
  c.actions = o.actions == "discrete" ? BoardActions::discrete : BoardActions::rate;
  c.action_step_deg = o.action_step;
  c.validate();
  return c;
}

// episodes first, first + 1, ... : the seed of episode k is seed + k; by the rollout planner over p when rollouts
std::vector<PlannedEpisode> play(const ModelPtr& model, const BoardTaskConfig& c, const PathSpeedPlannerConfig& p,
                                 const RolloutPlannerConfig* rollouts, std::uint64_t seed, int episodes,
                                 Progress* progress) {
  std::vector<PlannedEpisode> out;
  BoardTask task(model, c);
  const PathSpeedPlanner planner(task, p);
  for (int k = 0; k < episodes; ++k) {
    task.reset(seed + static_cast<std::uint64_t>(k));
    PlannedEpisode e;
    std::optional<RolloutPlanner> ahead;
    if (rollouts) ahead.emplace(task, p, rollout_candidates(p), *rollouts);
    while (!task.ended()) {
      const BoardStep st = ahead ? ahead->step(task) : planner.step(task);
      if (st.hole >= 0) e.hole = st.hole;
    }
    if (ahead) {
      e.rollout_steps = ahead->rollout_steps();
      e.unsafe_choices = ahead->unsafe_choices();
    }
    e.steps = task.steps();
    e.end = task.end();
    e.time_s = task.steps() * c.control_period;
    e.progress = task.progress();
    out.push_back(e);
    if (progress) progress->update(static_cast<double>(k + 1) / episodes);
  }
  return out;
}

PlanSummary summarise(const std::vector<PlannedEpisode>& episodes) {
  PlanSummary s;
  static_cast<learning::WholeBoardSummary&>(s) =
      learning::summarise(std::vector<learning::WholeBoardEpisode>(episodes.begin(), episodes.end()));
  for (const PlannedEpisode& e : episodes) {
    s.steps += e.steps;
    s.rollout_steps += e.rollout_steps;
    s.unsafe_choices += e.unsafe_choices;
  }
  return s;
}

// the grid --search plays: each setting from search_episodes starts (seeds 1000000 + seed + k, none of the reported
// episodes' seeds); the fastest mean time among the settings that reach the goal from every start wins
struct SearchResult {
  PathSpeedPlannerConfig best;
  int settings = 0, reaching_all = 0;
  double best_mean_s = 0.0;
};

SearchResult search(const ModelPtr& model, const BoardTaskConfig& c, const PlanOptions& o, double joint_deg,
                    Progress& progress) {
  std::vector<double> tilts{0.0};
  for (double t : {4.0, 5.0, 6.0}) {
    if (t < joint_deg - 1e-9) tilts.push_back(t);
  }
  // the grid in the order it is played: reaction, tilt, braking, corner speed, lead, gain, the last varying fastest;
  // discrete actions turn the tilt slowly (a swing of 1.5 s at the thesis's 0.1 deg per 25 ms), so their grid also
  // brakes early and more gently and takes corners faster
  const bool discrete = c.actions == BoardActions::discrete;
  const std::vector<double> reactions =
      discrete ? std::vector<double>{0.0, 0.5, 1.0} : std::vector<double>{o.planner.reaction};
  const std::vector<double> brakings =
      discrete ? std::vector<double>{0.3, 0.5, 0.7, 1.0} : std::vector<double>{0.5, 0.7, 0.9, 1.0};
  const std::vector<double> corners =
      discrete ? std::vector<double>{0.03, 0.06, 0.1, 0.15} : std::vector<double>{0.03, 0.06, 0.1};
  std::vector<PathSpeedPlannerConfig> grid;
  for (double reaction : reactions) {
    for (double tilt : tilts) {
      for (double braking : brakings) {
        for (double corner : corners) {
          // a corner speed above the user's --top-speed is not searched (the top speed is never raised)
          if (corner > o.planner.top_speed) continue;
          for (double lead : {0.01, 0.02, 0.03}) {
            for (double gain : {8.0, 12.0}) {
              PathSpeedPlannerConfig p = o.planner;
              p.tilt_limit_deg = tilt;
              p.braking = braking;
              p.corner_speed = corner;
              p.lead = lead;
              p.gain = gain;
              p.reaction = reaction;
              grid.push_back(p);
            }
          }
        }
      }
    }
  }
  if (grid.empty()) throw UsageError("--top-speed: below every corner speed --search tries (0.03 m/s and up)");
  SearchResult r;
  for (const PathSpeedPlannerConfig& p : grid) {
    const PlanSummary s = summarise(play(model, c, p, nullptr, 1000000 + o.seed, o.search_episodes, nullptr));
    ++r.settings;
    progress.update(static_cast<double>(r.settings) / static_cast<double>(grid.size()));
    if (s.goals < o.search_episodes) continue;
    ++r.reaching_all;
    if (r.reaching_all == 1 || s.mean_goal_time_s < r.best_mean_s) {
      r.best = p;
      r.best_mean_s = s.mean_goal_time_s;
    }
  }
  return r;
}

nlohmann::json planner_json(const PathSpeedPlannerConfig& p) {
  return {{"braking", p.braking},
          {"corner_speed_m_s", p.corner_speed},
          {"top_speed_m_s", p.top_speed},
          {"lead_m", p.lead},
          {"gain_per_s", p.gain},
          {"tilt_limit_deg", p.tilt_limit_deg},
          {"corner_angle_deg", p.corner_angle_deg},
          {"reaction", p.reaction}};
}

// the planner's refusal, naming the option that set the field
void validate_planner_options(const PathSpeedPlannerConfig& p) {
  try {
    p.validate();
  } catch (const brio::Error& e) {
    std::string what = e.what();
    const std::pair<const char*, const char*> flags[] = {{"braking", "--braking"},
                                                         {"corner_speed", "--corner-speed"},
                                                         {"top_speed", "--top-speed"},
                                                         {"lead", "--lead"},
                                                         {"gain", "--gain"},
                                                         {"tilt_limit_deg", "--tilt-limit"},
                                                         {"corner_angle_deg", "--corner-angle"},
                                                         {"reaction", "--reaction"}};
    for (const auto& [field, flag] : flags) {
      const std::string head = std::string("planner: ") + field + " ";
      if (what.rfind(head, 0) == 0) throw UsageError(std::string(flag) + ": " + what.substr(9));
    }
    throw UsageError(what);
  }
}

// the rollout planner's refusal, naming the option that set the field
void validate_rollout_options(const RolloutPlannerConfig& r) {
  try {
    r.validate();
  } catch (const brio::Error& e) {
    std::string what = e.what();
    const std::pair<const char*, const char*> flags[] = {
        {"horizon_s", "--horizon"}, {"tail_s", "--tail"}, {"replan_s", "--replan"}};
    for (const auto& [field, flag] : flags) {
      const std::string head = std::string("rollout planner: ") + field + " ";
      if (what.rfind(head, 0) == 0) throw UsageError(std::string(flag) + ": " + what.substr(17));
    }
    throw UsageError(what);
  }
}

// what a plan played, for printing
struct PlanOutcome {
  std::string maze, mech_name;
  BoardMechanism mechanism;
  BoardTaskConfig c;
  double joint_deg = 0.0, used_deg = 0.0;
  PathTimeFloors floors, joint_floors;
  SearchResult found;
  PlanSummary s;
  std::vector<PlannedEpisode> episodes;
};

// the plan as one JSON object on stdout (docs/cli.md lists its keys)
void print_json(const PlanOptions& o, const PlanOutcome& r) {
  const auto& [maze_name, mech_name, mechanism, c, joint_deg, used_deg, floors, joint_floors, found, s, episodes] = r;
  const double deg = 180.0 / 3.141592653589793;
  nlohmann::json j;
  j["maze"] = maze_name;
  j["mechanism"] = {{"urdf", mech_name},
                    {"tilt_limit_deg", joint_deg},
                    {"rate_deg_s", mechanism.pitch.max_velocity * deg},
                    {"acceleration_deg_s2", std::isfinite(mechanism.pitch.max_acceleration)
                                                ? nlohmann::json(mechanism.pitch.max_acceleration * deg)
                                                : nlohmann::json("infinite")}};
  j["control_rate_hz"] = o.control_rate;
  j["actions"] = o.actions;
  j["action_step_deg"] = c.actions == BoardActions::discrete ? nlohmann::json(o.action_step) : nlohmann::json(nullptr);
  j["planner"] = planner_json(o.planner);
  j["search"] = o.search ? nlohmann::json{{"settings", found.settings},
                                          {"reaching_all", found.reaching_all},
                                          {"episodes_each", o.search_episodes},
                                          {"best_mean_s", found.best_mean_s}}
                         : nlohmann::json(nullptr);
  j["rollouts"] = o.rollouts ? nlohmann::json{{"horizon_s", o.rollout.horizon_s},
                                              {"tail_s", o.rollout.tail_s},
                                              {"replan_s", o.rollout.replan_s},
                                              {"candidates", rollout_candidates(o.planner).size()},
                                              {"rollout_steps_per_step",
                                               static_cast<double>(s.rollout_steps) / static_cast<double>(s.steps)},
                                              {"unsafe_choices", s.unsafe_choices}}
                             : nlohmann::json(nullptr);
  j["seed"] = o.seed;
  j["episodes"] = o.episodes;
  j["goals"] = s.goals;
  j["mean_goal_time_s"] = s.goals ? nlohmann::json(s.mean_goal_time_s) : nlohmann::json(nullptr);
  j["best_goal_time_s"] = s.goals ? nlohmann::json(s.best_goal_time_s) : nlohmann::json(nullptr);
  j["shortcuts"] = s.shortcuts;
  j["holes"] = s.holes;
  j["timeouts"] = s.timeouts;
  j["other_ends"] = s.other;
  nlohmann::json caught = nlohmann::json::object();
  for (const auto& [h, n] : s.by_hole) caught[std::to_string(h)] = n;
  j["holes_caught"] = caught;
  auto floors_json = [](const PathTimeFloors& f, double tilt) {
    return nlohmann::json{{"tilt_deg", tilt},
                          {"stop_at_corners_s", f.stop_at_corners},
                          {"wall_at_corners_s", f.wall_at_corners},
                          {"straight_s", f.straight}};
  };
  j["floors"] = floors_json(joint_floors, joint_deg);
  j["floors_at_planner_tilt"] = floors_json(floors, used_deg);
  nlohmann::json records = nlohmann::json::array();
  for (const auto& rec : learning::known_records(maze_name)) {
    records.push_back({{"who", rec.who}, {"seconds", rec.seconds}, {"source", rec.source}});
  }
  j["records"] = records;
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t k = 0; k < episodes.size(); ++k) {
    list.push_back({{"episode", k + 1},
                    {"end", to_string(episodes[k].end)},
                    {"time_s", episodes[k].time_s},
                    {"progress", episodes[k].progress}});
  }
  j["per_episode"] = list;
  std::cout << j.dump(2) << "\n";
}

// the plan as lines of text on stdout
void print_text(const PlanOptions& o, const PlanOutcome& r) {
  const auto& [maze_name, mech_name, mechanism, c, joint_deg, used_deg, floors, joint_floors, found, s, episodes] = r;
  const double deg = 180.0 / 3.141592653589793;
  const std::string how = c.actions == BoardActions::discrete
                              ? "the thesis's four actions of " + app::shortest_text(o.action_step) + " deg"
                              : std::string("rate commands");
  std::printf("planner on %s (%s mechanism: +-%.2f deg, %.1f deg/s; %s at %.0f Hz): %d of %d episodes reached the goal",
              maze_name.c_str(), mech_name.c_str(), joint_deg, mechanism.pitch.max_velocity * deg, how.c_str(),
              o.control_rate, s.goals, o.episodes);
  if (s.goals) std::printf(", mean time %.2f s, best %.2f s", s.mean_goal_time_s, s.best_goal_time_s);
  if (const std::string records = learning::records_text(maze_name); !records.empty()) {
    std::printf(" (%s)", records.c_str());
  }
  std::printf("\n%d shortcuts (a path point %.3f m ahead in one step: not goals), %d holes, %d cut off, %d other\n",
              s.shortcuts, c.shortcut_jump, s.holes, s.timeouts, s.other);
  if (!s.by_hole.empty()) {
    std::printf("holes that caught the ball:");
    for (const auto& [h, n] : s.by_hole) std::printf(" %d (%d)", h, n);
    std::printf("\n");
  }
  std::printf(
      "floors of the path at +-%.2f deg (5/7 g sin tilt): stopping at every corner %.1f s, into a wall at every "
      "corner %.1f s, all of it as one straight line from rest to rest %.1f s\n",
      joint_deg, joint_floors.stop_at_corners, joint_floors.wall_at_corners, joint_floors.straight);
  std::printf(
      "planner: braking %g, reaction %g, corner speed %g m/s, top speed %g m/s, lead %g m, gain %g 1/s, tilt %s",
      o.planner.braking, o.planner.reaction, o.planner.corner_speed, o.planner.top_speed, o.planner.lead,
      o.planner.gain,
      o.planner.tilt_limit_deg > 0.0 ? (app::shortest_text(o.planner.tilt_limit_deg) + " deg").c_str()
                                     : "the mechanism's");
  if (o.search) {
    std::printf("; chosen by --search among %d settings (%d reached the goal from all %d search starts)",
                found.settings, found.reaching_all, o.search_episodes);
  }
  std::printf("\n");
  if (o.rollouts) {
    std::printf(
        "rollouts: every %g s the best of %zu settings played %g s ahead (and survived %g s of the one above), "
        "%.1f rollout steps per step; %d choices found none that kept the ball\n",
        o.rollout.replan_s, rollout_candidates(o.planner).size(), o.rollout.horizon_s, o.rollout.tail_s,
        static_cast<double>(s.rollout_steps) / static_cast<double>(s.steps), s.unsafe_choices);
  }
}

int run(PlanOptions o) {
  validate_planner_options(o.planner);
  validate_rollout_options(o.rollout);
  const auto maze_path = resolve_maze_path(o.maze);
  const Maze maze = load_maze(maze_path);
  if (maze.path().size() < 2 || !maze.goal()) {
    throw UsageError("--maze: maze '" + maze.name() + "' has no marked path and goal to play to");
  }
  const BoardMechanism mechanism = load_board_mechanism(resolve_mechanism_path(o.urdf));
  const BoardTaskConfig c = task_config(o);
  const ModelPtr model = make_model(maze, mechanism, with_steps_dividing(PhysicsParams{}, c.control_period));
  const double deg = 180.0 / 3.141592653589793;
  const double joint_deg = deg * planner_tilt_limit(mechanism, PathSpeedPlannerConfig{});
  SearchResult found;
  if (o.search) {
    Progress progress("plan (search)", show_progress(o.json));
    found = search(model, c, o, joint_deg, progress);
    progress.finish();
    if (found.reaching_all == 0) {
      throw UsageError("--search: no setting of the grid reached the goal of '" + maze.name() + "' from all " +
                       std::to_string(o.search_episodes) + " search starts");
    }
    o.planner = found.best;
  }
  Progress playing("plan", show_progress(o.json));
  const std::vector<PlannedEpisode> episodes =
      play(model, c, o.planner, o.rollouts ? &o.rollout : nullptr, o.seed, o.episodes, &playing);
  playing.finish();
  const PlanSummary s = summarise(episodes);
  // the planner's tilt in degrees as given (planner_tilt_limit's rule, without a round trip through radians)
  const double used_deg = o.planner.tilt_limit_deg > 0.0 ? std::min(o.planner.tilt_limit_deg, joint_deg) : joint_deg;
  const PathTimeFloors floors = path_time_floors(maze.path(), model->physics().gravity, used_deg / deg);
  const PathTimeFloors joint_floors = path_time_floors(maze.path(), model->physics().gravity, joint_deg / deg);
  const PlanOutcome r{maze.name(), o.urdf.empty() ? "thesis" : o.urdf,
                      mechanism,   c,
                      joint_deg,   used_deg,
                      floors,      joint_floors,
                      found,       s,
                      episodes};
  if (o.json) {
    print_json(o, r);
  } else {
    print_text(o, r);
  }
  return exit_ok;
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  static PlanOptions o;
  auto* c = app.add_subcommand("plan",
                               "Play a whole board from start to goal with the path-speed planner, which knows the "
                               "model: the fastest play brio knows the physics allows (docs/planning.md)");
  c->add_option("--maze", o.maze, "maze file or built-in name (default classic)");
  c->add_option("--urdf", o.urdf,
                "board mechanism: a URDF file, or thesis (the default: +-3 deg, 60 deg/s) or real (the real board: "
                "+-8 deg, XL330-M077-T servos; docs/physics.md)");
  c->add_option("--episodes", o.episodes, "episodes to play (default 10)")->check(CLI::Range(1, 100000));
  c->add_option("--seed", o.seed, "seed of the start noise of episode 1; episode k uses seed + k - 1 (default 1)")
      ->check(app::seed_validator());
  c->add_option("--start-noise", o.start_noise, "standard deviation of the start along each axis (m, default 0.001)")
      ->check(CLI::Range(0.0, 0.1));
  c->add_option("--control-rate", o.control_rate,
                "actions per second (default 55, CyberRunner's; the physics step is made to divide its period)")
      ->check(CLI::Range(1.0, 1000.0));
  c->add_option("--actions", o.actions,
                "rate (two tilt-rate commands, as CyberRunner's; the default) or discrete (the thesis's four actions, "
                "each turning both motor commands by --action-step, as the areas' QCONs act)")
      ->check(CLI::IsMember({"rate", "discrete"}));
  c->add_option("--action-step", o.action_step,
                "with --actions discrete: each action's turn of each motor (deg, "
                "default 0.1, the thesis's)")
      ->check(CLI::Range(0.001, 10.0));
  c->add_option("--braking", o.planner.braking,
                "brake into corners at this fraction of the rolling law's most at the tilt used (default 1)");
  c->add_option("--corner-speed", o.planner.corner_speed, "speed allowed at a corner of the path (m/s, default 0.06)");
  c->add_option("--top-speed", o.planner.top_speed, "speed never exceeded (m/s, default 0.6)");
  c->add_option("--lead", o.planner.lead, "steer at the path point this far ahead (m, default 0.03)");
  c->add_option("--gain", o.planner.gain, "acceleration per m/s of velocity error (1/s, default 8)");
  c->add_option("--tilt-limit", o.planner.tilt_limit_deg, "most tilt used (deg; default 0: the mechanism's)");
  c->add_option("--corner-angle", o.planner.corner_angle_deg,
                "a path waypoint turning by more than this is a corner (deg, default 20)");
  c->add_option("--reaction", o.planner.reaction,
                "brake this many swings of the tilt early (a swing: the commands' time from one tilt limit to the "
                "other; default 0)");
  c->add_flag("--search", o.search,
              "first choose braking, corner speed, lead, gain and tilt (and with discrete actions the reaction) from a "
              "grid by playing each (docs/planning.md)");
  c->add_option("--search-episodes", o.search_episodes, "starts each setting of --search plays (default 5)")
      ->check(CLI::Range(1, 1000));
  c->add_flag("--rollouts", o.rollouts,
              "look ahead on the model: every --replan seconds play settings around the planner's own (corner speeds "
              "up to 0.45 m/s, a lead of 0.05 m, the mechanism's whole tilt) --horizon seconds ahead and follow the "
              "one that gets farthest and keeps the ball on the marked route through a --tail of the planner's own "
              "(docs/planning.md)");
  c->add_option("--horizon", o.rollout.horizon_s,
                "with --rollouts: seconds each setting is played ahead (default 0.8)");
  c->add_option("--tail", o.rollout.tail_s,
                "with --rollouts: seconds of the planner's own setting after the horizon that must keep the ball "
                "(default 1)");
  c->add_option("--replan", o.rollout.replan_s, "with --rollouts: seconds between choices (default 0.05)");
  c->add_flag("--json", o.json, "print one JSON object instead of text");
  c->callback([&exit_code] { exit_code = run(o); });
}

}  // namespace brio::cli
