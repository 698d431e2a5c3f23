// brio parameters: the learning parameter table and the default set of each kind of task, as text or as the
// Markdown tables of docs/cli.md.
#include "cli_support.hpp"

#include "default_sets.hpp"
#include "parameters.hpp"

#include <iostream>

namespace brio::cli {

void add_parameters_command(CLI::App& app, int& exit_code) {
  static bool markdown = false;
  static bool examples = false;
  auto* c = app.add_subcommand(
      "parameters",
      "List the learning parameters of --set, --param and brio train --NAME, and each task kind's defaults");
  c->add_flag("--markdown", markdown, "print the Markdown tables of docs/cli.md");
  c->add_flag("--examples", examples, "print one valid non-default NAME=VALUE per parameter");
  c->callback([&exit_code] {
    std::cout << (markdown   ? learning::parameters_markdown() + "\n" + learning::default_sets_markdown()
                  : examples ? learning::parameter_examples()
                             : learning::parameters_help() + "\n" + learning::default_sets_help());
    exit_code = exit_ok;
  });
}

}  // namespace brio::cli
