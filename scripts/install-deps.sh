#!/usr/bin/env bash
# Installs every Debian package that building, testing and running phong-demo need: the same
# names on Debian 12 (bookworm) and Debian 13 (trixie), and on Ubuntu 24.04 (22.04 lacks
# libspng-dev and glad 2).
# Idempotent: does nothing when all are present. Runs apt-get as root, or through sudo.
set -euo pipefail

packages=(
  # build
  build-essential cmake pkg-config python3-glad
  # libraries
  libglfw3-dev libglm-dev libegl-dev libegl-mesa0 libtinygltf-dev libstb-dev nlohmann-json3-dev zlib1g-dev
  libimgui-dev libgtest-dev libbenchmark-dev libcli11-dev libspng-dev libturbojpeg0-dev
  libavcodec-dev libavformat-dev libswscale-dev libgif-dev
  # tests: a display for the viewer's window tests, real X key events, GL for GLX, xwd (x11-apps)
  # to read what a window shows
  xvfb xauth xdotool libgl1 libglx-mesa0 libgl1-mesa-dri x11-utils x11-apps python3
  # tests: ffprobe reads the videos back
  ffmpeg
  # run time: the panel's font, which has the Greek letters of the equations
  fonts-dejavu-core
  # formatting checks
  clang-format
)

# Installed where the distribution has it: Mesa 25.1 removed OSMesa, and without its header the
# build leaves the OSMesa backend out (CMake's PHONG_OSMESA) and EGL renders everything.
# Debian's chromium opens the HTML reports in the tests; Ubuntu ships it as a snap only, and there
# the browser test is skipped. emscripten builds the web edition (scripts/web.sh, docs/web.md);
# its tests skip where it is absent.
optional=(libosmesa6-dev chromium emscripten)

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
# The optional packages not installed that apt knows of (from its lists as they are now).
optional_missing() {
  for package in "${optional[@]}"; do
    installed "$package" || ! apt-cache show "$package" >/dev/null 2>&1 || echo "$package"
  done
}

missing=()
for package in "${packages[@]}"; do
  installed "$package" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ] && [ -z "$(optional_missing)" ]; then
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null; then
  as_root=(sudo)
else
  echo "install-deps: need root (or sudo) to install:" "${missing[@]}" $(optional_missing) >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
read -r -a extra <<<"$(optional_missing | tr '\n' ' ')"
missing+=("${extra[@]}")
for package in "${optional[@]}"; do
  installed "$package" || [[ " ${missing[*]} " == *" $package "* ]] ||
    echo "install-deps: $package is not in this distribution; going on without it" >&2
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}" >&2
# With recommends, as the packages were tested (xvfb recommends the fonts it starts with).
"${as_root[@]}" apt-get install -y -qq "${missing[@]}" >/dev/null
