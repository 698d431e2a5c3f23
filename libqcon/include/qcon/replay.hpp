#pragma once
/// @file replay.hpp  Lin's experience replay: recent lessons (trials) kept and replayed, newest step first.
///
/// Source: L.-J. Lin, "Self-improving reactive agents based on reinforcement learning, planning and teaching",
/// Machine Learning 8 (1992): a lesson is replayed backwards so that a reward propagates through it in one pass.

#include <qcon/transition.hpp>

#include <cstddef>
#include <deque>
#include <optional>
#include <string_view>
#include <vector>

namespace qcon {

/// What is kept and how it is replayed.
enum class ReplayKind {
  lessons,  ///< Lin's: the most recent lessons (trials), replayed after each trial, each from its last step back
  uniform   ///< a ring of the most recent transitions; after each online update, `updates` drawn uniformly from it,
            ///< then `ending_updates` from a ring of the most recent transitions that ended a trial
};

/// The file and CLI name: "lessons", "uniform".
std::string_view to_string(ReplayKind k) noexcept;
/// The kind named name, or nullopt.
std::optional<ReplayKind> replay_kind_from_string(std::string_view name) noexcept;

/// Replay settings; off by default so the thesis's online learning stays the default.
struct ReplayConfig {
  bool enabled = false;                   ///< keep and replay lessons or transitions
  ReplayKind kind = ReplayKind::lessons;  ///< Lin's lessons or uniform draws from recent transitions
  int lessons = 10;                       ///< most recent lessons kept (1 to 10000)
  int passes = 1;                         ///< replays of the kept lessons after each trial (1 to 100)
  bool backwards = true;                  ///< replay each lesson from its last step to its first (Lin); else in order
  int capacity = 100000;                  ///< uniform: most recent transitions kept (1 to 10^7)
  int updates = 4;                        ///< uniform: updates on drawn transitions after each online update (1 to 64)
  int ending_updates = 0;  ///< uniform: then updates on transitions drawn from the trial endings kept (0 to 64)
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
  /// True while a lesson is being recorded (between a trial's first step and its end).
  bool in_progress() const noexcept { return !current_.empty(); }
  /// Replaces the kept lessons (oldest first; at most the limit, none empty) and drops the lesson in progress;
  /// throws qcon::Error otherwise.
  void restore(std::deque<std::vector<Transition>> lessons);

private:
  std::size_t limit_;
  std::vector<Transition> current_;
  std::deque<std::vector<Transition>> lessons_;
};

/// A ring of the most recent transitions, for uniform replay.
class TransitionMemory {
public:
  /// Keeps at most capacity transitions (at least 1).
  explicit TransitionMemory(int capacity = 1);
  /// Adds t, overwriting the oldest once full.
  void record(const Transition& t);
  /// Number kept.
  std::size_t size() const noexcept { return items_.size(); }
  /// The i-th kept transition (0 <= i < size(), in no particular order).
  const Transition& operator[](std::size_t i) const { return items_[i]; }
  /// The slot the next record() overwrites once full (the oldest kept transition then).
  std::size_t next_slot() const noexcept { return next_; }
  /// Replaces the content with items in storage order and the next slot, as size(), operator[] and next_slot()
  /// gave them; throws qcon::Error when they cannot come from a ring of this capacity.
  void restore(std::vector<Transition> items, std::size_t next_slot);

private:
  std::size_t capacity_;
  std::size_t next_ = 0;
  std::vector<Transition> items_;
};

}  // namespace qcon
