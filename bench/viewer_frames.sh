#!/usr/bin/env bash
# The viewer's frame time beside the bare frame (the same mesh, program and view size, draw and
# swap only: `view --benchmark-frames` prints both), under Xvfb, for the default scene and the
# report's lesson at 1280×720 and 1920×1080, panel docked; the lesson again as a lecturer
# projects it (--ui-scale 2: the code column, the caption, the panel at twice the size); and at
# 720p again with one core kept busy by a bounded busy loop this script starts. Runs are interleaved RUNS times so that each
# configuration sees the same machine; it prints every run and the median of each column.
# usage: bench/viewer_frames.sh [BUILD_DIR (default build)] [RUNS (default 3)] [FRAMES (300)]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=$(realpath "${1:-build}")/phong-demo
runs=${2:-3}
frames=${3:-300}
command -v Xvfb >/dev/null || { echo "viewer_frames: needs Xvfb" >&2; exit 2; }
. bench/xvfb.sh
BENCH_XVFB=
busy=
trap 'kill ${BENCH_XVFB:-} ${busy:-} 2>/dev/null || true' EXIT
start_xvfb 2000x1200x24
one() { # label input width height [view options...]
  local label=$1 input=$2 width=$3 height=$4
  shift 4
  DISPLAY=$BENCH_DISPLAY "$exe" view "$input" --benchmark-frames "$frames" --width "$width" \
    --height "$height" "$@" 2>/dev/null |
    awk -v label="$label" '/^frame time:/ { gsub(",", "", $4); viewer = $4 }
      /^bare frame:/ { bare = $4 }
      /^step change \(first/ { step = $6 }
      END { printf "%s viewer %s ms bare %s ms%s\n", label, viewer, bare, step ? " step " step " ms" : "" }'
}
results=$(mktemp)
for run in $(seq "$runs"); do
  one default-720p assets/scenes/default.json 1280 720 | tee -a "$results"
  one lesson-720p assets/lessons/report.json 1280 720 | tee -a "$results"
  one default-1080p assets/scenes/default.json 1920 1080 | tee -a "$results"
  one lesson-1080p assets/lessons/report.json 1920 1080 | tee -a "$results"
  one projector-720p assets/lessons/report.json 1280 720 --ui-scale 2 | tee -a "$results"
  one projector-1080p assets/lessons/report.json 1920 1080 --ui-scale 2 | tee -a "$results"
  # One core busy for as long as the next run takes (bounded: it ends by itself).
  timeout 60 sh -c 'while :; do :; done' &
  busy=$!
  one default-720p-busy assets/scenes/default.json 1280 720 | tee -a "$results"
  kill "$busy" 2>/dev/null || true
  busy=
done
echo "medians over $runs runs (ms; FPS = 1000 / ms):"
median() { sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
for label in default-720p lesson-720p default-1080p lesson-1080p projector-720p projector-1080p \
  default-720p-busy; do
  viewer=$(awk -v l="$label" '$1 == l { print $3 }' "$results" | median)
  bare=$(awk -v l="$label" '$1 == l { print $6 }' "$results" | median)
  awk -v label="$label" -v v="$viewer" -v b="$bare" 'BEGIN {
    printf "  %-18s viewer %6.2f (%3.0f FPS)  bare %6.2f (%3.0f FPS)  overhead %+5.1f %%\n",
           label, v, 1000 / v, b, 1000 / b, 100 * (v / b - 1) }'
done
rm -f "$results"
