#!/usr/bin/env python3
"""The HTML reports opened in a real browser (Debian's headless Chromium), their compare views
used with the browser's own mouse and keyboard events:

- the grade report of a mistaken shader (`grade --report`) and the frame suite's report
  (frames_report.write_report, on the same real frames);
- in every compare view the expected and the actual frame have the same rendered size and
  position (neither is stretched to the controls' width);
- the slider from the keyboard (End, Home, arrows) moves the line: the actual frame is clipped
  at the slider's value and the handle drawn there;
- a mouse drag across the frames moves the line to the pointer, and starts no native image drag;
- flicker alternates the two frames whole, and a second click stops it at the slider's line.

usage: report_browser_test.py PHONG_DEMO_EXE SOURCE_DIR
(PHONG_BROWSER_SHOTS=DIR also keeps a screenshot of each page after the drag.)
"""
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "support"))
sys.path.insert(0, os.path.join(HERE, "..", "frames"))

from chromium_page import ChromiumPage, find_chromium  # noqa: E402
from script_checks import check, run_script  # noqa: E402

WIDGETS = """Array.from(document.querySelectorAll('[data-compare]')).map(w => {
  const box = s => { const b = w.querySelector(s).getBoundingClientRect();
                     return [b.left, b.top, b.width, b.height]; };
  return {expected: box('.compare-expected'), actual: box('.compare-actual'),
          view: box('.compare-view')};
})"""

STATE = """(() => { const w = document.querySelectorAll('[data-compare]')[0];
  const v = w.querySelector('.compare-view').getBoundingClientRect();
  const h = w.querySelector('.compare-handle').getBoundingClientRect();
  return {value: Number(w.querySelector('.compare-slider').value),
          clip: w.querySelector('.compare-actual').style.clipPath,
          handle: (h.left + h.width / 2 - v.left) / v.width * 100,
          flickering: w.classList.contains('flickering'), drags: window.__drags}; })()"""


def clipped_at(state):
    """The slider position the actual frame's clip-path shows (inset(0 R% 0 0): 100 − R)."""
    found = re.fullmatch(r"inset\(0(?:px)? ([\d.]+)% 0(?:px)? 0(?:px)?\)", state["clip"] or "")
    return 100 - float(found.group(1)) if found else None


def check_page(page, url, what, shots):
    page.open(url)
    widgets = page.eval(WIDGETS)
    check(f"{what}: has compare views", len(widgets) > 0, url)
    for i, w in enumerate(widgets):
        same = all(abs(a - b) < 0.5 for a, b in zip(w["expected"], w["actual"]))
        check(f"{what}: compare view {i}: the actual frame has the expected one's size and place",
              same and abs(w["view"][2] - w["expected"][2]) < 0.5, json.dumps(w))

    page.eval("""(() => { window.__drags = 0;
      document.addEventListener('dragstart', () => { window.__drags += 1; }, true);
      const w = document.querySelectorAll('[data-compare]')[0];
      w.scrollIntoView({block: 'center'}); })()""")
    page.call("Input.setInterceptDrags", {"enabled": True})
    page.eval("document.querySelectorAll('[data-compare]')[0].querySelector('.compare-slider')"
              ".focus()")
    page.key("End", "End", 35)
    end = page.eval(STATE)
    page.key("Home", "Home", 36)
    for _ in range(5):
        page.key("ArrowRight", "ArrowRight", 39)
    five = page.eval(STATE)
    check(f"{what}: keys move the line (End: 100, Home then 5 × →: 5), clip and handle with it",
          end["value"] == 100 and clipped_at(end) == 100 and five["value"] == 5 and
          clipped_at(five) == 5 and abs(five["handle"] - 5) < 1, f"{end} {five}")

    view = page.eval("(() => { const b = document.querySelectorAll('[data-compare]')[0]"
                     ".querySelector('.compare-view').getBoundingClientRect();"
                     " return [b.left, b.top, b.width, b.height]; })()")
    y = view[1] + view[3] / 2
    page.events.clear()
    page.drag(view[0] + 0.2 * view[2], y, view[0] + 0.7 * view[2], y)
    dragged = page.eval(STATE)
    native = [e for e in page.events if e["method"] == "Input.dragIntercepted"]
    check(f"{what}: a mouse drag moves the line to the pointer (70 %), no native image drag",
          abs(dragged["value"] - 70) <= 1 and abs(clipped_at(dragged) - dragged["value"]) < 0.01
          and abs(dragged["handle"] - dragged["value"]) < 1 and dragged["drags"] == 0 and
          not native, f"{dragged} native drags: {len(native)}")
    if shots:
        page.screenshot(os.path.join(shots, what.replace(" ", "_") + "_dragged.png"))

    button = page.eval("(() => { const b = document.querySelectorAll('[data-compare]')[0]"
                       ".querySelector('.compare-flicker').getBoundingClientRect();"
                       " return [b.left + b.width / 2, b.top + b.height / 2]; })()")
    page.click(*button)
    # The clip sampled every 40 ms for 2.2 s: the flicker's 500 ms period shows both frames
    # whole however late the timer runs.
    seen = page.eval("""new Promise(done => {
      const a = document.querySelectorAll('[data-compare]')[0].querySelector('.compare-actual');
      const seen = new Set(); let n = 0;
      const t = setInterval(() => { seen.add(a.style.clipPath);
        if (++n === 55) { clearInterval(t); done(Array.from(seen)); } }, 40); })""")
    flickering = page.eval(STATE)
    page.click(*button)
    stopped = page.eval(STATE)
    check(f"{what}: flicker alternates the two frames whole, a second click stops it at the line",
          flickering["flickering"] and "none" in seen and
          any(clipped_at({"clip": s}) == 0 for s in seen) and
          all(s == "none" or clipped_at({"clip": s}) == 0 for s in seen) and
          not stopped["flickering"] and clipped_at(stopped) == stopped["value"],
          f"{seen} {flickering} {stopped}")


