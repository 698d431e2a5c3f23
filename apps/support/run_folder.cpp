#include "run_folder.hpp"

#include "file_io.hpp"
#include "usage_error.hpp"

#include <brio/error.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace brio::app {
namespace {

namespace fs = std::filesystem;

fs::path parent_of(const fs::path& folder) {
  const fs::path clean = folder.lexically_normal();
  const fs::path p = (clean.has_filename() ? clean : clean.parent_path()).parent_path();
  return p.empty() ? fs::path(".") : p;
}

void sync_path(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void require_replaceable_folder(const std::string& option, const std::string& folder,
                                const std::vector<std::string>& names, const std::vector<NamedPath>& keep) {
  std::error_code ec;
  const fs::path parent = parent_of(folder);
  if (!fs::is_directory(parent, ec))
    throw UsageError(option + " " + folder + ": folder " + parent.string() + " does not exist");
  // the folder is replaced whole: nothing the command reads or writes elsewhere may live in it
  const fs::path whole = fs::weakly_canonical(fs::absolute(folder), ec);
  for (const NamedPath& k : keep) {
    if (k.path.empty()) continue;
    const fs::path where = fs::weakly_canonical(fs::absolute(k.path), ec).parent_path();
    if (where == whole) {
      throw UsageError(option + " " + folder + ": " + k.option + " " + k.path +
                       " lies inside it, and the folder is replaced whole; give a folder of its own");
    }
  }
  const auto status = fs::symlink_status(folder, ec);
  if (ec || !fs::exists(status)) return;
  if (!fs::is_directory(status)) {
    throw UsageError(option + " " + folder + ": exists and is not a folder; refusing to replace it");
  }
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (std::find(names.begin(), names.end(), name) == names.end() || !it->is_regular_file()) {
      throw UsageError(option + " " + folder + ": exists and holds '" + name +
                       "', which this command does not write; refusing to replace a folder it did not make");
    }
  }
  if (ec) throw UsageError(option + " " + folder + ": cannot list the folder: " + ec.message());
}

void write_folder_atomically(const std::string& folder, const std::vector<FolderFile>& files) {
  const fs::path target = fs::path(folder).lexically_normal();
  const fs::path name = target.has_filename() ? target.filename() : target.parent_path().filename();
  const fs::path parent = parent_of(folder);
  const fs::path building = temporary_beside(parent / name);
  std::error_code ec;
  const auto fail = [&](const std::string& what) {
    std::error_code ignored;
    fs::remove_all(building, ignored);
    throw Error(folder + ": error: " + what);
  };
  if (!fs::create_directory(building, ec)) fail("cannot make " + building.string() + ": " + ec.message());
  try {
    for (const auto& [file, text] : files) write_file_atomically(building / file, text);
  } catch (const Error& e) {
    fail(e.what());
  }
  sync_path(building);
  const fs::path where = parent / name;
  if (fs::exists(fs::symlink_status(where, ec))) {
    // one exchange: readers see the old folder or the new one, never a mixture
    if (::renameat2(AT_FDCWD, building.c_str(), AT_FDCWD, where.c_str(), RENAME_EXCHANGE) != 0) {
      // a file system without exchanges: the old folder steps aside first; a crash between the two renames
      // leaves no folder at the name, and both whole folders beside it
      const fs::path old = temporary_beside(where);
      if (::rename(where.c_str(), old.c_str()) != 0)
        fail("cannot move the old folder aside: " + std::string(std::strerror(errno)));
      if (::rename(building.c_str(), where.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        ::rename(old.c_str(), where.c_str());
        fail("cannot put the new folder in place: " + why);
      }
      sync_path(parent);
      fs::remove_all(old, ec);
      return;
    }
    sync_path(parent);
    fs::remove_all(building, ec);  // the old folder, now at the temporary name
    return;
  }
  if (::rename(building.c_str(), where.c_str()) != 0)
    fail("cannot put the folder in place: " + std::string(std::strerror(errno)));
  sync_path(parent);
}

}  // namespace brio::app
