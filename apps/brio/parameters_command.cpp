// brio parameters: the learning parameter table, as text or as the Markdown table of docs/cli.md.
#include "cli_support.hpp"

#include "parameters.hpp"

#include <iostream>

namespace brio::cli {

void add_parameters_command(CLI::App& app, int& exit_code) {
  static bool markdown = false;
  static bool examples = false;
  auto* c = app.add_subcommand("parameters", "List the learning parameters of --set, --param and brio train --NAME");
  c->add_flag("--markdown", markdown, "print the Markdown table of docs/cli.md");
  c->add_flag("--examples", examples, "print one valid non-default NAME=VALUE per parameter");
  c->callback([&exit_code] {
    std::cout << (markdown   ? learning::parameters_markdown()
                  : examples ? learning::parameter_examples()
                             : learning::parameters_help());
    exit_code = exit_ok;
  });
}

}  // namespace brio::cli
