#!/usr/bin/env bash
# Makes the zip to upload as a Gradescope programming assignment's autograder: setup.sh and
# run_autograder (tools/gradescope/) at its top, and this repository's HEAD as phong-demo/.
# Commit first: uncommitted changes are not in the bundle.
#
#   scripts/make-gradescope-bundle.sh [OUT.zip]      (default: gradescope-autograder.zip)
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(realpath -m "${1:-gradescope-autograder.zip}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp tools/gradescope/setup.sh tools/gradescope/run_autograder "$work/"
mkdir "$work/phong-demo"
git archive HEAD | tar -x -C "$work/phong-demo"
python3 - "$work" "$out" <<'PY'
import os, sys, zipfile
work, out = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(out + ".tmp", "w", zipfile.ZIP_DEFLATED) as bundle:
    for folder, _, files in os.walk(work):
        for name in sorted(files):
            path = os.path.join(folder, name)
            info = zipfile.ZipInfo.from_file(path, os.path.relpath(path, work))
            info.compress_type = zipfile.ZIP_DEFLATED
            with open(path, "rb") as f:
                bundle.writestr(info, f.read())  # keeps the files' modes (setup.sh runs)
os.replace(out + ".tmp", out)
PY
echo "$out"
