# The GLFW + ImGui viewer (issue 3): `phong-demo view`. Linked into phong-demo after phong_app,
# which calls phong::runView (defined in viewer_main.cpp).
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # Requires: stb, whose -lstb it adds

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
  ../platform/input_events.cpp
  ../platform/glfw_window.cpp
  camera_control.cpp
  curves.cpp
  frame_capture.cpp
  frame_stats.cpp
  gizmo_geometry.cpp
  gizmos.cpp
  imgui_layer.cpp
  input.cpp
  overlay_cache.cpp
  panel.cpp
  scene_edit.cpp
  shader_watch.cpp
  viewer_app.cpp
  viewer_main.cpp
  viewer_options.cpp)
target_link_libraries(phong_viewer PUBLIC phong_app phong_render phong_imgui_backends glfw)
# glad's header comes first where GL is used; GLFW must not pull in <GL/gl.h> as well.
target_compile_definitions(phong_viewer PUBLIC GLFW_INCLUDE_NONE)

# phong_app's dispatcher (app/cli.cpp) calls runView, which this library defines: a cycle of two
# static libraries, which CMake resolves by repeating them on link lines. Without it, a binary
# that pulls cli.cpp in only through this library (a test of the view options) misses runView.
target_link_libraries(phong_app INTERFACE phong_viewer)
