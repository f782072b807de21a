#!/usr/bin/env python3
"""`phong-demo grade` through the real binary.

- The project's own shaders/phong.frag scores full marks (exit 0), and so do two correct shaders
  written in other styles (tests/students/): the report-exact case is graded only on request.
- Each known mistake of shaders/mistakes.json, applied to phong.frag and graded as if it were a
  student's file, fails (exit 1) and is named first in the diagnosis: the catalogue's mistakes
  are each told apart by the cases.
- The report's code as written (REPORT_EXACT forced on) is named as report_exact.
- Two mistakes at once are named as the pair; one outside the catalogue is placed by light type,
  term and cone, with the worst pixel and the inspect command that explains it (run, it agrees).
- `--mistake-matrix`: every mistake told apart from the correct shader and from every other; a
  catalogue with a twin and a mistake no case sees fails.
- `--cases LESSON.json` grades each step of a lesson; a mistake is named there too.
- A file that does not compile is exit 2, with the driver's message at the student's file and
  line; --json is one object whose score agrees with the table's.
- A shader that never ends is stopped at --timeout in a child process (exit 3, the case named,
  no process left); a submission past --memory-limit is exit 3 too.
- grade DIR grades a class (--jobs 2): a line per student (full marks, the mistake, does not
  build, no .frag), the class's distribution and mistakes, --csv and the class page of
  --report; a folder with no submissions, a report folder that is a file, a CSV over a
  submission: one line, nothing graded.
- --report DIR: index.html with the summary table (a row per case), the diagnosis, and a section
  with the slider per failing case, whose expected/actual/diff PNGs decode at the grader's size;
  none for the project's shader; all or nothing (a place it cannot write, a folder in the way
  part-way: one stderr line, nothing left), never over the student's file.

usage: grade_test.py PHONG_DEMO_EXE SOURCE_DIR
"""
import json
import os
import sys
import re
import shutil
import struct
import xml.etree.ElementTree as ElementTree
import subprocess
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from script_checks import check, processes_mentioning, run_script  # noqa: E402



def run(exe, *args):
    return subprocess.run([exe, "grade", *args], capture_output=True, text=True, timeout=300)


