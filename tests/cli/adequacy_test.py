#!/usr/bin/env python3
"""Mutation adequacy and the diagnosis beyond the catalogue, through the real binary.

- `grade --adequacy` on the default suite: a row per operator, no surviving mutant (exit 0);
  the equivalent ones are listed with why.
- On a suite of one case (ambient_only) most mutants survive: they are listed, exit 1 (the test
  that would fail on a survivor can fail).
- The confusion test: every killed mutant written as a student's file (--write-mutants) and
  graded as a class (--jobs 2, --csv): each is explained in all of its failing cases (by itself,
  an edit the cases cannot tell from it, or a catalogue mistake whose frames are the same), or
  its frames are said to be one flat colour; most are named as themselves.
- The mutants' frames: drawn the first time a diagnosis needs them (a file in
  PHONG_DEMO_CACHE_DIR), used as they are the next time; a corrupt file is drawn again, never
  trusted; another phong.frag is another key, another file.

ADEQUACY_TEST=--quick leaves the confusion test out (a quick run while working on the grader).

usage: adequacy_test.py PHONG_DEMO_EXE SOURCE_DIR
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from script_checks import check, run_script  # noqa: E402


def grade(exe, *args, env=None):
    return subprocess.run([exe, "grade", *args], capture_output=True, text=True, timeout=1200,
                          env=env)


def diagnosis(stdout):
    return [line for line in stdout.splitlines() if line.startswith("diagnosis:")]


def check_adequacy(exe, source, tmp):
    done = grade(exe, "--adequacy", "--equivalent")
    rows = [line.split() for line in done.stdout.splitlines()]
    operators = [r[0] for r in rows[1:] if len(r) == 5 and r[1].isdigit()]
    check("--adequacy: a row per operator, swap to ignore_switch",
          "swap" in operators and "ignore_switch" in operators and len(operators) >= 13,
          done.stdout[:600])
    summary = [line for line in done.stdout.splitlines() if " mutants of shade()" in line]
    check("--adequacy: no mutant of shade() survives the default suite (exit 0)",
          done.returncode == 0 and summary and ", 0 surviving," in summary[0],
          done.stdout[-1500:] + done.stderr[-500:])
    equivalent = [line for line in done.stdout.splitlines() if line.startswith("equivalent ")]
    check("--adequacy --equivalent: each equivalent mutant listed with why",
          equivalent and all("no pixel of the 240 sweep scenes differs" in line
                             for line in equivalent), "\n".join(equivalent[:5]))

    # One case: the suite sees almost nothing.
    one = os.path.join(tmp, "one_case")
    os.makedirs(one)
    scene = json.load(open(os.path.join(source, "tests", "frames", "scenes", "ambient_only.json")))
    scene["mesh"] = os.path.join(source, "assets", "models", "cube.gltf")
    json.dump(scene, open(os.path.join(one, "ambient_only.json"), "w"))
    done = grade(exe, "--adequacy", "--cases", one, "--sweep", "12")
    survivors = [line for line in done.stdout.splitlines() if line.startswith("surviving ")]
    check("--adequacy on one case: the mutants it misses listed, exit 1",
          done.returncode == 1 and len(survivors) > 50 and
          any("normalize(-P) written (-P)" in line for line in survivors),
          done.stdout[-800:] + done.stderr[-300:])


def check_confusion(exe, tmp):
    mutants = os.path.join(tmp, "mutants")
    done = grade(exe, "--adequacy", "--write-mutants", mutants)
    files = sorted(os.listdir(mutants)) if os.path.isdir(mutants) else []
    check("--write-mutants: each killed mutant as a student's file", len(files) > 150,
          done.stderr[-300:])
    table = os.path.join(tmp, "mutants.csv")
    # A generous limit: this is no test of timeouts, and ctest may run it beside others.
    done = grade(exe, mutants, "--jobs", "2", "--csv", table, "--timeout", "300")
    rows = list(csv.DictReader(open(table))) if os.path.exists(table) else []
    check("the mutants graded as a class: a row each", len(rows) == len(files),
          f"{len(rows)} rows for {len(files)} files: {done.stderr[-300:]}")
    unexplained, self_named = [], 0
    for row in rows:
        said = row["diagnosis"]
        full = re.match(r"(\S+) \((\d+) of (\d+) failing cases\)", said)
        flat = re.match(r"your frames are (black|white|one flat colour)", said)
        if full and full.group(2) == full.group(3):
            self_named += full.group(1) == "edit:" + row["student"].replace("-", "@", 1) \
                .replace("-", ":", 1).replace("-", "/", 1)
        elif not flat:
            unexplained.append(f"{row['student']}: {said}")
    check("confusion: every killed mutant's failing cases explained in full (or its frames flat)",
          rows and not unexplained, "; ".join(unexplained[:8]))
    check("confusion: most mutants named as themselves",
          rows and self_named >= len(rows) // 2, f"{self_named} of {len(rows)}")
    print(f"    {self_named} of {len(rows)} mutants named as themselves; the others as an edit or "
          "a catalogue mistake with the same frames")


def check_cache(exe, source, tmp):
    cache = os.path.join(tmp, "cache")
    env = dict(os.environ, PHONG_DEMO_CACHE_DIR=cache)
    student = os.path.join(source, "tests", "students", "view_vector_not_normalised.frag")
    first = grade(exe, student, env=env)
    files = sorted(os.listdir(cache)) if os.path.isdir(cache) else []
    named = diagnosis(first.stdout)
    check("a diagnosis beyond the catalogue draws the mutants' frames once, into the cache",
          first.returncode == 1 and len(files) == 1 and files[0].startswith("mutant-frames-") and
          named and "normalize(-P) written (-P)" in named[0],
          " | ".join(named) + first.stderr[-300:])
    if len(files) != 1:
        return
    path = os.path.join(cache, files[0])
    kept = open(path, "rb").read()
    again = grade(exe, student, env=env)
    check("warm: the same diagnosis from the file as it is",
          diagnosis(again.stdout) == named and open(path, "rb").read() == kept)
    broken = bytearray(kept)
    broken[len(broken) // 2] ^= 0x5A
    open(path, "wb").write(bytes(broken))
    again = grade(exe, student, env=env)
    check("a corrupt file is drawn again, not trusted: the same diagnosis, the file whole again",
          diagnosis(again.stdout) == named and open(path, "rb").read() == kept,
          " | ".join(diagnosis(again.stdout)))
    open(path, "wb").write(kept[: len(kept) // 3])
    again = grade(exe, student, env=env)
    check("a truncated file is drawn again", diagnosis(again.stdout) == named and
          open(path, "rb").read() == kept)

    # Another phong.frag (a comment added): another key, another file.
    data = os.path.join(tmp, "data")
    os.makedirs(data)
    for name in ("assets", "tests"):
        os.symlink(os.path.join(source, name), os.path.join(data, name))
    shutil.copytree(os.path.join(source, "shaders"), os.path.join(data, "shaders"))
    with open(os.path.join(data, "shaders", "phong.frag"), "a") as f:
        f.write("// a comment: the same shader, another text\n")
    again = grade(exe, student, env=dict(env, PHONG_DEMO_DATA_DIR=data))
    check("another phong.frag: its mutants drawn under another key",
          again.returncode == 1 and len(os.listdir(cache)) == 2,
          str(os.listdir(cache)) + again.stderr[-300:])


def main(exe, source):
    source = os.path.abspath(source)
    tmp = tempfile.mkdtemp(prefix="phong_adequacy_test_")
    try:
        check_adequacy(exe, source, tmp)
        check_cache(exe, source, tmp)
        if "--quick" not in os.environ.get("ADEQUACY_TEST", ""):
            check_confusion(exe, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    run_script(main, __doc__)
