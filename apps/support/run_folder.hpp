#pragma once
// outputs that belong together (an agent and its log, a sweep's CSV and summary) written as one folder that
// appears whole or not at all: a crash never leaves a new file beside an old one (docs/reliability.md)

#include "output_paths.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace brio::app {

// one file of a run folder: its name inside the folder and its content
using FolderFile = std::pair<std::string, std::string>;

// throws UsageError (naming option) unless folder is absent, or a folder holding nothing but files of these names
// ('#' stands for one digit: a run folder written before, which will be replaced), its parent exists and is
// writable, and none of the files to keep (the command's inputs and other outputs, named by their options) is the
// folder or lies inside it; called before any time is spent
void require_replaceable_folder(const std::string& option, const std::string& folder,
                                const std::vector<std::string>& names, const std::vector<NamedPath>& keep);

// a folder built file by file beside its place and put there whole by commit(); until then (or when destroyed
// without it) the old folder stays as it was and the temporary one is removed
class FolderBuilder {
public:
  explicit FolderBuilder(const std::string& folder);  // throws brio::Error when the temporary folder cannot be made
  ~FolderBuilder();
  FolderBuilder(const FolderBuilder&) = delete;
  FolderBuilder& operator=(const FolderBuilder&) = delete;
  // writes one file of the folder (fsynced); throws brio::Error naming the folder
  void add(const std::string& file, std::string_view text);
  // puts the folder in place in one rename (an exchange when it exists; the old one is then removed)
  void commit();

private:
  std::string folder_;
  std::filesystem::path where_, building_;
  bool committed_ = false;
};

// writes files as the folder, atomically: a hidden temporary folder beside it gets every file (each fsynced), then
// takes its place in one rename (an exchange when the folder exists; the old one is then removed); throws
// brio::Error on failure, leaving the old folder as it was
void write_folder_atomically(const std::string& folder, const std::vector<FolderFile>& files);

}  // namespace brio::app
