# The reference-frame suite (docs/regression-testing.md): `ctest -L frames`.
# frames.render renders every case of cases.json in one phong-demo process (FIXTURES_SETUP); each
# case is then one cheap ctest test, frames.<name>, that compares its frame with
# tests/references/<name>.png. Frames, diffs and report.html land in this build folder.
# Debian's own python3 (standard library only): a pyenv-style shim first in PATH costs ~0.1 s a
# start, and the suite starts it once per case.
find_program(FRAMES_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FRAMES_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(FRAMES_PYTHON ${Python3_EXECUTABLE})
endif()

set(FRAMES_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/frames.py)
set(FRAMES_ARGS --build-dir ${CMAKE_BINARY_DIR} --phong-demo $<TARGET_FILE:phong-demo>
                --work-dir ${CMAKE_CURRENT_BINARY_DIR})

# The case list is cases.json: editing it re-runs configure, so a new case is a new ctest test.
set(FRAMES_MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/cases.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FRAMES_MANIFEST})
file(READ ${FRAMES_MANIFEST} frames_json)
string(JSON frames_count LENGTH "${frames_json}" cases)
math(EXPR frames_last "${frames_count} - 1")

# The suite runs twice, against the same references within the same tolerances: through the
# default backend (EGL, Mesa's surfaceless platform) as frames.*, and through OSMesa as
# frames_osmesa.* (label osmesa too), each in its own work folder.
function(phong_frames_suite prefix backend work_dir labels)
  set(args --build-dir ${CMAKE_BINARY_DIR} --phong-demo $<TARGET_FILE:phong-demo>
           --work-dir ${work_dir})
  if(backend)
    list(APPEND args --backend ${backend})
  endif()
  add_test(NAME ${prefix}.render COMMAND ${FRAMES_PYTHON} ${FRAMES_SCRIPT} render ${args})
  set_tests_properties(${prefix}.render PROPERTIES FIXTURES_SETUP ${prefix}_rendered
                       LABELS "${labels}" TIMEOUT 120)
  phong_test_environment(${prefix}.render)
  foreach(i RANGE ${frames_last})
    string(JSON frames_input GET "${frames_json}" cases ${i} input)
    get_filename_component(frames_name ${frames_input} NAME_WE)
    add_test(NAME ${prefix}.${frames_name}
             COMMAND ${FRAMES_PYTHON} ${FRAMES_SCRIPT} check ${frames_name} ${args})
    set_tests_properties(${prefix}.${frames_name} PROPERTIES FIXTURES_REQUIRED ${prefix}_rendered
                         LABELS "${labels}" TIMEOUT 60)
    phong_test_environment(${prefix}.${frames_name})
  endforeach()
endfunction()
phong_frames_suite(frames "" ${CMAKE_CURRENT_BINARY_DIR} frames)
if(PHONG_HAVE_OSMESA)
  phong_frames_suite(frames_osmesa osmesa ${CMAKE_CURRENT_BINARY_DIR}/osmesa "frames;osmesa")
else()
  # Said, not silent: ctest lists it as skipped, with the reason in its output.
  add_test(NAME frames_osmesa.skipped COMMAND ${FRAMES_PYTHON} -c
           "print('skipped: this build has no OSMesa backend (PHONG_OSMESA=OFF or no osmesa.pc)'); raise SystemExit(77)")
  set_tests_properties(frames_osmesa.skipped PROPERTIES SKIP_RETURN_CODE 77
                       LABELS "frames;osmesa")
endif()

# One command accepts every changed frame (and prints which): cmake --build <dir> --target
# frames-update. frames-docs refreshes the report's figures in docs/images/figures/.
add_custom_target(frames-update
  COMMAND ${FRAMES_PYTHON} ${FRAMES_SCRIPT} update ${FRAMES_ARGS}
  DEPENDS phong-demo USES_TERMINAL VERBATIM)
add_custom_target(frames-docs
  COMMAND ${FRAMES_PYTHON} ${FRAMES_SCRIPT} docs ${FRAMES_ARGS}
  DEPENDS phong-demo USES_TERMINAL VERBATIM)

# The suite's own tests, labelled so that `ctest -L frames` stays the suite alone (-L is a regex:
# these labels must not contain "frames").
set(SUITE_TEST ${CMAKE_CURRENT_SOURCE_DIR}/suite_test.py)
set(SUITE_ENV PHONG_DEMO=$<TARGET_FILE:phong-demo>
              SUITE_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/selftest)
foreach(test_case determinism mutated_shader missing_reference update_rewrites_only_changed
                  renderer_note bad_manifest compile_error_is_one_failure
                  says_what_it_tested_and_speaks_junit renderer_set)
  add_test(NAME regression.${test_case}
           COMMAND ${FRAMES_PYTHON} ${SUITE_TEST} -v SuiteTest.test_${test_case})
  set_tests_properties(regression.${test_case} PROPERTIES LABELS regression
                       ENVIRONMENT "${SUITE_ENV}" TIMEOUT 120)
  phong_test_environment(regression.${test_case})
endforeach()

# Tolerant on every driver, sensitive to every shading change (drivers_test.py): the suite on
# llvmpipe, llvmpipe at 128 bits and softpipe, with the project's shaders and with 23 changes.
add_test(NAME regression.drivers COMMAND ${FRAMES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/drivers_test.py)
set_tests_properties(regression.drivers PROPERTIES LABELS regression TIMEOUT 1500
                     ENVIRONMENT "PHONG_DEMO=$<TARGET_FILE:phong-demo>;DRIVERS_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/drivers")
phong_test_environment(regression.drivers)

# The report's own test (frames_report.py alone, no phong-demo): the summary table, the slider, the
# shared style and script of assets/report/.
add_test(NAME frames_report COMMAND ${FRAMES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py -v)
set_tests_properties(frames_report PROPERTIES LABELS regression TIMEOUT 60)
phong_test_environment(frames_report)
