#include "text_reader.hpp"

#include "qcon/error.hpp"

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <system_error>
#include <fcntl.h>
#include <unistd.h>

namespace qcon::detail {

TextReader::TextReader(std::string_view text, std::string source) : source_(std::move(source)) {
  if (text.find('\0') != std::string_view::npos) fail(1, "the file contains a NUL byte; expected text");
  std::size_t pos = 0;
  int number = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view row = text.substr(pos, end - pos);
    pos = end + 1;
    ++number;
    if (const auto hash = row.find('#'); hash != std::string_view::npos) row = row.substr(0, hash);
    Line line;
    line.number = number;
    std::size_t i = 0;
    while (i < row.size()) {
      while (i < row.size() && (row[i] == ' ' || row[i] == '\t' || row[i] == '\r')) ++i;
      std::size_t j = i;
      while (j < row.size() && row[j] != ' ' && row[j] != '\t' && row[j] != '\r') ++j;
      if (j > i) line.tokens.push_back(row.substr(i, j - i));
      i = j;
    }
    if (!line.tokens.empty()) lines_.push_back(std::move(line));
  }
  total_lines_ = number;
}

void TextReader::fail(int line, const std::string& what) const {
  throw Error(source_ + ":" + std::to_string(line) + ": error: " + what);
}

void TextReader::fail_here(const std::string& what) const {
  fail(at_end() ? total_lines_ : lines_[next_].number, what);
}

bool TextReader::next_is(std::string_view keyword) const { return !at_end() && lines_[next_].tokens[0] == keyword; }

const Line& TextReader::expect(std::string_view keyword, int count) {
  if (at_end()) {
    fail(total_lines_, "the file ends early (truncated?): expected a '" + std::string(keyword) + "' line");
  }
  const Line& line = lines_[next_];
  if (line.tokens[0] != keyword) {
    fail(line.number, "expected a '" + std::string(keyword) + "' line, got '" + std::string(line.tokens[0]) + "'");
  }
  if (count >= 0 && line.tokens.size() != static_cast<std::size_t>(count) + 1) {
    fail(line.number, "'" + std::string(keyword) + "' takes " + std::to_string(count) + " value(s), got " +
                          std::to_string(line.tokens.size() - 1));
  }
  ++next_;
  return line;
}

double TextReader::number(const Line& line, std::size_t index, std::string_view what) const {
  if (index >= line.tokens.size()) fail(line.number, "missing " + std::string(what));
  const std::string_view t = line.tokens[index];
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || ptr != t.data() + t.size()) {
    fail(line.number, "expected a number for " + std::string(what) + ", got '" + std::string(t) + "'");
  }
  if (!std::isfinite(v)) fail(line.number, std::string(what) + " must be finite, got '" + std::string(t) + "'");
  return v;
}

long long TextReader::integer(const Line& line, std::size_t index, std::string_view what, long long lo,
                              long long hi) const {
  if (index >= line.tokens.size()) fail(line.number, "missing " + std::string(what));
  const std::string_view t = line.tokens[index];
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || ptr != t.data() + t.size()) {
    fail(line.number, "expected a whole number for " + std::string(what) + ", got '" + std::string(t) + "'");
  }
  if (v < lo || v > hi) {
    fail(line.number, std::string(what) + " must be " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                          std::to_string(v));
  }
  return v;
}

std::string exact(double v) {
  std::array<char, 32> buffer{};
  const auto [ptr, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return std::string(buffer.data(), ec == std::errc() ? ptr : buffer.data());
}

std::string read_bounded(const std::filesystem::path& path, std::size_t max_bytes) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(path.string() + ": error: cannot read: " + ec.message());
  if (size > max_bytes) {
    throw Error(path.string() + ": error: file is " + std::to_string(size) + " bytes, more than the limit of " +
                std::to_string(max_bytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": error: cannot open: " + std::strerror(errno));
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) throw Error(path.string() + ": error: short read");
  return text;
}

namespace {

// writes text into a new file at temp and flushes it to the disk; false with errno set when any call fails
bool write_durably(const std::filesystem::path& temp, std::string_view text) {
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return false;
  const char* at = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, at, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int why = n < 0 ? errno : EIO;
      ::close(fd);
      errno = why;
      return false;
    }
    at += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int why = errno;
    ::close(fd);
    errno = why;
    return false;
  }
  return ::close(fd) == 0;
}

// flushes a folder's entries (the rename into it) to the disk; file systems that cannot are left as they are
void sync_folder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// removes the temporary files a killed writer of name left in folder (".NAME.part.PID.N" of a process that is gone)
void remove_stale_temporaries(const std::filesystem::path& folder, const std::string& name) {
  const std::string prefix = "." + name + ".part.";
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    if (entry.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = entry.substr(prefix.size());
    const auto dot = rest.find('.');
    if (dot == 0 || dot == std::string::npos || rest.find_first_not_of("0123456789") != dot) continue;
    const long pid = std::strtol(rest.substr(0, dot).c_str(), nullptr, 10);
    if (pid <= 0 || pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    std::filesystem::remove(it->path(), ignored);
  }
}

}  // namespace

void write_atomically(const std::filesystem::path& path, const std::string& text) {
  const auto folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    throw Error(path.string() + ": error: folder " + folder.string() + " does not exist");
  }
  static std::atomic<unsigned> counter{0};
  std::string name = ".";
  name += path.filename().string();
  name += ".part.";
  name += std::to_string(::getpid());
  name += '.';
  name += std::to_string(counter++);
  const auto temp = folder / name;
  if (!write_durably(temp, text)) {
    const std::string why = std::strerror(errno);
    std::filesystem::remove(temp, ec);
    throw Error(path.string() + ": error: cannot write " + temp.string() + ": " + why);
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(temp, ec);
    throw Error(path.string() + ": error: cannot replace the file: " + why);
  }
  sync_folder(folder);
  remove_stale_temporaries(folder, path.filename().string());
}

}  // namespace qcon::detail
