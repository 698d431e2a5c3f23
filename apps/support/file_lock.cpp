#include "file_lock.hpp"

#include "usage_error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace brio::app {
namespace {

// what a lock file says of its holder, on one line ("" when it says nothing readable)
std::string holder_of(int fd) {
  char text[256] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  if (n <= 0) return "";
  std::string line(text, static_cast<std::size_t>(n));
  line = line.substr(0, line.find('\n'));
  for (char& c : line) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return line;
}

}  // namespace

FileLock::FileLock(const std::string& option, const std::string& path) : lock_path_(path + ".lock") {
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd_ < 0) {
      throw UsageError(option + " " + path + ": cannot make its lock file " + lock_path_ + ": " + std::strerror(errno));
    }
    struct stat st {};
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
      ::close(fd_);
      fd_ = -1;
      throw UsageError(option + " " + path + ": its lock file " + lock_path_ + " is not a regular file");
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int why = errno;
      const std::string holder = holder_of(fd_);
      ::close(fd_);
      fd_ = -1;
      if (why == EWOULDBLOCK) {
        throw UsageError(option + " " + path + ": in use by another brio run (" +
                         (holder.empty() ? std::string("its holder has not written its name yet") : holder) +
                         "); wait for it to end, or give another file");
      }
      throw UsageError(option + " " + path + ": cannot lock " + lock_path_ + ": " + std::strerror(why));
    }
    // a holder that released the lock removed the file after we opened it: lock the file now at the name
    struct stat now {};
    if (::stat(lock_path_.c_str(), &now) == 0 && now.st_dev == st.st_dev && now.st_ino == st.st_ino) {
      char host[256] = {};
      ::gethostname(host, sizeof host - 1);
      const std::time_t t = std::time(nullptr);
      char when[64] = {};
      std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
      const std::string line = "process " + std::to_string(::getpid()) + " on " + host + ", since " + when + "\n";
      // the lock is held even when the holder's name cannot be written
      [[maybe_unused]] const bool named =
          ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, line.data(), line.size(), 0) == static_cast<ssize_t>(line.size());
      return;
    }
    ::close(fd_);
    fd_ = -1;
  }
  throw UsageError(option + " " + path + ": its lock file " + lock_path_ + " keeps being replaced");
}

FileLock::FileLock(FileLock&& other) noexcept : lock_path_(std::move(other.lock_path_)), fd_(other.fd_) {
  other.fd_ = -1;
}

FileLock& FileLock::operator=(FileLock&& other) noexcept {
  if (this != &other) {
    release();
    lock_path_ = std::move(other.lock_path_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

FileLock::~FileLock() { release(); }

void FileLock::release() noexcept {
  if (fd_ < 0) return;
  // removed while still held, so that a waiting process finds the file gone and makes its own
  ::unlink(lock_path_.c_str());
  ::close(fd_);
  fd_ = -1;
}

}  // namespace brio::app
