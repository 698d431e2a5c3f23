# the Python module brio (docs/python.md): the native part _brio (pybind11 over the learning layer) and the package's
# Python files, laid out under <build>/python/brio so that the tests import it from the build tree.
# BRIO_PYTHON: AUTO builds it when Python's development files, NumPy and pybind11 are found; ON requires them (CI);
# OFF skips it. Debian's /usr/bin/python3 is preferred (its NumPy is the one scripts/setup-debian.sh installs);
# -DPython3_EXECUTABLE=... picks another.
set(BRIO_PYTHON AUTO CACHE STRING "Build the Python module: AUTO (when found), ON (required) or OFF")
set_property(CACHE BRIO_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(BRIO_PYTHON_BUILT OFF PARENT_SCOPE)
if(BRIO_PYTHON STREQUAL "OFF")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy QUIET)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT (Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND))
  set(missing "")
  if(NOT Python3_FOUND)
    string(APPEND missing " python3-dev")
  endif()
  if(NOT Python3_NumPy_FOUND)
    string(APPEND missing " python3-numpy")
  endif()
  if(NOT pybind11_FOUND)
    string(APPEND missing " pybind11-dev")
  endif()
  if(BRIO_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "BRIO_PYTHON=ON but the Python module's packages are missing:${missing}")
  endif()
  message(STATUS "Python module: not built (install${missing})")
  return()
endif()
message(STATUS "Python module: built for ${Python3_EXECUTABLE} ${Python3_VERSION}, NumPy ${Python3_NumPy_VERSION}")

set(BRIO_PYTHON_PACKAGE_DIR "${CMAKE_BINARY_DIR}/python/brio")
pybind11_add_module(brio_python MODULE brio_module.cpp)
set_target_properties(brio_python PROPERTIES OUTPUT_NAME _brio LIBRARY_OUTPUT_DIRECTORY "${BRIO_PYTHON_PACKAGE_DIR}")
target_link_libraries(brio_python PRIVATE brio_learning)
# render_mode="rgb_array" through the offscreen renderer where the viewer's folder built it
if(TARGET brio_render)
  target_link_libraries(brio_python PRIVATE brio_render)
  target_compile_definitions(brio_python PRIVATE BRIO_PYTHON_RENDER=1)
else()
  message(STATUS "Python module: without rendering (the offscreen renderer needs libgl-dev libegl-dev libfreetype-dev)")
endif()
brio_enable_warnings(brio_python)

# the package's Python files beside the native part, copied on every build
file(GLOB BRIO_PYTHON_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/brio/*.py")
add_custom_target(brio_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory "${BRIO_PYTHON_PACKAGE_DIR}"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${BRIO_PYTHON_FILES} "${BRIO_PYTHON_PACKAGE_DIR}"
  COMMENT "Python package files to ${BRIO_PYTHON_PACKAGE_DIR}")
add_dependencies(brio_python brio_python_files)

# installed into the prefix's site folder of that Python (Debian: <prefix>/lib/python3.X/dist-packages, on
# Debian's sys.path for the prefix /usr/local)
set(BRIO_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where the Python package brio is installed, relative to the prefix")
install(TARGETS brio_python LIBRARY DESTINATION "${BRIO_PYTHON_INSTALL_DIR}/brio")
install(FILES ${BRIO_PYTHON_FILES} DESTINATION "${BRIO_PYTHON_INSTALL_DIR}/brio")

set(BRIO_PYTHON_BUILT ON PARENT_SCOPE)
set(BRIO_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" PARENT_SCOPE)
set(BRIO_PYTHON_PATH "${CMAKE_BINARY_DIR}/python" PARENT_SCOPE)
