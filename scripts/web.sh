#!/usr/bin/env bash
# The web edition (docs/web.md): installs what it needs (emscripten where the distribution has
# it), builds the renderer, scenes, glTF, lessons and the viewer's keyboard to WebAssembly, and
# writes a static site to build-web/site/ (BUILD_WEB_DIR to change it).
#
# usage: scripts/web.sh                 build the site
#        scripts/web.sh --serve [PORT]  build it, then serve it on http://127.0.0.1:PORT/ (8000)
# The test suite builds its own (tests/web/): PHONG_WEB_NO_INSTALL=1 skips the installing, and
# PHONG_WEB_TEST_SCENES=1 adds the frame suite's scenes (tests/frames/scenes) to the site.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_WEB_DIR:-build-web}

[ "${PHONG_WEB_NO_INSTALL:-0}" = 1 ] || scripts/install-deps.sh
if ! command -v emcmake >/dev/null; then
  echo "web: emscripten is not installed, and this distribution has no package for it" >&2
  exit 1
fi
# Debian 12's emscripten runs its JavaScript tools with the node on PATH; one that is not
# Debian's nodejs finds the acorn module it needs only here.
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}

test_scenes=OFF
[ "${PHONG_WEB_TEST_SCENES:-0}" = 1 ] && test_scenes=ON
emcmake cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPHONG_WERROR=ON \
  -DPHONG_WEB_TEST_SCENES=$test_scenes >/dev/null
cmake --build "$build_dir" -j"$(nproc)"

# The site whole or not at all: made beside the old one, then put in its place.
site="$build_dir/site"
rm -rf "$site.new"
mkdir -p "$site.new"
cp web/site/* "$site.new/"
cp "$build_dir"/phong-web.js "$build_dir"/phong-web.wasm "$build_dir"/phong-web.data "$site.new/"
rm -rf "$site"
mv "$site.new" "$site"
echo "web: wrote $(pwd)/$site ($(du -sh "$site" | cut -f1), $(ls "$site" | wc -l) files)" >&2

if [ "${1:-}" = "--serve" ]; then
  port=${2:-8000}
  echo "web: serving http://127.0.0.1:$port/ (Ctrl+C stops)" >&2
  exec python3 -m http.server --bind 127.0.0.1 --directory "$site" "$port"
fi
