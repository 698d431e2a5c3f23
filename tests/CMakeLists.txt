# plain test executables run by ctest; the data folder is the source tree's. COST (seconds alone, here) starts the
# long tests first under ctest -j, for a fresh build has no timings of its own
set(BRIO_TEST_ENV "BRIO_DATA_DIR=${PROJECT_SOURCE_DIR}/libbrio/data")

function(brio_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE brio::brio)
  brio_enable_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 300)
endfunction()

brio_add_test(test_physics)
# the same tests under the fixed 1 ms step (the default is the adaptive scheme, checked against this one)
add_test(NAME test_physics_fixed COMMAND test_physics 0.001 0)
set_tests_properties(test_physics_fixed PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 300)
brio_add_test(test_maze_format)
brio_add_test(test_board_mechanism)
brio_add_test(test_learning_task)
brio_add_test(test_maze_areas)
target_compile_definitions(test_learning_task PRIVATE BRIO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

if(BRIO_BUILD_APPS)
  add_test(NAME test_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:brio_cli>)
  # 145 s here alone, 726 s under ASan beside two other tests (scripts/sanitizer-tests.sh)
  set_tests_properties(test_cli PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 1800 COST 100)
  add_test(NAME test_cli_board COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_board.sh $<TARGET_FILE:brio_cli>)
  set_tests_properties(test_cli_board PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 900 COST 30)
  add_test(NAME test_committee_threads COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_committee_threads.sh
                                              $<TARGET_FILE:brio_cli>)
  set_tests_properties(test_committee_threads PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 600)
  # sweeps past one process: shards and journals always, MPI ranks where mpirun and an MPI build are present
  # every reader of user files under seeded mutations: only the project's own errors, never a crash
  add_executable(test_fuzz_parsers test_fuzz_parsers.cpp)
  target_link_libraries(test_fuzz_parsers PRIVATE brio_learning)
  target_compile_definitions(test_fuzz_parsers PRIVATE BRIO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(TARGET brio_view_core)
    target_link_libraries(test_fuzz_parsers PRIVATE brio_view_core)
    target_compile_definitions(test_fuzz_parsers PRIVATE BRIO_FUZZ_TRACES)
  endif()
  brio_enable_warnings(test_fuzz_parsers)
  add_test(NAME test_fuzz_parsers COMMAND test_fuzz_parsers)
  set_tests_properties(test_fuzz_parsers PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 300)
  # a training run killed with SIGKILL and resumed from its checkpoint ends byte for byte as one never killed
  add_test(NAME test_train_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_train_resume.sh $<TARGET_FILE:brio_cli>)
  set_tests_properties(test_train_resume PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 300)
  # one ctest case each: test_cli_outputs.gnuplot_text and the like (brio-view's cases where it is built)
  set(BRIO_VIEW_FOR_TESTS "")
  set(BRIO_OUTPUT_CASES gnuplot_text not_regular_outputs readonly_outputs inputs_kept checkpoint_kept locks)
  if(TARGET brio_view)
    set(BRIO_VIEW_FOR_TESTS $<TARGET_FILE:brio_view>)
    list(APPEND BRIO_OUTPUT_CASES frames_folder video_no_shell)
  endif()
  foreach(case ${BRIO_OUTPUT_CASES})
    add_test(NAME test_cli_outputs.${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_outputs.sh $<TARGET_FILE:brio_cli> "${BRIO_VIEW_FOR_TESTS}"
                     ${case})
    set_tests_properties(test_cli_outputs.${case} PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 300
                                                             SKIP_RETURN_CODE 77)
  endforeach()
  add_test(NAME test_shipped_agents COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_shipped_agents.sh $<TARGET_FILE:brio_cli>)
  set_tests_properties(test_shipped_agents PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 300)
  foreach(mode shards mpi)
    add_test(NAME test_sweep_${mode}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_cluster.sh $<TARGET_FILE:brio_cli> ${mode}
                     ${BRIO_MPI_BUILT})
    set_tests_properties(test_sweep_${mode} PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 600 SKIP_RETURN_CODE 77)
  endforeach()
endif()

# the house rules (scripts/check-code-rules.sh): function size, the one thread pool, the seam, no scratch paths;
# labelled static, so that the sanitizer builds do not run it again
add_test(NAME test_code_rules COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-code-rules.sh ${CMAKE_BINARY_DIR})
set_tests_properties(test_code_rules PROPERTIES LABELS static TIMEOUT 900 COST 60)

# each library, built alone and installed, serves a project that only calls find_package
add_test(NAME test_brio_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.sh ${PROJECT_SOURCE_DIR}/libbrio
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer/brio)
set_tests_properties(test_brio_consumer PROPERTIES TIMEOUT 600 COST 45)

# libqcon tests link qcon alone (never brio); the examples folder holds their shared environments
function(qcon_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE qcon::qcon)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  brio_enable_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endfunction()

qcon_add_test(test_net)
# white-box: the net kernels' two widths compared
target_include_directories(test_net PRIVATE ${PROJECT_SOURCE_DIR}/libqcon/src)
qcon_add_test(test_qlearning)
qcon_add_test(test_committee)
qcon_add_test(test_agent_file)

add_test(NAME test_qcon_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.sh ${PROJECT_SOURCE_DIR}/libqcon
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer/qcon)
set_tests_properties(test_qcon_consumer PROPERTIES TIMEOUT 600 COST 35)

# the viewer's tests, where brio-view is built
if(TARGET brio_view_core)
  add_executable(test_view_model test_view_model.cpp)
  target_link_libraries(test_view_model PRIVATE brio_view_core)
  brio_enable_warnings(test_view_model)
  add_test(NAME test_view_model COMMAND test_view_model ${CMAKE_CURRENT_SOURCE_DIR}/data/edited.maze)
  set_tests_properties(test_view_model PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 120)
endif()
if(TARGET brio_view_core)
  add_executable(test_view_render test_view_render.cpp)
  target_link_libraries(test_view_render PRIVATE brio_view_core)
  brio_enable_warnings(test_view_render)
  add_test(NAME test_view_render COMMAND test_view_render)
  set_tests_properties(test_view_render PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 120)
endif()
if(TARGET brio_view_core)
  add_test(NAME test_view_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_view_cli.sh $<TARGET_FILE:brio_view> $<TARGET_FILE:brio_cli>)
  set_tests_properties(test_view_cli PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 600 COST 40)
  add_test(NAME test_view_window COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_view_window.sh $<TARGET_FILE:brio_view>)
  set_tests_properties(test_view_window PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 300)
endif()
