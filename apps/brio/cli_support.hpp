#pragma once
// shared pieces of the brio command line: exit codes, value parsing, progress display.

#include <CLI/CLI.hpp>
#include <array>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace brio::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_failure = 1;

// thrown for bad command-line values; main prints it and exits 2
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// the whole text as a finite number, or nullopt
std::optional<double> parse_finite(const std::string& text);

// parses "A,B" into two finite numbers; option names the flag in the error
std::array<double, 2> parse_pair(const std::string& text, const std::string& option);

// the pieces of text between separators (an empty text is one empty piece)
std::vector<std::string> split(const std::string& text, char separator);

// throws UsageError when a non-empty output path names a folder that does not exist
void require_output_folders(std::initializer_list<std::string> paths);

// true when progress may be drawn: stderr is a terminal, not in CI, not --json
bool show_progress(bool json);

// a one-line progress bar on stderr, redrawn at most ten times a second
class Progress {
public:
  Progress(std::string label, bool enabled);
  void update(double fraction);
  void finish();

private:
  std::string label_;
  bool enabled_;
  std::int64_t last_draw_ms_ = -1000;
};

void add_maze_commands(CLI::App& app, int& exit_code);
void add_sim_command(CLI::App& app, int& exit_code);
void add_train_command(CLI::App& app, int& exit_code);
void add_sweep_command(CLI::App& app, int& exit_code);

}  // namespace brio::cli
