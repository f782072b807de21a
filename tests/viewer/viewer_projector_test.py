#!/usr/bin/python3
"""The viewer on a projector: 1920×1080 at --ui-scale 2 (issue 24).

- the docked panel takes at most 30 % of the window's width: F12's message names the 3-D view's
  size, which is the window left of the panel;
- at UI scale 1 on the same window the panel keeps its 390 px;
- inspecting a point at --ui-scale 2 (on the report lesson's first step, and on the default
  scene's four lights), the Pixel breakdown lies whole inside the panel, unscrolled: the panel
  says where it laid the section out (PHONG_VIEWER_LAYOUT_LOG); the Lobe and vectors section
  follows it, for the point's α;
- a lesson step's code stands in a column right of the 3-D view, above the caption, as
  `render --code` lays the slide out (issue 31), the lines it is about highlighted; N hides it,
  and the 3-D view takes the column back.

usage: viewer_projector_test.py PHONG_DEMO_EXE
"""

import os
import re
import shutil
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from viewer_test_support import (Viewer, Xvfb, check, require_tools, run_test,  # noqa: E402
                                 take_file)

WIDTH, HEIGHT = 1920, 1080
VIEW = re.compile(r"3-D view (\d+)x(\d+)(?:, with the step's code (\d+)x\d+,)? written to")
LAYOUT = re.compile(r"layout: the Pixel section from y (-?\d+) to (-?\d+), the panel from "
                    r"(-?\d+) to (-?\d+), scrolled (-?\d+)")
LOBE = re.compile(r"layout: the Lobe section from y -?\d+ to -?\d+, light (\d+), alpha "
                  r"(\d+), V at phi (-?[\d.]+)")
CODE = re.compile(r"layout: the code of (\d+) excerpt\(s\), (\d+) lines, (\d+) highlighted, "
                  r"from x (-?\d+) to (-?\d+), y (-?\d+) to (-?\d+), the caption from y (-?\d+) "
                  r"\(step (\d+)\)")
SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def breakdown_fits(exe, xvfb, work, inputs):
    viewer = Viewer(exe, [*inputs, "--width", str(WIDTH), "--height", str(HEIGHT), "--ui-scale",
                          "2", "--pick", "560", "420"], xvfb, cwd=work,
                    extra_env={"PHONG_VIEWER_LAYOUT_LOG": "1"})
    try:
        viewer.wait_for_window()
        viewer.wait_for_line(lambda l: "inspecting pixel 560 420" in l, 60)
        time.sleep(1.0)  # the panel's frames after the pick: the last layout stands
        found = [LAYOUT.search(l) for _, l in viewer.lines if LAYOUT.search(l)]
        check(found, f"no layout line:\n{viewer.stderr_text()}")
        top, bottom, panel_top, panel_bottom, scrolled = (int(v) for v in found[-1].groups())
        check(panel_top <= top and bottom <= panel_bottom and scrolled == 0,
              f"{inputs}: the breakdown spans {top}..{bottom}, the panel {panel_top}.."
              f"{panel_bottom} (scrolled {scrolled}): not all of it is on screen")
        # Below it, the lobe and the vectors of the light whose breakdown is open, for the
        # point's own α, and V's angle from R no more than the whole angle between them.
        # (On the lesson's step 1 the one light reaches the point.)
        lobes = [LOBE.search(l) for _, l in viewer.lines if LOBE.search(l)]
        check(lobes or not inputs, f"{inputs}: no lobe section:\n{viewer.stderr_text()}")
        if lobes:
            light, alpha, phi = lobes[-1].groups()
            check(alpha == "32" and abs(float(phi)) <= 90,
                  f"{inputs}: the lobe of light {light} at alpha {alpha}, V at {phi}")
        return bottom - top, panel_bottom - panel_top
    finally:
        viewer.kill()


