#pragma once
// the fastest known plays of a real board from start to goal, to set brio's times beside

#include <cstdio>
#include <string>
#include <vector>

namespace brio::learning {

// one record: who set it, its time (s) and where it is published
struct RecordTime {
  const char* who;
  double seconds;
  const char* source;
};

// the records on the board of the built-in maze named maze (classic: the real 40-hole board, CyberRunner's hard
// layout); none for other mazes
inline std::vector<RecordTime> known_records(const std::string& maze) {
  if (maze != "classic") return {};
  return {{"human record", 15.41, "Lars-Goran Danielsson, 2022"}, {"CyberRunner", 14.48, "Bi and D'Andrea, ICRA 2024"}};
}

// the records of known_records(maze) as text, "human record 15.41 s, CyberRunner 14.48 s"; empty when none
inline std::string records_text(const std::string& maze) {
  std::string text;
  for (const RecordTime& r : known_records(maze)) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, " %.2f s", r.seconds);
    text += (text.empty() ? "" : ", ") + std::string(r.who) + seconds;
  }
  return text;
}

}  // namespace brio::learning
