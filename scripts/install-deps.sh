#!/usr/bin/env bash
# Installs every Debian 12 package that building, testing and running phong-demo need.
# Idempotent: does nothing when all are present. Runs apt-get as root, or through sudo.
set -euo pipefail

packages=(
  # build
  build-essential cmake pkg-config python3-glad
  # libraries
  libglfw3-dev libglm-dev libosmesa6-dev libegl-dev libegl-mesa0 libtinygltf-dev libstb-dev nlohmann-json3-dev zlib1g-dev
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

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null; then
  as_root=(sudo)
else
  echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
# With recommends, as the packages were tested (xvfb recommends the fonts it starts with).
"${as_root[@]}" apt-get install -y -qq "${missing[@]}" >/dev/null
