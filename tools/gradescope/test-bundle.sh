#!/usr/bin/env bash
# The Gradescope bundle end to end, laid out as Gradescope lays it out: run as root in a bare
# Debian or Ubuntu (../shared/tools/fresh-debian.sh 'tools/gradescope/test-bundle.sh'), from a
# clone of this repository. Makes the bundle, unpacks it into /autograder/source, runs setup.sh
# there, then grades seven submissions through /autograder/run_autograder and checks each
# /autograder/results/results.json: a correct shader (full marks), a known mistake (named), one
# that does not build and one that never finishes (0 points, the reason said), a macOS zip
# (__MACOSX/ left out), two shaders with a phong.frag at the top (it is graded, and named), two
# with none (0 points: it cannot choose, both named).
set -euo pipefail
cd "$(dirname "$0")/../.."
repo=$(pwd)
bundle=$(scripts/make-gradescope-bundle.sh /tmp/phong-gradescope-bundle.zip)
rm -rf /autograder
mkdir -p /autograder/source /autograder/submission /autograder/results
python3 - "$bundle" /autograder/source <<'PY'
import os, sys, zipfile
with zipfile.ZipFile(sys.argv[1]) as bundle:
    for info in bundle.infolist():
        path = bundle.extract(info, sys.argv[2])
        mode = info.external_attr >> 16
        if mode:
            os.chmod(path, mode & 0o7777)  # as unzip keeps them
PY
cp /autograder/source/run_autograder /autograder/run_autograder
(cd /autograder/source && bash ./setup.sh)

grade_submission() {  # NAME: grades what /autograder/submission holds, checks results.json
  PHONG_GRADE_ARGS="--timeout 10" /autograder/run_autograder >/dev/null 2>&1
  python3 - "$1" /autograder/results/results.json <<'PY'
import json, sys
name, path = sys.argv[1], sys.argv[2]
r = json.load(open(path))
lines = r["output"].splitlines()
said = "\n".join(lines[1:]) if lines and lines[0].startswith("graded: ") else r["output"]
checks = {  # evaluated for the one submission only: a result that was not graded has no max
    "correct": lambda: r["score"] == r["max_score"] >= 30 and len(r["tests"]) == r["max_score"]
    and lines[0] == "graded: phong.frag",
    "mistake": lambda: 0 < r["score"] < r["max_score"] and "blinn_phong" in said,
    "broken": lambda: r["score"] == 0 and said.startswith("does not build: "),
    "looping": lambda: r["score"] == 0 and "did not finish: timed out after 10 s of CPU time" in said,
    "macos_zip": lambda: r["score"] == r["max_score"] and lines[0] == "graded: mine.frag",
    "two_shaders": lambda: r["score"] == r["max_score"] and lines[0] == "graded: phong.frag",
    "cannot_choose": lambda: r["score"] == 0 and "cannot choose: a.frag, b.frag" in r["output"],
}
ok = checks[name]()
print(f"{'ok  ' if ok else 'FAIL'} {name}: score {r['score']}"
      f"{'/' + str(r['max_score']) if 'max_score' in r else ''}: {' | '.join(lines[:2])}")
sys.exit(0 if ok else 1)
PY
}

submit() {  # NAME FILE: the submission holds FILE as phong.frag
  rm -rf /autograder/submission/* /autograder/results/*
  cp "$2" /autograder/submission/phong.frag
  grade_submission "$1"
}

work=$(mktemp -d)
sed 's|vec3 R = reflect(-L, N);|vec3 H = normalize(L + V);|; s|pow(max(dot(R, V), 0.0), shininess)|pow(max(dot(N, H), 0.0), shininess)|' \
  "$repo/shaders/phong.frag" >"$work/mistake.frag"
sed 's|vec3 V = normalize(-P);|vec3 V = normalize(-P)|' "$repo/shaders/phong.frag" >"$work/broken.frag"
sed 's|vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {|&\n  for (int j = 0; j < lightCount;) { Kd = Kd * 0.5 + 0.1; }|' \
  "$repo/shaders/phong.frag" >"$work/looping.frag"
status=0
submit correct "$repo/tests/students/correct_helpers.frag" || status=1
submit mistake "$work/mistake.frag" || status=1
submit broken "$work/broken.frag" || status=1
submit looping "$work/looping.frag" || status=1
# A zip made on a Mac: mine.frag and __MACOSX/._mine.frag (its resource fork, binary).
rm -rf /autograder/submission/* /autograder/submission/.[!.]* /autograder/results/*
cp "$repo/tests/students/correct_inline.frag" /autograder/submission/mine.frag
mkdir /autograder/submission/__MACOSX
printf '\0\5\26\7\0\2' >/autograder/submission/__MACOSX/._mine.frag
grade_submission macos_zip || status=1
# Two shaders: the phong.frag at the top wins over an old one in a folder, and is named.
rm -rf /autograder/submission/* /autograder/results/*
cp "$repo/tests/students/correct_inline.frag" /autograder/submission/phong.frag
mkdir /autograder/submission/viejo
cp "$work/mistake.frag" /autograder/submission/viejo/phong.frag
grade_submission two_shaders || status=1
# Two shaders and no phong.frag at the top: 0 points, both named.
rm -rf /autograder/submission/* /autograder/results/*
cp "$repo/tests/students/correct_inline.frag" /autograder/submission/a.frag
cp "$work/mistake.frag" /autograder/submission/b.frag
grade_submission cannot_choose || status=1
rm -rf "$work"
[ $status -eq 0 ] && echo "gradescope bundle: 7 of 7 submissions graded as expected"
exit $status
