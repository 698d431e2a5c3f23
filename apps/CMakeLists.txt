find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# what both programs share: usage errors and exit codes, number and list parsing, output-folder checks, file I/O
add_library(brio_app_support STATIC support/text_values.cpp support/output_paths.cpp support/file_io.cpp support/run_folder.cpp
                                    support/exit_codes.cpp support/gnuplot.cpp support/file_lock.cpp)
target_include_directories(brio_app_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(brio_app_support PUBLIC CLI11::CLI11 brio::brio)
brio_enable_warnings(brio_app_support)

# the learning layer, the one place where libbrio and libqcon meet: the labyrinth environment, training, greedy
# evaluation and play, the random baseline, sweeps, the parameter table and agents' task records
add_library(brio_learning STATIC
  learning/learning_errors.cpp
  learning/run_spec.cpp
  learning/default_sets.cpp
  learning/parameters.cpp
  learning/training.cpp
  learning/committee_training.cpp
  learning/area_trainer.cpp
  learning/first_training.cpp
  learning/handover_rounds.cpp
  learning/work_pool.cpp
  learning/gym_environment.cpp
  learning/board_play.cpp
  learning/board_play_report.cpp
  learning/run_checkpoint.cpp
  learning/task_record.cpp
  learning/whole_board.cpp
  learning/greedy_play.cpp
  learning/play_log.cpp
  learning/sweep.cpp
  learning/sweep_stats.cpp
  learning/sweep_report.cpp
  learning/sweep_records.cpp)
target_include_directories(brio_learning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/learning)

target_link_libraries(brio_learning PUBLIC brio_app_support brio::brio qcon::qcon nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(brio_learning PRIVATE Threads::Threads)
brio_enable_warnings(brio_learning)
# position-independent, so that the Python module (a shared object) links the learning layer
set_target_properties(brio_app_support brio_learning PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(brio_cli
  brio/main.cpp
  brio/cli_support.cpp
  brio/learning_error_names.cpp
  brio/maze_command.cpp
  brio/maze_regions_command.cpp
  brio/play_command.cpp
  brio/plan_command.cpp
  brio/sim_command.cpp
  brio/sweep_command.cpp
  brio/train_command.cpp
  brio/train_all_areas.cpp
  brio/train_whole_board.cpp
  brio/eval_command.cpp
  brio/parameters_command.cpp
  brio/plot_command.cpp)
set_target_properties(brio_cli PROPERTIES OUTPUT_NAME brio)
# brio sweep over the ranks of an MPI job where MPI is found (docs/cluster.md): only this program links MPI
option(BRIO_WITH_MPI "Build brio sweep for MPI jobs (mpirun) when MPI is found" ON)
if(BRIO_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(BRIO_WITH_MPI AND MPI_CXX_FOUND)
  message(STATUS "brio sweep: MPI ${MPI_CXX_VERSION} found, built for mpirun")
  target_sources(brio_cli PRIVATE learning/sweep_ranks_mpi.cpp)
  target_link_libraries(brio_cli PRIVATE MPI::MPI_CXX)
  set(BRIO_MPI_BUILT ON PARENT_SCOPE)
else()
  message(STATUS "brio sweep: built without MPI (install libopenmpi-dev for mpirun sweeps)")
  target_sources(brio_cli PRIVATE learning/sweep_ranks_single.cpp)
  set(BRIO_MPI_BUILT OFF PARENT_SCOPE)
endif()
target_link_libraries(brio_cli PRIVATE brio_learning CLI11::CLI11 nlohmann_json::nlohmann_json)
brio_enable_warnings(brio_cli)
install(TARGETS brio_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
include(GNUInstallDirs)
install(DIRECTORY agents DESTINATION ${CMAKE_INSTALL_DATADIR}/brio)

# the viewer builds only where OpenGL (with EGL), GLFW, FreeType and libpng are found
option(BRIO_BUILD_VIEWER "Build brio-view when its libraries are found" ON)
if(BRIO_BUILD_VIEWER)
  add_subdirectory(brio-view)
endif()

# the Python module, after the viewer's folder so that it finds the offscreen renderer (brio_render) there
add_subdirectory(python)
set(BRIO_PYTHON_BUILT ${BRIO_PYTHON_BUILT} PARENT_SCOPE)
set(BRIO_PYTHON_EXECUTABLE ${BRIO_PYTHON_EXECUTABLE} PARENT_SCOPE)
set(BRIO_PYTHON_PATH ${BRIO_PYTHON_PATH} PARENT_SCOPE)
