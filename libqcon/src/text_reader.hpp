#pragma once
// line-by-line reading of qcon's text files with located errors, and exact number formatting

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace qcon::detail {

// one non-blank, non-comment line split at blanks
struct Line {
  int number = 0;
  std::vector<std::string_view> tokens;
};

class TextReader {
public:
  TextReader(std::string_view text, std::string source);
  // the next line, which must start with keyword and hold exactly count values after it (count < 0: any)
  const Line& expect(std::string_view keyword, int count = -1);
  // true when the next line starts with keyword
  bool next_is(std::string_view keyword) const;
  bool at_end() const { return next_ >= lines_.size(); }
  [[noreturn]] void fail(int line, const std::string& what) const;
  [[noreturn]] void fail_here(const std::string& what) const;
  double number(const Line& line, std::size_t index, std::string_view what) const;
  long long integer(const Line& line, std::size_t index, std::string_view what, long long lo, long long hi) const;
  const Line& last() const { return lines_[next_ - 1]; }

private:
  std::string source_;
  std::vector<Line> lines_;
  std::size_t next_ = 0;
  int total_lines_ = 0;
};

// shortest decimal text that reads back as the same double
std::string exact(double v);
std::string read_bounded(const std::filesystem::path& path, std::size_t max_bytes);
void write_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace qcon::detail
