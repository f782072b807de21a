find_package(GTest REQUIRED)
include(GoogleTest)

# What every test runs with, whatever the shell that started ctest exported: this tree's data
# (not a PHONG_DEMO_DATA_DIR left set), Mesa's shader cache and the grader's mutant frames in the
# build tree (not $HOME's, which may be absent or read-only; the tests of the cache itself use
# folders of their own), and none of Mesa's debug switches (they print on stderr, which the CLI
# tests read).
set(PHONG_TEST_ENVIRONMENT
  "PHONG_DEMO_DATA_DIR=${CMAKE_SOURCE_DIR}"
  "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache"
  "PHONG_DEMO_CACHE_DIR=${CMAKE_BINARY_DIR}/phong-demo-cache")
set(PHONG_TEST_ENVIRONMENT_MODIFICATION
  "MESA_DEBUG=unset:" "LIBGL_DEBUG=unset:" "LP_DEBUG=unset:" "GALLIVM_DEBUG=unset:")
function(phong_test_environment)
  set_property(TEST ${ARGN} APPEND PROPERTY ENVIRONMENT ${PHONG_TEST_ENVIRONMENT})
  set_property(TEST ${ARGN} APPEND PROPERTY ENVIRONMENT_MODIFICATION
               ${PHONG_TEST_ENVIRONMENT_MODIFICATION})
endfunction()

