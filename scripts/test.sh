#!/usr/bin/env bash
# Installs what is needed, builds, and runs the whole test suite (the README's test command).
# BUILD_DIR (default build) is where it builds; extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}

scripts/install-deps.sh
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPHONG_BUILD_TESTS=ON -DPHONG_WERROR=ON \
  >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" "$@"
