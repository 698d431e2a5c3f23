#pragma once
// libbrio's private bounded file reading and atomic file writing (temporary file beside the target, then rename)

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace brio::detail {

// Reads a whole file, refusing files larger than max_bytes; throws brio::Error naming the path.
std::string read_file(const std::filesystem::path& path, std::size_t max_bytes);

// Writes text to path through a temporary file in the same folder and a rename, so readers never see half a file.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace brio::detail
