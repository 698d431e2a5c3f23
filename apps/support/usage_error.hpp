#pragma once
// what both programs throw for bad command-line values, and the exit codes they report it with

#include <stdexcept>

namespace brio::app {

inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;
inline constexpr int exit_bad_input = 2;

// bad options or input files; main prints the message and exits with exit_bad_input
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// a run that became unstable (a simulation or a learner that diverged); main prints the message and exits with
// exit_failure
struct InstabilityError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace brio::app
