find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# what both programs share: usage errors and exit codes, number and list parsing, output-folder checks
add_library(brio_app_support STATIC support/text_values.cpp support/output_paths.cpp)
target_include_directories(brio_app_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
brio_enable_warnings(brio_app_support)

add_executable(brio_cli
  brio/main.cpp
  brio/cli_support.cpp
  brio/maze_command.cpp
  brio/sim_command.cpp
  brio/sweep_command.cpp
  brio/train_command.cpp
  brio/training.cpp)
set_target_properties(brio_cli PROPERTIES OUTPUT_NAME brio)
target_link_libraries(brio_cli PRIVATE brio_app_support brio::brio qcon::qcon CLI11::CLI11 nlohmann_json::nlohmann_json)
brio_enable_warnings(brio_cli)
find_package(Threads REQUIRED)
target_link_libraries(brio_cli PRIVATE Threads::Threads)
install(TARGETS brio_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# the viewer builds only where OpenGL (with EGL), GLFW, FreeType and libpng are found
option(BRIO_BUILD_VIEWER "Build brio-view when its libraries are found" ON)
if(BRIO_BUILD_VIEWER)
  add_subdirectory(brio-view)
endif()
