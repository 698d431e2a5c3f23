#pragma once
/// @file error.hpp  The error type libqcon throws.

#include <stdexcept>
#include <string>

namespace qcon {

/// Every error libqcon throws: invalid configuration, bad arguments, unreadable or malformed agent files.
class Error : public std::runtime_error {
public:
  /// Wraps a complete, human-readable message (for files: "FILE:LINE: error: ...").
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Learning diverged: a net's output or a learning target is no longer finite (a learning rate too high, say).
class Divergence : public Error {
public:
  /// Wraps a complete, human-readable message.
  using Error::Error;
};

}  // namespace qcon
