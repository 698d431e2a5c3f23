# plain test executables run by ctest; the data folder is the source tree's. COST (seconds alone, here) starts the
# long tests first under ctest -j, for a fresh build has no timings of its own
set(BRIO_TEST_ENV "BRIO_DATA_DIR=${PROJECT_SOURCE_DIR}/libbrio/data")

# the names of file's cases, each the first group of a line matching pattern, into out; read at configure
# time, and a change to the file configures again
function(brio_case_names out file pattern)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(STRINGS ${file} lines REGEX "${pattern}")
  if(NOT lines)
    message(FATAL_ERROR "${file} has no test case")
  endif()
  set(names "")
  foreach(line ${lines})
    string(REGEX REPLACE "${pattern}.*" "\\1" name "${line}")
    list(APPEND names ${name})
  endforeach()
  set(${out} ${names} PARENT_SCOPE)
endfunction()

# every TEST_CASE(NAME) of source as a ctest of its own, PREFIX.NAME, running `EXECUTABLE --case NAME ARGS...`
# (tests/check.hpp)
function(brio_add_cases prefix executable source)
  brio_case_names(cases ${source} "^TEST_CASE\\(([a-z0-9_]+)\\)")
  foreach(case ${cases})
    add_test(NAME ${prefix}.${case} COMMAND ${executable} --case ${case} ${ARGN})
    set_tests_properties(${prefix}.${case} PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 300)
  endforeach()
endfunction()

# every case_NAME() of a shell test as a ctest of its own, PREFIX.NAME, running `bash script ARGS... NAME` (the
# case is the script's last argument; run_case in cli_expect.sh)
function(brio_add_shell_cases prefix script)
  brio_case_names(cases ${script} "^case_([a-z0-9_]+)\\(\\)")
  foreach(case ${cases})
    add_test(NAME ${prefix}.${case} COMMAND bash ${script} ${ARGN} ${case})
    set_tests_properties(${prefix}.${case} PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 600 SKIP_RETURN_CODE 77)
  endforeach()
endfunction()

