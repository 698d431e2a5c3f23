// brio: the headless command line (maze checks, simulation, training, evaluation, sweeps).
#include "cli_support.hpp"
#include "learning_error_names.hpp"

#include <brio/version.hpp>

int main(int argc, char** argv) {
  CLI::App app{"brio: a physically faithful BRIO Labyrinth simulation and its learning agents"};
  app.set_version_flag("--version", std::string("brio ") + brio::version());
  app.require_subcommand(1);
  int exit_code = brio::cli::exit_ok;
  brio::cli::add_maze_commands(app, exit_code);
  brio::cli::add_sim_command(app, exit_code);
  brio::cli::add_train_command(app, exit_code);
  brio::cli::add_eval_command(app, exit_code);
  brio::cli::add_play_command(app, exit_code);
  brio::cli::add_plan_command(app, exit_code);
  brio::cli::add_sweep_command(app, exit_code);
  brio::cli::add_parameters_command(app, exit_code);
  brio::cli::add_plot_command(app, exit_code);
  brio::app::require_decimal_numbers(app);
  return brio::app::run_main(
      "brio", app,
      [&] {
        try {
          brio::app::refuse_empty_arguments(argc, argv);
          brio::cli::refuse_unknown_command(app, argc, argv);
          app.parse(argc, argv);
          return exit_code;
        } catch (...) {
          std::rethrow_exception(brio::cli::named_by_flag(std::current_exception()));
        }
      },
      "run 'brio --help' or 'brio COMMAND --help' for usage");
}
