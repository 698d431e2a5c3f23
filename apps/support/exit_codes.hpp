#pragma once
// the exit-code contract both programs keep: 0 success, 2 bad input (a message naming file, line or option), 1 an
// unstable simulation or an internal error

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace brio::app {

// runs body (which parses app's options and does the work) and turns every error into its message on stderr and
// its exit code; usage_hint is printed after an option parse error
int run_main(const std::string& program, CLI::App& app, const std::function<int()>& body,
             const std::string& usage_hint);

}  // namespace brio::app
