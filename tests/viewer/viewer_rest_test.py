#!/usr/bin/python3
"""The viewer rests when nothing changes (docs/viewer.md, "When the viewer draws").

Under Xvfb, where llvmpipe has no vsync to wait on and a viewer that draws every frame takes a
whole core or more:

- on the default scene and on a still step of the report's lesson, with no input, the viewer
  takes less than a tenth of one core's time over 3 s (its CPU time from /proc, after the
  start-up frames and the lesson's prewarm): it sleeps in the window system's wait;
- a key press (D: light 1 moves) is still drawn at once: the window as the X server shows it
  (xwd) changes within the settle time, and the viewer rests again after it;
- a shader saved on disk while it rests is reloaded and drawn (the status line says so);
- with the panel hidden, an edit puts * in the title and undoing it takes it away; Esc over
  unsaved changes shows its question on the screen, and once nothing is unsaved quits at once.

usage: viewer_rest_test.py PHONG_DEMO_EXE SOURCE_DIR
"""

import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from viewer_test_support import (Viewer, Xvfb, check, require_tools, run_test,  # noqa: E402
                                 screen_png)

TICKS = os.sysconf("SC_CLK_TCK")
# A viewer that draws continuously uses a core or more here (1.67 of 2 measured): a tenth of
# one is far from it, and far above the few wake-ups a second of one at rest.
AT_REST = 0.1


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICKS  # utime + stime


def share_of_a_core(viewer, seconds=3.0):
    before = cpu_seconds(viewer.process.pid)
    time.sleep(seconds)
    return (cpu_seconds(viewer.process.pid) - before) / seconds


def differs(a, b):
    return any(row_a != row_b for row_a, row_b in zip(a[2], b[2]))


def changes_on_screen(viewer, before, workdir, timeout=3.0):
    """Seconds until the window on screen differs from `before`; None if it does not in time."""
    start = time.monotonic()
    while time.monotonic() - start < timeout:
        if differs(before, screen_png(viewer, os.path.join(workdir, "after.png"))):
            return time.monotonic() - start
        time.sleep(0.05)
    return None


def title(viewer, xvfb):
    return subprocess.run(["xdotool", "getwindowname", viewer.window], env=xvfb.env(),
                          capture_output=True, text=True, timeout=20).stdout.strip()


def main():
    require_tools()
    check(shutil.which("xwd") is not None, "xwd is not installed (scripts/install-deps.sh)")
    exe = os.path.abspath(sys.argv[1])
    source = os.path.abspath(sys.argv[2])
    xvfb = Xvfb()
    workdir = tempfile.mkdtemp(prefix="phong_rest_")
    try:
        for label, args, settle in (
                ("the default scene", [], 1.5),
                # The lesson builds its neighbour steps' programs once at rest: then it rests.
                ("a still lesson step", [os.path.join(source, "assets", "lessons",
                                                      "report.json")], 4.0)):
            viewer = Viewer(exe, ["--width", "960", "--height", "600", *args], xvfb, cwd=workdir)
            try:
                viewer.wait_for_window()
                time.sleep(settle)
                idle = share_of_a_core(viewer)
                check(idle < AT_REST, f"{label}: at rest the viewer took {idle:.1%} of a core")
                print(f"ok  {label}: at rest, {idle:.1%} of one core")
                before = screen_png(viewer, os.path.join(workdir, "before.png"))
                viewer.keys("d")
                took = changes_on_screen(viewer, before, workdir)
                check(took is not None, f"{label}: a key press was not drawn")
                print(f"ok  {label}: a key press is drawn ({took:.2f} s to the screen)")
                time.sleep(1.0)
                idle = share_of_a_core(viewer)
                check(idle < AT_REST, f"{label}: after the key, {idle:.1%} of a core")
                print(f"ok  {label}: at rest again after it, {idle:.1%} of one core")
            finally:
                viewer.kill()

        # Unsaved changes with the panel hidden: the title's * comes and goes with them (undoing
        # back to the opened scene clears it), and Esc's question shows on the screen.
        viewer = Viewer(exe, ["--width", "960", "--height", "600"], xvfb, cwd=workdir)
        try:
            viewer.wait_for_window()
            viewer.keys("p")
            time.sleep(1.0)
            check(not title(viewer, xvfb).endswith("*"), f"opened: {title(viewer, xvfb)}")
            viewer.keys("d")
            time.sleep(0.5)
            check(title(viewer, xvfb).endswith(" *"), f"after D: {title(viewer, xvfb)}")
            before = screen_png(viewer, os.path.join(workdir, "before.png"))
            since = time.monotonic()
            viewer.keys("Escape")
            viewer.wait_for_line(lambda l: "Esc again quits without saving" in l, 10, since)
            check(changes_on_screen(viewer, before, workdir) is not None,
                  "Esc over unsaved changes, panel hidden: nothing changed on the screen")
            viewer.keys("ctrl+z")
            time.sleep(0.5)
            check(not title(viewer, xvfb).endswith("*"),
                  f"undone back to the opened scene, the title still says *: {title(viewer, xvfb)}")
            viewer.keys("Escape")  # nothing unsaved: it quits at once
            check(viewer.wait_exit() == 0, "Esc did not quit once the edit was undone")
            print("ok  unsaved changes: the title's * comes and goes, Esc's question is on screen")
        finally:
            viewer.kill()

        # A shader saved while the viewer rests: reloaded and drawn, though nothing else moves.
        shaders = os.path.join(workdir, "data", "shaders")
        shutil.copytree(os.path.join(source, "shaders"), shaders)
        shutil.copytree(os.path.join(source, "assets"), os.path.join(workdir, "data", "assets"))
        viewer = Viewer(exe, ["--width", "960", "--height", "600"], xvfb, cwd=workdir,
                        extra_env={"PHONG_DEMO_DATA_DIR": os.path.join(workdir, "data")})
        try:
            viewer.wait_for_window()
            time.sleep(1.5)
            before = screen_png(viewer, os.path.join(workdir, "before.png"))
            path = os.path.join(shaders, "phong.frag")
            with open(path, encoding="utf-8") as f:
                text = f.read()
            since = time.monotonic()
            with open(path + ".new", "w", encoding="utf-8") as f:
                f.write(text.replace("return clamp(color, 0.0, 1.0);",
                                     "return clamp(color, 0.0, 1.0) * 0.5;", 1))
            os.replace(path + ".new", path)
            viewer.wait_for_line(lambda line: "reloaded" in line, 30, since)
            took = changes_on_screen(viewer, before, workdir)
            check(took is not None, "a shader saved at rest was not drawn")
            print(f"ok  a shader saved while the viewer rests is reloaded and drawn ({took:.2f} s "
                  "from the reload)")
        finally:
            viewer.kill()
    finally:
        xvfb.stop()
        shutil.rmtree(workdir, ignore_errors=True)


if __name__ == "__main__":
    run_test(main)
