#pragma once
// an advisory lock on a file that a run appends to or checkpoints into, held for the run, so that two commands
// never write the same journal or checkpoint at once (docs/reliability.md)

#include <string>

namespace brio::app {

// holds flock() on PATH.lock (made when absent) from construction until destruction; the lock file names the
// holder (process id, host, start time) and is removed when the lock is released
class FileLock {
public:
  // takes the lock without waiting; throws UsageError naming option, path and the holder's process and host when
  // another process holds it, or when the lock file cannot be made (a folder that is not writable)
  FileLock(const std::string& option, const std::string& path);
  ~FileLock();
  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

private:
  void release() noexcept;
  std::string lock_path_;
  int fd_ = -1;
};

}  // namespace brio::app
