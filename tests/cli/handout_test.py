#!/usr/bin/env python3
"""`phong-demo handout DIR`: the kit a lecturer hands out (issue 34, in part).

- It writes the starter phong.frag, contract.glsl, README.md and the self-check's reference/.
- No solution in it: no file of the kit is the project's phong.frag, and the starter graded
  unchanged scores at most a third of the cases.
- The starter is an exercise file a first-year student can read: at most 120 lines, none of the
  tool's machinery (no preprocessor, LIGHTING_MODEL, SHOW_MAP, GOURAUD, REPORT_EXACT, the light
  masks), a TODO for each part of the sum.
- The kit's contract.glsl is the harness's own (one source), and the README's commands run.
- A folder that exists and is not empty is refused in one line, and left as it was.
- The self-check: its reference/ frames are the solution's of every graded case. A file in the
  kit is graded against them (and says so), without the solution: a correct exercise file and a
  correct whole file get full marks, a catalogue mistake is named as the solution's grading names
  it, and the starter's score is the one the solution gives. Where the solution is absent
  (a data folder without shaders/phong.frag), the kit still grades, and a file outside a kit is
  refused in one line.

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
        check("handout writes the starter, the contract, the README and the self-check's frames",
              done.returncode == 0 and
              files == ["README.md", "contract.glsl", "phong.frag", "reference"],
              f"{files} {done.stderr}")
        files = [f for f in files if f != "reference"]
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
        graded = json.loads(done.stdout or "{}")
        check("the starter graded unchanged scores at most a third of the cases",
              done.returncode == 1 and score[1] > 0 and 3 * score[0] <= score[1],
              f"{score} {done.stderr[-300:]}")
        check("... graded in the kit, against its frames, as it says",
              graded.get("mode") == "kit" and os.path.samefile(graded.get("kit"), kit),
              str(graded.get("mode")))
        done = subprocess.run([exe, "grade", os.path.join(kit, "phong.frag"), "--json",
                               "--no-kit"], capture_output=True, text=True, timeout=600)
        with_solution = json.loads(done.stdout or "{}")
        check("... with the score the solution gives it",
              with_solution.get("mode") == "solution" and with_solution.get("score") == score,
              f"{with_solution.get('score')} {score}")

        page = os.path.join(tmp, "page")
        subprocess.run([exe, "grade", os.path.join(kit, "phong.frag"), "--report", page],
                       capture_output=True, text=True, timeout=600)
        html = open(os.path.join(page, "index.html"), encoding="utf-8").read() \
            if os.path.isfile(os.path.join(page, "index.html")) else ""
        check("... and its --report page says it is a self-check, not the solution's grading",
              "a self-check against the kit" in html and "shaders/phong.frag</code>," not in html,
              html[:300])

        index = json.load(open(os.path.join(kit, "reference", "kit.json"), encoding="utf-8"))
        cases = sorted(n[:-5] for n in os.listdir(os.path.join(source, "tests", "frames", "scenes")))
        check("reference/: the solution's frame of every graded case",
              set(index["cases"]) <= set(cases) and len(index["cases"]) == score[1] and
              all(os.path.isfile(os.path.join(kit, "reference", "cases", c + ".png"))
                  for c in index["cases"]), str(index["cases"])[:200])

        # Students' files in the kit, graded against its frames: full marks where correct, a
        # catalogue mistake named as the solution's grading names it.
        students = os.path.join(source, "tests", "students")
        for name in ("exercise_correct.frag", "correct_inline.frag",
                     "exercise_ambient_without_kd.frag"):
            shutil.copy(os.path.join(students, name), kit)
            mine = os.path.join(kit, name)
            in_kit = json.loads(subprocess.run([exe, "grade", mine, "--json"], capture_output=True,
                                               text=True, timeout=600).stdout or "{}")
            solved = json.loads(subprocess.run([exe, "grade", mine, "--json", "--no-kit"],
                                               capture_output=True, text=True,
                                               timeout=600).stdout or "{}")
            first = lambda g: ((g.get("diagnosis") or [{}])[0]).get("mistake")  # noqa: E731
            correct = "correct" in name
            check(f"{name} in the kit: " + ("full marks" if correct else "its mistake named"),
                  in_kit.get("mode") == "kit" and
                  (in_kit.get("score", [0, 1])[0] == in_kit.get("score", [0, 1])[1] if correct
                   else first(in_kit) == "ambient_without_kd" == first(solved)),
                  f"{in_kit.get('score')} {first(in_kit)} {first(solved)}")

        # Where the solution is not (a data folder without shaders/phong.frag): the kit grades.
        data = os.path.join(tmp, "data")
        shutil.copytree(os.path.join(source, "assets"), os.path.join(data, "assets"))
        shutil.copytree(os.path.join(source, "shaders"), os.path.join(data, "shaders"))
        shutil.copytree(os.path.join(source, "tests", "frames", "scenes"),
                        os.path.join(data, "tests", "frames", "scenes"))
        os.remove(os.path.join(data, "shaders", "phong.frag"))
        env = dict(os.environ, PHONG_DEMO_DATA_DIR=data)
        done = subprocess.run([exe, "grade", os.path.join(kit, "exercise_correct.frag")],
                              capture_output=True, text=True, timeout=600, env=env)
        check("without the solution, a file in the kit is graded against its frames",
              done.returncode == 0 and "mode: a self-check" in done.stdout and
              f"score: {score[1]}/{score[1]}" in done.stdout, done.stdout[-300:] + done.stderr)
        outside = os.path.join(tmp, "outside.frag")
        shutil.copy(os.path.join(students, "exercise_correct.frag"), outside)
        done = subprocess.run([exe, "grade", outside], capture_output=True, text=True,
                              timeout=600, env=env)
        check("... and a file outside a kit is refused in one line naming the solution",
              done.returncode != 0 and len(done.stderr.splitlines()) == 1 and
              "phong.frag" in done.stderr and "kit" in done.stderr, done.stderr)
        for name in ("exercise_correct.frag", "correct_inline.frag",
                     "exercise_ambient_without_kd.frag"):
            os.remove(os.path.join(kit, name))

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
              done.returncode == 0 and sorted(os.listdir(empty)) == files + ["reference"] and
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
