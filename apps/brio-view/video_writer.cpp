#include "video_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <system_error>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace brio::view {
namespace {

// the ffmpeg arguments that encode raw RGB frames from standard input into a file of the extension's format
std::vector<std::string> ffmpeg_arguments(const std::string& ext, int width, int height, double fps,
                                          const std::filesystem::path& output) {
  std::vector<std::string> args{"ffmpeg",    "-y",
                                "-loglevel", "error",
                                "-f",        "rawvideo",
                                "-pix_fmt",  "rgb24",
                                "-s",        std::to_string(width) + "x" + std::to_string(height),
                                "-r",        std::to_string(fps),
                                "-i",        "-"};
  if (ext == ".mp4") {
    args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "23", "-movflags", "+faststart"});
  } else {
    args.insert(args.end(), {"-vf",
                             "split[a][b];[a]palettegen=max_colors=64:stats_mode=diff[p];[b][p]paletteuse="
                             "dither=none:diff_mode=rectangle"});
  }
  // the file: protocol, so that no name is read as an option or as another protocol (a URL)
  args.push_back("file:" + std::filesystem::absolute(output).string());
  return args;
}

}  // namespace

bool ffmpeg_available() {
  const char* path = std::getenv("PATH");
  std::string folders = path != nullptr ? path : "/usr/bin:/bin";
  for (std::size_t at = 0; at <= folders.size();) {
    const std::size_t end = std::min(folders.find(':', at), folders.size());
    const std::string folder = end > at ? folders.substr(at, end - at) : ".";
    if (::access((folder + "/ffmpeg").c_str(), X_OK) == 0) return true;
    at = end + 1;
  }
  return false;
}

VideoWriter::VideoWriter(const std::filesystem::path& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  const std::string ext = path.extension().string();
  if (ext != ".mp4" && ext != ".gif") {
    throw std::runtime_error(path.string() + ": --video needs a .mp4 or .gif file name");
  }
  if (!ffmpeg_available()) {
    throw std::runtime_error("--video needs ffmpeg (Debian: apt-get install ffmpeg); --frames DIR writes PNGs instead");
  }
  temporary_ = path;
  temporary_ += ".part" + ext;
  const std::vector<std::string> args = ffmpeg_arguments(ext, width, height, fps, temporary_);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // ffmpeg runs without a shell, reading the frames from a pipe on its standard input
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("could not start ffmpeg: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
  const int rc = ::posix_spawnp(&child_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    throw std::runtime_error(std::string("could not start ffmpeg: ") + std::strerror(rc));
  }
  // a broken pipe (ffmpeg gone) is an error from write(), reported below, not a signal that ends the program
  std::signal(SIGPIPE, SIG_IGN);
  pipe_ = fds[1];
}

VideoWriter::~VideoWriter() {
  if (pipe_ >= 0) {
    ::close(pipe_);
    wait_for_ffmpeg();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

int VideoWriter::wait_for_ffmpeg() {
  int status = 0;
  while (::waitpid(child_, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void VideoWriter::add(const RgbImage& frame) {
  if (frame.width != width_ || frame.height != height_) throw std::runtime_error("video frame of the wrong size");
  const std::uint8_t* at = frame.pixels.data();
  std::size_t left = frame.pixels.size();
  while (left > 0) {
    const ssize_t n = ::write(pipe_, at, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("ffmpeg stopped taking frames for " + path_.string());
    at += n;
    left -= static_cast<std::size_t>(n);
  }
}

void VideoWriter::finish() {
  ::close(pipe_);
  pipe_ = -1;
  if (wait_for_ffmpeg() != 0) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    throw std::runtime_error("ffmpeg failed to write " + path_.string());
  }
  std::filesystem::rename(temporary_, path_);
}

}  // namespace brio::view
