# Benchmarks (not tests): they print figures, they assert nothing.
find_package(benchmark REQUIRED)

if(PHONG_HAVE_OSMESA)
  # The baseline `render` is measured against: context + 4-light shader + one frame, in bare C.
  add_executable(bare_osmesa bare_osmesa.c)
  target_link_libraries(bare_osmesa PRIVATE PkgConfig::OSMESA)

  # Process start → PNG on disk, `phong-demo render` beside bare_osmesa, plus the stage times.
  add_executable(render_bench render_bench.cpp)
  target_link_libraries(render_bench PRIVATE benchmark::benchmark phong_warnings)
  target_compile_definitions(render_bench PRIVATE
    PHONG_DEMO_EXE="$<TARGET_FILE:phong-demo>"
    BARE_OSMESA_EXE="$<TARGET_FILE:bare_osmesa>"
    PHONG_SOURCE_TREE="${CMAKE_SOURCE_DIR}")
  add_dependencies(render_bench phong-demo bare_osmesa)
endif()

# EGL beside OSMesa (a warm frame, process start → PNG) and 720p sequences to PNG and MP4.
add_executable(headless_bench headless_bench.cpp)
target_link_libraries(headless_bench PRIVATE benchmark::benchmark phong_headless phong_warnings)
target_compile_definitions(headless_bench PRIVATE
  PHONG_DEMO_EXE="$<TARGET_FILE:phong-demo>"
  PHONG_SOURCE_TREE="${CMAKE_SOURCE_DIR}")
add_dependencies(headless_bench phong-demo)

# `grade` over the whole suite in one process: the project's shader, and a catalogue mistake with
# its diagnosis (and with --report), Mesa's shader cache off.
add_executable(grade_bench grade_bench.cpp)
target_link_libraries(grade_bench PRIVATE benchmark::benchmark phong_grade phong_warnings
                      nlohmann_json::nlohmann_json)
target_compile_definitions(grade_bench PRIVATE PHONG_SOURCE_TREE="${CMAKE_SOURCE_DIR}")

# The viewer's pixel inspector: the CPU breakdown and arrows of one picked point, per frame.
if(PHONG_BUILD_VIEWER)
  add_executable(inspector_bench inspector_bench.cpp)
  target_link_libraries(inspector_bench PRIVATE benchmark::benchmark phong_viewer phong_warnings)
  target_compile_definitions(inspector_bench PRIVATE PHONG_SOURCE_TREE="${CMAKE_SOURCE_DIR}")
endif()

# A generated torus of a million triangles (issue 14's layout), for bench/big_model_bench.sh.
add_executable(make_big_mesh make_big_mesh.cpp)
target_link_libraries(make_big_mesh PRIVATE phong_warnings)
