// libFuzzer target: the viewer's trace reader (brio::view::TraceReplay) accepts a brio sim trace or refuses it with
// brio::Error, checking every row against the limits of the default board
#include "episodes.hpp"

#include <brio/error.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("brio-fuzz-trace-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  brio::view::TraceBounds bounds;
  bounds.field_x = 0.3;
  bounds.field_y = 0.2;
  bounds.frame = 0.01;
  bounds.max_speed = 5.0;
  bounds.roll.lower = bounds.pitch.lower = -0.0524;
  bounds.roll.upper = bounds.pitch.upper = 0.0524;
  try {
    (void)brio::view::TraceReplay(file, bounds);
  } catch (const brio::Error&) {
  }
  return 0;
}
