#include "qcon/replay.hpp"

#include "qcon/error.hpp"

#include <string>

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
  if (ending_updates < 0 || ending_updates > 64) throw Error("replay: ending updates must be 0 to 64 per step");
  if (ending_updates > 0 && kind != ReplayKind::uniform) throw Error("replay: ending updates need uniform replay");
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

void TransitionMemory::restore(std::vector<Transition> items, std::size_t next_slot) {
  const bool full = items.size() == capacity_;
  if (items.size() > capacity_ || (full ? next_slot >= capacity_ : next_slot != items.size())) {
    throw Error("replay: " + std::to_string(items.size()) + " transitions with next slot " + std::to_string(next_slot) +
                " cannot be the content of a memory of " + std::to_string(capacity_));
  }
  items_ = std::move(items);
  next_ = next_slot % capacity_;
}

LessonMemory::LessonMemory(int lessons) : limit_(static_cast<std::size_t>(lessons < 1 ? 1 : lessons)) {}

void LessonMemory::record(const Transition& t) { current_.push_back(t); }

void LessonMemory::close_lesson() {
  if (!current_.empty()) lessons_.push_back(std::move(current_));
  current_.clear();
  while (lessons_.size() > limit_) lessons_.pop_front();
}

void LessonMemory::restore(std::deque<std::vector<Transition>> lessons) {
  if (lessons.size() > limit_) {
    throw Error("replay: " + std::to_string(lessons.size()) + " lessons, more than the " + std::to_string(limit_) +
                " kept");
  }
  for (const auto& l : lessons) {
    if (l.empty()) throw Error("replay: a kept lesson cannot be empty");
  }
  lessons_ = std::move(lessons);
  current_.clear();
}

}  // namespace qcon
