#pragma once
// the area tests' small board: two areas side by side, one hole in the right one near its corner

#include <brio/brio.hpp>

#include <optional>

namespace task_test {

// a 0.2 x 0.1 m field, the left area's subgoal at its right edge, the right one's at its far corner
inline brio::MazeDef area_maze() {
  brio::MazeDef d;
  d.name = "areas";
  d.field = {0.2, 0.1};
  d.start = {0.03, 0.05};
  d.holes = {{{0.17, 0.02}, 0.0075}};
  d.areas = {{"left", {0.0, 0.0}, {0.1, 0.1}, {0.09, 0.05}, std::nullopt},
             {"right", {0.1, 0.0}, {0.2, 0.1}, {0.19, 0.09}, std::nullopt}};
  return d;
}

}  // namespace task_test
