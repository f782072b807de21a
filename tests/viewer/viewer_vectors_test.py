#!/usr/bin/python3
"""The inspector's vectors in the 3-D view, read from the screen (issue 25).

With a point inspected (T over the sphere, under the report's white light alone), the viewer
draws N, V, L and R as arrows from the point, each kind in its own colour (N yellow, V cyan, L
orange, R magenta), never the light's: the test reads the window from the X server (xwd)
before and after the pick, and finds each colour among the pixels that changed. Under
Blinn-Phong (Shift+M from Phong) H is drawn in green in R's place. On the 16 × 8 sphere under
Gouraud, the breakdown at a pick is the sum at that pixel's triangle: the equations' colour is
the GPU's pixel (within 3/255).

usage: viewer_vectors_test.py PHONG_DEMO_EXE
"""

import json
import os
import re
import shutil
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from viewer_test_support import Viewer, Xvfb, check, require_tools, run_test, screen_png  # noqa

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# src/viewer/pixel_inspector.cpp's colours, 0..255.
COLOURS = {"N": (255, 224, 61), "V": (79, 219, 255), "L": (255, 140, 31), "R": (255, 79, 219),
           "H": (89, 255, 110)}
PICK = re.compile(r"the equations give (\d+),(\d+),(\d+), the GPU drew (\d+),(\d+),(\d+)")
TOLERANCE = 24  # the arrows' shading at their edges, and the dark outline's blend


def changed_colours(before, after):
    """How many pixels that changed between the two screens lie near each vector's colour."""
    counts = dict.fromkeys(COLOURS, 0)
    for row_before, row_after in zip(before, after):
        for x in range(0, len(row_after), 3):
            pixel = tuple(row_after[x:x + 3])
            if pixel == tuple(row_before[x:x + 3]):
                continue
            for name, colour in COLOURS.items():
                if all(abs(a - b) <= TOLERANCE for a, b in zip(pixel, colour)):
                    counts[name] += 1
    return counts


def main():
    require_tools()
    exe = os.path.abspath(sys.argv[1])
    xvfb = Xvfb(1100, 800)
    work = tempfile.mkdtemp(prefix="phong_vectors_")
    # The report's scene with its white light alone (the others off).
    with open(os.path.join(SOURCE_DIR, "assets", "scenes", "report.json")) as f:
        report = json.load(f)
    report["mesh"] = os.path.join(SOURCE_DIR, "assets", "models", "sphere.gltf")
    for light in report["lights"][1:]:
        light["enabled"] = False
    scene = os.path.join(work, "white.json")
    with open(scene, "w") as f:
        json.dump(report, f)
    viewer = Viewer(exe, [scene, "--width", "1000", "--height", "700"], xvfb, cwd=work)
    try:
        viewer.wait_for_window()
        viewer.keys("p")  # the panel hidden: the whole window is the 3-D view
        time.sleep(1.5)
        _, _, before = screen_png(viewer, os.path.join(work, "before.png"))
        # Up and right of the sphere's centre, on the side the white light at (0, 4, 6) lights.
        since = time.monotonic()
        viewer.move(560, 300)
        viewer.keys("t")
        viewer.wait_for_line(lambda l: "inspecting pixel" in l, 60, since)
        time.sleep(1.0)
        _, _, phong = screen_png(viewer, os.path.join(work, "phong.png"))
        counts = changed_colours(before, phong)
        # V points at the eye: seen nearly end-on, it covers the fewest pixels.
        for name, least in (("N", 20), ("V", 8), ("L", 20), ("R", 20)):
            check(counts[name] >= least, f"Phong: {name}'s colour on {counts[name]} changed "
                                         f"pixels (all: {counts})")
        check(counts["H"] < 5, f"Phong draws no H: {counts}")
        print(f"ok  Phong: N, V, L, R each in its colour ({counts})")
        viewer.keys("shift+m")  # up the ladder from Phong: Blinn-Phong
        time.sleep(2.0)
        _, _, blinn = screen_png(viewer, os.path.join(work, "blinn.png"))
        counts = changed_colours(before, blinn)
        check(counts["H"] >= 20 and counts["R"] < 5,
              f"Blinn-Phong: H on {counts['H']} pixels, R on {counts['R']} ({counts})")
        print(f"ok  Blinn-Phong: H in green, no R ({counts})")
        viewer.kill()
        report["mesh"] = os.path.join(SOURCE_DIR, "assets", "models", "sphere_coarse.gltf")
        report["lighting_model"] = "gouraud"
        with open(scene, "w") as f:
            json.dump(report, f)
        for x, y in ((320, 300), (260, 380)):  # the view is left of the panel
            viewer = Viewer(exe, [scene, "--width", "1000", "--height", "700", "--pick", str(x),
                                  str(y)], xvfb, cwd=work)
            viewer.wait_for_window()
            _, line = viewer.wait_for_line(lambda l: "inspecting pixel" in l, 60)
            found = PICK.search(line)
            check(found, line)
            values = [int(v) for v in found.groups()]
            check(max(abs(a - b) for a, b in zip(values[:3], values[3:])) <= 3, line)
            print(f"ok  Gouraud at ({x}, {y}): {line.split(': ', 1)[1]}")
            viewer.kill()
    finally:
        viewer.kill()
        xvfb.stop()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    run_test(main)
