#pragma once
// what one frame shows: the board's angles, the ball, the active area, and the heads-up display's contents

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace brio::view {

// the moving parts of a frame
struct ViewState {
  double roll = 0.0;                                                     // roll joint angle (rad)
  double pitch = 0.0;                                                    // pitch joint angle (rad)
  Eigen::Vector3d ball{0.0, 0.0, 0.00635};                               // ball centre (m, board frame)
  Eigen::Quaterniond ball_orientation = Eigen::Quaterniond::Identity();  // ball orientation (board frame)
  double ball_radius = 0.00635;                                          // m
  bool show_ball = true;
  int active_area = -1;                                   // index into the maze's areas, -1 for none
  std::optional<Eigen::Vector2d> cursor;                  // editor cursor on the floor (m, board frame)
  double grid = 0.0;                                      // editor grid pitch (m), drawn over the floor when positive
  std::optional<std::array<Eigen::Vector2d, 2>> segment;  // editor: a wall being drawn (m, board frame)
  std::vector<std::array<Eigen::Vector2d, 2>> highlight_boxes;  // editor selection rectangles (m, board frame)
};

// the heads-up display: text lines top-left, optional Q values with the chosen action, a banner in the middle
struct HudInfo {
  std::vector<std::string> lines;
  std::optional<std::array<double, 4>> q_values;
  int chosen_action = -1;
  std::string banner;  // large centred message ("hole 3", "goal!"), empty for none
  std::string footer;  // key help along the bottom
};

}  // namespace brio::view
