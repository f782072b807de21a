#!/usr/bin/env bash
# Gradescope's autograder setup (https://gradescope-autograders.readthedocs.io): run once, as
# root, when the autograder image is built, from /autograder/source, where the bundle made by
# scripts/make-gradescope-bundle.sh is unpacked. Installs phong-demo's packages (Debian's and
# Ubuntu's names are the same) and builds the program alone: no tests, no viewer, no benchmarks.
set -euo pipefail
cd "$(dirname "$0")/phong-demo"
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPHONG_BUILD_TESTS=OFF \
  -DPHONG_BUILD_VIEWER=OFF -DPHONG_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build -j"$(nproc)" --target phong-demo phong_encoders
build/phong-demo --version
