#pragma once
// brio-view's command line, parsed once; the window and offscreen front ends read it

#include <brio/maze.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace brio::view {

struct ViewOptions {
  std::string maze;        // file or built-in name; empty: classic, or two-holes with --agent
  std::string urdf;        // board mechanism (default: the shipped one)
  std::string agent;       // agent file to watch
  std::string trace;       // trace CSV to replay
  bool play = false;       // a person plays
  bool edit = false;       // the editor
  std::string save_as;     // where the editor saves (default: the maze file itself)
  bool offscreen = false;  // no window
  std::string png, frames, video;
  int width = 1280, height = 720;
  std::optional<std::array<double, 2>> tilt_deg;  // roll, pitch
  std::optional<Vec2> ball;                       // ball position (m, board frame)
  std::optional<std::array<double, 3>> camera;    // yaw (deg), elevation (deg), distance (m)
  bool top = false;                               // camera straight down
  bool hud = true;
  double fps = 30.0;
  double seconds = 32.0;  // longest episode or trace time rendered offscreen (a 600-action episode and its hold)
  double at = 0.0;        // time of the --png frame in an episode or trace (s)
  int episodes = 1;
  std::uint64_t seed = 1;  // with --agent: replaces the recorded seed of the episode starts when seed_given
  bool seed_given = false;
  int area = -1;  // the area shown (with --agent: replaces the recorded one when area_given)
  bool area_given = false;
  int max_actions = 600;  // with --agent: replaces the recorded actions per episode when max_actions_given
  bool max_actions_given = false;
  std::vector<std::string> settings;  // with --agent: NAME=VALUE overrides of the recorded task (--set)
  std::string log;                    // offscreen with --agent: write the play log of every action here
  double quit_after = 0.0;            // window: close after this many seconds (0: never)
  std::string report;                 // window: write a JSON report here when it closes
};

}  // namespace brio::view
