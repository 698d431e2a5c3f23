# libbrio: the BRIO Labyrinth model and its ODE physics; builds and installs on its own.
cmake_minimum_required(VERSION 3.20)
include(${CMAKE_CURRENT_LIST_DIR}/cmake/BrioBuild.cmake)
project(brio VERSION ${BRIO_VERSION_TEXT} LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
# brio's URDF extension (<brio_servo>) is read with the XML parser urdfdom itself uses
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)

set(BRIO_GENERATED_INCLUDE "${CMAKE_CURRENT_BINARY_DIR}/include")
configure_file(include/brio/version.hpp.in "${BRIO_GENERATED_INCLUDE}/brio/version.hpp" @ONLY)
set(BRIO_INSTALL_DATA_DIR "${CMAKE_INSTALL_FULL_DATADIR}/brio")
set(BRIO_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
configure_file(src/data_locations.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/private/data_locations.hpp" @ONLY)

add_library(brio
  src/board_mechanism.cpp
  src/board_task.cpp
  src/data_files.cpp
  src/file_io.cpp
  src/holed_floor.cpp
  src/learning_task.cpp
  src/maze_areas.cpp
  src/maze_path.cpp
  src/path_follower.cpp
  src/path_speed_planner.cpp
  src/rollout_planner.cpp
  src/maze.cpp
  src/maze_format.cpp
  src/model.cpp
  src/nearby_index.cpp
  src/ode_runtime.cpp
  src/physics_params.cpp
  src/simulation.cpp
  src/version.cpp
)
add_library(brio::brio ALIAS brio)
set_target_properties(brio PROPERTIES EXPORT_NAME brio POSITION_INDEPENDENT_CODE ON)
target_compile_features(brio PUBLIC cxx_std_20)
target_include_directories(brio
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${BRIO_GENERATED_INCLUDE}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src
    ${CMAKE_CURRENT_BINARY_DIR}/private)
target_link_libraries(brio
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::ODE PkgConfig::TINYXML urdfdom::urdfdom_model)
brio_enable_warnings(brio)

install(TARGETS brio EXPORT brioTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/brio DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES "${BRIO_GENERATED_INCLUDE}/brio/version.hpp" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/brio)
install(DIRECTORY data/mazes DESTINATION ${CMAKE_INSTALL_DATADIR}/brio)
install(FILES data/brio_board.urdf data/brio_board_real.urdf DESTINATION ${CMAKE_INSTALL_DATADIR}/brio)

set(BRIO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/brio)
install(EXPORT brioTargets NAMESPACE brio:: DESTINATION ${BRIO_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/cmake/brioConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/brioConfig.cmake" INSTALL_DESTINATION ${BRIO_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/brioConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/brioConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/brioConfigVersion.cmake"
  DESTINATION ${BRIO_CMAKE_DIR})
