#include "output_paths.hpp"

#include "usage_error.hpp"

#include <brio/data_files.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace brio::app {

std::filesystem::path folder_of(const std::string& path) {
  const std::filesystem::path clean = std::filesystem::path(path).lexically_normal();
  const std::filesystem::path parent = (clean.has_filename() ? clean : clean.parent_path()).parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

void require_folder_writable(const std::string& option, const std::string& path, const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    throw UsageError(option + " " + path + ": the folder " + folder.string() + " does not exist");
  }
  // the new file is made in the folder and renamed there: both need write and search permission on it
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    throw UsageError(option + " " + path + ": the folder " + folder.string() + " is not writable (" +
                     std::strerror(errno) + ")");
  }
}

void require_writable_outputs(const std::vector<NamedPath>& outputs) {
  for (const NamedPath& out : outputs) {
    if (out.path.empty()) continue;
    if (out.path.back() == '/')
      throw UsageError(out.option + " " + out.path + ": names a folder, expected a file name");
    require_folder_writable(out.option, out.path, folder_of(out.path));
    struct stat st {};
    if (::stat(out.path.c_str(), &st) != 0) continue;
    if (S_ISDIR(st.st_mode)) {
      throw UsageError(out.option + " " + out.path + ": is a folder, expected a file name");
    }
    if (!S_ISREG(st.st_mode)) {
      throw UsageError(out.option + " " + out.path +
                       ": exists and is not a regular file (a FIFO, socket or device); refusing to replace it");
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

std::string mechanism_input(const std::string& urdf) {
  return urdf.empty() ? std::string() : resolve_mechanism_path(urdf).string();
}

}  // namespace brio::app
