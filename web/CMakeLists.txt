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
# state, keyboard, commands and scene view): the lists the desktop build compiles too.
include(${SRC}/sources.cmake)
set(PHONG_WEB_SOURCES
  ${PHONG_UTIL_SOURCES} ${PHONG_SCENE_SOURCES} ${PHONG_IMAGE_SOURCES} image/image_decode_web.cpp
  ${PHONG_GLTF_SOURCES} ${PHONG_SHADING_SOURCES} ${PHONG_TEXT_SOURCES} ${PHONG_LOAD_SOURCES}
  ${PHONG_GLSL_SOURCES} ${PHONG_GL_SOURCES} ${PHONG_RENDER_SOURCES} ${PHONG_SLIDE_SOURCES}
  ${PHONG_VIEWER_CORE_SOURCES}
  web/web_app.cpp web/web_keys.cpp web/web_api.cpp web/third_party_implementations.cpp)
list(TRANSFORM PHONG_WEB_SOURCES PREPEND ${SRC}/)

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