def png_size(path):
    """(width, height) from the IHDR of a PNG file, None when it is not one."""
    try:
        with open(path, "rb") as f:
            head = f.read(24)
    except OSError:
        return None
    if len(head) < 24 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def check_report(exe, source, tmp, student):
    """--report on a mistaken shader, on the project's own, and where it cannot be written."""
    report = os.path.join(tmp, "report")
    done = run(exe, student, "--report", report)
    failing = [line.split()[0] for line in done.stdout.splitlines() if " FAIL " in line]
    cases = len([line for line in done.stdout.splitlines()[1:]
                 if re.match(r"\S+ +(pass|FAIL) ", line)])
    try:
        with open(os.path.join(report, "index.html"), encoding="utf-8") as f:
            page = f.read()
    except OSError as e:
        check("--report writes index.html", False, f"{e}; {done.stderr}")
        return
    rows = re.findall(r'<tr data-case="([^"]+)"', page)
    check("--report: the summary table first, a row per case",
          done.returncode == 1 and len(rows) == cases > len(failing) > 0 and
          page.index('<table class="summary"') < page.index("<h2>Diagnosis</h2>"),
          f"{len(rows)} rows, {cases} cases")
    check("--report: the diagnosis", "your frames match blinn_phong (" in page)
    check("--report: a section with the slider per failing case",
          all(f'<div class="case" id="case-{name}">' in page for name in failing) and
          page.count('<div class="compare" data-compare>') == len(failing))
    sizes = {png_size(os.path.join(report, name, role + ".png"))
             for name in failing for role in ("expected", "actual", "diff")}
    check("--report: each failing case's expected, actual and diff PNGs, 160x120",
          sizes == {(160, 120)}, str(sizes))
    for name in ("report.css", "compare.js"):
        with open(os.path.join(source, "assets", "report", name), encoding="utf-8") as f:
            check(f"--report inlines assets/report/{name}", f.read() in page)

    own = os.path.join(tmp, "own_report")
    done = run(exe, os.path.join(source, "shaders", "phong.frag"), "--report", own)
    with open(os.path.join(own, "index.html"), encoding="utf-8") as f:
        page = f.read()
    check("--report on the project's shader: every row passes, no failing section",
          done.returncode == 0 and 'class="case"' not in page and
          len(re.findall(r'<tr data-case="[^"]+"><td>[^<]+</td><td class="passed">', page)) ==
          cases and os.listdir(own) == ["index.html"], str(os.listdir(own)))

    blocker = os.path.join(tmp, "a_file")
    with open(blocker, "w", encoding="utf-8") as f:
        f.write("not a folder\n")
    done = run(exe, student, "--report", os.path.join(blocker, "report"))
    check("--report under a regular file: one line naming it, non-zero",
          done.returncode != 0 and len(done.stderr.splitlines()) == 1 and
          f"{blocker}: is a regular file" in done.stderr, done.stderr)
    # Part-way: the last failing case's folder is a file; the folders made before it go again.
    partway = os.path.join(tmp, "partway")
    os.makedirs(partway)
    with open(os.path.join(partway, failing[-1]), "w", encoding="utf-8") as f:
        f.write("in the way\n")
    done = run(exe, student, "--report", partway)
    check("--report blocked part-way leaves nothing",
          done.returncode != 0 and len(done.stderr.splitlines()) == 1 and
          os.listdir(partway) == [failing[-1]], f"{done.stderr} {os.listdir(partway)}")
    # A report where the student's file is: refused, the file as it was.
    mine = os.path.join(tmp, "mine")
    os.makedirs(mine)
    shutil.copyfile(student, os.path.join(mine, "index.html"))
    done = run(exe, os.path.join(mine, "index.html"), "--report", mine)
    with open(os.path.join(mine, "index.html"), "rb") as f, open(student, "rb") as g:
        same = f.read() == g.read()
    check("--report over the student's file is refused",
          done.returncode != 0 and "output is the input" in done.stderr and same and
          os.listdir(mine) == ["index.html"], done.stderr)


