#include "file_io.hpp"

#include "brio/error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <atomic>
#include <fstream>
#include <unistd.h>
#include <system_error>

namespace brio::detail {

std::string read_file(const std::filesystem::path& path, std::size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(path.string() + ": error: is a directory, expected a file");
  }
  // a FIFO or a device would block or never end: only regular files (links followed) are read
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw Error(path.string() + ": error: not a regular file (a FIFO, socket or device), expected a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw Error(path.string() + ": error: cannot open: " + std::strerror(errno));
  }
  std::string text;
  char buffer[65536];
  while (in) {
    in.read(buffer, sizeof buffer);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (text.size() + got > max_bytes) {
      throw Error(path.string() + ": error: file is larger than the limit of " + std::to_string(max_bytes) + " bytes");
    }
    text.append(buffer, got);
  }
  if (in.bad()) {
    throw Error(path.string() + ": error: read failed");
  }
  return text;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  const auto folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    throw Error(path.string() + ": error: folder " + folder.string() + " does not exist");
  }
  // a temporary name beside the target, unique per process and call, so the rename stays on one file system
  static std::atomic<unsigned> counter{0};
  std::string temp_name = ".";
  temp_name += path.filename().string();
  temp_name += ".part.";
  temp_name += std::to_string(::getpid());
  temp_name += '.';
  temp_name += std::to_string(counter++);
  const auto temp = folder / temp_name;
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw Error(path.string() + ": error: cannot write " + temp.string() + ": " + std::strerror(errno));
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(temp, ec);
      throw Error(path.string() + ": error: cannot write " + temp.string());
    }
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    // the reason is read before remove() overwrites the error code
    const std::string why = ec.message();
    std::filesystem::remove(temp, ec);
    throw Error(path.string() + ": error: cannot replace the file: " + why);
  }
}

}  // namespace brio::detail
