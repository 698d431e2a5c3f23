#pragma once
/// @file file_io.hpp  Bounded file reading and atomic file writing.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace brio {

/// Reads a whole file, refusing files larger than max_bytes; throws brio::Error naming the path.
std::string read_file(const std::filesystem::path& path, std::size_t max_bytes);

/// Writes text to path through a temporary file in the same folder and a rename, so readers never see half a file.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace brio