def check_class(exe, source, tmp, text, mistake):
    """grade DIR: a class of five, two at a time; a line each, the class, the CSV, the page."""
    subs = os.path.join(tmp, "class")
    os.makedirs(os.path.join(subs, "dan"))
    os.makedirs(os.path.join(subs, "eve"))
    shutil.copy(os.path.join(source, "tests", "students", "correct_helpers.frag"),
                os.path.join(subs, "ana.frag"))
    shutil.copy(os.path.join(source, "tests", "students", "correct_inline.frag"),
                os.path.join(subs, "dan", "phong.frag"))
    mistaken = text
    for before, after in mistake["replace"]:
        mistaken = mistaken.replace(before, after, 1)
    with open(os.path.join(subs, "bob.frag"), "w", encoding="utf-8") as f:
        f.write(mistaken)
    with open(os.path.join(subs, "cid.frag"), "w", encoding="utf-8") as f:
        f.write(text.replace("vec3 V = normalize(-P);", "vec3 V = normalize(-P)", 1))
    csv_path, page_dir = os.path.join(tmp, "class.csv"), os.path.join(tmp, "class_report")
    done = run(exe, subs, "--jobs", "2", "--csv", csv_path, "--report", page_dir)
    lines = {l.split()[0]: l for l in done.stdout.splitlines() if l and not l.startswith(" ")}
    check("a class: one line per student, exit 1 as not all have full marks",
          done.returncode == 1 and
          re.match(r"ana +(\d+)/\1 +full marks", lines.get("ana", "")) is not None and
          re.match(r"dan +(\d+)/\1 +full marks", lines.get("dan", "")) is not None and
          f"  {mistake['name']} (" in lines.get("bob", "") and
          "does not build: " in lines.get("cid", "") and
          "a `;` is missing at the end of this line" in lines.get("cid", "") and
          "not graded: holds no .frag file" in lines.get("eve", ""),
          done.stdout + done.stderr)
    check("... then the class: full marks, the distribution, the mistakes by count",
          "class: 5 submissions, 2 with full marks" in done.stdout and
          f"mistake {mistake['name']}: 1 student" in done.stdout and
          "does not build: 1" in done.stdout, done.stdout)
    with open(csv_path, encoding="utf-8") as f:
        rows = f.read().splitlines()
    check("--csv: a header and a row per student",
          rows[0] == "student,file,passed,cases,outcome,diagnosis" and len(rows) == 6 and
          rows[1].startswith("ana,") and ",graded,full marks" in rows[1], str(rows))
    with open(os.path.join(page_dir, "index.html"), encoding="utf-8") as f:
        page = f.read()
    check("--report: the class page links each graded student's own page",
          'href="ana/index.html"' in page and 'href="bob/index.html"' in page and
          os.path.exists(os.path.join(page_dir, "bob", "index.html")) and
          'href="cid/index.html"' not in page, page[:400])
    empty = os.path.join(tmp, "no_submissions")
    os.makedirs(empty)
    done = run(exe, empty)
    check("a folder with no submissions is one line, exit 1",
          done.returncode == 1 and len(done.stderr.splitlines()) == 1 and
          "holds no submissions" in done.stderr, done.stderr)
    a_file = os.path.join(tmp, "a_file")
    open(a_file, "w").write("not a folder\n")
    done = run(exe, subs, "--report", a_file)
    check("a class report folder that is a file is one line, nothing graded",
          done.returncode == 1 and "not a folder" in done.stderr and done.stdout == "",
          done.stdout + done.stderr)
    done = run(exe, subs, "--report", os.path.join(subs, "ana.frag"))
    check("a class report folder inside the class is refused, nothing graded",
          done.returncode == 1 and "inside the class folder" in done.stderr and
          done.stdout == "", done.stdout + done.stderr)
    done = run(exe, subs, "--csv", os.path.join(subs, "bob.frag"))
    check("--csv onto a submission is refused", done.returncode == 1 and
          "output is the input" in done.stderr and done.stdout == "", done.stderr)


def check_worst_pixel(exe, text):
    """The worst pixel's line, and the inspect command it prints, which explains that pixel."""
    worst = re.search(r"^worst pixel: \((\d+), (\d+)\) of (\w+), (\d+)/255 apart: yours "
                      r"\((\d+), (\d+), (\d+)\), expected \((\d+), (\d+), (\d+)\)$", text, re.M)
    check("the worst pixel: where, in which case, the student's colour and the expected one",
          worst is not None and
          max(abs(int(worst.group(5 + c)) - int(worst.group(8 + c))) for c in range(3)) ==
          int(worst.group(4)), text[-1500:])
    if worst is None:
        return
    command = re.search(r"^the expected colour there, as `phong-demo (inspect [^`]+)` explains it:$",
                        text, re.M)
    check("... with the inspect command that explains it", command is not None and
          f"--pixel {worst.group(1)} {worst.group(2)}" in command.group(1), text[-1500:])
    expected = "reference 8-bit (%s, %s, %s)" % worst.group(8, 9, 10)
    check("... and the expected colour's breakdown there, as inspect gives it",
          re.search(r"^    lights\[0\] ", text, re.M) is not None and
          "    " + expected in text, text[-1500:])
    if command is not None:
        shown = subprocess.run([exe, *command.group(1).split()], capture_output=True, text=True,
                               timeout=120)
        check("... which, run, gives the same expected colour",
              shown.returncode == 0 and expected in shown.stdout, shown.stdout + shown.stderr)


