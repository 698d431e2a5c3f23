# benchmarks: not tests; their numbers go to docs/benchmarks.md
find_package(PkgConfig REQUIRED)
pkg_check_modules(BENCH_ODE REQUIRED IMPORTED_TARGET ode)
add_executable(bench_physics bench_physics.cpp)
target_link_libraries(bench_physics PRIVATE brio::brio PkgConfig::BENCH_ODE)
brio_enable_warnings(bench_physics)

add_executable(bench_qcon bench_qcon.cpp)
target_link_libraries(bench_qcon PRIVATE qcon::qcon)
target_include_directories(bench_qcon PRIVATE ${PROJECT_SOURCE_DIR}/libqcon/src)
brio_enable_warnings(bench_qcon)

if(TARGET brio_view_core)
  add_executable(bench_view bench_view.cpp)
  target_link_libraries(bench_view PRIVATE brio_view_core)
  brio_enable_warnings(bench_view)
endif()

if(TARGET brio_learning)
  add_executable(bench_env bench_env.cpp)
  target_link_libraries(bench_env PRIVATE brio_learning)
  brio_enable_warnings(bench_env)
endif()