def view_width(exe, xvfb, work, scale):
    shot = os.path.join(work, f"shot-{scale}.png")
    viewer = Viewer(exe, ["--width", str(WIDTH), "--height", str(HEIGHT), "--ui-scale", scale,
                          "--screenshot-to", shot], xvfb, cwd=work)
    try:
        viewer.wait_for_window()
        time.sleep(1.0)
        since = time.monotonic()
        viewer.keys("F12")
        take_file(shot, 60, viewer)
        _, line = viewer.wait_for_line(lambda l: VIEW.search(l) is not None, 30, since)
        return int(VIEW.search(line).group(1))
    finally:
        viewer.kill()


def code_beside_caption(exe, xvfb, work, lesson):
    """Step 7 of the report lesson: phong.frag's corrected() beside the report's attenuation."""
    shot = os.path.join(work, "code.png")
    viewer = Viewer(exe, [lesson, "--width", str(WIDTH), "--height", str(HEIGHT), "--ui-scale",
                          "2", "--screenshot-to", shot], xvfb, cwd=work,
                    extra_env={"PHONG_VIEWER_LAYOUT_LOG": "1"})
    try:
        viewer.wait_for_window()
        viewer.keys(*["Next"] * 6)
        viewer.wait_for_line(lambda l: "layout: the code of" in l and "(step 7)" in l, 60)
        time.sleep(1.0)
        found = [CODE.search(l) for _, l in viewer.lines if CODE.search(l)]
        excerpts, lines, marked, x0, x1, y0, y1, caption, step = (
            int(v) for v in found[-1].groups())
        check(step == 7 and excerpts == 2 and marked == 2 and lines >= 10,
              f"step {step}: {excerpts} excerpts, {lines} lines, {marked} highlighted")
        # As `render --code` lays it out: the column right of the frame, above the caption.
        check(y0 == 0 and y1 == caption and 0 < caption < HEIGHT and x0 < x1,
              f"the code's column from y {y0} to {y1}, x {x0} to {x1}, the caption from {caption}")

        def view_after(*keys):
            since = time.monotonic()
            viewer.keys(*keys, "F12")
            take_file(shot, 60, viewer)
            _, line = viewer.wait_for_line(lambda l: VIEW.search(l) is not None, 30, since)
            return int(VIEW.search(line).group(1))

        with_code = view_after()
        check(abs(with_code - x0) <= 2,
              f"the 3-D view is {with_code} px wide, the code starts at x {x0}")
        without = view_after("n")
        check(abs(without - x1) <= 2 and without > with_code * 1.4,
              f"N: the view {without} px wide, was {with_code}; the code ended at x {x1}")
        return with_code, x1 - x0, lines
    finally:
        viewer.kill()


def main():
    require_tools()
    exe = os.path.abspath(sys.argv[1])
    xvfb = Xvfb(2000, 1200)
    work = tempfile.mkdtemp(prefix="phong_projector_")
    try:
        projector = view_width(exe, xvfb, work, "2")
        check(projector >= WIDTH * 0.70 - 1,
              f"at --ui-scale 2 the panel takes {100 - 100 * projector / WIDTH:.0f} % of the width")
        print(f"ok  --ui-scale 2 at 1920x1080: the panel takes {100 - 100 * projector / WIDTH:.0f} %")
        desk = view_width(exe, xvfb, work, "1")
        check(WIDTH - desk in range(395, 415),
              f"at --ui-scale 1 the panel is {WIDTH - desk} px wide, not its 390 (+ margins)")
        print(f"ok  --ui-scale 1: the panel keeps its width ({WIDTH - desk} px with its margins)")
        lesson = os.path.join(SOURCE_DIR, "assets", "lessons", "report.json")
        view, column, lines = code_beside_caption(exe, xvfb, work, lesson)
        print(f"ok  step 7's code: {lines} lines in a {column}-px column beside the {view}-px view; "
              f"N gives the view the column back")
        for inputs in ([lesson], []):
            tall, panel = breakdown_fits(exe, xvfb, work, inputs)
            print(f"ok  {inputs or 'the default scene'}: the {tall}-px breakdown is whole in the "
                  f"{panel}-px panel at --ui-scale 2")
    finally:
        xvfb.stop()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    run_test(main)
