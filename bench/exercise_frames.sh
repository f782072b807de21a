#!/usr/bin/env bash
# The viewer's frame time with four fragment shaders of the same sum, under Xvfb, the default
# scene at 1280×720: the project's shaders/phong.frag (the solution, an exercise file like a
# student's, its lights made constant by harness/lights.glsl); a student's exercise file (tests/students/exercise_correct.frag: only
# shade(), its lights made constant by harness/lights.glsl), once as it is, its light loop with
# a `continue` (Mesa 22.3 does not unroll such a loop), and once with `if (light.enabled) {...}`
# instead; and a whole-stage file that knows no masks (tests/students/correct_inline.frag).
# Interleaved RUNS times; prints every run and the medians.
# usage: bench/exercise_frames.sh [BUILD_DIR (default build)] [RUNS (default 3)] [FRAMES (300)]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=$(realpath "${1:-build}")/phong-demo
runs=${2:-3}
frames=${3:-300}
command -v Xvfb >/dev/null || { echo "exercise_frames: needs Xvfb" >&2; exit 2; }
. bench/xvfb.sh
BENCH_XVFB=
trap 'kill ${BENCH_XVFB:-} 2>/dev/null || true' EXIT
start_xvfb 2000x1200x24
one() { # label shader
  DISPLAY=$BENCH_DISPLAY "$exe" view assets/scenes/default.json --shader "$2" \
    --benchmark-frames "$frames" --width 1280 --height 720 2>/dev/null |
    awk -v label="$1" '/^frame time:/ { gsub(",", "", $4); viewer = $4 }
      END { printf "%s %s ms\n", label, viewer }'
}
results=$(mktemp)
without_continue=$(mktemp --suffix=.frag)
trap 'kill ${BENCH_XVFB:-} 2>/dev/null || true; rm -f "$without_continue"' EXIT
python3 - tests/students/exercise_correct.frag "$without_continue" <<'PY'
import sys
text = open(sys.argv[1], encoding="utf-8").read()
start = text.index("    if (!light.enabled) continue;\n")
end = text.index("  }\n  return clamp(")
body = text[start + len("    if (!light.enabled) continue;\n"):end]
assert body, "no light loop with a continue"
text = text[:start] + "    if (light.enabled) {\n" + body + "    }\n" + text[end:]
open(sys.argv[2], "w", encoding="utf-8").write(text)
PY
for run in $(seq "$runs"); do
  one project shaders/phong.frag | tee -a "$results"
  one exercise-continue tests/students/exercise_correct.frag | tee -a "$results"
  one exercise-if "$without_continue" | tee -a "$results"
  one whole-no-masks tests/students/correct_inline.frag | tee -a "$results"
done
echo "medians over $runs runs (ms per frame):"
for label in project exercise-continue exercise-if whole-no-masks; do
  awk -v label="$label" '$1 == label { print $2 }' "$results" | sort -n |
    awk -v label="$label" '{ a[NR] = $1 } END { printf "  %-17s %s\n", label, a[int((NR + 1) / 2)] }'
done
rm -f "$results"
