# --- GL loader, generated at build time by glad 2 (loads through the current context) ----------
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --api gl:core=3.3 --reproducible --out-path ${GLAD_DIR} c
  COMMENT "Generating the GL 3.3 core loader with glad"
  VERBATIM)
add_library(phong_glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(phong_glad SYSTEM PUBLIC ${GLAD_DIR}/include)
set_target_properties(phong_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- scene + assets + CPU reference: no GL -------------------------------------------------------
add_library(phong_core STATIC
  util/paths.cpp
  util/text.cpp
  scene/scene.cpp
  scene/scene_json.cpp
  scene/scene_validate.cpp
  scene/scene_write.cpp
  scene/default_view.cpp
  assets/image.cpp
  assets/image_diff.cpp
  assets/mipmaps.cpp
  assets/gltf_loader.cpp
  assets/gltf_prescan.cpp
  assets/gltf_validate.cpp
  assets/gltf_validate_nodes.cpp
  assets/gltf_accessors.cpp
  assets/gltf_scene_walk.cpp
  assets/gltf_images.cpp
  assets/gltf_element_names.cpp
  shading/phong_reference.cpp)
target_include_directories(phong_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phong_core
  PUBLIC glm::glm phong_warnings
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json PkgConfig::STB ZLIB::ZLIB)

# --- renderer: draws into whatever context is current -------------------------------------------
add_library(phong_render STATIC
  render/gl_check.cpp
  render/shader_program.cpp
  render/gpu_model.cpp
  render/phong_uniforms.cpp
  render/renderer.cpp
  render/read_pixels.cpp)
target_link_libraries(phong_render PUBLIC phong_core phong_glad)

# --- platform: OSMesa (headless) ----------------------------------------------------------------
add_library(phong_osmesa STATIC platform/osmesa_context.cpp)
target_link_libraries(phong_osmesa PUBLIC phong_render PkgConfig::OSMESA)

# --- the program ---------------------------------------------------------------------------------
add_library(phong_app STATIC
  app/cli.cpp
  app/headless.cpp
  app/load_input.cpp
  app/render_command.cpp
  app/compare_command.cpp)
target_link_libraries(phong_app PUBLIC phong_osmesa)
target_compile_definitions(phong_app PRIVATE PHONG_VERSION="${PROJECT_VERSION}")

add_executable(phong-demo app/main.cpp)
# phong_app's dispatcher calls runView, defined by the viewer (or the stub): app first.
target_link_libraries(phong-demo PRIVATE phong_app)
if(PHONG_BUILD_VIEWER)
  add_subdirectory(viewer)
  target_link_libraries(phong-demo PRIVATE phong_viewer)
else()
  target_sources(phong-demo PRIVATE app/view_stub.cpp)
endif()

# `cmake --install`: the program in bin/, its data where dataDirectory() looks (../share/phong-demo).
include(GNUInstallDirs)
install(TARGETS phong-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/shaders ${CMAKE_SOURCE_DIR}/assets
        DESTINATION ${CMAKE_INSTALL_DATADIR}/phong-demo)
