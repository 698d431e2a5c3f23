# libqcon's own build settings, so that the folder builds alone: its version (libqcon/VERSION, kept equal to the
# project's VERSION by the top-level build) and qcon_enable_warnings(TARGET).
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/../VERSION" QCON_VERSION_TEXT LIMIT_COUNT 1)
string(STRIP "${QCON_VERSION_TEXT}" QCON_VERSION_TEXT)
option(BRIO_WERROR "Treat compiler warnings as errors" OFF)
function(qcon_enable_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
    if(BRIO_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()
