#!/usr/bin/env python3
"""`phong-demo grade` over the corpus of tests/students/ (its students.json), as a class hands
it in: full files in students' own styles, each graded alone through the real binary.

- Every correct shader scores full marks (exit 0), whatever its bytes: a UTF-8 BOM with CRLF
  line ends, Latin-1 comments, CR-only line ends, tabs.
- Every wrong one fails (exit 1), and its diagnosis (the "diagnosis:" and "also:" lines) names
  the part that differs: one of the entry's `parts`.
- No wrong one is named with a catalogue mistake it did not make: where the first sentence names
  a catalogue mistake, the file's own header says that mistake's words (checked for the ones the
  catalogue holds).

usage: students_test.py PHONG_DEMO_EXE SOURCE_DIR
"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from script_checks import check, run_script  # noqa: E402


def diagnosis_lines(stdout):
    return [line.split(":", 1)[1].strip() for line in stdout.splitlines()
            if line.startswith("diagnosis:") or line.startswith("     also:")]


def main(exe, source):
    folder = os.path.join(source, "tests", "students")
    corpus = json.load(open(os.path.join(folder, "students.json"), encoding="utf-8"))
    catalogue = [m["name"] for m in
                 json.load(open(os.path.join(source, "shaders", "mistakes.json")))["mistakes"]]
    entries = corpus["students"]
    check("the corpus holds at least 25 wrong shaders and 5 correct ones",
          sum(e["expect"] == "fails" for e in entries) >= 25 and
          sum(e["expect"] == "full" for e in entries) >= 5, str(len(entries)))
    raw = {e["file"]: open(os.path.join(folder, e["file"]), "rb").read() for e in entries}
    check("the encoded variants are what they say: a BOM with CRLF, Latin-1, CR only, tabs",
          raw["correct_bom_crlf.frag"].startswith(b"\xef\xbb\xbf") and
          b"\r\n" in raw["correct_bom_crlf.frag"] and
          any(b > 127 for b in raw["correct_latin1.frag"]) and
          b"\xc3" not in raw["correct_latin1.frag"] and
          b"\n" not in raw["correct_cr_only.frag"] and b"\r" in raw["correct_cr_only.frag"] and
          b"\t" in raw["correct_tabs.frag"])
    for entry in entries:
        path = os.path.join(folder, entry["file"])
        # A generous limit: this is no test of timeouts, and ctest may run it beside others.
        done = subprocess.run([exe, "grade", path, "--timeout", "300"], capture_output=True,
                              text=True, timeout=600)
        lines = diagnosis_lines(done.stdout)
        if entry["expect"] == "full":
            check(f"{entry['file']}: full marks", done.returncode == 0 and not lines,
                  done.stdout[-400:] + done.stderr[-400:])
            continue
        said = " ".join(lines).lower()
        check(f"{entry['file']}: fails, and the diagnosis names {' or '.join(entry['parts'])}",
              done.returncode == 1 and any(p.lower() in said for p in entry["parts"]),
              f"exit {done.returncode}: " + (" | ".join(lines) or done.stderr)[:600])
        # A catalogue mistake named first is one the file's header says it made.
        first = lines[0] if lines else ""
        header = raw[entry["file"]].decode("utf-8", "replace").split("\n\n")[0].lower()
        for name in catalogue:
            if first.startswith(f"your frames match {name} ("):
                words = set(name.split("_")) - {"not", "of", "for", "with", "in", "d", "l"}
                check(f"{entry['file']}: {name}, named first, is the mistake its header says",
                      entry["file"].startswith(name) or
                      sum(w in header for w in words) >= len(words) - 1,
                      f"{first[:200]} | header: {header[:300]}")


if __name__ == "__main__":
    run_script(main, __doc__)
