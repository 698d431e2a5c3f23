# libqcon: connectionist Q-learning after Lin's QCON; depends on Eigen alone; builds and installs on its own.
cmake_minimum_required(VERSION 3.20)
include(${CMAKE_CURRENT_LIST_DIR}/cmake/QconBuild.cmake)
project(qcon VERSION ${QCON_VERSION_TEXT} LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(QCON_GENERATED_INCLUDE "${CMAKE_CURRENT_BINARY_DIR}/include")
configure_file(include/qcon/version.hpp.in "${QCON_GENERATED_INCLUDE}/qcon/version.hpp" @ONLY)

add_library(qcon
  src/activation.cpp
  src/agent_file.cpp
  src/checkpoint_file.cpp
  src/committee.cpp
  src/episode.cpp
  src/net.cpp
  src/qcon_agent.cpp
  src/random.cpp
  src/replay.cpp
  src/schedule.cpp
  src/selection.cpp
  src/tabular.cpp
  src/text_reader.cpp
  src/trainer.cpp
  src/version.cpp
  src/wide_kernels.cpp
)
add_library(qcon::qcon ALIAS qcon)
set_target_properties(qcon PROPERTIES EXPORT_NAME qcon POSITION_INDEPENDENT_CODE ON)
target_compile_features(qcon PUBLIC cxx_std_20)
target_include_directories(qcon
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${QCON_GENERATED_INCLUDE}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(qcon PUBLIC Eigen3::Eigen)
qcon_enable_warnings(qcon)


install(TARGETS qcon EXPORT qconTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/qcon DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES "${QCON_GENERATED_INCLUDE}/qcon/version.hpp" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/qcon)

set(QCON_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/qcon)
install(EXPORT qconTargets NAMESPACE qcon:: DESTINATION ${QCON_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/cmake/qconConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/qconConfig.cmake" INSTALL_DESTINATION ${QCON_CMAKE_DIR})
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/qconConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/qconConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/qconConfigVersion.cmake"
  DESTINATION ${QCON_CMAKE_DIR})
