#pragma once
// brio-view's command line, parsed once; the window and offscreen front ends read it

#include <brio/maze.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace brio::view {

struct ViewOptions {
  std::string maze;          // file or built-in name; empty: classic, or two-holes with --agent
  std::string urdf;          // board mechanism (default: the shipped one)
  std::string agent;         // agent file to watch
  std::string trace;         // trace CSV to replay
  bool play = false;         // a person plays
  bool edit = false;         // the editor
  std::string save_as;       // where the editor saves (default: the maze file itself)
  bool offscreen = false;    // no window
  std::string png, frames, video;
  int width = 1280, height = 720;
  std::optional<std::array<double, 2>> tilt_deg;  // roll, pitch
  std::optional<Vec2> ball;                       // ball position (m, board frame)
  std::optional<std::array<double, 3>> camera;    // yaw (deg), elevation (deg), distance (m)
  bool top = false;          // camera straight down
  bool hud = true;
  double fps = 30.0;
  double seconds = 32.0;     // longest episode or trace time rendered offscreen (a 600-action episode and its hold)
  double at = 0.0;           // time of the --png frame in an episode or trace (s)
  int episodes = 1;
  std::uint64_t seed = 1;
  int area = -1;
  double period = 0.05;      // the agent's action period (s)
  int max_actions = 600;
  double quit_after = 0.0;   // window: close after this many seconds (0: never)
  std::string report;        // window: write a JSON report here when it closes
};

}  // namespace brio::view
