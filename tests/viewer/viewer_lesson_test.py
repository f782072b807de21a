#!/usr/bin/python3
"""A lesson in the viewer, in a real window under Xvfb, stepped with real X key events.

Opens assets/lessons/report.json and asserts, each F12 screenshot against `phong-demo render
--captions` of the lesson (one PNG per step, at the screenshot's size, 3/255 on 99.9 % of pixels:
F12 in a lesson writes the step's slide, its caption burnt in):

- the lesson opens on step 1, and Page Down shows step 2; then every step, Page Down after Page
  Down, is its PNG of `render LESSON --out-dir`;
- an edit made during a step (D moves the selected light) shows, and is dropped when the step is
  left: Page Up then Page Down shows step 2 as written;
- Ctrl+Right steps forward like Page Down; a step with a comparison opens in the split view, and
  F12 writes what is shown: the split frame `render` writes for that step;
- Shift+B shows the split's difference instead of its halves; B turns the split view off;
- a grid step (small multiples) is its grid as `render` draws it; Shift+G turns the grid off and
  on; Ctrl + click on its second tile names that tile and explains it, as `inspect --step`
  explains the slide's pixel there, within 1/255, with the GPU's pixel within 3/255;
- Esc quits with exit code 0;
- `--ui-scale 2` rasterises the panel's font at 28 px (twice 14); the docked panel then takes no
  more than 30 % of the window, or the strip it took at scale 1 (F12, the 3-D view left of it,
  says how much); Ctrl+= scales by a quarter more;
- the panel's collapse arrow makes it a narrow strip, and the 3-D view grows to nearly the whole
  window; the arrow again gives back the panel and the view as they were.

usage: viewer_lesson_test.py PHONG_DEMO_EXE
"""

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from viewer_test_support import (Viewer, Xvfb, check, png_size, require_tools,  # noqa: E402
                                 run_test, take_file)

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LESSON = os.path.join(SOURCE_DIR, "assets", "lessons", "report.json")


GRID_LINE = re.compile(r"inspecting pixel (\d+) (\d+) \((.*)\): the equations give "
                       r"(\d+),(\d+),(\d+), the GPU drew (\d+),(\d+),(\d+)")


