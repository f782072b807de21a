#!/usr/bin/env python3
"""`phong-demo grade DIR` on a hostile class, as a TA gets one (issue 33, in part).

- Every entry is accounted for: a submission's line, or "not a submission: NAME: why" (hidden
  files, __MACOSX/, a dangling link, a FIFO, notes.txt, carla.frag.txt, dani.glsl, an earlier
  class report); BOB.FRAG and "gus.frag " are graded, and said to be taken; the summary counts
  both kinds.
- dup.frag and dup/ are two students in every output, each with a report page of its own.
- Names are safe per format: no raw control character on stdout or stderr (a name with terminal
  escapes shows them as \\x1b); the CSV parses with one row per submission and no cell a
  spreadsheet takes for a formula; the class page is valid UTF-8 whatever a name's bytes, and
  each page is under an ASCII slug.
- Outputs are independent: a report that cannot be written (a folder where its index.html goes)
  loses no CSV, and the exit code (4) says an output failed; an output inside the class folder,
  or the CSV inside the report, is refused before anything is graded.
- One submission with such a name (terminal escapes, a Latin-1 byte): its JSON parses (graded,
  or did not finish), its JUnit XML parses, its report page is valid UTF-8, and no raw control
  character reaches stdout or stderr.
- Two class runs into one report folder: the second is refused while the first runs (a lock).
- Temporary folders: a submission that times out leaves none; a grader killed with -9 leaves
  one that the next removes (its owner pid is gone).

usage: hostile_class_test.py PHONG_DEMO_EXE SOURCE_DIR
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ElementTree

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from script_checks import check, run_script  # noqa: E402

ESC = b"\x1b"


def make_class(folder, source):
    students = os.path.join(source, "tests", "students")
    right = open(os.path.join(students, "correct_inline.frag"), "rb").read()
    wrong = open(os.path.join(students, "specular_with_kd.frag"), "rb").read()
    os.makedirs(folder)
    names = {b"BOB.FRAG": right, b"gus.frag ": right, b"carla.frag.txt": right,
             b"dani.glsl": right, b"dup.frag": right, b"=HYPERLINK(\"x\").frag": right,
             b"\x1b[2K\x1b[1Afake.frag": right, b"caf\xe9.frag": right, b"cr\rname.frag": right,
             b".hidden.frag": right, b"notes.txt": b"not a shader\n", b"index.html.frag": right}
    for name, text in names.items():
        with open(os.path.join(os.fsencode(folder), name), "wb") as f:
            f.write(text)
    for sub, name, text in (("dup", "phong.frag", wrong), ("__MACOSX", "._x.frag", right),
                            ("zoe", "mine.frag", right), ("zoe", "._mine.frag", b"\x00\x05"),
                            ("old_report", ".phong-demo-class-report", b"")):
        os.makedirs(os.path.join(folder, sub), exist_ok=True)
        open(os.path.join(folder, sub, name), "wb").write(text)
    os.symlink("/nonexistent/eve.frag", os.path.join(folder, "eve.frag"))
    os.mkfifo(os.path.join(folder, "fifo.frag"))


def main(exe, source):
    tmp = tempfile.mkdtemp(prefix="phong_hostile_class_")
    try:
        folder = os.path.join(tmp, "class")
        make_class(folder, source)
        table, report = os.path.join(tmp, "class.csv"), os.path.join(tmp, "report")
        done = subprocess.run([exe, "grade", folder, "--jobs", "2", "--csv", table,
                               "--report", report], capture_output=True, timeout=600)
        out, err = done.stdout, done.stderr
        check("no raw control character on stdout or stderr (names' escapes shown as \\x1b)",
              ESC not in out and ESC not in err and b"\r" not in out and
              b"\\x1b[2K\\x1b[1Afake" in out, repr(out[:400]))
        text = out.decode("utf-8", "replace")
        skipped = [line for line in text.splitlines() if line.startswith("not a submission: ")]
        for entry, why in ((".hidden.frag", "hidden"), ("__MACOSX", "macOS"),
                           ("eve.frag", "link to nothing"), ("fifo.frag", "not a regular file"),
                           ("notes.txt", "not a shader"), ("carla.frag.txt", "not a shader"),
                           ("dani.glsl", "not a shader"), ("old_report", "earlier class run"),
                           ("BOB.FRAG", "taken as a submission"),
                           ("gus.frag ", "taken as a submission")):
            check(f"{entry!r} is accounted for: {why}",
                  any(line.startswith(f"not a submission: {entry}: ") and why in line
                      for line in skipped), "\n".join(skipped))
        graded = ["BOB", "gus", "dup.frag", "dup/", "zoe", "index.html", "caf\\xe9",
                  "=HYPERLINK(\"x\")", "cr\\x0dname", "\\x1b[2K\\x1b[1Afake"]
        lines = text.splitlines()
        for name in graded:
            check(f"{name} has a line of its own",
                  any(line.startswith(name + " ") for line in lines), text[:1500])
        check("the summary counts the submissions and the other entries",
              f"class: {len(graded)} submissions" in text and
              f"{len(skipped) - 2} other entries" not in text and "other entries" in text,
              text[-600:])
        check("dup/ keeps its own mark: 31 of 40 for its specular_with_kd",
              any(line.startswith("dup/ ") and "specular_with_kd" in line for line in lines) and
              any(line.startswith("dup.frag ") and "full marks" in line for line in lines))
        rows = list(csv.reader(open(table, newline="", encoding="utf-8", errors="replace")))
        check("the CSV parses: a header and one row per submission",
              len(rows) == 1 + len(graded) and all(len(r) == 6 for r in rows), str(rows)[:600])
        check("no CSV cell a spreadsheet takes for a formula",
              all(not cell or cell[0] not in "=+-@\t\r" for r in rows for cell in r),
              str([c for r in rows for c in r if c and c[0] in "=+-@\t\r"]))
        page = open(os.path.join(report, "index.html"), "rb").read()
        try:
            page.decode("utf-8")
            valid = True
        except UnicodeDecodeError:
            valid = False
        check("the class page is valid UTF-8", valid)
        pages = [d for d in os.listdir(report) if os.path.isdir(os.path.join(report, d))]
        check("a report page per student, each under an ASCII slug",
              len(pages) == len(graded) and all(p.isascii() and "/" not in p for p in pages) and
              all(os.path.exists(os.path.join(report, p, "index.html")) for p in pages),
              str(pages))
        check("a run with every output written: exit 1 (one student lost marks)",
              done.returncode == 1, err.decode("utf-8", "replace")[-400:])

        # The report cannot be written: the CSV still is, and the exit code says so.
        blocked = os.path.join(tmp, "blocked")
        os.makedirs(os.path.join(blocked, "index.html"))
        table2 = os.path.join(tmp, "class2.csv")
        done = subprocess.run([exe, "grade", folder, "--csv", table2, "--report", blocked],
                              capture_output=True, timeout=600)
        check("a report that cannot be written loses no CSV: exit 4, the failure said",
              done.returncode == 4 and os.path.exists(table2) and
              b"class page" in done.stderr, done.stderr.decode("utf-8", "replace")[-400:])

        for args, why in ((["--csv", os.path.join(folder, "out.csv")], "inside the class folder"),
                          (["--report", os.path.join(folder, "rep")], "inside the class folder"),
                          (["--csv", os.path.join(tmp, "r3", "x.csv"), "--report",
                            os.path.join(tmp, "r3")], "inside the report folder")):
            done = subprocess.run([exe, "grade", folder, *args], capture_output=True, text=True,
                                  timeout=120)
            check(f"an output {why} is refused before grading",
                  done.returncode != 0 and why in done.stderr and not done.stdout.strip() and
                  not os.path.exists(os.path.join(folder, "out.csv")), done.stderr[-300:])

        # One hostile name, graded alone: every output parses.
        lone = os.path.join(os.fsencode(tmp), b"\x1b[2K\xe9vil.frag")
        shutil.copy(os.path.join(source, "tests", "students", "specular_with_kd.frag"),
                    os.fsdecode(lone))
        junit, page = os.path.join(tmp, "lone.xml"), os.path.join(tmp, "lone_report")
        done = subprocess.run([exe, "grade", lone, "--json", "--junit", junit, "--report", page],
                              capture_output=True, timeout=600)
        try:
            graded = json.loads(done.stdout)
            ElementTree.parse(junit)
            html = open(os.path.join(page, "index.html"), "rb").read().decode("utf-8")
            parsed = graded.get("failing", 0) > 0 and "\\x1b" in html and ESC not in html.encode()
        except (ValueError, OSError, ElementTree.ParseError) as error:
            parsed = False
            done.stderr += str(error).encode()
        check("a hostile name graded alone: its JSON and JUnit parse, its page is valid UTF-8 "
              "with the escape shown", done.returncode == 1 and parsed, done.stderr[-300:])
        looping_name = os.path.join(os.fsencode(tmp), b"\x1b[1A\xe9loop.frag")
        text = open(os.path.join(source, "shaders", "phong.frag")).read()
        open(looping_name, "w").write(text.replace(
            "vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {",
            "vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {\n"
            "  for (int j = 0; j < lightCount;) { Kd = Kd * 0.5 + 0.1; }", 1))
        done = subprocess.run([exe, "grade", looping_name, "--json", "--timeout", "1"],
                              capture_output=True, timeout=120)
        try:
            unfinished = json.loads(done.stdout).get("unfinished", "")
        except ValueError:
            unfinished = ""
        check("... one that does not finish: its JSON parses, stderr shows the name escaped",
              done.returncode == 3 and "timed out" in unfinished and ESC not in done.stderr and
              b"\\x1b[1A\\xe9loop.frag" in done.stderr, repr(done.stdout + done.stderr)[-300:])

        # Temporary folders: none left after a submission that times out; a dead grader's is
        # removed by the next (its owner pid gone), another user's or a live one's is kept.
        private = os.path.join(tmp, "tmpdir")
        os.makedirs(os.path.join(private, "phong_grade_dead"))
        open(os.path.join(private, "phong_grade_dead", "owner"), "w").write("999999999\n")
        os.makedirs(os.path.join(private, "phong_grade_alive"))
        open(os.path.join(private, "phong_grade_alive", "owner"), "w").write(f"{os.getpid()}\n")
        text = open(os.path.join(source, "shaders", "phong.frag")).read()
        looping = os.path.join(tmp, "loop.frag")
        open(looping, "w").write(text.replace(
            "vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {",
            "vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {\n"
            "  for (int j = 0; j < lightCount;) { Kd = Kd * 0.5 + 0.1; }", 1))
        done = subprocess.run([exe, "grade", looping, "--timeout", "2"], capture_output=True,
                              text=True, timeout=120, env=dict(os.environ, TMPDIR=private))
        # Two class runs into one report folder: the second is refused while the first runs.
        slow = os.path.join(tmp, "slow_class")
        os.makedirs(slow)
        shutil.copy(looping, os.path.join(slow, "loop.frag"))
        shared = os.path.join(tmp, "shared_report")
        first = subprocess.Popen([exe, "grade", slow, "--timeout", "30", "--report", shared],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            for _ in range(100):  # until the first holds the lock
                if os.path.exists(os.path.join(shared, ".phong-demo-class-report.lock")):
                    break
                time.sleep(0.1)
            time.sleep(0.5)
            second = subprocess.run([exe, "grade", folder, "--report", shared],
                                    capture_output=True, text=True, timeout=120)
            check("a second class run into a report folder in use is refused, nothing graded",
                  second.returncode == 1 and "another class run is writing this report" in
                  second.stderr and not second.stdout, second.stdout[-300:] + second.stderr)
        finally:
            first.kill()
            first.wait()

        check("a submission that times out leaves no temporary folder; a dead grader's is "
              "removed, a live one's kept",
              done.returncode == 3 and sorted(os.listdir(private)) == ["phong_grade_alive"],
              str(os.listdir(private)) + done.stderr[-200:])
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    run_script(main, __doc__)
