#include "frame_sources.hpp"

#include <algorithm>

namespace brio::view {

FrameSource agent_frames(std::shared_ptr<AgentEpisode> episode, int episodes, double hold) {
  struct Clock {
    double episode_start = 0.0;  // when the current episode began (s, on the frame clock)
    double ended_at = -1.0;      // when it ended, -1 while it runs
    int done = 0;
    ViewState before, after;
  };
  auto clock = std::make_shared<Clock>();
  clock->before = clock->after = episode->view();
  return [episode, episodes, hold, clock](double t, ViewState& view, HudInfo& hud) {
    const double period = episode->action_period();
    if (clock->ended_at >= 0.0 && t >= clock->ended_at + hold) {
      ++clock->done;
      if (episodes > 0 && clock->done >= episodes) return false;
      episode->reset();
      clock->episode_start = t;
      clock->ended_at = -1.0;
      clock->before = clock->after = episode->view();
    }
    // take actions until the episode's clock passes t
    while (clock->ended_at < 0.0 && clock->episode_start + episode->actions() * period <= t) {
      clock->before = episode->view();
      const bool running = episode->step();
      clock->after = episode->view();
      if (!running) clock->ended_at = clock->episode_start + episode->actions() * period;
    }
    const double last_action = clock->episode_start + (episode->actions() - 1) * period;
    const double u = clock->ended_at >= 0.0 ? 1.0 : std::clamp((t - last_action) / period, 0.0, 1.0);
    view = episode->actions() == 0 ? clock->after : blend(clock->before, clock->after, u);
    hud = episode->hud();
    return true;
  };
}

FrameSource trace_frames(std::shared_ptr<TraceReplay> trace, double ball_radius, double hold) {
  return [trace, ball_radius, hold](double t, ViewState& view, HudInfo& hud) {
    if (t > trace->duration() + hold) return false;
    view = trace->view_at(t, ball_radius);
    hud = trace->hud_at(t);
    return true;
  };
}

}  // namespace brio::view
