#pragma once
// brio-view in a window (GLFW): watch an agent, replay a trace, play by hand, or edit the maze

#include "view_session.hpp"

namespace brio::view {

// opens the window and runs until it is closed; returns the exit status
int run_window(const ViewSession& session, const ViewOptions& options);

}  // namespace brio::view
