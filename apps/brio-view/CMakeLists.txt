find_package(OpenGL COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 QUIET)
find_package(Freetype QUIET)
find_package(PNG QUIET)
if(NOT (OpenGL_OpenGL_FOUND AND OpenGL_EGL_FOUND AND glfw3_FOUND AND Freetype_FOUND AND PNG_FOUND))
  message(STATUS "brio-view: not built (needs OpenGL with EGL, GLFW 3.3, FreeType and libpng; Debian: "
                 "libgl-dev libegl-dev libglfw3-dev libfreetype-dev libpng-dev)")
  return()
endif()

# everything but the window: scene, camera, rendering, offscreen context, images, episodes, the editor's model
add_library(brio_view_core STATIC
  camera.cpp
  scene_mesh.cpp
  font_atlas.cpp
  gl_renderer.cpp
  offscreen_context.cpp
  png_file.cpp
  episodes.cpp
  frame_sources.cpp
  view_session.cpp
  video_writer.cpp
  maze_editor.cpp
  offscreen_app.cpp)
target_include_directories(brio_view_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brio_view_core PUBLIC brio_learning OpenGL::OpenGL OpenGL::EGL Freetype::Freetype
                                            PNG::PNG)
brio_enable_warnings(brio_view_core)

add_executable(brio_view main.cpp window_app.cpp)
set_target_properties(brio_view PROPERTIES OUTPUT_NAME brio-view)
target_link_libraries(brio_view PRIVATE brio_view_core glfw CLI11::CLI11)
brio_enable_warnings(brio_view)
install(TARGETS brio_view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
