// brio: the headless command line (maze checks, simulation, training, sweeps).
#include "cli_support.hpp"

#include <brio/error.hpp>
#include <brio/version.hpp>
#include <qcon/error.hpp>

#include <cstdio>
#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"brio: a physically faithful BRIO Labyrinth simulation and its learning agents"};
  app.set_version_flag("--version", std::string("brio ") + brio::version());
  app.require_subcommand(1);
  int exit_code = brio::cli::exit_ok;
  brio::cli::add_maze_commands(app, exit_code);
  brio::cli::add_sim_command(app, exit_code);
  brio::cli::add_train_command(app, exit_code);
  brio::cli::add_sweep_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "brio: error: " << e.what() << "\n";
    std::cerr << "run 'brio --help' or 'brio COMMAND --help' for usage\n";
    return brio::cli::exit_bad_input;
  } catch (const brio::cli::UsageError& e) {
    std::cerr << "brio: error: " << e.what() << "\n";
    return brio::cli::exit_bad_input;
  } catch (const brio::Error& e) {
    std::cerr << e.what() << "\n";
    return brio::cli::exit_bad_input;
  } catch (const qcon::Error& e) {
    std::cerr << "brio: error: " << e.what() << "\n";
    return brio::cli::exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "brio: internal error: " << e.what() << "\n";
    return brio::cli::exit_failure;
  }
  return exit_code;
}
