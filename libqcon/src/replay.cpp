#include "qcon/replay.hpp"

#include "qcon/error.hpp"

namespace qcon {

void ReplayConfig::validate() const {
  if (lessons < 1 || lessons > 10000) throw Error("replay: lessons must be 1 to 10000");
  if (passes < 1 || passes > 100) throw Error("replay: passes must be 1 to 100");
}

LessonMemory::LessonMemory(int lessons) : limit_(static_cast<std::size_t>(lessons < 1 ? 1 : lessons)) {}

void LessonMemory::record(const Transition& t) { current_.push_back(t); }

void LessonMemory::close_lesson() {
  if (!current_.empty()) lessons_.push_back(std::move(current_));
  current_.clear();
  while (lessons_.size() > limit_) lessons_.pop_front();
}

}  // namespace qcon
