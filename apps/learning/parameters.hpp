#pragma once
// the one table of learning parameters: each once, with its name, help, unit and how its text is parsed into a
// RunSpec and written back; brio train's flags, --set, brio sweep --param, their --help and docs/cli.md come from it

#include "run_spec.hpp"

#include <functional>
#include <string>
#include <vector>

namespace brio::learning {

struct Parameter {
  std::string name;     // as in --set NAME=VALUE, --param NAME and brio train --NAME
  std::string syntax;   // what a value looks like, e.g. "NUMBER" or "linear:START:END:STEP"
  std::string unit;     // SI or "-" for none
  std::string help;     // one sentence, with the default
  std::string example;  // a valid value other than the default (docs and tests)
  // parses text into spec; throws InputError on text that does not parse (ranges are the libraries' to check)
  std::function<void(RunSpec&, const std::string&)> assign;
  // the parameter's value in spec, as text that assign takes back
  std::function<std::string(const RunSpec&)> value;
};

// every parameter, in the order they are listed
const std::vector<Parameter>& parameters();
// the parameter called name, or nullptr
const Parameter* find_parameter(const std::string& name);
// the names, comma-separated
std::string parameter_names();

// parses value into spec and validates the result with the libraries' own checks; throws InputError naming the
// parameter and the value on bad text, an unknown name, or a value a library refuses
void apply_parameter(RunSpec& spec, const std::string& name, const std::string& value);
// applies NAME=VALUE pairs (the --set options) in order
void apply_settings(RunSpec& spec, const std::vector<std::string>& settings);
// true when one of the NAME=VALUE pairs sets the parameter called name
bool sets_parameter(const std::vector<std::string>& settings, const std::string& name);
// the run's limits (validate_run_limits, InputError) and the libraries' checks of a spec's agent, task, physics and
// servo rate (their brio::Error or qcon::Error)
void validate_spec(const RunSpec& spec);

// NAME=EXAMPLE per line: one valid, non-default setting of every parameter
std::string parameter_examples();
// the table as text for --help: one parameter per line with its syntax, unit and help
std::string parameters_help();
// the table as a Markdown table (docs/cli.md)
std::string parameters_markdown();

}  // namespace brio::learning
