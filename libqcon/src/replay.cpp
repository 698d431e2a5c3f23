#include "qcon/replay.hpp"

#include "qcon/error.hpp"

namespace qcon {

std::string_view to_string(ReplayKind k) noexcept { return k == ReplayKind::uniform ? "uniform" : "lessons"; }

std::optional<ReplayKind> replay_kind_from_string(std::string_view name) noexcept {
  if (name == "lessons") return ReplayKind::lessons;
  if (name == "uniform") return ReplayKind::uniform;
  return std::nullopt;
}

void ReplayConfig::validate() const {
  if (lessons < 1 || lessons > 10000) throw Error("replay: lessons must be 1 to 10000");
  if (passes < 1 || passes > 100) throw Error("replay: passes must be 1 to 100");
  if (capacity < 1 || capacity > 10000000) throw Error("replay: capacity must be 1 to 10000000 transitions");
  if (updates < 1 || updates > 64) throw Error("replay: updates must be 1 to 64 per step");
}

TransitionMemory::TransitionMemory(int capacity) : capacity_(static_cast<std::size_t>(capacity < 1 ? 1 : capacity)) {}

void TransitionMemory::record(const Transition& t) {
  if (items_.size() < capacity_) {
    items_.push_back(t);
  } else {
    items_[next_] = t;
  }
  next_ = (next_ + 1) % capacity_;
}

LessonMemory::LessonMemory(int lessons) : limit_(static_cast<std::size_t>(lessons < 1 ? 1 : lessons)) {}

void LessonMemory::record(const Transition& t) { current_.push_back(t); }

void LessonMemory::close_lesson() {
  if (!current_.empty()) lessons_.push_back(std::move(current_));
  current_.clear();
  while (lessons_.size() > limit_) lessons_.pop_front();
}

}  // namespace qcon
