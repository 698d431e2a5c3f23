#include "output_paths.hpp"

#include "usage_error.hpp"

#include <filesystem>
#include <sys/stat.h>
#include <utility>

namespace brio::app {

void require_output_folders(std::initializer_list<std::string> paths) {
  for (const std::string& path : paths) {
    if (path.empty()) continue;
    const auto parent = std::filesystem::path(path).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent)) {
      throw UsageError("the folder of '" + path + "' does not exist");
    }
  }
}

namespace {

// how a path is compared: its device and inode when it exists, else its normalised absolute form
struct Identity {
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
  std::string absolute;
  bool operator==(const Identity& o) const {
    return exists == o.exists && (exists ? device == o.device && inode == o.inode : absolute == o.absolute);
  }
};

Identity identity_of(const std::string& path) {
  Identity id;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.device = st.st_dev;
    id.inode = st.st_ino;
  } else {
    std::error_code ec;
    id.absolute = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec).string();
    if (id.absolute.empty()) id.absolute = std::filesystem::absolute(path).lexically_normal().string();
  }
  return id;
}

}  // namespace

void require_distinct_files(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  std::vector<std::pair<const NamedPath*, Identity>> seen_inputs, seen_outputs;
  for (const NamedPath& in : inputs) {
    if (!in.path.empty()) seen_inputs.emplace_back(&in, identity_of(in.path));
  }
  for (const NamedPath& out : outputs) {
    if (out.path.empty()) continue;
    const Identity id = identity_of(out.path);
    for (const auto& [in, in_id] : seen_inputs) {
      if (in_id.exists && id == in_id) {
        throw UsageError(out.option + " " + out.path + " is the same file as " + in->option + " " + in->path +
                         ": refusing to overwrite an input");
      }
    }
    for (const auto& [other, other_id] : seen_outputs) {
      if (id == other_id) {
        throw UsageError(out.option + " " + out.path + " and " + other->option + " " + other->path +
                         " name the same file: each output needs its own");
      }
    }
    seen_outputs.emplace_back(&out, id);
  }
}

}  // namespace brio::app
