#!/usr/bin/env python3
"""`phong-demo handout DIR`: the kit a lecturer hands out (issue 34, in part).

- It writes the starter phong.frag, contract.glsl and README.md, and nothing else.
- No solution in it: no file of the kit is the project's phong.frag, and the starter graded
  unchanged scores at most a third of the cases.
- The starter is an exercise file a first-year student can read: at most 120 lines, none of the
  tool's machinery (no preprocessor, LIGHTING_MODEL, SHOW_MAP, GOURAUD, REPORT_EXACT, the light
  masks), a TODO for each part of the sum.
- The kit's contract.glsl is the harness's own (one source), and the README's commands run.
- A folder that exists and is not empty is refused in one line, and left as it was.

usage: handout_test.py PHONG_DEMO_EXE SOURCE_DIR
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from script_checks import check, run_script  # noqa: E402


def main(exe, source):
    tmp = tempfile.mkdtemp(prefix="phong_handout_")
    try:
        kit = os.path.join(tmp, "kit")
        done = subprocess.run([exe, "handout", kit], capture_output=True, text=True, timeout=60)
        files = sorted(os.listdir(kit)) if os.path.isdir(kit) else []
        check("handout writes the starter, the contract and the README",
              done.returncode == 0 and files == ["README.md", "contract.glsl", "phong.frag"],
              f"{files} {done.stderr}")
        solution = open(os.path.join(source, "shaders", "phong.frag"), "rb").read()
        check("no file of the kit is the solution",
              all(open(os.path.join(kit, f), "rb").read() != solution for f in files))
        check("the kit's contract.glsl is the harness's",
              open(os.path.join(kit, "contract.glsl"), "rb").read() ==
              open(os.path.join(source, "shaders", "contract.glsl"), "rb").read())

        starter = open(os.path.join(kit, "phong.frag"), encoding="utf-8").read()
        machinery = [word for word in ("#if", "#define", "LIGHTING_MODEL", "SHOW_MAP", "GOURAUD",
                                       "REPORT_EXACT", "LIGHT_COUNT", "_LIGHTS", "mayBeOn",
                                       "hasSpecular", "void main")
                     if word in starter]
        check("the starter is at most 120 lines, with none of the tool's machinery",
              len(starter.splitlines()) <= 120 and not machinery,
              f"{len(starter.splitlines())} lines, {machinery}")
        todos = re.findall(r"TODO (\d+)", starter)
        check("... and a TODO for each part of the sum, in order",
              todos == [str(i) for i in range(1, 8)], str(todos))

        done = subprocess.run([exe, "grade", os.path.join(kit, "phong.frag"), "--json"],
                              capture_output=True, text=True, timeout=600)
        score = json.loads(done.stdout or "{}").get("score", [0, 0])
        check("the starter graded unchanged scores at most a third of the cases",
              done.returncode == 1 and score[1] > 0 and 3 * score[0] <= score[1],
              f"{score} {done.stderr[-300:]}")

        readme = open(os.path.join(kit, "README.md"), encoding="utf-8").read()
        for command in ("phong-demo view --shader phong.frag", "phong-demo grade phong.frag"):
            check(f"the README says `{command}`", command in readme)
        done = subprocess.run([exe, "view", "--help"], capture_output=True, text=True, timeout=60)
        check("... and view takes --shader", "--shader" in done.stdout, done.stdout[-200:])

        # "kit2/" as a shell completes it, into an empty folder: the kit, readable by others.
        empty = os.path.join(tmp, "kit2")
        os.makedirs(empty)
        done = subprocess.run([exe, "handout", empty + "/"], capture_output=True, text=True,
                              timeout=60)
        check("handout kit/ into an empty folder writes the kit there, readable by others",
              done.returncode == 0 and sorted(os.listdir(empty)) == files and
              os.stat(empty).st_mode & 0o005 == 0o005, done.stderr + oct(os.stat(empty).st_mode))

        # A folder that is not empty: refused, nothing of it touched.
        taken = os.path.join(tmp, "taken")
        os.makedirs(taken)
        open(os.path.join(taken, "notes.txt"), "w").write("mine\n")
        done = subprocess.run([exe, "handout", taken], capture_output=True, text=True, timeout=60)
        check("a folder that is not empty is refused in one line and left as it was",
              done.returncode == 1 and len(done.stderr.splitlines()) == 1 and
              "not an empty folder" in done.stderr and os.listdir(taken) == ["notes.txt"] and
              not done.stdout, done.stderr)
        left = [n for n in os.listdir(tmp) if n.startswith(".")]
        check("... and no half-made kit is left beside it", not left, str(left))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    run_script(main, __doc__)
