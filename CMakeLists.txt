cmake_minimum_required(VERSION 3.22)
project(phong-demo VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# The program is found at <build>/phong-demo, tests beside it.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(PHONG_BUILD_TESTS "Build the test suite" ON)
option(PHONG_BUILD_VIEWER "Build the GLFW/ImGui viewer" ON)
option(PHONG_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(PHONG_BUILD_FUZZERS "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(GLAD_EXECUTABLE glad REQUIRED DOC "Debian's python3-glad (glad 2)")

# Our own code is warning-clean; third-party headers are included as SYSTEM where it matters.
add_library(phong_warnings INTERFACE)
target_compile_options(phong_warnings INTERFACE -Wall -Wextra)

# Where shaders/ and assets/ live when nothing else says: the source tree this binary was built from.
add_compile_definitions(PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_subdirectory(src)
if(PHONG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PHONG_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(tools)
if(PHONG_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
