#include "cli_support.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace brio::cli {

bool show_progress(bool json) {
  if (json) return false;
  if (const char* ci = std::getenv("CI"); ci != nullptr && *ci != '\0') return false;
  return isatty(STDERR_FILENO) != 0;
}

Progress::Progress(std::string label, bool enabled) : label_(std::move(label)), enabled_(enabled) {}

void Progress::update(double fraction) {
  if (!enabled_) return;
  const auto now =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch())
          .count();
  if (now - last_draw_ms_ < 100) return;
  last_draw_ms_ = now;
  constexpr int width = 30;
  const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * width);
  std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%", label_.c_str(), filled, "##############################", width - filled,
               "", static_cast<int>(fraction * 100.0));
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_) return;
  last_draw_ms_ = -1000;
  update(1.0);
  std::fprintf(stderr, "\n");
}

void refuse_unknown_command(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  const std::string given = argv[1];
  std::string known;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (command->get_name() == given) return;
    known += (known.empty() ? "" : ", ") + command->get_name();
  }
  throw UsageError("unknown command '" + given + "' (known: " + known + ")");
}

}  // namespace brio::cli
