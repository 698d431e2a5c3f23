#pragma once
// the exit-code contract both programs keep: 0 success, 2 bad input (a message naming file, line or option), 1 an
// unstable simulation or an internal error

#include <CLI/CLI.hpp>
#include <exception>
#include <functional>
#include <string>

namespace brio::app {

// prints an error thrown by a command (not a CLI11 parse error) as run_main does and returns its exit code
int report_error(const std::string& program, std::exception_ptr error);

// runs body (which parses app's options and does the work) and turns every error into its message on stderr and
// its exit code; usage_hint is printed after an option parse error
int run_main(const std::string& program, CLI::App& app, const std::function<int()>& body,
             const std::string& usage_hint);

}  // namespace brio::app