def check_mistake_matrix(exe, source, tmp):
    """Every mistake against the correct shader and every other, over the graded suite."""
    done = subprocess.run([exe, "grade", "--mistake-matrix"], capture_output=True, text=True,
                          timeout=300)
    with open(os.path.join(source, "shaders", "mistakes.json"), encoding="utf-8") as f:
        names = [m["name"] for m in json.load(f)["mistakes"]] + ["report_exact"]
    rows = {line.split()[0]: line for line in done.stdout.splitlines()[1:]}
    check("--mistake-matrix: every mistake is told apart from the correct shader and every "
          "other over the graded suite (a name the grader gives is never a guess)",
          done.returncode == 0 and all(name in rows for name in names) and
          "CANNOT TELL" not in done.stdout and "every mistake is told apart" in done.stdout,
          done.stdout + done.stderr)
    # phong.frag with its local variables renamed (as a course might, to its own names): every
    # mistake of the catalogue still applies, builds and is told apart.
    renamed_data = os.path.join(tmp, "renamed_data")
    for folder in ("shaders", "assets"):
        shutil.copytree(os.path.join(source, folder), os.path.join(renamed_data, folder))
    frag = os.path.join(renamed_data, "shaders", "phong.frag")
    with open(frag, encoding="utf-8") as f:
        shader = f.read()
    for old_name, new_name in (("L", "towardsLight"), ("Pl", "lightAt"), ("terms", "lit"),
                               ("color", "total"), ("d", "dist")):
        shader = re.sub(r"(^|[^.\w])" + old_name + r"\b", r"\g<1>" + new_name, shader)
    with open(frag, "w", encoding="utf-8") as f:
        f.write(shader)
    done = subprocess.run([exe, "grade", "--mistake-matrix",
                           "--cases", os.path.join(source, "tests", "frames", "scenes")],
                          capture_output=True, text=True, timeout=300,
                          env=dict(os.environ, PHONG_DEMO_DATA_DIR=renamed_data))
    check("... and on a phong.frag whose locals were renamed, every mistake still applies and is "
          "told apart", done.returncode == 0 and "every mistake is told apart" in done.stdout,
          done.stdout + done.stderr)
    # A catalogue with a mistake twice under two names: the matrix must say so, and fail.
    data = os.path.join(tmp, "matrix_data")
    for folder in ("shaders", "assets"):
        shutil.copytree(os.path.join(source, folder), os.path.join(data, folder))
    path = os.path.join(data, "shaders", "mistakes.json")
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    twin = dict(doc["mistakes"][0], name="blinn_phong_again")
    invisible = {"name": "changes_nothing", "says": "a comment added",
                 "replace": [["vec3 shade(vec3 P", "// nothing\nvec3 shade(vec3 P"]]}
    doc["mistakes"] += [twin, invisible]
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f)
    done = subprocess.run([exe, "grade", "--mistake-matrix",
                           "--cases", os.path.join(source, "tests", "frames", "scenes")],
                          capture_output=True, text=True, timeout=300,
                          env=dict(os.environ, PHONG_DEMO_DATA_DIR=data))
    check("... and a catalogue it cannot tell apart fails, naming the twins and the invisible one",
          done.returncode == 1 and
          "CANNOT TELL: blinn_phong_again from blinn_phong" in done.stdout and
          "CANNOT TELL: changes_nothing from the correct shader" in done.stdout,
          done.stdout + done.stderr)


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
    # Correct shaders written otherwise than the project's (their own helpers, R = 2(N·L)N − L,
    # Horner's f_att, no REPORT_EXACT branch) score full marks: the graded suite is the exercise.
    for other in ("correct_helpers.frag", "correct_inline.frag"):
        student = os.path.join(source, "tests", "students", other)
        done = run(exe, student)
        check(f"{other}, a correct shader of another style, scores full marks",
              done.returncode == 0 and "FAIL" not in done.stdout and
              re.search(r"score: (\d+)/\1\n", done.stdout) is not None and
              "not graded: 1 case(s) drawn with the report's code as written (report_exact)"
              in done.stdout, done.stdout[-400:] + done.stderr)
        done = run(exe, student, "--report-exact-cases")
        check(f"{other}: --report-exact-cases grades the report's case too, which it fails",
              done.returncode == 1 and " FAIL " in next(
                  (l for l in done.stdout.splitlines() if l.startswith("report_exact ")), ""),
              done.stdout[-400:])
    # As editors save it: Notepad's BOM and CRLF, a Spanish comment in Latin-1, old Mac CR line
    # ends: full marks; the same shader in UTF-16 is refused with that reason, exit 2.
    inline = os.path.join(source, "tests", "students", "correct_inline.frag")
    with open(inline, encoding="utf-8") as f:
        inline_text = f.read()
    with tempfile.TemporaryDirectory(prefix="phong_grade_encodings_") as tmp:
        saved = {
            "bom_crlf.frag": b"\xef\xbb\xbf" + inline_text.replace("\n", "\r\n").encode(),
            "latin1.frag": ("// direcci\u00f3n de la luz, atenuaci\u00f3n\n" +
                            inline_text).encode("latin-1", errors="replace"),
            "cr.frag": inline_text.replace("\n", "\r").encode(),
        }
        for name, data in saved.items():
            path = os.path.join(tmp, name)
            with open(path, "wb") as f:
                f.write(data)
            done = run(exe, path)
            check(f"a correct shader saved as {name} scores full marks",
                  done.returncode == 0 and re.search(r"score: (\d+)/\1\n", done.stdout) is not None,
                  done.stdout[-300:] + done.stderr)
        utf16 = os.path.join(tmp, "utf16.frag")
        with open(utf16, "wb") as f:
            f.write(inline_text.encode("utf-16"))
        done = run(exe, utf16)
        check("a shader saved as UTF-16 is refused as such, exit 2",
              done.returncode == 2 and "is UTF-16 text" in done.stderr, done.stderr)
        code = os.path.join(tmp, "accent_in_code.frag")
        with open(code, "w", encoding="utf-8") as f:
            f.write(inline_text.replace("vec3 shade(", "float \u00e9 = 1.0;\nvec3 shade(", 1))
        done = run(exe, code)
        check("a non-ASCII character in code is named at its line and column, exit 2",
              done.returncode == 2 and re.search(r"line \d+, column \d+: '\u00e9' \(U\+00E9\)",
                                                 done.stderr) is not None, done.stderr)
    # A shader that draws black is said to draw black, and no mistake is named for it because
    # that mistake's frames are black too (light_vector_reversed's are, in most cases); the
    # worst pixel's breakdown gives the case's real size.
    done = run(exe, os.path.join(source, "tests", "students", "black_returns_zero.frag"))
    first = next((l for l in done.stdout.splitlines() if l.startswith("diagnosis: ")), "")
    check("a shader that draws black: its frames said black, no mistake named",
          done.returncode == 1 and
          re.match(r"diagnosis: your frames are black in (\d+) of \1 cases", first) is not None and
          "your frames match" not in done.stdout and "pixel (" in done.stdout and
          " of 160x120," in done.stdout, done.stdout[:1500])
    done = run(exe, shader, "--report-exact-cases")
    check("the project's shader passes the report's case too",
          done.returncode == 0 and "FAIL" not in done.stdout, done.stdout[-300:])

    with tempfile.TemporaryDirectory(prefix="phong_grade_test_") as tmp:
        # A loop whose counter does not advance (llvmpipe has no watchdog): the child that draws
        # it is stopped at --timeout, the grader says where, exit 3, and no process is left.
        looping = os.path.join(tmp, "looping.frag")
        with open(looping, "w", encoding="utf-8") as f:
            f.write(text.replace("vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {",
                                 "vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {\n"
                                 "  for (int j = 0; j < lightCount;) { Kd = Kd * 0.5 + 0.1; }", 1))
        done = run(exe, looping, "--timeout", "3")
        lines = done.stderr.splitlines()
        check("a shader that never ends times out in a named case, exit 3",
              done.returncode == 3 and len(lines) == 1 and
              re.match(r"phong-demo: error: .*looping\.frag: timed out after 3 s of CPU time in "
                       r"case \w+", lines[0]) is not None and done.stdout == "", done.stderr)
        survivors = processes_mentioning(looping)
        check("... and leaves no process drawing it", not survivors, str(survivors))
        done = run(exe, looping, "--timeout", "3", "--json")
        check("--json says so too", done.returncode == 3 and "timed out after 3 s of CPU time" in
              json.loads(done.stdout or "{}").get("unfinished", ""),
              done.stdout + done.stderr)
        if "ASAN_OPTIONS" not in os.environ:  # ASan's shadow memory does not fit any limit
            done = run(exe, shader, "--memory-limit", "256")
            check("a submission past the memory limit is reported as such, exit 3",
                  done.returncode == 3 and ("ran out of memory" in done.stderr or
                                            "the memory limit is 256 MiB" in done.stderr),
                  done.stderr)

        # Each mistake made in phong.frag (an exercise file, graded inside the harness), or, for
        # one in the harness's main() (the normal not renormalised), in the whole stage as one
        # file (graded as a course's whole file is).
        whole = "\n".join(open(os.path.join(source, "shaders", part), encoding="utf-8").read()
                          for part in ("contract.glsl", os.path.join("harness", "lights.glsl"),
                                       "phong.frag", os.path.join("harness", "main.frag")))
        for mistake in catalogue:
            in_exercise = all(before in text for before, _ in mistake["replace"])
            mistaken = text if in_exercise else whole
            for before, after in mistake["replace"]:
                check(f"{mistake['name']}: its text is in phong.frag or the harness",
                      before in mistaken)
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
        # The report's code as written: the solution with the catalogue's report slips, the
        # edits the report-exact rung draws (mistakes.json's "models").
        with open(os.path.join(source, "shaders", "mistakes.json"), encoding="utf-8") as f:
            catalogue_doc = json.load(f)
        by_name = {m["name"]: m for m in catalogue_doc["mistakes"]}
        as_report = text
        for name in catalogue_doc["models"]["report_exact"]:
            for before, after in by_name[name]["replace"]:
                check(f"report_exact: {name}'s text is in phong.frag", before in as_report)
                as_report = as_report.replace(before, after, 1)
        with open(report, "w", encoding="utf-8") as f:
            f.write(as_report)
        done = run(exe, report, "--report-exact-cases")
        check("the report's code is named report_exact",
              done.returncode == 1 and "diagnosis: your frames match report_exact" in done.stdout,
              done.stdout[-300:])

        # A mistake outside the catalogue and the mutants (3n for n): the failing cases drawn
        # one light and one term at a time say where it is.
        outside = os.path.join(tmp, "spot_cubed.frag")
        with open(outside, "w", encoding="utf-8") as f:
            f.write(text.replace("return pow((cosTheta - cosCutoff) / (1.0 - cosCutoff), n);",
                                 "return pow((cosTheta - cosCutoff) / (1.0 - cosCutoff), 3.0 * n);",
                                 1))
        done = run(exe, outside)
        check("a mistake outside the catalogue is placed: only spot lights, inside the cone",
              done.returncode == 1 and "drawn one light and one term at a time: only spot lights "
              "differ, in the diffuse and specular terms, inside the cone; point and directional "
              "lights" in done.stdout, done.stdout[-500:])
        check_worst_pixel(exe, done.stdout)

        # One a single edit makes (2n for n): said as that edit, at its line, with the one the
        # cases cannot tell from it (n doubled where lightSpot() passes it is the same).
        doubled = os.path.join(tmp, "spot_squared.frag")
        with open(doubled, "w", encoding="utf-8") as f:
            f.write(text.replace("return pow((cosTheta - cosCutoff) / (1.0 - cosCutoff), n);",
                                 "return pow((cosTheta - cosCutoff) / (1.0 - cosCutoff), 2.0 * n);",
                                 1))
        done = run(exe, doubled)
        first = next((line for line in done.stdout.splitlines()
                      if line.startswith("diagnosis:")), "")
        check("a single edit outside the catalogue is named as the edit, with its ties",
              done.returncode == 1 and first.startswith("diagnosis: your frames match the "
                                                        "project's shade() with ") and
              "n written (2.0 * n)" in first and
              "light.exponent written (2.0 * light.exponent)" in first and
              "cannot tell the two apart" in first, first or done.stdout[-400:])
        graded = json.loads(run(exe, doubled, "--json").stdout or "{}")
        edit = ((graded.get("diagnosis") or [{}])[0]).get("edit", {})
        check("... and --json carries the edit: its line, before and after",
              edit.get("line", 0) > 0 and edit.get("before", "") != edit.get("after", "") and
              graded["diagnosis"][0]["mistake"].startswith("edit:"), str(graded)[-400:])

        # Two mistakes at once: no single one explains every failing case; the pair does.
        both = os.path.join(tmp, "two_at_once.frag")
        mistaken = text
        for mistake in catalogue:
            if mistake["name"] in ("blinn_phong", "hard_edged_spot"):
                for before, after in mistake["replace"]:
                    mistaken = mistaken.replace(before, after, 1)
        with open(both, "w", encoding="utf-8") as f:
            f.write(mistaken)
        done = run(exe, both)
        first = next((line for line in done.stdout.splitlines()
                      if line.startswith("diagnosis:")), "")
        pair = re.search(r"two mistakes at once, (\w+) \(.*\) and (\w+) \(.*\), in (\d+) of (\d+) "
                         r"failing cases$", first)
        check("two mistakes at once are named as the pair that explains every failing case",
              done.returncode == 1 and pair is not None and
              sorted(pair.group(1, 2)) == ["blinn_phong", "hard_edged_spot"] and
              pair.group(3) == pair.group(4), first or done.stdout[-400:])
        graded = json.loads(run(exe, both, "--json").stdout or "{}")
        check("... and --json lists both", sorted(
            (graded.get("diagnosis") or [{}])[0].get("mistakes", [])) ==
            ["blinn_phong", "hard_edged_spot"], str(graded.get("diagnosis"))[:300])

        check_mistake_matrix(exe, source, tmp)

        binary = os.path.join(tmp, "picture.frag")
        shutil.copy(os.path.join(source, "assets", "models", "cube_color.png"), binary)
        done = run(exe, binary)
        check("a submission that is not a shader (a PNG) says so, exit 2",
              done.returncode == 2 and len(done.stderr.splitlines()) == 1 and
              "picture.frag: is not a GLSL shader: it holds binary data" in done.stderr,
              done.stderr)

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

        check_report(exe, source, tmp, os.path.join(tmp, "blinn_phong.frag"))
        check_class(exe, source, tmp, text, catalogue[0])

        # A lesson as the cases: one case per step, named by its number and title; a grid step
        # one per variant in its own lighting model (not the report-exact ones).
        lesson = os.path.join(source, "assets", "lessons", "report.json")
        with open(lesson, encoding="utf-8") as f:
            steps = json.load(f)["steps"]
        case_count = sum(
            1 if "variants" not in step else
            sum(1 for v in step["variants"] if "lighting_model" not in v.get("set", {}))
            for step in steps)
        done = run(exe, shader, "--cases", lesson, "--json")
        graded = json.loads(done.stdout) if done.returncode == 0 else {}
        check("--cases LESSON.json: one case per step or variant, full marks for the project's "
              "shader",
              graded.get("score") == [case_count, case_count] and case_count > len(steps) and
              graded["cases"][0]["name"] == "01-the-guided-light-alone" and
              graded["cases"][1]["name"].startswith("02-the-red-second-light") and
              graded["cases"][1]["name"].endswith("-1"),
              done.stdout[:300] + done.stderr)
        done = run(exe, os.path.join(tmp, "distance_from_eye.frag"), "--cases", lesson)
        check("--cases LESSON.json: a mistake is still named",
              done.returncode == 1 and "diagnosis: your frames match distance_from_eye" in
              done.stdout, done.stdout[-400:])
        done = run(exe, shader, "--cases", os.path.join(source, "README.md"))
        check("--cases that is neither a folder nor a lesson: one line, exit 1",
              done.returncode == 1 and len(done.stderr.splitlines()) == 1 and
              "README.md: is neither a folder of scene files nor a lesson" in done.stderr,
              done.stderr)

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
