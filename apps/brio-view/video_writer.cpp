#include "video_writer.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>

namespace brio::view {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool ffmpeg_available() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

VideoWriter::VideoWriter(const std::filesystem::path& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  const std::string ext = path.extension().string();
  std::string codec;
  if (ext == ".mp4") {
    codec = "-c:v libx264 -pix_fmt yuv420p -crf 23 -movflags +faststart";
  } else if (ext == ".gif") {
    codec =
        "-vf 'split[a][b];[a]palettegen=max_colors=64:stats_mode=diff[p];[b][p]paletteuse=dither=none:"
        "diff_mode=rectangle'";
  } else {
    throw std::runtime_error(path.string() + ": --video needs a .mp4 or .gif file name");
  }
  if (!ffmpeg_available()) {
    throw std::runtime_error("--video needs ffmpeg (Debian: apt-get install ffmpeg); --frames DIR writes PNGs instead");
  }
  temporary_ = path;
  temporary_ += ".part" + ext;
  char size[64];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  const std::string command = "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s " + std::string(size) + " -r " +
                              std::to_string(fps) + " -i - " + codec + " " + quoted(temporary_.string());
  pipe_ = popen(command.c_str(), "w");
  if (pipe_ == nullptr) throw std::runtime_error("could not start ffmpeg");
}

VideoWriter::~VideoWriter() {
  if (pipe_ != nullptr) {
    pclose(pipe_);
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void VideoWriter::add(const RgbImage& frame) {
  if (frame.width != width_ || frame.height != height_) throw std::runtime_error("video frame of the wrong size");
  if (std::fwrite(frame.pixels.data(), 1, frame.pixels.size(), pipe_) != frame.pixels.size()) {
    throw std::runtime_error("ffmpeg stopped taking frames for " + path_.string());
  }
}

void VideoWriter::finish() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    throw std::runtime_error("ffmpeg failed to write " + path_.string());
  }
  std::filesystem::rename(temporary_, path_);
}

}  // namespace brio::view
