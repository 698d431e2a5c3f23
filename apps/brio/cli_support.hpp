#pragma once
// shared pieces of the brio command line: exit codes, value parsing, progress display.

#include "exit_codes.hpp"
#include "file_io.hpp"
#include "output_paths.hpp"
#include "text_values.hpp"
#include "usage_error.hpp"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace brio::cli {

// the pieces both programs share (apps/support)
using app::exit_bad_input;
using app::exit_failure;
using app::exit_ok;
using app::parse_finite;
using app::parse_pair;
using app::read_text_file;
using app::require_distinct_files;
using app::require_writable_outputs;
using app::split;
using app::UsageError;
using app::write_file_atomically;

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

// refuses a first argument that is neither an option nor one of app's commands, naming the commands (CLI11 alone
// says only that a subcommand is required)
void refuse_unknown_command(const CLI::App& app, int argc, const char* const* argv);

void add_maze_commands(CLI::App& app, int& exit_code);
void add_maze_regions_command(CLI::App& maze, int& exit_code);
void add_sim_command(CLI::App& app, int& exit_code);
void add_train_command(CLI::App& app, int& exit_code);
void add_sweep_command(CLI::App& app, int& exit_code);
void add_eval_command(CLI::App& app, int& exit_code);
void add_play_command(CLI::App& app, int& exit_code);
void add_plan_command(CLI::App& app, int& exit_code);
void add_parameters_command(CLI::App& app, int& exit_code);
void add_plot_command(CLI::App& app, int& exit_code);

}  // namespace brio::cli
