#pragma once
/// @file file_output.hpp  Writing a whole file so that readers and crashes never see half of it, and appending durably.

#include <filesystem>
#include <string_view>

namespace brio {

/// Writes text to path through a temporary file beside it (flushed with fsync), a rename and an fsync of the
/// folder; removes the temporary file on any error and throws brio::Error naming the path and the reason.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

/// Appends text to the existing file at path and flushes it to the disk (fsync) before returning; throws
/// brio::Error naming the path and the reason.
void append_file_durably(const std::filesystem::path& path, std::string_view text);

}  // namespace brio
