#!/usr/bin/python3
"""The window is the slide (issue 31): with the panel hidden, every step of both lessons, at
1920×1080 and at 1280×720, --ui-scale 2, shows on screen (read back from the X server with
xwd) what `render --captions --code` writes for that step at the window's size: at least 98 % of
the pixels within 24/255. The rest is the HUD, which stands in the slide's free space, and the
edges of glyphs, which two font rasterisers may draw a little differently.

And a scene's split view (B) against `render --split`, the halves and their labels.

The same layout is one code path (slide/slide.h: the viewer blends the slide's chrome over the
tiles it draws), so a second layout anywhere, a label moved, a caption band of another height or
a code column of another width fails here.

usage: viewer_slide_test.py PHONG_DEMO_EXE SOURCE_DIR
"""

import os
import re
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from viewer_test_support import (Viewer, Xvfb, check, require_tools, run_test,  # noqa: E402
                                 screen_png)

SIZES = ((1920, 1080, "2"), (1280, 720, "2"))
TOLERANCE, MOST_DIFFERENT = "24", "2"  # /255, and % of pixels


def slides(exe, lesson, width, height, out_dir):
    done = subprocess.run([exe, "render", lesson, "--captions", "--code", "--width", str(width),
                           "--height", str(height), "--out-dir", out_dir],
                          capture_output=True, text=True, timeout=300)
    check(done.returncode == 0, f"render {lesson} --captions --code: {done.stderr}")
    return [os.path.join(out_dir, name) for name in sorted(os.listdir(out_dir))]


def settled_screen(viewer, path, before):
    """The window once it differs from `before` (the last step's: every step has its own
    caption) and two reads in a row agree: the step's frame is drawn and shown."""
    previous = None
    for _ in range(40):
        _, _, rows = screen_png(viewer, path)
        if rows == previous and rows != before:
            return rows
        previous = rows
        time.sleep(0.3)
    check(False, f"the window did not show the next step, or did not settle: {path}")


def compare(exe, expected, actual, diff):
    done = subprocess.run([exe, "compare", expected, actual, "--tolerance", TOLERANCE,
                           "--max-bad-percent", MOST_DIFFERENT, "--diff", diff],
                          capture_output=True, text=True, timeout=120)
    figure = re.search(r"pixels over tolerance \d+: \d+ of \d+ \(([\d.]+)%\)", done.stdout)
    return done.returncode == 0, float(figure.group(1)) if figure else 100.0, done.stdout


def lesson_in_window(exe, xvfb, lesson, width, height, scale, work):
    name = os.path.splitext(os.path.basename(lesson))[0]
    expected = slides(exe, lesson, width, height, os.path.join(work, f"{name}-{width}"))
    viewer = Viewer(exe, [lesson, "--width", str(width), "--height", str(height), "--ui-scale",
                          scale], xvfb)
    worst = 0.0
    try:
        viewer.wait_for_window()
        time.sleep(1.0)
        _, _, before = screen_png(viewer, os.path.join(work, "with-panel.png"))
        viewer.keys("p")  # the panel hidden: the window is the slide (settled_screen waits)
        for step, slide in enumerate(expected, start=1):
            if step > 1:
                viewer.keys("Next")
            shown = os.path.join(work, f"{name}-{width}-window-{step:02d}.png")
            before = settled_screen(viewer, shown, before)
            same, percent, said = compare(exe, slide, shown, shown.replace(".png", ".diff.png"))
            check(same, f"{name} step {step} at {width}x{height} (--ui-scale {scale}): the "
                        f"window is not its slide {slide}:\n{said}")
            worst = max(worst, percent)
        viewer.keys("Escape")
        viewer.wait_exit()
    finally:
        viewer.kill()
    print(f"ok  {name}: {len(expected)} steps at {width}x{height} (--ui-scale {scale}), each "
          f"its slide (at most {worst:.2f} % of pixels over {TOLERANCE}/255)")


def split_in_window(exe, xvfb, source, work):
    """A scene's split (B, gizmos hidden with G) is `render --split report-exact`'s slide: the
    halves cut at the divider, both labels."""
    scene = os.path.join(source, "assets", "scenes", "default.json")
    width, height = 1280, 720
    expected = os.path.join(work, "split.png")
    done = subprocess.run([exe, "render", scene, "--split", "report-exact", "--width", str(width),
                           "--height", str(height), "-o", expected], capture_output=True,
                          text=True, timeout=120)
    check(done.returncode == 0, f"render --split: {done.stderr}")
    viewer = Viewer(exe, [scene, "--width", str(width), "--height", str(height), "--ui-scale",
                          "2"], xvfb)
    try:
        viewer.wait_for_window()
        time.sleep(1.0)
        _, _, before = screen_png(viewer, os.path.join(work, "split-before.png"))
        viewer.keys("p", "g", "b")
        shown = os.path.join(work, "split-window.png")
        settled_screen(viewer, shown, before)
        same, percent, said = compare(exe, expected, shown, shown.replace(".png", ".diff.png"))
        check(same, f"the window's split is not render --split's slide:\n{said}")
    finally:
        viewer.kill()
    print(f"ok  the default scene split (B) is render --split's slide ({percent:.2f} % over)")


def main():
    require_tools()
    exe, source = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    xvfb = Xvfb(2000, 1200)
    try:
        with tempfile.TemporaryDirectory(prefix="phong_slide_test_") as work:
            for width, height, scale in SIZES:
                for lesson in ("report.json", "models.json"):
                    lesson_in_window(exe, xvfb, os.path.join(source, "assets", "lessons", lesson),
                                     width, height, scale, work)
            split_in_window(exe, xvfb, source, work)
    finally:
        xvfb.stop()


if __name__ == "__main__":
    run_test(main)
