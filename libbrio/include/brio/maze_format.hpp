#pragma once
/// @file maze_format.hpp  Reading and writing the brio maze text format (docs/maze-format.md).

#include <brio/maze.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace brio {

/// The format version this library writes and reads ("brio-maze 1").
inline constexpr int maze_format_version = 1;
/// Largest maze file accepted (bytes).
inline constexpr std::size_t max_maze_file_bytes = 1 << 20;

/// Parses maze text; source names it in errors. Throws brio::ParseError listing every problem with line and column.
Maze parse_maze(std::string_view text, const std::string& source);

/// Reads and parses a maze file; throws brio::ParseError or brio::Error naming the file.
Maze load_maze(const std::filesystem::path& path);

/// Formats a maze in the text format; parse_maze of the result gives back an equal maze.
std::string format_maze(const Maze& maze);

/// Writes a maze file atomically (temporary file and rename).
void save_maze(const Maze& maze, const std::filesystem::path& path);

}  // namespace brio
