#pragma once
/// @file error.hpp  The error types libbrio throws.

#include <stdexcept>
#include <string>

namespace brio {

/// Base of every error libbrio throws: bad input, failed I/O, invalid configuration.
class Error : public std::runtime_error {
public:
  /// Wraps a complete, human-readable message.
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A file could not be parsed or validated; what() holds one "FILE:LINE:COL: error: ..." line per problem.
class ParseError : public Error {
public:
  /// Takes the full message, the file name and the position (1-based) of the first problem.
  ParseError(const std::string& message, std::string file, int line, int column)
      : Error(message), file_(std::move(file)), line_(line), column_(column) {}
  /// The file (or source name) the first problem was found in.
  const std::string& file() const noexcept { return file_; }
  /// The 1-based line of the first problem, 0 when it concerns the whole file.
  int line() const noexcept { return line_; }
  /// The 1-based column of the first problem, 0 when unknown.
  int column() const noexcept { return column_; }

private:
  std::string file_;
  int line_;
  int column_;
};

}  // namespace brio
