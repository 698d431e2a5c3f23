// Whole-board play (brio play): a committee that rolls the ball through a gap in a wall into the goal reaches it
// far short of the goal's path point, which is a shortcut and not a goal; the path-following rule on the same board
// reaches the goal along the path; a shipped committee's time in each area adds up to its time to the goal.
#include "check.hpp"

#include "board_play.hpp"
#include "board_play_report.hpp"
#include "default_sets.hpp"

#include <brio/brio.hpp>
#include <qcon/committee.hpp>

#include <numeric>
#include <string>

namespace {

using namespace brio::learning;

// a wall across the middle with a gap at its left end, a path round its right end back to a goal in the top-left
// corner: tilted towards -x and +y the ball rolls through the gap along the left frame into the goal
brio::Maze gap_maze() {
  brio::MazeDef d;
  d.name = "gap";
  d.field = {0.25, 0.16};
  d.walls.push_back({{0.03, 0.08}, {0.19, 0.08}, 0.005, 0.012});
  d.start = {0.05, 0.04};
  d.path = {{0.05, 0.04}, {0.22, 0.04}, {0.22, 0.12}, {0.012, 0.12}, {0.012, 0.13}};
  d.goal = brio::Goal{{0.012, 0.13}, 0.012};
  d.areas.push_back({"all", {0.0, 0.0}, {0.25, 0.16}, {0.012, 0.13}, brio::Vec2(0.05, 0.04)});
  return brio::Maze(d);
}

// a committee of one area whose QCON always chooses action a1 (pitch and roll both down: towards -x and +y)
qcon::Committee always_a1(const RunSpec& spec) {
  qcon::QconConfig c = spec.agent;
  c.architecture = qcon::Architecture::net_per_action;
  c.state_size = 6;
  c.hidden = {2};
  qcon::QconAgent seeded(c, 1);
  qcon::QconState state = seeded.state();
  // every net (the learnt, target and averaged ones alike) outputs 1 for a1 and 0 for the others, whatever it sees
  for (auto* nets : {&state.nets, &state.target_nets, &state.averaged_nets}) {
    for (std::size_t a = 0; a < nets->size(); ++a) {
      for (auto& w : (*nets)[a].weights) w.setZero();
      for (auto& b : (*nets)[a].biases) b.setZero();
      (*nets)[a].biases.back()(0) = a == 1 ? 1.0 : 0.0;
    }
  }
  qcon::Region whole;
  whole.name = "all";
  whole.dims = {0, 1};
  whole.lo = Eigen::Vector2d(-100.0, -100.0);
  whole.hi = Eigen::Vector2d(100.0, 100.0);
  std::vector<qcon::QconAgent> agents;
  agents.emplace_back(c, state);
  return qcon::Committee(std::move(agents), {whole});
}

RunSpec gap_spec() {
  RunSpec spec = default_run_spec(TaskKind::area);
  spec.maze = "gap";
  spec.task.inputs = brio::StateInputs::thesis;
  return spec;
}

}  // namespace

TEST_CASE(a_goal_reached_through_a_gap_is_a_shortcut) {
  const RunSpec spec = gap_spec();
  const brio::ModelPtr model = make_run_model(gap_maze(), brio::BoardMechanism{}, spec);
  BoardPlayConfig config;
  config.start_noise = 0.0;
  config.max_actions = 2000;
  const auto played = play_board(model, spec, always_a1(spec), config, 1);
  const BoardEpisode& e = played.front();
  const auto ball = e.taken.front().position;
  std::printf("a1 throughout: %s after %.2f s, progress %.3f (from %.3f, %.3f)\n", board_end_name(e), e.time_s,
              e.progress, ball.x(), ball.y());
  CHECK(e.progress < 0.1);  // it never came along the path
  CHECK(e.shortcut);
  CHECK(std::string(board_end_name(e)) == "shortcut");
  const BoardSummary s = summarise(played, 1);
  CHECK(s.goals == 0);
  CHECK(s.shortcuts == 1);
  CHECK(s.success_rate == 0.0);
  // along the path instead, the same board's goal is a goal
  const auto followed = play_board(model, spec, std::nullopt, config, 1);
  std::printf("path following: %s after %.2f s\n", board_end_name(followed.front()), followed.front().time_s);
  CHECK(!followed.front().shortcut);
  CHECK(followed.front().end == brio::TaskEnd::subgoal);
}

TEST_CASE(time_in_the_areas_adds_up_to_the_time_to_the_goal) {
  const BoardPlayer player = load_board_player(BRIO_SOURCE_DIR "/apps/agents/classic.committee", "", {});
  BoardPlayConfig config;
  const auto played = play_board(player.model, player.spec, player.committee, config, 1);
  const BoardEpisode& e = played.front();
  CHECK(e.end == brio::TaskEnd::subgoal);
  CHECK(e.area_time_s.size() == player.model->maze().areas().size());
  const double total = std::accumulate(e.area_time_s.begin(), e.area_time_s.end(), 0.0);
  std::printf("classic: goal after %.2f s, areas' times add up to %.2f s\n", e.time_s, total);
  CHECK_NEAR(total, e.time_s, 1e-9);
  // every area took control and held it for at least one action
  for (double t : e.area_time_s) CHECK(t >= player.spec.task.action_period);
  const BoardSummary s = summarise(played, static_cast<int>(e.area_time_s.size()));
  CHECK_NEAR(s.area_mean_time_s[3], e.area_time_s[3], 1e-12);
}

TEST_MAIN("test_board_play")
