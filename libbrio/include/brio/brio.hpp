#pragma once
/// @file brio.hpp  Umbrella header: the whole public API of libbrio.

#include <brio/board_mechanism.hpp>
#include <brio/board_task.hpp>
#include <brio/data_files.hpp>
#include <brio/error.hpp>
#include <brio/file_output.hpp>
#include <brio/learning_task.hpp>
#include <brio/maze.hpp>
#include <brio/maze_format.hpp>
#include <brio/model.hpp>
#include <brio/path_follower.hpp>
#include <brio/path_speed_planner.hpp>
#include <brio/rollout_planner.hpp>
#include <brio/physics_params.hpp>
#include <brio/simulation.hpp>
#include <brio/version.hpp>