def grid_point(exe, width, height, step):
    """A pixel on the sphere of the step's second tile: its centre, found with inspect."""
    def inspect(x, y):
        done = subprocess.run([exe, "inspect", LESSON, "--step", str(step), "--pixel", str(x),
                               str(y), "--width", str(width), "--height", str(height),
                               "--captions", "--json"], capture_output=True, text=True,
                              timeout=120)
        return json.loads(done.stdout) if done.returncode == 0 else {}

    # A pixel right of the middle, a quarter down, names the tile it is in and its place there:
    # the tile's centre follows, wherever the layout put the tile.
    for x in range(width // 2 + 4, width, max(1, width // 16)):
        tile = inspect(x, height // 4).get("tile")
        if not tile or tile["pixel"][0] < 0:
            continue
        centre = (x - tile["pixel"][0] + tile["size"][0] // 2,
                  height // 4 - tile["pixel"][1] + tile["size"][1] // 2)
        report = inspect(*centre)
        if report.get("surface") and report.get("tile", {}).get("label") == tile["label"]:
            return centre
    raise AssertionError("no pixel of the second tile on the sphere")


def compare(exe, expected, actual, label, same=True):
    done = subprocess.run([exe, "compare", expected, actual, "--tolerance", "3",
                           "--max-bad-percent", "0.1"], capture_output=True, text=True,
                          timeout=120)
    check((done.returncode == 0) == same,
          f"{label}: {actual} {'is not' if same else 'should differ from'} {expected}:\n"
          f"{done.stdout}{done.stderr}")


def main():
    exe = os.path.abspath(sys.argv[1])
    require_tools()
    work = tempfile.mkdtemp(prefix="phong_viewer_lesson_")
    shot_path = os.path.join(work, "shot.png")
    xvfb = Xvfb()
    viewer = None
    try:
        viewer = Viewer(exe, [LESSON, "--screenshot-to", shot_path, "--width", "640",
                              "--height", "360"], xvfb)
        viewer.wait_for_window()
        # The steps' code off (N): in this small window the 3-D view keeps its width, and each
        # step's F12 is the slide at one size (viewer_projector_test reads the code column).
        viewer.keys("n", "F12")
        first = take_file(shot_path, 60, viewer)
        width, height = png_size(first)
        slides = os.path.join(work, "slides")
        # F12 in a lesson writes the step's slide, caption burnt in, as `render --captions`.
        done = subprocess.run([exe, "render", LESSON, "--out-dir", slides, "--width", str(width),
                               "--height", str(height), "--captions"], capture_output=True,
                              text=True, timeout=300)
        check(done.returncode == 0, f"render of the lesson failed: {done.stderr}")
        steps = sorted(os.listdir(slides))
        step = lambda n: os.path.join(slides, steps[n - 1])  # noqa: E731
        compare(exe, step(1), first, "the lesson opens on step 1")

        viewer.keys("Next", "F12")
        compare(exe, step(2), take_file(shot_path, 30, viewer), "Page Down shows step 2")
        viewer.keys("d", "d", "d", "d", "F12")
        compare(exe, step(2), take_file(shot_path, 30, viewer), "D moves the light in step 2",
                same=False)
        viewer.keys("Prior", "Next", "F12")
        compare(exe, step(2), take_file(shot_path, 30, viewer),
                "going back and forth shows step 2 as written")

        split_step = next(n for n in range(1, len(steps) + 1) if "report-s-code" in steps[n - 1])
        viewer.keys(*["ctrl+Right"] * (split_step - 2), "F12")
        compare(exe, step(split_step), take_file(shot_path, 30, viewer),
                f"Ctrl+Right reaches step {split_step}, shown split as render splits it")
        viewer.keys("shift+b", "F12")
        compare(exe, step(split_step), take_file(shot_path, 30, viewer),
                "Shift+B shows the difference, not the halves", same=False)
        viewer.keys("shift+b")
        viewer.keys("b", "F12")
        compare(exe, step(split_step), take_file(shot_path, 30, viewer), "B ends the split view",
                same=False)
        # A grid step: Shift+G turns the grid off and on again; Ctrl + click on its second tile
        # explains that tile, as `inspect --step` explains the slide's pixel there, and the
        # GPU's pixel there agrees.
        grid_step = 3
        viewer.keys(*["Prior"] * (split_step - grid_step), "F12")
        compare(exe, step(grid_step), take_file(shot_path, 30, viewer),
                f"step {grid_step} is its grid, as render draws it")
        viewer.keys("shift+g", "F12")
        compare(exe, step(grid_step), take_file(shot_path, 30, viewer), "Shift+G ends the grid",
                same=False)
        viewer.keys("shift+g", "F12")
        compare(exe, step(grid_step), take_file(shot_path, 30, viewer), "Shift+G shows it again")
        tile_x, tile_y = grid_point(exe, width, height, grid_step)
        expected = json.loads(subprocess.run(
            [exe, "inspect", LESSON, "--step", str(grid_step), "--pixel", str(tile_x),
             str(tile_y), "--width", str(width), "--height", str(height), "--captions", "--json"],
            capture_output=True, text=True, timeout=120, check=True).stdout)
        since = time.monotonic()
        viewer.click(tile_x, tile_y, "ctrl")
        _, line = viewer.wait_for_line(lambda text: "inspecting pixel" in text, 30, since)
        found = GRID_LINE.search(line)
        check(found is not None and found.group(3) == expected["tile"]["label"],
              f"the pick names tile {expected['tile']['label']!r}: {line}")
        values = [int(v) for v in found.groups()[3:]]
        check(all(abs(a - b) <= 1 for a, b in zip(values[0:3], expected["reference_8bit"])) and
              all(abs(a - b) <= 3 for a, b in zip(values[0:3], values[3:6])),
              f"the tile's breakdown is not inspect's {expected['reference_8bit']}: {line}")
        viewer.keys("shift+t")

        # Every step, from the first: F12 is the PNG `render LESSON --out-dir` wrote for it.
        viewer.keys(*["Prior"] * (grid_step - 1))
        for n in range(1, len(steps) + 1):
            viewer.keys("F12")
            compare(exe, step(n), take_file(shot_path, 30, viewer), f"step {n} as written")
            viewer.keys("Next")
        viewer.keys("Escape")
        check(viewer.wait_exit() == 0, f"exit code {viewer.process.returncode}")
        check("GL error" not in viewer.stderr_text(), viewer.stderr_text())
        panel = {}
        for scale in ("1", "2"):
            viewer = Viewer(exe, [LESSON, "--screenshot-to", shot_path, "--width", "1280",
                                  "--height", "720", "--ui-scale", scale], xvfb)
            viewer.wait_for_window()
            time.sleep(0.5)
            viewer.keys("n", "F12")  # the step's code off: the view is all the panel leaves
            width, _ = png_size(take_file(shot_path, 30, viewer))
            panel[scale] = 1280 - width
            if scale == "1":
                # The title bar's arrow collapses the panel to a strip; the view grows beside it.
                viewer.click(891, 20)
                # ImGui takes a click over two frames (press, release): each F12 draws one, so
                # the shot is asked again until the view has grown (at most 20 times), not
                # after a guessed wait that a loaded machine outlasts.
                for _ in range(20):
                    time.sleep(0.2)
                    viewer.keys("F12")
                    collapsed, _ = png_size(take_file(shot_path, 30, viewer))
                    if collapsed > width:
                        break
                check(1280 - 80 <= collapsed < 1280,
                      f"collapsed, the panel leaves a {collapsed}-px view of 1280")
                viewer.click(1280 - 10 - 44 + 11, 20)  # the strip's arrow
                for _ in range(20):  # as above: asked again until the panel is back
                    time.sleep(0.2)
                    viewer.keys("F12")
                    expanded, _ = png_size(take_file(shot_path, 30, viewer))
                    if expanded < collapsed:
                        break
                check(expanded == width, f"expanded again the view is {expanded}, not {width}")
            if scale == "2":
                check("UI scale 2.00: the panel's font 28 px" in viewer.stderr_text(),
                      viewer.stderr_text())
                since = time.monotonic()
                viewer.keys("ctrl+equal")
                viewer.wait_for_line(lambda l: "UI scale 2.50: the panel's font 35 px" in l, 10,
                                     since)
            viewer.keys("Escape")
            check(viewer.wait_exit() == 0, f"exit code {viewer.process.returncode}")
        # The strip is the panel and its 10-px margins: 390 + 20 at scale 1; at 2 the font
        # doubles but the panel takes no more than 30 % of the window (or its scale-1 width).
        check(panel["1"] in range(405, 416) and
              panel["2"] <= max(panel["1"], int(0.30 * 1280)) + 1,
              f"the docked panel takes {panel['1']} px at scale 1 and {panel['2']} at 2")
    finally:
        if viewer is not None:
            viewer.kill()
        xvfb.stop()
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    run_test(main)
