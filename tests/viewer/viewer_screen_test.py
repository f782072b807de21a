#!/usr/bin/python3
"""What the viewer's window shows on the screen, read back from the X server with xwd.

Where the window can present a part of the frame (GLX_MESA_copy_sub_buffer: llvmpipe has it),
the viewer draws the docked panel's strip only when the panel changed and presents only the 3-D
view otherwise. This test reads the window as the X server holds it, not the GL back buffer, and
asserts that it is the whole frame as drawn:

- after keys that change the scene and the panel (D moves light 1: the panel's position fields
  change), the screen, read before Ctrl+F12, equals Ctrl+F12's capture of the frame that follows (3/255),
  except in the panel's frame-rate readout at its top, which changes four times a second;
- the same after the panel is hidden and shown again (the view's size changes twice), and after
  the window is resized;
- the strip on screen is the panel, not the background: the screen differs from the background
  colour over most of the panel.

usage: viewer_screen_test.py PHONG_DEMO_EXE
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from viewer_test_support import (Viewer, Xvfb, check, require_tools, run_test,  # noqa: E402
                                 screen_png, take_file)

# The panel's frame-rate text and frame-time plot: its first rows, at UI scale 1 (Xvfb's).
READOUT_ROWS = 110


def compare(exe, expected, actual):
    done = subprocess.run([exe, "compare", expected, actual, "--tolerance", "3",
                           "--max-bad-percent", "100", "--json"],
                          capture_output=True, text=True, timeout=60)
    check(done.returncode in (0, 1), f"compare failed: {done.stderr}")
    return json.loads(done.stdout)


def main():
    require_tools()
    check(shutil.which("xwd") is not None,
          "xwd is not installed; this test needs it (scripts/install-deps.sh installs x11-apps)")
    exe = os.path.abspath(sys.argv[1])
    xvfb = Xvfb()
    workdir = tempfile.mkdtemp(prefix="phong_screen_")
    window_shot = os.path.join(workdir, "window.png")
    viewer = None
    try:
        viewer = Viewer(exe, ["--no-vsync", "--window-screenshot-to", window_shot], xvfb,
                        cwd=workdir)
        viewer.wait_for_window()

        def capture_frame():
            since = time.monotonic()
            viewer.keys("ctrl+F12")
            drawn = take_file(window_shot, 60, viewer)
            viewer.wait_for_line(lambda line: "window written" in line, 30, since)
            return drawn

        def screen_equals_frame(label):
            # The screen first, as the frames since the last change presented it; then Ctrl+F12, which
            # writes the whole frame it was pressed in from the GL back buffer. (Ctrl+F12 draws the
            # strip and presents the whole window itself: read after it, the screen would agree
            # whatever the frames before it presented.) Its message in the panel is the one an
            # earlier Ctrl+F12 left there: the panel shows the same text.
            time.sleep(0.5)
            screen = os.path.join(workdir, f"{label}.screen.png")
            width, height, rows = screen_png(viewer, screen)
            drawn = capture_frame()
            result = compare(exe, drawn, screen)
            check(result["same_size"], f"{label}: the screen is {width}x{height}, Ctrl+F12's "
                  f"{result['expected_size']}")
            region = result.get("changed_region")
            if result["bad_pixels"] > 0:
                check(region is not None and region["y1"] <= READOUT_ROWS,
                      f"{label}: the screen differs from the frame drawn ({result['bad_pixels']} "
                      f"pixels over 3/255, in {region}): only the panel's frame-rate readout, in "
                      f"its first {READOUT_ROWS} rows, may change ({drawn} vs {screen})")
            return width, height, rows

        capture_frame()  # from now on the panel's status line reads "window written to ..."
        width, height, rows = screen_equals_frame("start")
        viewer.keys("d", "d", "d")  # light 1 moves: the scene and the panel's fields change
        width, height, rows = screen_equals_frame("moved")
        # The panel's strip on screen is the panel: its lower half is mostly not the background
        # (the default scene's is black; ImGui's window is a dark grey, about 14/255).
        strip = [row[3 * (width - 300):] for row in rows[height // 2:]]
        lit = sum(1 for row in strip for i in range(0, len(row), 3) if max(row[i:i + 3]) > 6)
        check(lit > 0.5 * 300 * len(strip),
              f"the strip on screen is mostly background ({lit} of {300 * len(strip)} pixels)")
        viewer.keys("p")  # the panel hidden: the view is the whole window
        screen_equals_frame("panel-hidden")
        viewer.keys("p")
        screen_equals_frame("panel-shown")
        viewer.resize(1000, 640)
        time.sleep(0.5)
        screen_equals_frame("resized")
        viewer.keys("Escape", "Escape")  # the first asks: the moved light is not saved
        code = viewer.wait_exit()
        check(code == 0, f"the viewer exited {code}:\n{viewer.stderr_text()}")
        check("GL error" not in viewer.stderr_text(), f"GL error:\n{viewer.stderr_text()}")
    finally:
        if viewer is not None:
            viewer.kill()
        xvfb.stop()
    shutil.rmtree(workdir, ignore_errors=True)


if __name__ == "__main__":
    run_test(main)
