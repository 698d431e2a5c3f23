#pragma once
/// @file path_follower.hpp  A hand-written controller for a learning task: steer the tilt towards a point ahead on
/// the maze's marked path, the ball's velocity damped. A baseline, and a teacher whose plays a learner can learn from.

#include <brio/learning_task.hpp>
#include <brio/maze.hpp>

#include <vector>

namespace brio {

/// The point of the polyline nearest p, moved lookahead (m) along it, stopping at its last point (m, board frame).
Vec2 ahead_on_path(const std::vector<Vec2>& path, const Vec2& p, double lookahead);

/// The task action (an index into LearningTask::actions) that moves the motors towards the tilt that pushes the
/// ball to aim (m, board frame) less its velocity: 3 degrees per unit of state (decimetre, decimetre per second),
/// at most max_tilt_deg on each motor; state is the task's current state.
int steer_towards(const LearningTask& task, const TaskState& state, const Vec2& aim, double max_tilt_deg = 1.5);

/// steer_towards the point lookahead (m) ahead on the maze's marked path (the maze the task was built on; a maze
/// without a path aims at the task's subgoal, or holds the ball where it is).
int follow_path(const LearningTask& task, const Maze& maze, const TaskState& state, double lookahead = 0.02);

}  // namespace brio
