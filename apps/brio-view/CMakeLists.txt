find_package(OpenGL COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 QUIET)
find_package(Freetype QUIET)
find_package(PNG QUIET)
if(NOT (OpenGL_OpenGL_FOUND AND OpenGL_EGL_FOUND AND Freetype_FOUND))
  message(STATUS "brio-view and the offscreen renderer: not built (need OpenGL with EGL and FreeType; Debian: "
                 "libgl-dev libegl-dev libfreetype-dev)")
  return()
endif()

# the offscreen renderer: scene, camera, rendering, offscreen context, frames of a simulation; libbrio and OpenGL
# only (no window, no learning layer), position-independent for the Python module's render()
add_library(brio_render STATIC
  camera.cpp
  scene_mesh.cpp
  font_atlas.cpp
  gl_renderer.cpp
  offscreen_context.cpp
  board_frames.cpp)
target_include_directories(brio_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brio_render PUBLIC brio::brio OpenGL::OpenGL OpenGL::EGL Freetype::Freetype)
set_target_properties(brio_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
brio_enable_warnings(brio_render)

if(NOT (glfw3_FOUND AND PNG_FOUND))
  message(STATUS "brio-view: not built (needs GLFW 3.3 and libpng; Debian: libglfw3-dev libpng-dev)")
  return()
endif()

# everything but the window: images, episodes, the editor's model, the offscreen program, over the renderer
add_library(brio_view_core STATIC
  png_file.cpp
  episodes.cpp
  frame_sources.cpp
  view_session.cpp
  video_writer.cpp
  maze_editor.cpp
  offscreen_app.cpp)
target_include_directories(brio_view_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brio_view_core PUBLIC brio_render brio_learning PNG::PNG)
brio_enable_warnings(brio_view_core)

add_executable(brio_view main.cpp window_app.cpp)
set_target_properties(brio_view PROPERTIES OUTPUT_NAME brio-view)
target_link_libraries(brio_view PRIVATE brio_view_core glfw CLI11::CLI11)
brio_enable_warnings(brio_view)
install(TARGETS brio_view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
