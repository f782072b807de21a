#!/usr/bin/env python3
"""`phong-demo grade` through the real binary.

- The project's own shaders/phong.frag scores full marks (exit 0).
- Each known mistake of shaders/mistakes.json, applied to phong.frag and graded as if it were a
  student's file, fails (exit 1) and is named first in the diagnosis: the catalogue's mistakes
  are each told apart by the cases.
- The report's code as written (REPORT_EXACT forced on) is named as report_exact.
- A file that does not compile is exit 2, with the driver's message at the student's file and
  line; --json is one object whose score agrees with the table's.

usage: grade_test.py PHONG_DEMO_EXE SOURCE_DIR
"""
import json
import os
import xml.etree.ElementTree as ElementTree
import subprocess
import tempfile

from script_checks import check, run_script



def run(exe, *args):
    return subprocess.run([exe, "grade", *args], capture_output=True, text=True, timeout=300)


def main(exe, source):
    shader = os.path.join(source, "shaders", "phong.frag")
    with open(shader, encoding="utf-8") as f:
        text = f.read()
    with open(os.path.join(source, "shaders", "mistakes.json"), encoding="utf-8") as f:
        catalogue = json.load(f)["mistakes"]

    done = run(exe, shader)
    check("the project's shader scores full marks",
          done.returncode == 0 and "score:" in done.stdout and "FAIL" not in done.stdout,
          done.stdout[-400:] + done.stderr)
    with tempfile.TemporaryDirectory(prefix="phong_grade_test_") as tmp:
        for mistake in catalogue:
            mistaken = text
            for before, after in mistake["replace"]:
                check(f"{mistake['name']}: its text is in phong.frag", before in mistaken)
                mistaken = mistaken.replace(before, after, 1)
            student = os.path.join(tmp, mistake["name"] + ".frag")
            with open(student, "w", encoding="utf-8") as f:
                f.write(mistaken)
            done = run(exe, student)
            first = next((line for line in done.stdout.splitlines()
                          if line.startswith("diagnosis:")), "")
            check(f"{mistake['name']} is named first",
                  done.returncode == 1 and f"match {mistake['name']} (" in first,
                  first or done.stdout[-300:] + done.stderr)

        report = os.path.join(tmp, "report_exact.frag")
        with open(report, "w", encoding="utf-8") as f:
            f.write(text.replace("const bool CORRECTED = (REPORT_EXACT == 0);",
                                 "const bool CORRECTED = false;", 1))
        done = run(exe, report)
        check("the report's code is named report_exact",
              done.returncode == 1 and "diagnosis: your frames match report_exact" in done.stdout,
              done.stdout[-300:])

        broken = os.path.join(tmp, "broken.frag")
        lines = text.splitlines()
        lines[9] = "this is not GLSL;"  # line 10 of the student's file
        with open(broken, "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
        done = run(exe, broken)
        check("a file that does not compile is exit 2 at its line",
              done.returncode == 2 and len(done.stderr.splitlines()) == 1 and
              "broken.frag:10:" in done.stderr, done.stderr)

        junit = os.path.join(tmp, "grade.xml")
        done = run(exe, os.path.join(tmp, "blinn_phong.frag"), "--junit", junit)
        try:
            suite = ElementTree.parse(junit).getroot()
            failed = [case for case in suite.iter("testcase") if case.find("failure") is not None]
            check("--junit: a testcase per case, the diagnosis in each failure",
                  suite.get("failures") == str(len(failed)) and len(failed) > 0 and
                  int(suite.get("tests")) > len(failed) and
                  all("blinn_phong" in case.find("failure").get("message") for case in failed))
        except (OSError, ElementTree.ParseError) as e:
            check("--junit writes XML", False, str(e))

        done = run(exe, os.path.join(tmp, "blinn_phong.frag"), "--json")
        try:
            graded = json.loads(done.stdout)
            check("--json: one object, the score and the diagnosis",
                  graded["score"][0] < graded["score"][1] and
                  graded["diagnosis"][0]["mistake"] == "blinn_phong", done.stdout[:300])
        except (ValueError, KeyError, IndexError) as e:
            check("--json parses", False, f"{e}: {done.stdout[:300]}")


if __name__ == "__main__":
    run_script(main, __doc__)
