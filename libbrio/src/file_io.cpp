#include "file_io.hpp"

#include "brio/error.hpp"
#include "brio/file_output.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <atomic>
#include <fstream>
#include <fcntl.h>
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

}  // namespace brio::detail

namespace brio {
namespace {

// writes all of text to fd; false with errno set when a call fails
bool write_all(int fd, std::string_view text) {
  const char* at = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, at, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    at += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

// writes text to the open fd, flushes it to the disk and closes fd; false with errno set when any call fails
bool write_and_close(int fd, std::string_view text) {
  if (!write_all(fd, text) || ::fsync(fd) != 0) {
    const int why = errno;
    ::close(fd);
    errno = why;
    return false;
  }
  return ::close(fd) == 0;
}

// writes text into a new file at temp and flushes it to the disk; false with errno set when any call fails
bool write_durably(const std::filesystem::path& temp, std::string_view text) {
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  return fd >= 0 && write_and_close(fd, text);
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

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  const auto folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    throw Error(path.string() + ": error: folder " + folder.string() + " does not exist");
  }
  // the rename would put a regular file where a folder, FIFO, socket or device was: refused (links followed)
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw Error(path.string() + ": error: exists and is not a regular file (" +
                (std::filesystem::is_directory(status) ? "a folder" : "a FIFO, socket or device") +
                "); refusing to replace it");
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
  if (!write_durably(temp, text)) {
    const std::string why = std::strerror(errno);
    std::filesystem::remove(temp, ec);
    throw Error(path.string() + ": error: cannot write " + temp.string() + ": " + why);
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    // the reason is read before remove() overwrites the error code
    const std::string why = ec.message();
    std::filesystem::remove(temp, ec);
    throw Error(path.string() + ": error: cannot replace the file: " + why);
  }
  sync_folder(folder);
  remove_stale_temporaries(folder, path.filename().string());
}

void append_file_durably(const std::filesystem::path& path, std::string_view text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0 || !write_and_close(fd, text)) {
    throw Error(path.string() + ": error: cannot append: " + std::strerror(errno));
  }
}

}  // namespace brio
