#include "brio/version.hpp"

namespace brio {

const char* version() noexcept { return version_string; }

}  // namespace brio
