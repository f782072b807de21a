# The GLFW + ImGui viewer: `phong-demo view` (app/view_command.cpp calls runViewer).
# PkgConfig::IMGUI is found in src/CMakeLists.txt (headless text uses its font atlas too).

# Debian's libimgui-dev ships the GLFW and OpenGL 3 backends as sources: built from there, not
# copied into the repo. The OpenGL 3 backend reaches GL through glad like the rest of the
# program (its own gl3w loader would dlopen libGL behind glad's back).
set(PHONG_IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends
    CACHE PATH "Folder holding imgui_impl_glfw.cpp and imgui_impl_opengl3.cpp")
foreach(backend imgui_impl_glfw.cpp imgui_impl_opengl3.cpp)
  if(NOT EXISTS ${PHONG_IMGUI_BACKENDS_DIR}/${backend})
    message(FATAL_ERROR "${PHONG_IMGUI_BACKENDS_DIR}/${backend} not found (install libimgui-dev)")
  endif()
endforeach()
add_library(phong_imgui_backends STATIC
  ${PHONG_IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
  ${PHONG_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
target_include_directories(phong_imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends)
target_link_libraries(phong_imgui_backends PUBLIC PkgConfig::IMGUI glfw phong_glad)
set_source_files_properties(${PHONG_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp PROPERTIES
  COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  COMPILE_OPTIONS "-include;glad/gl.h")
target_compile_options(phong_imgui_backends PRIVATE -w)  # third-party code: not ours to warn on

add_library(phong_viewer STATIC
  # viewer/ itself; the window-free part, shared with the web edition, from src/sources.cmake
  curves.cpp
  frame_stats.cpp
  gizmos.cpp
  imgui_layer.cpp
  overlay_cache.cpp
  panel.cpp
  panel_sections.cpp
  shader_watch.cpp
  shader_trial.cpp
  viewer_app.cpp
  viewer_events.cpp
  viewer_frame.cpp
  slide_chrome.cpp
  viewer_main.cpp
  lobe_plot.cpp
  lesson_overlay.cpp
  pixel_inspector.cpp
  pixel_panel.cpp
  plot.cpp
  redraw_schedule.cpp
  inspector_view.cpp
  viewer_benchmark.cpp)
list(TRANSFORM PHONG_VIEWER_CORE_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/src/ OUTPUT_VARIABLE viewer_core)
target_sources(phong_viewer PRIVATE ${viewer_core})
target_link_libraries(phong_viewer
  PUBLIC phong_slide phong_render phong_platform phong_load phong_text phong_shading phong_process
         phong_imgui_backends)
