#!/usr/bin/env bash
# Grades a generated class of 60 submissions with `grade DIR --jobs 2` (the corpus of
# tests/students/, correct and wrong, then each mistake of shaders/mistakes.json, to 60) twice:
# first with no mutant frames on disk (a fresh PHONG_DEMO_CACHE_DIR: the class draws them once,
# the first uncached diagnosis), then warm. Then one correct and one wrong submission (outside
# the catalogue: the mutants name it) alone, from process start, five times each. Prints the
# figures; asserts nothing. Issue 32's goals on the project's 2-core machine: 60 submissions in
# at most 3 minutes with the first, uncached diagnosis; one correct submission in at most 2 s, a
# wrong one diagnosed in at most 5 s warm.
#
#   bench/grade_class_bench.sh [BUILD_DIR]      (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
exe=$(realpath "${1:-build}/phong-demo")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$work/class" <<'PY'
import json, os, shutil, sys
out = sys.argv[1]
os.makedirs(out)
source = open("shaders/phong.frag").read()
kinds = [(name[:-5], open("tests/students/" + name, "rb").read())
         for name in sorted(os.listdir("tests/students")) if name.endswith(".frag")]
for mistake in json.load(open("shaders/mistakes.json"))["mistakes"]:
    text = source
    for before, after in mistake["replace"]:
        text = text.replace(before, after, 1)
    kinds.append((mistake["name"], text.encode()))
for i in range(60):
    name, text = kinds[i % len(kinds)]
    with open(os.path.join(out, f"student{i:02d}_{name}.frag"), "wb") as f:
        f.write(text)
PY
export PHONG_DEMO_CACHE_DIR="$work/mutant-cache"
for run in "uncached (the mutants' frames drawn once)" "warm"; do
  start=$(date +%s.%N)
  "$exe" grade "$work/class" --jobs 2 >"$work/class.txt" || true
  end=$(date +%s.%N)
  python3 - "$start" "$end" "$work/class.txt" "$run" <<'PY'
import sys
start, end, text = float(sys.argv[1]), float(sys.argv[2]), open(sys.argv[3]).read()
students = [l for l in text.splitlines() if l.startswith("student")]
print(f"grade DIR --jobs 2, {sys.argv[4]}: {len(students)} submissions in {end - start:.1f} s, "
      f"{(end - start) / max(len(students), 1):.2f} s a submission")
print(text[text.index("class:"):].splitlines()[0])
PY
done
times=()
for _ in 1 2 3 4 5; do
  s=$(date +%s.%N)
  "$exe" grade tests/students/correct_helpers.frag >/dev/null
  e=$(date +%s.%N)
  times+=("$(python3 -c "print(f'{$e - $s:.2f}')")")
done
echo "one correct submission, process start to exit: ${times[*]} s (median $(printf '%s\n' "${times[@]}" | sort -n | sed -n 3p) s)"
times=()
for _ in 1 2 3 4 5; do
  s=$(date +%s.%N)
  "$exe" grade tests/students/view_vector_not_normalised.frag >/dev/null || true
  e=$(date +%s.%N)
  times+=("$(python3 -c "print(f'{$e - $s:.2f}')")")
done
echo "one wrong submission outside the catalogue, warm: ${times[*]} s (median $(printf '%s\n' "${times[@]}" | sort -n | sed -n 3p) s)"
echo "on: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
