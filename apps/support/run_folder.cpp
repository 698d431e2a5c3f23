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

// a path made absolute and canonical as far as it exists, without a trailing separator
fs::path canonical_of(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path), ec).lexically_normal();
  if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();
  return p;
}

// a folder entry's name against a name the command writes, where each '#' stands for one digit
bool name_matches(const std::string& name, const std::string& pattern) {
  if (name.size() != pattern.size()) return false;
  for (std::size_t k = 0; k < name.size(); ++k) {
    const bool digit = name[k] >= '0' && name[k] <= '9';
    if (pattern[k] == '#' ? !digit : name[k] != pattern[k]) return false;
  }
  return true;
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
  require_folder_writable(option, folder, folder_of(folder));
  // the folder is replaced whole: nothing the command reads or writes elsewhere may be it or live in it
  const fs::path whole = canonical_of(folder);
  for (const NamedPath& k : keep) {
    if (k.path.empty()) continue;
    const fs::path other = canonical_of(k.path);
    if (other == whole) {
      throw UsageError(option + " " + folder + ": " + k.option + " " + k.path +
                       " names the same place, and the folder is replaced whole; give each its own");
    }
    const auto [end, at] = std::mismatch(whole.begin(), whole.end(), other.begin(), other.end());
    if (end == whole.end()) {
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
    const bool ours =
        std::any_of(names.begin(), names.end(), [&](const std::string& n) { return name_matches(name, n); });
    if (!ours || !it->is_regular_file()) {
      throw UsageError(option + " " + folder + ": exists and holds '" + name +
                       "', which this command does not write; refusing to replace a folder it did not make");
    }
  }
  if (ec) throw UsageError(option + " " + folder + ": cannot list the folder: " + ec.message());
}

FolderBuilder::FolderBuilder(const std::string& folder) : folder_(folder) {
  const fs::path target = fs::path(folder).lexically_normal();
  const fs::path name = target.has_filename() ? target.filename() : target.parent_path().filename();
  where_ = folder_of(folder) / name;
  building_ = temporary_beside(where_);
  std::error_code ec;
  if (!fs::create_directory(building_, ec)) {
    throw Error(folder + ": error: cannot make " + building_.string() + ": " + ec.message());
  }
}

FolderBuilder::~FolderBuilder() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(building_, ignored);
}

void FolderBuilder::add(const std::string& file, std::string_view text) {
  try {
    write_file_atomically(building_ / file, text);
  } catch (const Error& e) {
    throw Error(folder_ + ": error: " + e.what());
  }
}

void FolderBuilder::commit() {
  const auto fail = [&](const std::string& what) { throw Error(folder_ + ": error: " + what); };
  sync_path(building_);
  const fs::path parent = where_.parent_path();
  std::error_code ec;
  if (fs::exists(fs::symlink_status(where_, ec))) {
    // one exchange: readers see the old folder or the new one, never a mixture
    if (::renameat2(AT_FDCWD, building_.c_str(), AT_FDCWD, where_.c_str(), RENAME_EXCHANGE) != 0) {
      // a file system without exchanges: the old folder steps aside first; a crash between the two renames
      // leaves no folder at the name, and both whole folders beside it
      const fs::path old = temporary_beside(where_);
      if (::rename(where_.c_str(), old.c_str()) != 0)
        fail("cannot move the old folder aside: " + std::string(std::strerror(errno)));
      if (::rename(building_.c_str(), where_.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        ::rename(old.c_str(), where_.c_str());
        fail("cannot put the new folder in place: " + why);
      }
      committed_ = true;
      sync_path(parent);
      fs::remove_all(old, ec);
      return;
    }
    // the old folder is now at the temporary name: removed here, not by the destructor
    committed_ = true;
    sync_path(parent);
    fs::remove_all(building_, ec);
    return;
  }
  if (::rename(building_.c_str(), where_.c_str()) != 0)
    fail("cannot put the folder in place: " + std::string(std::strerror(errno)));
  committed_ = true;
  sync_path(parent);
}

void write_folder_atomically(const std::string& folder, const std::vector<FolderFile>& files) {
  FolderBuilder building(folder);
  for (const auto& [file, text] : files) building.add(file, text);
  building.commit();
}

}  // namespace brio::app