function(brio_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE brio::brio)
  brio_enable_warnings(${name})
  brio_add_cases(${name} ${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
endfunction()

brio_add_test(test_physics)
# the same tests under the fixed 1 ms step (the default is the adaptive scheme, checked against this one)
brio_add_cases(test_physics_fixed test_physics ${CMAKE_CURRENT_SOURCE_DIR}/test_physics.cpp 0.001 0)
# the adaptive steps against the fixed one
brio_add_test(test_adaptive_steps)
brio_add_test(test_maze_format)
brio_add_test(test_board_mechanism)
brio_add_test(test_learning_task)
brio_add_test(test_board_task)
brio_add_test(test_area_starts)
brio_add_test(test_maze_areas)
target_compile_definitions(test_learning_task PRIVATE BRIO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_compile_definitions(test_area_starts PRIVATE BRIO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

if(BRIO_BUILD_APPS)
  brio_add_shell_cases(test_cli ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:brio_cli>)
  # the long ones first under ctest -j (a fresh build has no timings of its own)
  set_tests_properties(test_cli.thesis_learner_and_eval test_cli.lasting_learner test_cli.areas_learn
                       PROPERTIES COST 100)
  brio_add_shell_cases(test_cli_board ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_board.sh $<TARGET_FILE:brio_cli>)
  brio_add_shell_cases(test_committee_threads ${CMAKE_CURRENT_SOURCE_DIR}/test_committee_threads.sh
                       $<TARGET_FILE:brio_cli>)
  # the default set of each kind of task: values read back, a flag changes only its own, help and evidence agree
  add_executable(test_default_sets test_default_sets.cpp)
  target_link_libraries(test_default_sets PRIVATE brio_learning)
  target_compile_definitions(test_default_sets PRIVATE BRIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  brio_enable_warnings(test_default_sets)
  brio_add_cases(test_default_sets test_default_sets ${CMAKE_CURRENT_SOURCE_DIR}/test_default_sets.cpp)
  # whole-board play: shortcuts are not goals, the areas' times add up to the time to the goal
  add_executable(test_board_play test_board_play.cpp)
  target_link_libraries(test_board_play PRIVATE brio_learning)
  target_compile_definitions(test_board_play PRIVATE BRIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  brio_enable_warnings(test_board_play)
  brio_add_cases(test_board_play test_board_play ${CMAKE_CURRENT_SOURCE_DIR}/test_board_play.cpp)
  # the flat learner's whole-board task: the progress reward, the scaled observation, the board task's record
  add_executable(test_whole_board test_whole_board.cpp)
  target_link_libraries(test_whole_board PRIVATE brio_learning)
  brio_enable_warnings(test_whole_board)
  brio_add_cases(test_whole_board test_whole_board ${CMAKE_CURRENT_SOURCE_DIR}/test_whole_board.cpp)
  # a task record's values keep their flags', the URDF's and the physics' bounds behind a valid checksum
  add_executable(test_task_record test_task_record.cpp)
  target_link_libraries(test_task_record PRIVATE brio_learning)
  brio_enable_warnings(test_task_record)
  brio_add_cases(test_task_record test_task_record ${CMAKE_CURRENT_SOURCE_DIR}/test_task_record.cpp)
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
  brio_add_cases(test_fuzz_parsers test_fuzz_parsers ${CMAKE_CURRENT_SOURCE_DIR}/test_fuzz_parsers.cpp)
  # a training run killed with SIGKILL and resumed from its checkpoint ends byte for byte as one never killed
  brio_add_shell_cases(test_train_resume ${CMAKE_CURRENT_SOURCE_DIR}/test_train_resume.sh $<TARGET_FILE:brio_cli>)
  # test_cli_outputs.gnuplot_text and the like; brio-view's cases skip (77) where it is not built
  set(BRIO_VIEW_FOR_TESTS "none")
  if(TARGET brio_view)
    set(BRIO_VIEW_FOR_TESTS $<TARGET_FILE:brio_view>)
  endif()
  brio_add_shell_cases(test_cli_outputs ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_outputs.sh $<TARGET_FILE:brio_cli>
                       ${BRIO_VIEW_FOR_TESTS})
  # one case per shipped committee, named by its file's stem in agents.json
  brio_case_names(agents ${PROJECT_SOURCE_DIR}/apps/agents/agents.json "^ *\"file\": \"([a-z0-9_]+)\\.committee\"")
  foreach(agent ${agents})
    add_test(NAME test_shipped_agents.${agent}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_shipped_agents.sh $<TARGET_FILE:brio_cli> ${agent})
    set_tests_properties(test_shipped_agents.${agent} PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 300)
  endforeach()
  # a disk that fills up: a preloaded library makes writes under one folder fail with ENOSPC after a budget
  enable_language(C)
  add_library(brio_test_full_disk MODULE full_disk.c)
  target_link_libraries(brio_test_full_disk PRIVATE ${CMAKE_DL_LIBS})
  brio_add_shell_cases(test_full_disk ${CMAKE_CURRENT_SOURCE_DIR}/test_full_disk.sh $<TARGET_FILE:brio_cli>
                       $<TARGET_FILE:brio_test_full_disk>)
  # the hostile run (scripts/hostile-run.sh): mutated files, hostile values and colliding outputs, all refused or
  # accepted, none crashing, hanging or losing data
  set(BRIO_VIEW_FOR_HOSTILE_RUN "none")
  if(TARGET brio_view)
    set(BRIO_VIEW_FOR_HOSTILE_RUN $<TARGET_FILE:brio_view>)
  endif()
  add_test(NAME test_hostile_run COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/hostile-run.sh --brio $<TARGET_FILE:brio_cli>
                                         --view ${BRIO_VIEW_FOR_HOSTILE_RUN} --per-kind 40 --budget 240)
  set_tests_properties(test_hostile_run PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 300)
  # the mpi_ cases skip (77) where mpirun or an MPI build is missing
  brio_add_shell_cases(test_sweep_cluster ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_cluster.sh $<TARGET_FILE:brio_cli>
                       ${BRIO_MPI_BUILT})
endif()

# the examples show what they say
if(BRIO_BUILD_EXAMPLES)
  brio_add_shell_cases(test_examples ${CMAKE_CURRENT_SOURCE_DIR}/test_examples.sh $<TARGET_FILE_DIR:roll_on_classic>)
endif()

# the Python module (docs/python.md): every test_NAME of a tests/python file as a ctest case, PREFIX.NAME, run by the
# Python the module was built for, importing it from the build tree; the Gymnasium test with its stand-in module
if(BRIO_PYTHON_BUILT)
  function(brio_add_python_cases prefix file pythonpath)
    brio_case_names(cases ${file} "^def test_([a-z0-9_]+)\\(\\)")
    foreach(case ${cases})
      add_test(NAME ${prefix}.${case} COMMAND ${BRIO_PYTHON_EXECUTABLE} ${file} --case ${case})
      set_tests_properties(${prefix}.${case} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 ENVIRONMENT
        "${BRIO_TEST_ENV};PYTHONPATH=${pythonpath};BRIO_CLI=$<TARGET_FILE:brio_cli>;PYTHONDONTWRITEBYTECODE=1")
    endforeach()
  endfunction()
  set(python_tests ${CMAKE_CURRENT_SOURCE_DIR}/python)
  foreach(name envs vector agents bad_input training examples)
    brio_add_python_cases(test_python_${name} ${python_tests}/test_python_${name}.py "${BRIO_PYTHON_PATH}:${python_tests}")
  endforeach()
  brio_add_python_cases(test_python_gymnasium ${python_tests}/test_python_gymnasium.py
                        "${python_tests}/stub:${BRIO_PYTHON_PATH}:${python_tests}")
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
  brio_add_cases(${name} ${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
endfunction()

qcon_add_test(test_net)
# white-box: the net kernels' two widths compared
target_include_directories(test_net PRIVATE ${PROJECT_SOURCE_DIR}/libqcon/src)
qcon_add_test(test_qlearning)
qcon_add_test(test_exploration)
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
  brio_add_cases(test_view_model test_view_model ${CMAKE_CURRENT_SOURCE_DIR}/test_view_model.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/edited.maze)
endif()
if(TARGET brio_view_core)
  add_executable(test_view_render test_view_render.cpp)
  target_link_libraries(test_view_render PRIVATE brio_view_core)
  brio_enable_warnings(test_view_render)
  brio_add_cases(test_view_render test_view_render ${CMAKE_CURRENT_SOURCE_DIR}/test_view_render.cpp)
endif()
if(TARGET brio_view_core)
  brio_add_shell_cases(test_view_cli ${CMAKE_CURRENT_SOURCE_DIR}/test_view_cli.sh $<TARGET_FILE:brio_view>
                       $<TARGET_FILE:brio_cli>)
  brio_add_shell_cases(test_view_window ${CMAKE_CURRENT_SOURCE_DIR}/test_view_window.sh $<TARGET_FILE:brio_view>)
endif()
