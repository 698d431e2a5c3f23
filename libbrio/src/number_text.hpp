#pragma once
// the shortest decimal text that reads back as the same double: the files' numbers and the messages' numbers

#include <array>
#include <charconv>
#include <string>

namespace brio::detail {

inline std::string number_text(double v) {
  std::array<char, 32> buffer{};
  const auto [ptr, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return ec == std::errc() ? std::string(buffer.data(), ptr) : std::string("nan");
}

// "(x, y)" with each coordinate as number_text writes it
template <class Point>
std::string point_text(const Point& p) {
  return "(" + number_text(p.x()) + ", " + number_text(p.y()) + ")";
}

}  // namespace brio::detail
