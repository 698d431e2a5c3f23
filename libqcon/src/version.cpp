#include "qcon/version.hpp"

namespace qcon {

const char* version() noexcept { return version_string; }

}  // namespace qcon
