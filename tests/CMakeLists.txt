# plain test executables run by ctest; the data folder is the source tree's
set(BRIO_TEST_ENV "BRIO_DATA_DIR=${PROJECT_SOURCE_DIR}/libbrio/data")

function(brio_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE brio::brio)
  brio_enable_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${BRIO_TEST_ENV}" TIMEOUT 300)
endfunction()

brio_add_test(test_physics)
