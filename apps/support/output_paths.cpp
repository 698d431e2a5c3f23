#include "output_paths.hpp"

#include "usage_error.hpp"

#include <filesystem>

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

}  // namespace brio::app
