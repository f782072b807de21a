# One static library per folder; each links only the layers below it (tests/tree/layering_test.py
# checks both the #includes and these link lines):
#
#   app        web             the command line: parses, dispatches; the web edition
#                              (web/CMakeLists.txt builds it with emscripten's compiler)
#   grade                      grading: cases, diagnosis, reports, a class
#   headless   viewer          the two sessions, side by side
#   slide      process         a slide's layout and composition; the one child runner
#   render     platform        the renderer; where contexts come from
#   gl                         the GL base: loader, error check, move-only owners, readback
#   load                       a scene or model path → Scene + ModelData, the model's lights
#   shading    gltf   video    the CPU reference; glTF → meshes; the MP4 and GIF encoders
#              text            text drawn into images (captions, labels)
#              image           images: decoding, PNG, comparison (no GL)
#   scene                      the scene as plain data, its JSON (no GL)
#   util                       errors, paths, the one reader and the one writer
# The lists of source files this build shares with the web edition (web/CMakeLists.txt).
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)

find_package(CLI11 REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
# ImGui: the viewer's panel (the headless text is stb_truetype's, phong_text).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # Requires: stb, whose -lstb it adds
find_package(GIF REQUIRED)

add_library(phong_util STATIC ${PHONG_UTIL_SOURCES} util/interrupt.cpp)
target_include_directories(phong_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phong_util PUBLIC phong_warnings)

add_library(phong_scene STATIC ${PHONG_SCENE_SOURCES})
target_link_libraries(phong_scene PUBLIC phong_util glm::glm nlohmann_json::nlohmann_json)

add_library(phong_image STATIC ${PHONG_IMAGE_SOURCES} image/image_decode.cpp)
target_link_libraries(phong_image
  PUBLIC phong_util
  PRIVATE PkgConfig::STB ZLIB::ZLIB PkgConfig::SPNG PkgConfig::TURBOJPEG)


add_library(phong_gltf STATIC ${PHONG_GLTF_SOURCES})
target_link_libraries(phong_gltf
  PUBLIC phong_image glm::glm
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json PkgConfig::STB)

# The video encoders: phong_video opens them on first use (video/video_encoder.h), a module,
# since FFmpeg's libraries would otherwise load at every start of the program. Beside
# phong-demo in the build tree.
add_library(phong_video STATIC video/video_encoder.cpp)
target_link_libraries(phong_video PUBLIC phong_image PRIVATE ${CMAKE_DL_LIBS})
add_library(phong_encoders MODULE
  video/encoder_module.cpp video/mp4_encoder.cpp video/gif_encoder.cpp)
set_target_properties(phong_encoders PROPERTIES OUTPUT_NAME phong-encoders PREFIX ""
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_include_directories(phong_encoders PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phong_encoders PRIVATE phong_warnings glm::glm PkgConfig::FFMPEG GIF::GIF)

add_library(phong_shading STATIC ${PHONG_SHADING_SOURCES})
target_link_libraries(phong_shading PUBLIC phong_scene phong_image)

# Text drawn into images (captions, labels, the split view's halves), with stb_truetype.
add_library(phong_text STATIC ${PHONG_TEXT_SOURCES})
target_link_libraries(phong_text PUBLIC phong_image phong_shading glm::glm PRIVATE PkgConfig::STB)

add_library(phong_load STATIC ${PHONG_LOAD_SOURCES})
target_link_libraries(phong_load PUBLIC phong_scene phong_gltf phong_shading)

# --- GL: the loader, generated at build time by glad 2 (loads through the current context) ----
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --api gl:core=3.3 --reproducible --out-path ${GLAD_DIR} c
  COMMENT "Generating the GL 3.3 core loader with glad"
  VERBATIM)
add_library(phong_glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(phong_glad SYSTEM PUBLIC ${GLAD_DIR}/include)
set_target_properties(phong_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# GLSL read as tokens, and the mistake catalogue's edits over it: the grader's mistakes, and the
# ladder's rungs made from the solution by the same edits (shaders/mistakes.json, "models").
add_library(phong_glsl STATIC ${PHONG_GLSL_SOURCES})
target_link_libraries(phong_glsl PUBLIC phong_scene PRIVATE nlohmann_json::nlohmann_json)

add_library(phong_gl STATIC ${PHONG_GL_SOURCES})
target_link_libraries(phong_gl PUBLIC phong_glad phong_image)

add_library(phong_render STATIC ${PHONG_RENDER_SOURCES})
target_link_libraries(phong_render PUBLIC phong_gl phong_glsl phong_scene phong_gltf phong_shading)

# --- platforms: OSMesa (headless) and, with the viewer, the GLFW window --------------------------
# OSMesa's header only, where it is built (PHONG_OSMESA): the library is opened at run time
# (platform/osmesa_context.h). PHONG_HAVE_OSMESA is public: `--version` and the tests read it.
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
add_library(phong_platform STATIC
  platform/headless_context.cpp platform/egl_context.cpp platform/osmesa_context.cpp)
target_include_directories(phong_platform PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_definitions(phong_platform PUBLIC PHONG_HAVE_OSMESA=${PHONG_HAVE_OSMESA})
target_link_libraries(phong_platform PUBLIC phong_gl PkgConfig::EGL ${CMAKE_DL_LIBS})
if(PHONG_BUILD_VIEWER)
  find_package(glfw3 3.3 REQUIRED)
  target_sources(phong_platform PRIVATE platform/glfw_window.cpp platform/input_events.cpp)
  target_link_libraries(phong_platform PUBLIC glfw)
  # glad's header comes first where GL is used; GLFW must not pull in <GL/gl.h> as well.
  target_compile_definitions(phong_platform PUBLIC GLFW_INCLUDE_NONE)
endif()

# --- the slide: one type, one layout and one composition for render, sequences and the window --
add_library(phong_slide STATIC ${PHONG_SLIDE_SOURCES})
target_link_libraries(phong_slide PUBLIC phong_text phong_load phong_scene phong_shading phong_glsl)

# --- the sessions over the renderer ---------------------------------------------------------------
add_library(phong_headless STATIC
  headless/headless_renderer.cpp headless/render_job.cpp headless/sequence.cpp
  headless/inspect.cpp headless/cpu_map.cpp headless/slide_render.cpp headless/lesson_claims.cpp)
find_package(Threads REQUIRED)
target_link_libraries(phong_headless PUBLIC phong_slide phong_render phong_platform phong_load phong_text phong_video Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)

# Child processes: the one runner (a time and memory limit, a group of its own, dies with its
# parent), for the grader and the viewer's shader trial.
add_library(phong_process STATIC process/child_process.cpp)
target_link_libraries(phong_process PUBLIC phong_util)

# Grading: a student's shade() against the project's, the diagnosis, the reports, a class.
add_library(phong_grade STATIC
  grade/grade.cpp grade/submission.cpp grade/cases.cpp grade/diagnosis.cpp grade/format.cpp grade/mistake_matrix.cpp
  grade/report_html.cpp
  grade/kit_frames.cpp grade/mutants.cpp grade/mutant_frames.cpp grade/mutant_diagnosis.cpp grade/sweep.cpp grade/adequacy.cpp grade/variant_folder.cpp grade/sandbox.cpp grade/handout.cpp
  grade/class_run.cpp)
target_link_libraries(phong_grade PUBLIC phong_headless phong_process
  PRIVATE nlohmann_json::nlohmann_json)
if(PHONG_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()

# --- the command line ------------------------------------------------------------------------------
add_library(phong_app STATIC
  app/cli.cpp
  app/command_line.cpp
  app/model_view_options.cpp
  app/scene_options.cpp
  app/inspect_command.cpp
  app/grade_command.cpp
  app/check_command.cpp
  app/handout_command.cpp
  app/render_command.cpp
  app/compare_command.cpp
  app/version_text.cpp)
target_link_libraries(phong_app PUBLIC phong_grade phong_headless CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
# --version: the versions this build was compiled against, from the find_package and pkg-config
# calls above (the one place they are known).
if(PHONG_HAVE_OSMESA)
  set(PHONG_OSMESA_VERSION "${OSMESA_VERSION}")
else()
  set(PHONG_OSMESA_VERSION "")
endif()
configure_file(app/build_info.h.in ${CMAKE_BINARY_DIR}/generated/app/build_info.h @ONLY)
target_include_directories(phong_app PRIVATE ${CMAKE_BINARY_DIR}/generated)
if(PHONG_BUILD_VIEWER)
  target_sources(phong_app PRIVATE app/view_command.cpp)
  target_link_libraries(phong_app PUBLIC phong_viewer)
else()
  target_sources(phong_app PRIVATE app/view_stub.cpp)
endif()

add_executable(phong-demo app/main.cpp)
target_link_libraries(phong-demo PRIVATE phong_app)
add_dependencies(phong-demo phong_encoders)

# `cmake --install`: the program in bin/, its data where dataDirectory() looks (../share/phong-demo).
include(GNUInstallDirs)
install(TARGETS phong-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS phong_encoders LIBRARY DESTINATION lib/phong-demo)  # where video_encoder.cpp looks
install(DIRECTORY ${CMAKE_SOURCE_DIR}/shaders ${CMAKE_SOURCE_DIR}/assets
        DESTINATION ${CMAKE_INSTALL_DATADIR}/phong-demo)
