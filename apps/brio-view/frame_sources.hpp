#pragma once
// frames against time for an agent's episodes or a trace, shared by the window and the offscreen renderer

#include "episodes.hpp"

#include <functional>
#include <memory>

namespace brio::view {

// fills the frame at time t (s, non-decreasing from call to call); false once there is nothing more to show
using FrameSource = std::function<bool(double t, ViewState& view, HudInfo& hud)>;

// an agent's greedy episodes in simulated time, the ball interpolated between actions; each episode's last frame
// is held for hold seconds; stops after episodes episodes (0: never)
FrameSource agent_frames(std::shared_ptr<AgentEpisode> episode, int episodes, double hold = 1.0);
// a trace replayed in its own time, the last frame held for hold seconds
FrameSource trace_frames(std::shared_ptr<TraceReplay> trace, double ball_radius, double hold = 1.0);

}  // namespace brio::view
