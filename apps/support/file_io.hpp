#pragma once
// the apps' own bounded file reading; atomic, durable writing is libbrio's (brio/file_output.hpp)

#include <brio/file_output.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace brio::app {

// reads a whole file, refusing files larger than max_bytes; throws UsageError naming the path
std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes);

// writes text to path through a temporary file, fsync, a rename and an fsync of the folder; throws brio::Error
using brio::write_file_atomically;

// a fresh temporary path beside path (same folder, hidden, unique per process and call) for outputs made by others
std::filesystem::path temporary_beside(const std::filesystem::path& path);

}  // namespace brio::app
