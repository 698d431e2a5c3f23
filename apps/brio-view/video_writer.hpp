#pragma once
// frames piped to ffmpeg (started without a shell) as raw RGB, encoded to MP4 (H.264) or an animated GIF by the
// file's extension; the file appears only when ffmpeg has finished (written beside it, then renamed)

#include "png_file.hpp"

#include <sys/types.h>
#include <filesystem>

namespace brio::view {

class VideoWriter {
public:
  // starts ffmpeg; throws std::runtime_error when it is missing or the extension is neither .mp4 nor .gif
  VideoWriter(const std::filesystem::path& path, int width, int height, double fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  // appends one frame of the size given at construction
  void add(const RgbImage& frame);
  // waits for ffmpeg and moves the file into place; throws std::runtime_error if ffmpeg failed
  void finish();

private:
  std::filesystem::path path_, temporary_;
  // waits for ffmpeg to end; its exit status (-1 when it did not exit normally)
  int wait_for_ffmpeg();
  pid_t child_ = -1;
  int pipe_ = -1;
  int width_, height_;
};

// true when an ffmpeg program is on PATH
bool ffmpeg_available();

}  // namespace brio::view
