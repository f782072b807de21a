# The web edition (docs/web.md): the renderer, scenes, glTF, lessons and the viewer's keyboard
# compiled to WebAssembly by Debian's emscripten, drawing into a WebGL 2 canvas. Configured by
# scripts/web.sh (emcmake cmake -S . -B build-web); the top-level CMakeLists.txt comes here alone
# when the compiler is emscripten's.
#
# Header-only libraries each get an include folder of their own (never all of /usr/include,
# whose glibc headers break the wasm build): links to Debian's headers, made at configure time.
set(PHONG_WEB_HEADERS ${CMAKE_BINARY_DIR}/web-include)
file(MAKE_DIRECTORY ${PHONG_WEB_HEADERS})
foreach(link glm nlohmann tiny_gltf.h stb)
  if(link STREQUAL "stb")
    set(target /usr/include/stb)
  else()
    set(target /usr/include/${link})
  endif()
  if(NOT EXISTS ${target})
    message(FATAL_ERROR "${target} not found: scripts/install-deps.sh installs the headers")
  endif()
  file(CREATE_LINK ${target} ${PHONG_WEB_HEADERS}/${link} SYMBOLIC)
endforeach()

set(SRC ${CMAKE_SOURCE_DIR}/src)
# What the site runs: the layers below the viewer, and the viewer's window-free parts (its
# state, keyboard, commands and scene view), each file the desktop build compiles too.
set(PHONG_WEB_SOURCES
  ${SRC}/util/files.cpp ${SRC}/util/memory.cpp ${SRC}/util/paths.cpp ${SRC}/util/text.cpp
  ${SRC}/util/source_text.cpp
  ${SRC}/scene/scene.cpp ${SRC}/scene/lighting_model.cpp ${SRC}/scene/scene_json.cpp
  ${SRC}/scene/scene_validate.cpp ${SRC}/scene/parameter_ranges.cpp ${SRC}/scene/scene_write.cpp
  ${SRC}/scene/strict_json.cpp ${SRC}/scene/scene_overrides.cpp ${SRC}/scene/animation.cpp
  ${SRC}/scene/default_view.cpp ${SRC}/scene/lesson.cpp ${SRC}/scene/variants.cpp
  ${SRC}/scene/code_excerpt.cpp
  ${SRC}/image/image.cpp ${SRC}/image/image_format.cpp ${SRC}/image/image_decode_web.cpp
  ${SRC}/image/image_diff.cpp ${SRC}/image/grid_layout.cpp
  ${SRC}/gltf/gltf_loader.cpp ${SRC}/gltf/gltf_document_shape.cpp ${SRC}/gltf/gltf_not_drawn.cpp
  ${SRC}/gltf/gltf_prescan.cpp ${SRC}/gltf/gltf_validate.cpp ${SRC}/gltf/gltf_validate_nodes.cpp
  ${SRC}/gltf/gltf_accessors.cpp ${SRC}/gltf/gltf_scene_walk.cpp ${SRC}/gltf/gltf_images.cpp
  ${SRC}/gltf/gltf_lights.cpp ${SRC}/gltf/gltf_element_names.cpp ${SRC}/gltf/mipmaps.cpp
  ${SRC}/shading/phong_reference.cpp ${SRC}/shading/false_colour.cpp
  ${SRC}/shading/difference_map.cpp
  ${SRC}/text/ui_font.cpp ${SRC}/text/burned_text.cpp ${SRC}/text/code_view.cpp
  ${SRC}/load/load_input.cpp ${SRC}/load/model_lights.cpp
  ${SRC}/glsl/glsl_tokens.cpp ${SRC}/glsl/glsl_pattern.cpp ${SRC}/glsl/mistake_catalogue.cpp
  ${SRC}/gl/gl.cpp ${SRC}/gl/framebuffer.cpp ${SRC}/gl/read_pixels.cpp ${SRC}/gl/static_buffer.cpp
  ${SRC}/render/shader_program.cpp ${SRC}/render/gpu_model.cpp ${SRC}/render/phong_uniforms.cpp
  ${SRC}/render/renderer.cpp
  ${SRC}/slide/slide.cpp ${SRC}/slide/slide_layout.cpp ${SRC}/slide/lesson_slides.cpp
  ${SRC}/viewer/camera_control.cpp ${SRC}/viewer/commands.cpp ${SRC}/viewer/key_bindings.cpp
  ${SRC}/viewer/scene_edit.cpp ${SRC}/viewer/viewer_state.cpp ${SRC}/viewer/scene_history.cpp
  ${SRC}/viewer/gizmo_geometry.cpp ${SRC}/viewer/view_regions.cpp ${SRC}/viewer/frame_capture.cpp
  ${SRC}/viewer/scene_view.cpp ${SRC}/viewer/document.cpp
  ${SRC}/viewer/viewer_options.cpp
  ${SRC}/web/web_app.cpp ${SRC}/web/web_keys.cpp ${SRC}/web/web_api.cpp
  ${SRC}/web/third_party_implementations.cpp)

add_executable(phong-web ${PHONG_WEB_SOURCES})
target_include_directories(phong-web PRIVATE ${SRC})
target_include_directories(phong-web SYSTEM PRIVATE ${PHONG_WEB_HEADERS} ${PHONG_WEB_HEADERS}/stb)
target_compile_options(phong-web PRIVATE -Wall -Wextra $<$<BOOL:${PHONG_WERROR}>:-Werror>)
# tinygltf's class differs with its options: every file sees the ones its implementation has
# (src/web/third_party_implementations.cpp).
target_compile_definitions(phong-web PRIVATE PHONG_SOURCE_DIR="/phong" GLFW_INCLUDE_NONE
  TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_INCLUDE_STB_IMAGE
  TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE)

# The site's files in the module's own file system, under /phong as PHONG_SOURCE_DIR says: the
# shaders, scenes, lessons and models, the report's code the lessons quote, the handout's
# starter, and the font the slide's layout measures labels with.
set(PHONG_WEB_FONT /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
set(PHONG_WEB_DATA
  "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/shaders@/phong/shaders"
  "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/assets/scenes@/phong/assets/scenes"
  "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/assets/lessons@/phong/assets/lessons"
  "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/assets/models@/phong/assets/models"
  "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/assets/kit@/phong/assets/kit"
  "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/assets/report@/phong/assets/report"
  "SHELL:--preload-file ${PHONG_WEB_FONT}@${PHONG_WEB_FONT}")
# The test suite's site (tests/web/) also holds the frame suite's scenes, which it draws.
option(PHONG_WEB_TEST_SCENES "Add tests/frames/scenes to the site" OFF)
if(PHONG_WEB_TEST_SCENES)
  list(APPEND PHONG_WEB_DATA
       "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/tests/frames/scenes@/phong/tests/frames/scenes")
endif()
target_link_options(phong-web PRIVATE
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1 -sMODULARIZE=1
  -sEXPORT_NAME=createPhongModule -sENVIRONMENT=web -sDISABLE_EXCEPTION_CATCHING=0
  -sEXPORTED_RUNTIME_METHODS=[ccall,cwrap,UTF8ToString,FS] ${PHONG_WEB_DATA})
target_compile_options(phong-web PRIVATE -fexceptions)
target_link_options(phong-web PRIVATE -fexceptions)
set_target_properties(phong-web PROPERTIES SUFFIX ".js")
