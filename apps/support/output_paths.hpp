#pragma once
// checks of where results will be written, made before any time is spent

#include <filesystem>
#include <string>
#include <vector>

namespace brio::app {

// a file a command reads or writes, with the option that named it
struct NamedPath {
  std::string option;  // e.g. "--trace"
  std::string path;    // empty: not given
};

// throws UsageError naming the option unless each given output file can be written: its folder exists and is
// writable, and the path is absent or a regular file (links followed; never a folder, FIFO, socket or device);
// called before any time is spent
void require_writable_outputs(const std::vector<NamedPath>& outputs);

// the folder an entry at path (a file, or a folder with or without a trailing separator) is made in: "." for a bare
// name
std::filesystem::path folder_of(const std::string& path);

// throws UsageError naming option and path unless folder exists and is writable (write and search permission)
void require_folder_writable(const std::string& option, const std::string& path, const std::filesystem::path& folder);

// throws UsageError naming both options when an output is the same file as an input or as another output: the same
// device and inode for files that exist (links and relative names resolved), the same normalised absolute path for
// outputs that do not exist yet; called before anything is written
void require_distinct_files(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

// the file a --urdf argument reads (a built-in mechanism's shipped URDF, or the file itself), empty when not given;
// throws brio::Error for a name that is neither
std::string mechanism_input(const std::string& urdf);

}  // namespace brio::app
