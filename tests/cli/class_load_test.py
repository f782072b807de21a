#!/usr/bin/env python3
"""A class graded --jobs 8 on whatever cores the machine has (issue 33): the time limits mean the
student's shader, not the machine's load.

- Each student's --timeout counts the CPU time of drawing their own cases, so 8 at once on 2
  cores (each given a quarter of a core, 4 times the wall-clock time) all finish: every correct
  student has full marks and every wrong one the score and diagnosis it gets graded alone.
- A shader that loops is still stopped at its limit, and said to be.
- The diagnosis has its own limit: past it the score stands and the report says the diagnosis
  was cut short.

usage: class_load_test.py PHONG_DEMO_EXE SOURCE_DIR
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from script_checks import check, run_script  # noqa: E402

TIMEOUT = "5"  # seconds of CPU time: a correct grading uses well under 1 on any machine


def main(exe, source):
    students = os.path.join(source, "tests", "students")
    wrong = ["blinn_phong_h_not_normalised.frag", "specular_with_kd.frag",
             "spot_exponent_ignored.frag", "ambient_without_kd.frag"]
    tmp = tempfile.mkdtemp(prefix="phong_class_load_")
    try:
        folder = os.path.join(tmp, "class")
        os.makedirs(folder)
        for i in range(8):
            shutil.copy(os.path.join(students, "correct_inline.frag"),
                        os.path.join(folder, f"right{i}.frag"))
        for i, name in enumerate(wrong * 2):
            shutil.copy(os.path.join(students, name), os.path.join(folder, f"wrong{i}.frag"))
        text = open(os.path.join(source, "shaders", "phong.frag")).read()
        open(os.path.join(folder, "loop.frag"), "w").write(text.replace(
            "vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {",
            "vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {\n"
            "  for (int j = 0; j < lightCount;) { Kd = Kd * 0.5 + 0.1; }", 1))

        # Each wrong shader graded alone, on an idle machine: what the class must say too.
        alone = {}
        for name in wrong:
            done = subprocess.run([exe, "grade", os.path.join(students, name), "--json",
                                   "--timeout", TIMEOUT], capture_output=True, text=True,
                                  timeout=600)
            doc = json.loads(done.stdout or "{}")
            best = doc.get("diagnosis") or [{}]
            alone[name] = (doc.get("score"), best[0].get("mistake"))

        table = os.path.join(tmp, "class.csv")
        done = subprocess.run([exe, "grade", folder, "--jobs", "8", "--timeout", TIMEOUT,
                               "--csv", table], capture_output=True, text=True, timeout=900)
        rows = {}
        if os.path.exists(table):
            with open(table, newline="", encoding="utf-8") as f:
                rows = {row["student"]: row for row in csv.DictReader(f)}
        check("--jobs 8: every submission has a row", len(rows) == 17, str(sorted(rows)))
        unfinished = sorted(s for s, row in rows.items() if row.get("outcome") == "did not finish")
        check("--jobs 8 --timeout 5: only the loop did not finish", unfinished == ["loop"],
              str(unfinished) + done.stderr[-400:])
        check("... said to have timed out in CPU time",
              "timed out after 5 s of CPU time" in rows.get("loop", {}).get("diagnosis", ""),
              str(rows.get("loop")))
        right = [s for s in rows if s.startswith("right")]
        check("--jobs 8: every correct student has full marks",
              len(right) == 8 and all(rows[s]["diagnosis"] == "full marks" for s in right),
              str({s: rows[s]["diagnosis"] for s in right}))
        for i, name in enumerate(wrong * 2):
            row = rows.get(f"wrong{i}", {})
            score, mistake = alone[name]
            said = f"{row.get('passed')}/{row.get('cases')}"
            check(f"--jobs 8: wrong{i} ({name}) has the score and diagnosis it has alone",
                  score is not None and said == f"{score[0]}/{score[1]}" and
                  (mistake is None or row.get("diagnosis", "").startswith(mistake)),
                  f"class: {said} {row.get('diagnosis')!r}; alone: {score} {mistake!r}")

        # The diagnosis's own limit: cut short, the score stands.
        shader = os.path.join(students, "specular_with_kd.frag")
        done = subprocess.run([exe, "grade", shader, "--json", "--diagnosis-timeout", "0.1"],
                              capture_output=True, text=True, timeout=600)
        doc = json.loads(done.stdout or "{}")
        cut = doc.get("diagnosis_cut_short", "")
        check("a diagnosis past --diagnosis-timeout is cut short, said so, the score kept",
              done.returncode == 1 and doc.get("score") == alone[
                  "specular_with_kd.frag"][0] and "the diagnosis was cut short" in cut and
              "--diagnosis-timeout" in cut and not doc.get("diagnosis"),
              done.stdout[-300:] + done.stderr[-300:])
        done = subprocess.run([exe, "grade", shader, "--diagnosis-timeout", "0.1"],
                              capture_output=True, text=True, timeout=600)
        check("... and the table says it under diagnosis:",
              "diagnosis: the diagnosis was cut short" in done.stdout, done.stdout[-400:])
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    run_script(main, __doc__)
