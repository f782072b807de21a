#!/usr/bin/env bash
# The viewer's frame time at 1280×720 under Xvfb without and with the pixel inspector on (a point
# picked: the breakdown, one pixel read back, the arrows, the Pixel section of the panel),
# interleaved RUNS times so that both see the same machine load. Prints each run's median and
# the difference of the medians of medians. Issue 10 allows the inspector 1 ms.
# usage: bench/inspector_frames.sh [BUILD_DIR (default build)] [RUNS (default 5)] [FRAMES (300)]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=$(realpath "${1:-build}")/phong-demo
runs=${2:-5}
frames=${3:-300}
command -v Xvfb >/dev/null || { echo "inspector_frames: needs Xvfb" >&2; exit 2; }
. bench/xvfb.sh
BENCH_XVFB=
trap 'kill ${BENCH_XVFB:-} 2>/dev/null || true' EXIT
start_xvfb 1600x1000x24
median_of() { # view arguments...; prints the run's median frame time in ms
  DISPLAY=$BENCH_DISPLAY "$exe" view assets/scenes/report.json --benchmark-frames "$frames" --width 1280 \
    --height 720 "$@" | awk '/^frame time:/ { gsub("ms,", "", $4); print $4 }'
}
off=() on=()
for run in $(seq "$runs"); do
  off+=("$(median_of)")
  on+=("$(median_of --pick 560 300)")
  echo "run $run: inspector off ${off[-1]} ms, on ${on[-1]} ms"
done
mid() { printf '%s\n' "$@" | sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
echo "median of medians: off $(mid "${off[@]}") ms, on $(mid "${on[@]}") ms; the inspector adds" \
  "$(awk -v a="$(mid "${on[@]}")" -v b="$(mid "${off[@]}")" 'BEGIN { printf "%.2f", a - b }') ms"
