#!/usr/bin/env bash
# Wall time of the reference-frame suite (issue 4 asks for under 20 s on the 2-core machine).
# Times `ctest -L frames` serially and with -j$(nproc), and `frames.py run` (one process renders,
# the comparisons run in threads), RUNS times each; prints every run and the median.
# usage: bench/frames_suite.sh [BUILD_DIR (default build)] [RUNS (default 3)]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=$(realpath "${1:-build}")
runs=${2:-3}
if [ ! -x "$build_dir/phong-demo" ] || [ ! -f "$build_dir/tests/frames/CTestTestfile.cmake" ]; then
  echo "frames_suite: build first: cmake -S . -B $build_dir && cmake --build $build_dir" >&2
  exit 2
fi

seconds() { # runs "$@" quietly, prints its wall time; fails when it fails
  local start end
  start=$(date +%s%N)
  "$@" >/dev/null 2>&1 || { echo "frames_suite: failed: $*" >&2; return 1; }
  end=$(date +%s%N)
  awk -v ns=$((end - start)) 'BEGIN { printf "%.2f", ns / 1e9 }'
}

measure() { # label, command...
  local label=$1 times=() t
  shift
  for _ in $(seq "$runs"); do
    t=$(seconds "$@")
    times+=("$t")
  done
  median=$(printf '%s\n' "${times[@]}" | sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }')
  printf '%-34s median %6.2f s   (runs: %s)\n' "$label" "$median" "${times[*]}"
}

cases=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["cases"]))' tests/frames/cases.json)
echo "frame suite: $cases cases, $runs runs each, $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
measure "ctest -L frames" ctest --test-dir "$build_dir" -L frames
measure "ctest -L frames -j$(nproc)" ctest --test-dir "$build_dir" -L frames -j"$(nproc)"
measure "frames.py run" /usr/bin/python3 tests/frames/frames.py run --build-dir "$build_dir"
