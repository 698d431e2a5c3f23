#pragma once
// the learning layer's errors as brio reports them: each input named by the flag that gave it

#include <exception>

namespace brio::cli {

/// error as brio's own: a learning::InputError as a UsageError naming brio's flag for its input (and what to do
/// next), a learning::InstabilityError as app::InstabilityError; any other error unchanged
std::exception_ptr named_by_flag(std::exception_ptr error);

}  // namespace brio::cli