def frame_suite_report(tmp, grade_report):
    """The frame suite's report on the grade report's real frames of one failing case."""
    from frames_common import Paths, Result
    from frames_report import write_report
    case = sorted(d for d in os.listdir(grade_report)
                  if os.path.isdir(os.path.join(grade_report, d)))[0]
    images = {role: os.path.join(grade_report, case, role + ".png")
              for role in ("expected", "actual", "diff")}
    figures = {"same_size": True, "max_channel_diff": 40, "bad_pixels": 100,
               "total_pixels": 19200, "bad_percent": 0.5, "rmse": 2.0, "psnr_db": 40.0,
               "changed_region": {"x0": 1, "y0": 2, "x1": 3, "y1": 4}}
    path = os.path.join(tmp, "frames", "report.html")
    os.makedirs(os.path.dirname(path))
    write_report(path, [Result(case, "failed", 3, 0.1, figures=figures, images=images)],
                 Paths("phong-demo", tmp), {}, "")
    return path


def main(exe, source):
    shots = os.environ.get("PHONG_BROWSER_SHOTS")
    if find_chromium() is None:
        # Debian has it (scripts/install-deps.sh installs it there); Ubuntu only as a snap.
        print("skipped: no chromium on this machine (Debian's package 'chromium')")
        sys.exit(77)
    with open(os.path.join(source, "shaders", "phong.frag"), encoding="utf-8") as f:
        text = f.read()
    with open(os.path.join(source, "shaders", "mistakes.json"), encoding="utf-8") as f:
        mistake = json.load(f)["mistakes"][0]
    with tempfile.TemporaryDirectory(prefix="phong_browser_test_") as tmp:
        student = os.path.join(tmp, "student.frag")
        for before, after in mistake["replace"]:
            text = text.replace(before, after, 1)
        with open(student, "w", encoding="utf-8") as f:
            f.write(text)
        report = os.path.join(tmp, "grade")
        done = subprocess.run([exe, "grade", student, "--report", report], capture_output=True,
                              text=True, timeout=300)
        check("the grade report is written", done.returncode == 1 and
              os.path.isfile(os.path.join(report, "index.html")), done.stderr)
        suite = frame_suite_report(tmp, report)
        with ChromiumPage() as page:
            check_page(page, "file://" + os.path.join(report, "index.html"), "grade report", shots)
            check_page(page, "file://" + suite, "frame suite report", shots)


if __name__ == "__main__":
    run_script(main, __doc__)