# phong_add_test(NAME SOURCES... LIBS...): one gtest binary, its cases registered with ctest.
function(phong_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  # tests/ itself: "support/..." from a test in any of its folders.
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE PHONG_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  set(properties ENVIRONMENT "${PHONG_TEST_ENVIRONMENT}"
      ENVIRONMENT_MODIFICATION "${PHONG_TEST_ENVIRONMENT_MODIFICATION}")
  if(ARG_LABELS)  # an empty value would make the next key a label
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

add_library(phong_test_support STATIC support/quad_reference.cpp)
target_include_directories(phong_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phong_test_support PUBLIC phong_shading phong_gltf phong_text phong_video)

phong_add_test(render_quad_test SOURCES render/render_quad_test.cpp
  LIBS phong_render phong_platform phong_test_support LABELS gl)
phong_add_test(scene_test SOURCES scene/scene_test.cpp scene/lighting_model_test.cpp
  LIBS phong_scene phong_load)
phong_add_test(phong_reference_test SOURCES shading/phong_reference_test.cpp LIBS phong_shading)
phong_add_test(difference_map_test SOURCES shading/difference_map_test.cpp LIBS phong_shading)
phong_add_test(lesson_test SOURCES scene/lesson_test.cpp LIBS phong_slide)
target_compile_definitions(lesson_test PRIVATE PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_library(phong_test_process STATIC support/run_process.cpp)
target_include_directories(phong_test_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
phong_add_test(cli_render_test SOURCES cli/cli_render_test.cpp
  LIBS phong_gltf phong_text phong_video phong_test_process nlohmann_json::nlohmann_json LABELS cli)
target_compile_definitions(cli_render_test PRIVATE PHONG_DEMO_EXE="$<TARGET_FILE:phong-demo>")
add_dependencies(cli_render_test phong-demo)
phong_add_test(shader_program_test SOURCES render/shader_program_test.cpp
  LIBS phong_render phong_platform LABELS gl)
phong_add_test(static_buffer_test SOURCES render/static_buffer_test.cpp
  LIBS phong_render phong_platform LABELS gl)
phong_add_test(memory_test SOURCES util/memory_test.cpp LIBS phong_util)
# What editors save is a shader: a BOM, CRLF, Latin-1 comments; binary and UTF-16 are not.
phong_add_test(source_text_test SOURCES util/source_text_test.cpp LIBS phong_util)
phong_add_test(gltf_loader_test
  SOURCES gltf/gltf_loader_test.cpp gltf/gltf_malformed_test.cpp gltf/gltf_hostile_input_test.cpp
    gltf/gltf_shared_samples_test.cpp support/gltf_builders.cpp
  LIBS phong_gltf phong_text phong_video TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
phong_add_test(gltf_lights_test SOURCES gltf/gltf_lights_test.cpp support/gltf_builders.cpp
  LIBS phong_load TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
phong_add_test(samples_render_test SOURCES render/samples_render_test.cpp
  LIBS phong_headless phong_test_support LABELS gl)
phong_add_test(image_diff_test SOURCES image/image_diff_test.cpp
  LIBS phong_gltf phong_text phong_video nlohmann_json::nlohmann_json LABELS compare)
add_subdirectory(frames)
add_subdirectory(web)

# --- viewer (issue 3) ------------------------------------------------------------------------
if(PHONG_BUILD_VIEWER)
  # viewer-logic: the viewer's pure parts, no window and no GL; viewer-window: GL and windows.
  phong_add_test(viewer_input_test SOURCES viewer/viewer_input_test.cpp LIBS phong_viewer
    LABELS viewer-logic)
  phong_add_test(pixel_inspector_test SOURCES viewer/pixel_inspector_test.cpp LIBS phong_viewer
    LABELS viewer-logic)
  phong_add_test(scene_history_test SOURCES viewer/scene_history_test.cpp LIBS phong_viewer
    LABELS viewer-logic)
  phong_add_test(redraw_schedule_test SOURCES viewer/redraw_schedule_test.cpp LIBS phong_viewer
    LABELS viewer-logic)
  phong_add_test(viewer_logic_test SOURCES viewer/viewer_logic_test.cpp LIBS phong_viewer
    LABELS viewer-logic)
  # Every step of both lessons laid out at every size the window takes (issue 35).
  phong_add_test(slide_layout_test SOURCES viewer/slide_layout_test.cpp LIBS phong_viewer
    LABELS viewer-logic)
  target_compile_definitions(slide_layout_test PRIVATE PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  phong_add_test(viewer_gl_test SOURCES viewer/viewer_gl_test.cpp LIBS phong_viewer phong_headless
    LABELS "viewer-window;gl")
  phong_add_test(overlay_cache_test SOURCES viewer/overlay_cache_test.cpp LIBS phong_viewer
    LABELS "viewer-window;gl")
  # Real windows under Xvfb, real X key events from xdotool: they fail (never skip) when either
  # is missing, since scripts/install-deps.sh installs both.
  add_test(NAME viewer_e2e_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_e2e_test.py $<TARGET_FILE:phong-demo>)
  add_test(NAME viewer_hot_reload_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_hot_reload_test.py
            $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
  add_test(NAME viewer_lesson_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_lesson_test.py
            $<TARGET_FILE:phong-demo>)
  add_test(NAME viewer_inspector_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_inspector_test.py
            $<TARGET_FILE:phong-demo>)
  add_test(NAME viewer_files_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_files_test.py
            $<TARGET_FILE:phong-demo>)
  # What the window shows on the screen (xwd reads it from the X server), where the viewer
  # presents only the part of a frame that changed.
  add_test(NAME viewer_screen_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_screen_test.py
            $<TARGET_FILE:phong-demo>)
  # The viewer at rest: next to no CPU with no input; a key and a saved shader still drawn.
  add_test(NAME viewer_rest_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_rest_test.py
            $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
  # The panel on a projector: at most 30 % of a 1920-pixel window at UI scale 2.
  add_test(NAME viewer_projector_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_projector_test.py
            $<TARGET_FILE:phong-demo>)
  # The inspector's N, V, L, R (and H) arrows, each kind in its colour, read from the screen.
  add_test(NAME viewer_vectors_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_vectors_test.py
            $<TARGET_FILE:phong-demo>)
  # The window is the slide: every step of both lessons on screen against render --captions
  # --code, at 1920×1080 and at 1280×720 with --ui-scale 2.
  add_test(NAME viewer_slide_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_slide_test.py
            $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
  set_tests_properties(viewer_slide_test PROPERTIES LABELS viewer-window TIMEOUT 600)
  phong_test_environment(viewer_slide_test)
  set_tests_properties(viewer_e2e_test viewer_hot_reload_test viewer_lesson_test
                       viewer_inspector_test viewer_files_test viewer_screen_test viewer_rest_test
                       viewer_projector_test viewer_vectors_test
                       PROPERTIES LABELS viewer-window TIMEOUT 180)
  phong_test_environment(viewer_e2e_test viewer_hot_reload_test viewer_lesson_test
                         viewer_inspector_test viewer_files_test viewer_screen_test
                         viewer_rest_test viewer_projector_test viewer_vectors_test)
endif()
phong_add_test(cli_compare_test SOURCES cli/cli_compare_test.cpp
  LIBS phong_gltf phong_text phong_video phong_test_process nlohmann_json::nlohmann_json LABELS compare)
target_compile_definitions(cli_compare_test PRIVATE PHONG_DEMO_EXE="$<TARGET_FILE:phong-demo>")
add_dependencies(cli_compare_test phong-demo)

phong_add_test(cli_options_test SOURCES cli/cli_options_test.cpp LIBS phong_app LABELS cli)
if(PHONG_BUILD_VIEWER)
  target_compile_definitions(cli_options_test PRIVATE PHONG_HAVE_VIEWER=1)
else()
  target_compile_definitions(cli_options_test PRIVATE PHONG_HAVE_VIEWER=0)
endif()

# The shape of src/: includes and link lines point down the layers; --self-test plants one of
# each the other way and must see both.
add_test(NAME layering COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tree/layering_test.py
         ${CMAKE_SOURCE_DIR})
add_test(NAME layering.self_test COMMAND /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/tree/layering_test.py --self-test ${CMAKE_SOURCE_DIR})
set_tests_properties(layering layering.self_test PROPERTIES LABELS layering)
phong_test_environment(layering layering.self_test)

# Hostile files and paths through the real binary (FIFOs, device nodes made in a temporary
# folder, symlink loops, inputs as outputs), each under a time limit so that a hang fails it.
add_test(NAME hostile_files_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile_files_test.py
          $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
set_tests_properties(hostile_files_test PROPERTIES LABELS cli TIMEOUT 300)
phong_test_environment(hostile_files_test)

# The style (.clang-format) holds for every C and C++ file of the tree.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE PHONG_FORMATTED_FILES CONFIGURE_DEPENDS
       ${CMAKE_SOURCE_DIR}/src/*.cpp ${CMAKE_SOURCE_DIR}/src/*.h ${CMAKE_SOURCE_DIR}/tests/*.cpp
       ${CMAKE_SOURCE_DIR}/tests/*.h ${CMAKE_SOURCE_DIR}/fuzz/*.cpp ${CMAKE_SOURCE_DIR}/bench/*.cpp
       ${CMAKE_SOURCE_DIR}/bench/*.c ${CMAKE_SOURCE_DIR}/tools/*.cpp ${CMAKE_SOURCE_DIR}/tools/*.h)
  add_test(NAME format COMMAND ${CLANG_FORMAT} --dry-run --Werror ${PHONG_FORMATTED_FILES})
  set_tests_properties(format PROPERTIES LABELS style)
endif()

# Every repository path a comment or a doc names exists in the repository.
add_test(NAME doc_paths COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tree/doc_paths_test.py
         ${CMAKE_SOURCE_DIR})
set_tests_properties(doc_paths PROPERTIES LABELS style)

# EGL beside OSMesa: no OSMesa at load time, a machine without it, both backends agree.
add_test(NAME headless_backends_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/headless_backends_test.py
          $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
set_tests_properties(headless_backends_test PROPERTIES LABELS "cli;osmesa" TIMEOUT 300)
phong_test_environment(headless_backends_test)

# render --animate: numbered PNGs, MP4 and GIF read back by ffprobe, Ctrl+C, nothing half-written.
add_test(NAME sequence_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/sequence_test.py
          $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
set_tests_properties(sequence_test PROPERTIES LABELS cli TIMEOUT 300)
phong_test_environment(sequence_test)

# inspect: the breakdown against the reference, the GPU's pixel against render's PNG.
phong_add_test(cli_inspect_test SOURCES cli/cli_inspect_test.cpp
  LIBS phong_gltf phong_text phong_video phong_test_process nlohmann_json::nlohmann_json LABELS cli)
target_compile_definitions(cli_inspect_test PRIVATE PHONG_DEMO_EXE="$<TARGET_FILE:phong-demo>"
                                                    PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(cli_inspect_test phong-demo)

# The GPU's false-colour maps (the viewer's) against the CPU reference's (render --show).
# The mistake catalogue after phong.frag's locals are renamed (no GL).
phong_add_test(mistake_catalogue_test SOURCES grade/mistake_catalogue_test.cpp
  LIBS phong_grade)
# The mutant generator over phong.frag and a small shade() (no GL).
phong_add_test(mutants_test SOURCES grade/mutants_test.cpp LIBS phong_grade)
phong_add_test(gpu_map_test SOURCES render/gpu_map_test.cpp LIBS phong_headless LABELS gl)
target_compile_definitions(gpu_map_test PRIVATE PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
phong_add_test(lighting_models_test SOURCES render/lighting_models_test.cpp LIBS phong_headless
  LABELS gl)
target_compile_definitions(lighting_models_test PRIVATE PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# lessons: one PNG per step, a step = its --set paths, a split = the two models' halves.
phong_add_test(cli_lesson_test SOURCES cli/cli_lesson_test.cpp
  LIBS phong_gltf phong_text phong_video phong_test_process LABELS cli)
target_compile_definitions(cli_lesson_test PRIVATE PHONG_DEMO_EXE="$<TARGET_FILE:phong-demo>"
                                                   PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(cli_lesson_test phong-demo)

# small multiples and lesson claims: each tile its variant's frame, check holds the report's claims.
phong_add_test(cli_grid_test SOURCES cli/cli_grid_test.cpp
  LIBS phong_gltf phong_text phong_video phong_test_process LABELS cli)
target_compile_definitions(cli_grid_test PRIVATE PHONG_DEMO_EXE="$<TARGET_FILE:phong-demo>"
                                                 PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(cli_grid_test phong-demo)

# grade: full marks for the project's shader, every known mistake named first, exit 2 at the line.
add_test(NAME grade_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/grade_test.py
          $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
set_tests_properties(grade_test PROPERTIES LABELS cli TIMEOUT 600)
phong_test_environment(grade_test)

# grade --adequacy: no mutant survives the suite, one that a one-case suite lets through is
# listed; each killed mutant graded as a class is explained in full (the confusion test); the
# mutant frames drawn once, used warm, and drawn again when corrupt or stale.
add_test(NAME adequacy_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/adequacy_test.py
          $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
set_tests_properties(adequacy_test PROPERTIES LABELS cli TIMEOUT 1500)
phong_test_environment(adequacy_test)

# A hostile class: every entry accounted for, names safe per format, outputs independent.
add_test(NAME hostile_class_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile_class_test.py
          $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
set_tests_properties(hostile_class_test PROPERTIES LABELS cli TIMEOUT 600)
phong_test_environment(hostile_class_test)

# `handout DIR`: the kit for students, with no solution in it.
add_test(NAME handout_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/handout_test.py
          $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
set_tests_properties(handout_test PROPERTIES LABELS cli TIMEOUT 600)
phong_test_environment(handout_test)

# --jobs 8 on 2 cores: the time limits count the student's CPU time, the diagnosis has its own.
add_test(NAME class_load_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/class_load_test.py
          $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
set_tests_properties(class_load_test PROPERTIES LABELS cli TIMEOUT 900)
phong_test_environment(class_load_test)

# tests/students/: every correct shader (BOM, Latin-1, CRLF, CR, tabs) full marks, every wrong
# one failing with a diagnosis that names the part that differs.
add_test(NAME students_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/students_test.py
          $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
set_tests_properties(students_test PROPERTIES LABELS cli TIMEOUT 900)
phong_test_environment(students_test)

# The grade report and the frame suite's report in headless Chromium: the compare views' frames
# the same size, keys, a mouse drag and flicker through the browser's own input events.
add_test(NAME report_browser_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_browser_test.py
          $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
set_tests_properties(report_browser_test PROPERTIES LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77)
phong_test_environment(report_browser_test)

# Every output flag of every command, pointed at every kind of input it reads, is refused and
# leaves the input as it was (in a copy of the data folder).
add_test(NAME outputs_over_inputs_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/outputs_over_inputs_test.py
          $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
set_tests_properties(outputs_over_inputs_test PROPERTIES LABELS cli TIMEOUT 300)
phong_test_environment(outputs_over_inputs_test)

# The one child runner: outcomes, limits, and no child left after SIGINT, SIGTERM, SIGHUP or
# kill -9 of its parent; `grade` and a class run interrupted leave nothing running.
add_executable(child_probe process/child_probe.cpp)
target_link_libraries(child_probe PRIVATE phong_process)
add_test(NAME process_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/process/process_test.py
          $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
set_tests_properties(process_test PROPERTIES LABELS cli TIMEOUT 300)
phong_test_environment(process_test)
set_property(TEST process_test APPEND PROPERTY ENVIRONMENT
             "PHONG_CHILD_PROBE=$<TARGET_FILE:child_probe>")

# The slide's one composition: the window's tiles with the chrome blended over them are the
# PNG's slide, for a frame, a split, a grid with its difference, the code column (no GL).
phong_add_test(slide_test SOURCES slide/slide_test.cpp LIBS phong_slide)
