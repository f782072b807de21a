#!/usr/bin/python3
"""The viewer's pixel inspector in a real window under Xvfb, with real X mouse and key events.

Opens the report's scene and asserts:

- Ctrl + left click on the sphere (the panel hidden: a click over it is the panel's) inspects the pixel clicked (the line the viewer writes names
  it), and the GPU's pixel read back there agrees with the equations' 8-bit colour within 3/255;
- the equations' colour is the `reference_8bit` that `phong-demo inspect` gives for the same
  pixel and size (within 1/255: the same CPU reference, probed by two processes);
- after D moves light 1 by four steps, T over the same point gives the colour `inspect` gives
  with that light moved by --set: the breakdown follows the scene as it is now;
- in the split view (B), Ctrl + click on the right half explains the report's code there, as
  `inspect --lighting-model report-exact` does, with that half's GPU pixel;
- F shows the false-colour map N·L of the selected light on the GPU, and F12 writes it: the map
  `render --show n_dot_l:0` writes from the CPU reference, within 3/255 on 99.5 % of pixels;
- a click on the background says there is nothing to inspect; Esc exits 0, no GL error;
- `--pick` outside the 3-D view is exit 2, said in one line.

usage: viewer_inspector_test.py PHONG_DEMO_EXE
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
from viewer_test_support import (Viewer, Xvfb, check, require_tools, run_test,  # noqa: E402
                                 take_file)

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(SOURCE_DIR, "assets", "scenes", "report.json")
WIDTH, HEIGHT = 640, 480
X, Y = 300, 215  # on the sphere, left of its highlight
LINE = re.compile(r"inspecting pixel (\d+) (\d+): the equations give (\d+),(\d+),(\d+), "
                  r"the GPU drew (\d+),(\d+),(\d+)")


def headless_reference(exe, *extra):
    return reference_at(exe, X, Y, *extra)


def reference_at(exe, x, y, *extra):
    done = subprocess.run([exe, "inspect", SCENE, "--pixel", str(x), str(y), "--width",
                           str(WIDTH), "--height", str(HEIGHT), "--json", *extra],
                          capture_output=True, text=True, timeout=120)
    check(done.returncode == 0, f"inspect failed: {done.stderr}")
    return json.loads(done.stdout)["reference_8bit"]


def next_pick(viewer, since):
    _, line = viewer.wait_for_line(lambda text: LINE.search(text) is not None, 30, since)
    values = [int(v) for v in LINE.search(line).groups()]
    return values[0:2], values[2:5], values[5:8], line


def close(a, b, tolerance):
    return all(abs(p - q) <= tolerance for p, q in zip(a, b))


def main():
    exe = os.path.abspath(sys.argv[1])
    require_tools()
    xvfb = Xvfb()
    viewer = None
    work = None
    try:
        work = tempfile.mkdtemp(prefix="phong_viewer_inspector_")
        # A pick outside the 3-D view is bad usage, as inspect's --pixel outside the image.
        outside = Viewer(exe, [SCENE, "--width", str(WIDTH), "--height", str(HEIGHT), "--pick",
                               "5000", "5000"], xvfb)
        code = outside.wait_exit()
        check(code == 2 and "--pick: 5000 5000 is outside the" in outside.stderr_text(),
              f"--pick outside the view: exit {code}, {outside.stderr_text()}")
        shot = os.path.join(work, "shot.png")
        viewer = Viewer(exe, [SCENE, "--width", str(WIDTH), "--height", str(HEIGHT),
                              "--screenshot-to", shot], xvfb)
        viewer.wait_for_window()
        viewer.keys("p")  # the panel off: at 640 px it covers the sphere's right half
        time.sleep(0.5)
        since = time.monotonic()
        viewer.click(X, Y, "ctrl")
        pixel, equations, gpu, line = next_pick(viewer, since)
        check(pixel == [X, Y], f"Ctrl + click inspected another pixel: {line}")
        check(close(equations, gpu, 3), f"the GPU and the equations disagree: {line}")
        expected = headless_reference(exe)
        check(close(equations, expected, 1),
              f"the viewer's breakdown {equations} is not inspect's {expected}")

        since = time.monotonic()
        viewer.keys("1", "d", "d", "d", "d", "t")
        _, moved, moved_gpu, line = next_pick(viewer, since)
        expected = headless_reference(exe, "--set", "lights[0].position=[1,4,6]")
        check(moved != equations, f"moving the light changed nothing: {line}")
        check(close(moved, expected, 1) and close(moved, moved_gpu, 3),
              f"after D ×4 the breakdown {moved} is not inspect's {expected}: {line}")

        # The split view (B): the right half draws the report's code. Ctrl + click there
        # explains that side, as inspect explains it in report-exact, with its GPU pixel.
        viewer.keys("b")
        time.sleep(0.5)
        right_x = WIDTH * 3 // 4 - 40
        since = time.monotonic()
        viewer.click(right_x, Y, "ctrl")
        pixel, exact, exact_gpu, line = next_pick(viewer, since)
        expected = reference_at(exe, right_x, Y, "--set", "lights[0].position=[1,4,6]",
                                "--lighting-model", "report-exact")
        check(pixel == [right_x, Y] and close(exact, expected, 1) and close(exact, exact_gpu, 3),
              f"in the split, the right side's breakdown {exact} is not report-exact's "
              f"{expected}: {line}")
        viewer.keys("b")

        viewer.keys("f", "F12")
        shown = take_file(shot, 30, viewer)
        expected_map = os.path.join(work, "map.png")
        done = subprocess.run([exe, "render", SCENE, "-o", expected_map, "--width", str(WIDTH),
                               "--height", str(HEIGHT), "--set", "lights[0].position=[1,4,6]",
                               "--show", "n_dot_l:0"], capture_output=True, text=True,
                              timeout=120)
        check(done.returncode == 0, done.stderr)
        compared = subprocess.run([exe, "compare", expected_map, shown, "--tolerance", "3",
                                   "--max-bad-percent", "0.5"], capture_output=True, text=True,
                                  timeout=120)
        check(compared.returncode == 0,
              f"F then F12 is not render --show n_dot_l:0:\n{compared.stdout}")
        viewer.keys("shift+f")

        since = time.monotonic()
        viewer.move(20, 20)
        viewer.keys("t")
        viewer.wait_for_line(lambda text: "nothing to inspect" in text, 30, since)
        since = time.monotonic()
        viewer.keys("Escape")  # unsaved changes: the first Esc asks
        viewer.wait_for_line(lambda l: "Esc again quits without saving" in l, 10, since)
        viewer.keys("Escape")
        check(viewer.wait_exit() == 0, f"exit code {viewer.process.returncode}")
        check("GL error" not in viewer.stderr_text(), viewer.stderr_text())
    finally:
        if viewer is not None:
            viewer.kill()
        xvfb.stop()
    if work:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    run_test(main)
