#!/usr/bin/env bash
# Installs what is needed, builds, and runs phong-demo on its default scene (the README's first
# command): in a window when there is a display, else headless to out/default.png.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}

scripts/install-deps.sh
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j"$(nproc)" --target phong-demo

# GLFW here is built for X11: a display is a DISPLAY whose server answers (xdpyinfo asks it).
if [ -n "${DISPLAY:-}" ] && xdpyinfo >/dev/null 2>&1; then
  exec "$build_dir/phong-demo" view "$@"
fi
mkdir -p out
if [ -n "${DISPLAY:-}" ]; then
  echo "phong-demo: the display '$DISPLAY' does not answer; rendering the default scene headless." >&2
else
  echo "phong-demo: no display found (DISPLAY is not set); rendering the default scene headless." >&2
fi
"$build_dir/phong-demo" render assets/scenes/default.json -o out/default.png "$@"
echo "phong-demo: wrote $(pwd)/out/default.png" >&2
