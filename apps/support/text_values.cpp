#include "text_values.hpp"

#include "usage_error.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>

namespace brio::app {

std::optional<double> parse_finite(const std::string& text) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string shortest_text(double x) {
  char text[64];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, x);
  return ec == std::errc() ? std::string(text, end) : std::string("?");
}

CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::string expected = "expected a whole number from 0 to 18446744073709551615, got '" + text + "'";
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return expected;
        std::uint64_t v = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec != std::errc() || ptr != text.data() + text.size()) return expected;
        return {};
      },
      "SEED");
}

void require_decimal_numbers(CLI::App& app) {
  const CLI::Validator whole(
      [](std::string& text) -> std::string {
        const std::size_t digits = text.rfind('-', 0) == 0 ? 1 : 0;
        if (text.size() > digits && text.find_first_not_of("0123456789", digits) == std::string::npos) return {};
        return "expected a whole decimal number, got '" + text + "'";
      },
      "");
  const CLI::Validator finite(
      [](std::string& text) -> std::string {
        if (parse_finite(text)) return {};
        return "expected a finite decimal number, got '" + text + "'";
      },
      "");
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();
    if (type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0) option->check(whole);
    if (type.rfind("FLOAT", 0) == 0) option->check(finite);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) require_decimal_numbers(*sub);
}

void refuse_empty_arguments(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const std::string previous = i > 1 ? argv[i - 1] : "";
    if (arg.empty() && previous.rfind("-", 0) == 0) {
      throw UsageError(previous + ": expected a value, got ''");
    }
    if (arg.empty()) throw UsageError("argument " + std::to_string(i) + " is empty");
    if (arg.rfind("--", 0) == 0 && arg.back() == '=') {
      throw UsageError(arg.substr(0, arg.size() - 1) + ": expected a value, got ''");
    }
  }
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto at = text.find(separator, start);
    out.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return out;
    start = at + 1;
  }
}

std::vector<double> parse_numbers(const std::string& text, std::size_t count, const std::string& option) {
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() != count) {
    throw UsageError(option + ": expected " + std::to_string(count) + " comma-separated numbers, got '" + text + "'");
  }
  std::vector<double> out;
  for (const std::string& part : parts) {
    const auto v = parse_finite(part);
    if (!v) throw UsageError(option + ": '" + part + "' is not a finite number (in '" + text + "')");
    out.push_back(*v);
  }
  return out;
}

std::array<double, 2> parse_pair(const std::string& text, const std::string& option) {
  const std::vector<double> v = parse_numbers(text, 2, option);
  return {v[0], v[1]};
}

}  // namespace brio::app
