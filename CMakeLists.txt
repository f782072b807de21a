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

# The web edition (web/CMakeLists.txt, scripts/web.sh): emscripten's compiler builds the site
# alone, none of the native program, its tests or its tools.
if(EMSCRIPTEN)
  option(PHONG_WERROR "Treat the project's own compiler warnings as errors" OFF)
  add_subdirectory(web)
  return()
endif()

option(PHONG_BUILD_TESTS "Build the test suite" ON)
option(PHONG_BUILD_VIEWER "Build the GLFW/ImGui viewer" ON)
option(PHONG_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(PHONG_BUILD_FUZZERS "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
# OSMesa, the second headless backend, is opened at run time; building it needs its header only.
# AUTO builds it where pkg-config finds osmesa (Debian 12 and 13: libosmesa6-dev); OFF builds
# without it, as a distribution with Mesa 25.1 or later (which removed OSMesa) must: EGL then
# renders everything, `--backend osmesa` says this build has none, and its tests skip.
set(PHONG_OSMESA AUTO CACHE STRING "Build the OSMesa backend: AUTO, ON or OFF")
set_property(CACHE PHONG_OSMESA PROPERTY STRINGS AUTO ON OFF)
set(PHONG_HAVE_OSMESA 0)
if(PHONG_OSMESA STREQUAL "ON")
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  set(PHONG_HAVE_OSMESA 1)
elseif(NOT PHONG_OSMESA STREQUAL "OFF")
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
  if(OSMESA_FOUND)
    set(PHONG_HAVE_OSMESA 1)
  endif()
endif()
if(PHONG_HAVE_OSMESA)
  message(STATUS "OSMesa backend: built (osmesa ${OSMESA_VERSION})")
else()
  message(STATUS "OSMesa backend: not built (PHONG_OSMESA=${PHONG_OSMESA}); EGL renders everything")
endif()
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(GLAD_EXECUTABLE glad REQUIRED DOC "Debian's python3-glad (glad 2)")

# Our own code is warning-clean; third-party headers are included as SYSTEM where it matters.
# PHONG_WERROR (scripts/test.sh turns it on) makes a warning fail the build: each compiler
# release finds its own (GCC 13's -Wdangling-reference found a real one).
option(PHONG_WERROR "Treat the project's own compiler warnings as errors" OFF)
add_library(phong_warnings INTERFACE)
target_compile_options(phong_warnings INTERFACE -Wall -Wextra $<$<BOOL:${PHONG_WERROR}>:-Werror>)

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
