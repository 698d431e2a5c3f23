#include "learning_error_names.hpp"

#include "learning_errors.hpp"
#include "usage_error.hpp"

namespace brio::cli {
namespace {

// the learning layer's inputs, the flag of brio that gives each (empty: none) and what a user does next
constexpr learning::InputName flag_names[] = {
    {"learner", "--learner", ""},
    {"trials", "--trials", ""},
    {"steps", "--steps", ""},
    {"evaluation starts", "--eval-starts", ""},
    {"measure", "--measure", ""},
    {"area", "--area", ""},
    {"shard", "--shard", ""},
    {"setting", "--set", ""},
    {"checkpoint", "--resume", ""},
    {"committee", "--agent",
     "play it on its own area with brio eval, or train a committee with brio train --all-areas"},
    {"committee record", "--agent", ""},
    {"agent", "--agent", "brio eval plays single QCON agents, brio play a committee from start to goal"},
    {"recorded maze", "--agent", "pass --maze to play it on this maze anyway"},
    {"recorded area", "--agent", "pass --area K to play it on another area"},
    {"ranks", "", "or run the sweep in parts with --shard K/N"},
    {"handover_rounds", "--handover-rounds", ""},
    {"polish_rounds", "--polish-rounds", ""},
    {"speed_rounds", "--speed-rounds", ""},
    {"area_seeds", "--area-seeds", ""},
    {"handover_check_actions", "--handover-check-actions", ""},
    {"play_actions", "--handover-play-actions", ""},
};

}  // namespace

std::exception_ptr named_by_flag(std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const learning::InputError& e) {
    return std::make_exception_ptr(app::UsageError(learning::named_by(e, flag_names)));
  } catch (const learning::InstabilityError& e) {
    return std::make_exception_ptr(app::InstabilityError(e.what()));
  } catch (...) {
    return error;
  }
}

}  // namespace brio::cli
