#pragma once
// numbers and lists from command-line text, with errors that name the option

#include <CLI/CLI.hpp>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace brio::app {

// the whole text as a finite number, or nullopt
std::optional<double> parse_finite(const std::string& text);

// x as the shortest decimal text that reads back as x (1e+308, not 309 digits; 3.0000000001, not 3.000000)
std::string shortest_text(double x);

// the pieces of text between separators (an empty text is one empty piece; a trailing separator ends in one)
std::vector<std::string> split(const std::string& text, char separator);

// exactly count comma-separated finite numbers; throws UsageError naming option otherwise
std::vector<double> parse_numbers(const std::string& text, std::size_t count, const std::string& option);

// parses "A,B" into two finite numbers; option names the flag in the error
std::array<double, 2> parse_pair(const std::string& text, const std::string& option);

// checks a seed's text before CLI11 converts it: a whole number from 0 to 2^64 - 1, no sign, no wrap, no clamp
CLI::Validator seed_validator();

// every integer option of app and of its subcommands takes decimal digits only (CLI11 alone also reads 0x10, 0b1
// and 0o7), and every floating-point one a finite decimal number (no nan, inf or hex float), as --set does; call it
// once every option is added
void require_decimal_numbers(CLI::App& app);

// refuses an empty command-line argument ('' or --NAME=), which would otherwise stand for a default or for nothing;
// throws UsageError naming the option it was the value of
void refuse_empty_arguments(int argc, const char* const* argv);

}  // namespace brio::app
