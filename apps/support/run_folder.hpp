#pragma once
// outputs that belong together (an agent and its log, a sweep's CSV and summary) written as one folder that
// appears whole or not at all: a crash never leaves a new file beside an old one (docs/reliability.md)

#include "output_paths.hpp"

#include <string>
#include <utility>
#include <vector>

namespace brio::app {

// one file of a run folder: its name inside the folder and its content
using FolderFile = std::pair<std::string, std::string>;

// throws UsageError (naming option) unless folder is absent, or a folder holding nothing but files of these names
// (a run folder written before, which will be replaced), its parent exists, and none of the files to keep (the
// command's inputs and other outputs, named by their options) lies inside it; called before any time is spent
void require_replaceable_folder(const std::string& option, const std::string& folder,
                                const std::vector<std::string>& names, const std::vector<NamedPath>& keep);

// writes files as the folder, atomically: a hidden temporary folder beside it gets every file (each fsynced), then
// takes its place in one rename (an exchange when the folder exists; the old one is then removed); throws
// brio::Error on failure, leaving the old folder as it was
void write_folder_atomically(const std::string& folder, const std::vector<FolderFile>& files);

}  // namespace brio::app
