#pragma once
// brio-view --offscreen: one PNG, a folder of PNG frames, or a video, drawn without a display

#include "view_session.hpp"

namespace brio::view {

// renders what the options ask for; returns the exit status; throws UsageError on bad options
int run_offscreen(const ViewSession& session, const ViewOptions& options);

}  // namespace brio::view
