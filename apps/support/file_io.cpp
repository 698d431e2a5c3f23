#include "file_io.hpp"

#include "usage_error.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace brio::app {

std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw UsageError(path.string() + ": is a directory, expected a file");
  // a FIFO or a device would block or never end: only regular files (links followed) are read
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw UsageError(path.string() + ": not a regular file (a FIFO, socket or device), expected a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError(path.string() + ": cannot open: " + std::strerror(errno));
  std::string text;
  char buffer[65536];
  while (in) {
    in.read(buffer, sizeof buffer);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (text.size() + got > max_bytes) {
      throw UsageError(path.string() + ": file is larger than the limit of " + std::to_string(max_bytes) + " bytes");
    }
    text.append(buffer, got);
  }
  if (in.bad()) throw UsageError(path.string() + ": read failed");
  return text;
}

std::filesystem::path temporary_beside(const std::filesystem::path& path) {
  const auto folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  static std::atomic<unsigned> counter{0};
  return folder /
         ("." + path.filename().string() + ".part." + std::to_string(::getpid()) + "." + std::to_string(counter++));
}

}  // namespace brio::app
