#!/bin/sh
# Regenerates the committed default assets (assets/models, assets/scenes) with phong-make-assets.
# Usage: scripts/make-assets.sh [BUILD_DIR]   (default: build/ in the repository)
# The generator is deterministic: on an up-to-date tree this leaves `git status` clean.
set -eu

repo=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$repo/build"}

# Configure only when the build dir is new; an existing one keeps its own options.
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$repo" -B "$build" -DPHONG_BUILD_TESTS=OFF -DPHONG_BUILD_BENCHMARKS=OFF
fi
cmake --build "$build" --target phong-make-assets
"$build/phong-make-assets" "$repo/assets"
echo "make-assets: wrote $repo/assets/models and $repo/assets/scenes"
