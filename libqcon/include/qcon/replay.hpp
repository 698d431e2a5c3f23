#pragma once
/// @file replay.hpp  Lin's experience replay: recent lessons (trials) kept and replayed, newest step first.
///
/// Source: L.-J. Lin, "Self-improving reactive agents based on reinforcement learning, planning and teaching",
/// Machine Learning 8 (1992): a lesson is replayed backwards so that a reward propagates through it in one pass.

#include <qcon/transition.hpp>

#include <cstddef>
#include <deque>
#include <vector>

namespace qcon {

/// Replay settings; off by default so the thesis's online learning stays the default.
struct ReplayConfig {
  bool enabled = false;   ///< keep and replay lessons
  int lessons = 10;       ///< most recent lessons kept (1 to 10000)
  int passes = 1;         ///< replays of the kept lessons after each trial (1 to 100)
  bool backwards = true;  ///< replay each lesson from its last step to its first (Lin); else in order
  /// Throws qcon::Error naming the first invalid field.
  void validate() const;
};

/// The memory of recent lessons.
class LessonMemory {
public:
  /// Keeps at most lessons lessons.
  explicit LessonMemory(int lessons = 10);
  /// Appends a step to the lesson in progress.
  void record(const Transition& t);
  /// Closes the lesson in progress (kept when not empty) and drops the oldest beyond the limit.
  void close_lesson();
  /// The kept lessons, oldest first.
  const std::deque<std::vector<Transition>>& lessons() const noexcept { return lessons_; }
  /// Number of kept lessons.
  std::size_t size() const noexcept { return lessons_.size(); }

private:
  std::size_t limit_;
  std::vector<Transition> current_;
  std::deque<std::vector<Transition>> lessons_;
};

}  // namespace qcon
