// libFuzzer target: the maze reader (brio::parse_maze) accepts an input or refuses it with brio::Error; anything
// else (a crash, a sanitizer report, another exception) is a finding
#include <brio/error.hpp>
#include <brio/maze_format.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)brio::parse_maze(text, "fuzz.maze");
  } catch (const brio::Error&) {
  }
  return 0;
}
