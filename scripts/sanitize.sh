#!/usr/bin/env bash
# Builds with clang and -fsanitize=address,undefined into build-sanitize/ and runs the whole
# suite there. Extra arguments go to ctest (e.g. -L gl).
#
#   scripts/sanitize.sh            the whole suite, the viewer's window tests included
#   scripts/sanitize.sh --quick    without the viewer (not built, its tests not run): the
#                                  headless, CLI, glTF and frame tests, about half the build
#
# Both use build-sanitize/: the full run after a quick one compiles only the viewer's part.
#
# The build is -O1 with line tables only (what ASan's and UBSan's reports need), lighter to
# compile than -O2 -g; build-sanitize/ is kept, so a second run rebuilds only what changed.
#
# ASAN_OPTIONS: quarantine_size_mb=0, since the thousand-reloads test frees and reallocates
# driver memory far beyond ASan's default quarantine; detect_leaks with the suppressions in
# tests/sanitizer/lsan.supp, which name only Mesa's, GLFW's and X11's libraries (their own
# caches live until exit; see LD_PRELOAD below). UBSan stops at the first report: a test that
# trips it fails.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build-sanitize}
viewer=ON
if [ "${1:-}" = --quick ]; then
  shift
  viewer=OFF
fi

scripts/install-deps.sh
command -v clang++ >/dev/null || { echo "sanitize: clang++ not found (apt-get install clang)" >&2; exit 1; }
flags="-O1 -gline-tables-only -fsanitize=address,undefined -fno-omit-frame-pointer"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags -fno-sanitize-recover=undefined" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DPHONG_BUILD_BENCHMARKS=OFF -DPHONG_BUILD_VIEWER="$viewer" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
export ASAN_OPTIONS="quarantine_size_mb=0:detect_leaks=1:abort_on_error=0:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$(pwd)/tests/sanitizer/lsan.supp:print_suppressions=0:${LSAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
# GLFW dlopens libGL and dlcloses it at glfwTerminate, and Mesa's driver goes with it: LeakSanitizer
# then sees the driver's caches in "<unknown module>" and no suppression can name them. Loaded
# up front, they stay mapped until exit and their leaks keep their library's name.
multiarch=/usr/lib/$(gcc -print-multiarch 2>/dev/null || echo x86_64-linux-gnu)
preload=()
for library in libGL.so.1 libGLX_mesa.so.0 libEGL_mesa.so.0 libgbm.so.1 dri/swrast_dri.so \
  libOSMesa.so.8; do
  [ -e "$multiarch/$library" ] && preload+=("$multiarch/$library")
done
LD_PRELOAD=$(IFS=:; echo "${preload[*]}")
export LD_PRELOAD
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" "$@"
