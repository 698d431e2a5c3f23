#pragma once
// checks of where results will be written, made before any time is spent

#include <initializer_list>
#include <string>
#include <vector>

namespace brio::app {

// throws UsageError when a non-empty output path's folder does not exist (a bare file name means the current one)
void require_output_folders(std::initializer_list<std::string> paths);

// a file a command reads or writes, with the option that named it
struct NamedPath {
  std::string option;  // e.g. "--trace"
  std::string path;    // empty: not given
};

// throws UsageError naming both options when an output is the same file as an input or as another output: the same
// device and inode for files that exist (links and relative names resolved), the same normalised absolute path for
// outputs that do not exist yet; called before anything is written
void require_distinct_files(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

}  // namespace brio::app
