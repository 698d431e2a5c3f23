# libqcon: connectionist Q-learning (issue 3). Only the build skeleton exists so far;
# the library target, its headers and its package files arrive with that issue.
cmake_minimum_required(VERSION 3.20)
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/BrioVersion.cmake)
project(qcon VERSION ${BRIO_PROJECT_VERSION} LANGUAGES CXX)
