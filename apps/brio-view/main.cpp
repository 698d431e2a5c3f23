// brio-view: watch an agent, replay a trace, play by hand, edit a maze, or render pictures and videos offscreen.
#include "offscreen_app.hpp"
#include "text_values.hpp"
#include "view_session.hpp"
#include "window_app.hpp"

#include "exit_codes.hpp"
#include "learning_errors.hpp"

#include <brio/version.hpp>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <sstream>

namespace {

// the learning layer's inputs by the flag of brio-view that gives each, and what a user does next
constexpr brio::learning::InputName flag_names[] = {
    {"area", "--area", ""},
    {"setting", "--set", ""},
    {"committee record", "--agent", ""},
    {"recorded maze", "--agent", "pass --maze to play it on this maze anyway"},
    {"recorded area", "--agent", "pass --area K to play it on another area"},
};

}  // namespace

int main(int argc, char** argv) {
  using brio::view::UsageError;
  brio::view::ViewOptions o;
  CLI::App app{"brio-view: see, play and edit the BRIO labyrinth (OpenGL)"};
  app.set_version_flag("--version", std::string("brio-view ") + brio::version());
  std::string tilt, ball, camera, size;
  app.add_option("--maze", o.maze, "maze file or built-in name (default classic; two-holes with --agent)");
  app.add_option("--urdf", o.urdf,
                 "board mechanism: a URDF file, or thesis (the default: +-3 deg, 60 deg/s) or real (the real board: "
                 "+-8 deg, XL330-M077-T servos; docs/physics.md)");
  app.add_option("--agent", o.agent, "watch this QCON agent file play (brio train --out)");
  app.add_option("--trace", o.trace, "replay a trace CSV (brio sim --trace)");
  app.add_flag("--play", o.play, "play with the arrow keys or the mouse");
  app.add_flag("--edit", o.edit, "edit the maze");
  app.add_option("--save-as", o.save_as, "where the editor saves (default: the maze file itself)");
  app.add_flag("--offscreen", o.offscreen, "render without a display (EGL)");
  app.add_option("--png", o.png, "offscreen: write one frame to this PNG");
  app.add_option("--frames", o.frames, "offscreen: write every frame of the episode or trace into this folder");
  app.add_option("--video", o.video, "offscreen: encode the episode or trace to this .mp4 or .gif (ffmpeg)");
  app.add_option("--size", size, "offscreen image or window size WIDTHxHEIGHT (default 1280x720)");
  app.add_option("--tilt", tilt, "still frame: board joint angles ROLL_DEG,PITCH_DEG");
  app.add_option("--ball", ball, "still frame: ball position X,Y (m, board frame; default the maze's start)");
  app.add_option("--camera", camera, "camera YAW_DEG,ELEVATION_DEG,DISTANCE_M");
  app.add_flag("--top", o.top, "camera straight down");
  app.add_flag("!--no-hud", o.hud, "leave the heads-up display out");
  app.add_option("--fps", o.fps, "offscreen frames per second (default 30)")->check(CLI::Range(1.0, 240.0));
  app.add_option("--seconds", o.seconds,
                 "offscreen: longest stretch rendered (s, default 32: a 600-action episode and its hold)")
      ->check(CLI::Range(0.0, 3600.0));
  app.add_option("--at", o.at, "offscreen --png of an episode or trace: the time shown (s)")
      ->check(CLI::Range(0.0, 3600.0));
  app.add_option("--episodes", o.episodes, "agent episodes to render offscreen (default 1)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--seed", o.seed,
                 "seed of the agent's episode starts (default: the agent's recorded seed, so its "
                 "episodes are those of brio eval)")
      ->check(brio::app::seed_validator());
  app.add_option("--area", o.area,
                 "the area shown; with --agent, play this area instead of the recorded one "
                 "(0-based)")
      ->check(CLI::Range(0, 255));
  double period = 0.0;
  app.add_option("--period", period,
                 "with --agent: the action period instead of the recorded one (s; as --set "
                 "period=)")
      ->check(CLI::Range(0.001, 10.0));
  app.add_option("--max-actions", o.max_actions,
                 "actions before an agent's episode is cut off (default: the "
                 "recorded, 600)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--set", o.settings, "with --agent: NAME=VALUE overriding a recorded setting (brio parameters)");
  app.add_option("--log", o.log,
                 "offscreen with --agent: write every action of the rendered episodes here (CSV, "
                 "as brio eval --log)");
  app.add_option("--quit-after", o.quit_after, "window: close after this many seconds")
      ->check(CLI::Range(0.0, 86400.0));
  app.add_option("--report", o.report, "window: write a JSON report (frames, motor angles, events) when it closes");
  brio::app::require_decimal_numbers(app);
  return brio::app::run_main(
      "brio-view", app,
      [&] {
        brio::app::refuse_empty_arguments(argc, argv);
        app.parse(argc, argv);
        o.seed_given = app.count("--seed") > 0;
        o.area_given = app.count("--area") > 0;
        o.max_actions_given = app.count("--max-actions") > 0;
        if (app.count("--period") > 0) {
          char text[40];
          std::snprintf(text, sizeof text, "period=%.17g", period);
          o.settings.insert(o.settings.begin(), text);
        }
        if (o.agent.empty() && (o.seed_given || o.max_actions_given || !o.settings.empty() || !o.log.empty())) {
          throw UsageError("--seed, --period, --max-actions, --set and --log go with --agent");
        }
        const int modes = (o.play ? 1 : 0) + (o.edit ? 1 : 0) + (!o.agent.empty() ? 1 : 0) + (!o.trace.empty() ? 1 : 0);
        if (modes > 1) throw UsageError("choose one of --play, --edit, --agent and --trace");
        if (o.offscreen && (o.play || o.edit)) throw UsageError("--play and --edit need a window, not --offscreen");
        if (!o.offscreen && (!o.png.empty() || !o.frames.empty() || !o.video.empty())) {
          throw UsageError("--png, --frames and --video need --offscreen");
        }
        if (!size.empty()) {
          int w = 0, h = 0;
          char x = 0, rest = 0;
          std::stringstream in(size);
          if (!(in >> w >> x >> h) || x != 'x' || (in >> rest) || w < 16 || h < 16 || w > 8192 || h > 8192) {
            throw UsageError("--size: expected WIDTHxHEIGHT, each 16 to 8192, got '" + size + "'");
          }
          o.width = w;
          o.height = h;
        }
        if (!tilt.empty()) {
          const auto v = brio::app::parse_numbers(tilt, 2, "--tilt");
          o.tilt_deg = {v[0], v[1]};
        }
        if (!ball.empty()) {
          const auto v = brio::app::parse_numbers(ball, 2, "--ball");
          o.ball = brio::Vec2(v[0], v[1]);
        }
        if (!camera.empty()) {
          const auto v = brio::app::parse_numbers(camera, 3, "--camera");
          if (v[1] < -89.0 || v[1] > 90.0 || v[2] <= 0.0) {
            throw UsageError("--camera: elevation must be in [-89, 90] degrees and the distance positive");
          }
          o.camera = {v[0], v[1], v[2]};
        }
        try {
          const brio::view::ViewSession session = brio::view::load_session(o);
          return o.offscreen ? brio::view::run_offscreen(session, o) : brio::view::run_window(session, o);
        } catch (const brio::learning::InputError& e) {
          throw UsageError(brio::learning::named_by(e, flag_names));
        }
      },
      "run 'brio-view --help' for usage");
}
