#include "cli_support.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace brio::cli {

std::optional<double> parse_finite(const std::string& text) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::array<double, 2> parse_pair(const std::string& text, const std::string& option) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) {
    throw UsageError(option + ": expected two numbers separated by a comma, got '" + text + "'");
  }
  std::array<double, 2> out{};
  const std::string parts[2] = {text.substr(0, comma), text.substr(comma + 1)};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto v = parse_finite(parts[i]);
    if (!v) throw UsageError(option + ": '" + parts[i] + "' is not a finite number (in '" + text + "')");
    out[i] = *v;
  }
  return out;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto at = text.find(separator, start);
    out.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return out;
    start = at + 1;
  }
}

void require_output_folders(std::initializer_list<std::string> paths) {
  for (const std::string& path : paths) {
    if (path.empty()) continue;
    const auto parent = std::filesystem::path(path).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent)) {
      throw UsageError("the folder of '" + path + "' does not exist");
    }
  }
}

bool show_progress(bool json) {
  if (json) return false;
  if (const char* ci = std::getenv("CI"); ci != nullptr && *ci != '\0') return false;
  return isatty(STDERR_FILENO) != 0;
}

Progress::Progress(std::string label, bool enabled) : label_(std::move(label)), enabled_(enabled) {}

void Progress::update(double fraction) {
  if (!enabled_) return;
  const auto now = std::chrono::duration_cast<std::chrono::milliseconds>(
                       std::chrono::steady_clock::now().time_since_epoch())
                       .count();
  if (now - last_draw_ms_ < 100) return;
  last_draw_ms_ = now;
  constexpr int width = 30;
  const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * width);
  std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%", label_.c_str(), filled, "##############################",
               width - filled, "", static_cast<int>(fraction * 100.0));
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_) return;
  last_draw_ms_ = -1000;
  update(1.0);
  std::fprintf(stderr, "\n");
}

}  // namespace brio::cli
