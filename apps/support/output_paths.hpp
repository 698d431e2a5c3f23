#pragma once
// checks of where results will be written, made before any time is spent

#include <initializer_list>
#include <string>

namespace brio::app {

// throws UsageError when a non-empty output path's folder does not exist (a bare file name means the current one)
void require_output_folders(std::initializer_list<std::string> paths);

}  // namespace brio::app
