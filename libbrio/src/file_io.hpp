#pragma once
// libbrio's private bounded file reading (its atomic writing is public: brio/file_output.hpp)

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace brio::detail {

// Reads a whole file, refusing files larger than max_bytes; throws brio::Error naming the path.
std::string read_file(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace brio::detail
