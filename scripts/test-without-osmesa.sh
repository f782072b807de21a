#!/usr/bin/env bash
# The build a distribution without OSMesa gets (Mesa 25.1 removed it; CMake's PHONG_OSMESA=OFF
# stands for such a machine here): configures, builds and runs the suite with EGL rendering
# everything. The OSMesa tests say they are skipped and why; everything else must pass, the
# viewer's window tests included. The benchmarks are left out, to keep the second build lean.
# BUILD_DIR (default build-without-osmesa) is where it builds; extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build-without-osmesa}

scripts/install-deps.sh
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPHONG_BUILD_TESTS=ON -DPHONG_OSMESA=OFF \
  -DPHONG_BUILD_VIEWER=ON -DPHONG_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
"$build_dir/phong-demo" --version | grep -q "OSMesa *not built" ||
  { echo "test-without-osmesa: the build has OSMesa after all" >&2; exit 1; }
# The web edition (label web) never reaches OSMesa in either build: scripts/test.sh tests it.
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" -LE web "$@"
