#!/usr/bin/env bash
# The web edition's site for the suite's page tests (web.site, their fixture): scripts/web.sh into
# the build tree, with the frame suite's scenes. Exit 77 (skipped) where emscripten is absent.
set -euo pipefail
source_dir=$1 build_dir=$2
if ! command -v emcmake >/dev/null; then
  echo "web.site: skipped: emscripten is not installed (scripts/install-deps.sh installs it where the distribution has it)"
  exit 77
fi
rm -rf "$build_dir/site"
BUILD_WEB_DIR="$build_dir" PHONG_WEB_NO_INSTALL=1 PHONG_WEB_TEST_SCENES=1 "$source_dir/scripts/web.sh"
