# libbrio's own build settings, so that the folder builds alone: its version (libbrio/VERSION, kept equal to the
# project's VERSION by the top-level build) and brio_enable_warnings(TARGET), the warning set
# the whole project uses (the top-level build's apps, tests and benchmarks too).
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/../VERSION" BRIO_VERSION_TEXT LIMIT_COUNT 1)
string(STRIP "${BRIO_VERSION_TEXT}" BRIO_VERSION_TEXT)
option(BRIO_WERROR "Treat compiler warnings as errors" OFF)
function(brio_enable_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
    if(BRIO_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()
