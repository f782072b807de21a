#!/usr/bin/env bash
# The viewer at rest: the CPU it takes, as a share of one core, over SECONDS with no input, on
# the default scene and on a still step of the report's lesson (the first), at 1280×720 under
# Xvfb. Read from /proc/PID/stat (user + system time, the process and its threads) after a
# start-up wait, so the first frames and the prewarm of the neighbour steps are not counted.
# Then one key press (an arrow, which moves the selected light) sent with xdotool, and the CPU
# it took to show it. The goal (issue 23): at most 5 % of one core at rest.
# usage: bench/viewer_idle.sh [BUILD_DIR (default build)] [SECONDS (default 10)]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=$(realpath "${1:-build}")/phong-demo
seconds=${2:-10}
command -v Xvfb >/dev/null || { echo "viewer_idle: needs Xvfb" >&2; exit 2; }
. bench/xvfb.sh
BENCH_XVFB=
viewer=
trap 'kill ${viewer:-} ${BENCH_XVFB:-} 2>/dev/null || true' EXIT
start_xvfb 1600x900x24
ticks=$(getconf CLK_TCK)
cpu_ticks() { awk '{ print $14 + $15 }' "/proc/$1/stat"; }
one() { # label input
  DISPLAY=$BENCH_DISPLAY "$exe" view "$2" --width 1280 --height 720 >/dev/null 2>&1 &
  viewer=$!
  sleep 4
  local before after
  before=$(cpu_ticks "$viewer")
  sleep "$seconds"
  after=$(cpu_ticks "$viewer")
  awk -v l="$1" -v t="$((after - before))" -v hz="$ticks" -v s="$seconds" 'BEGIN {
    printf "  %-8s at rest: %5.1f %% of one core over %d s\n", l, 100 * t / hz / s, s }'
  before=$(cpu_ticks "$viewer")
  local window
  window=$(DISPLAY=$BENCH_DISPLAY timeout 10 xdotool search --sync --onlyvisible --name '^phong-demo' | head -n 1)
  DISPLAY=$BENCH_DISPLAY xdotool windowfocus --sync "$window" key Right
  sleep 2
  after=$(cpu_ticks "$viewer")
  awk -v l="$1" -v t="$((after - before))" -v hz="$ticks" 'BEGIN {
    printf "  %-8s one key press, then rest again: %.2f s of CPU\n", l, t / hz }'
  kill "$viewer"
  wait "$viewer" 2>/dev/null || true
  viewer=
}
echo "viewer at rest, 1280x720, $(nproc) cores: $(awk -F': ' '/model name/ { print $2; exit }' /proc/cpuinfo)"
one default assets/scenes/default.json
one lesson assets/lessons/report.json
