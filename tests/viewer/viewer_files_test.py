#!/usr/bin/python3
"""The viewer's file operations in a real window under Xvfb, with real X key and mouse events.

- Ctrl+O lists the scene files of the opened file's folder; a click on one opens it (the line
  the viewer writes names it, and F12 is then `phong-demo render` of that scene);
- over unsaved changes (D moved a light) the first click says so and opens nothing; the same
  click again opens;
- three edits and three Ctrl+Z give back the scene exactly: Ctrl+S writes the same bytes as before
  the edits;
- Ctrl+R reads the opened file again; a file broken on disk is said and the scene stays;
- a model with vertex colours (COLOR_0, which the Phong model does not draw) opens with the panel's
  "File" section naming the element, as `render` says it on stderr.

usage: viewer_files_test.py PHONG_DEMO_EXE
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from viewer_test_support import (Viewer, Xvfb, check, render_and_compare,  # noqa: E402
                                 require_tools, run_test, take_file)

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def scene(mesh, light_x):
    return {"mesh": mesh, "camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
            "lights": [{"type": "point", "position": [light_x, 2, 4], "diffuse": [0.9, 0.8, 0.7],
                        "specular": [1, 1, 1]}]}


def main():
    exe = os.path.abspath(sys.argv[1])
    require_tools()
    work = tempfile.mkdtemp(prefix="phong_viewer_files_")
    mesh = os.path.join(SOURCE_DIR, "assets", "models", "sphere.gltf")
    other = os.path.join(work, "a_other.json")   # the list starts with the opened folder, sorted
    opened = os.path.join(work, "b_opened.json")
    for path, x in ((other, -3), (opened, 3)):
        with open(path, "w") as f:
            json.dump(scene(mesh, x), f)
    saved = os.path.join(work, "saved.json")
    shot = os.path.join(work, "shot.png")
    xvfb = Xvfb()
    viewer = None
    try:
        viewer = Viewer(exe, [opened, "--width", "640", "--height", "480", "--save-to", saved,
                              "--screenshot-to", shot], xvfb)
        viewer.wait_for_window()
        # Undo gives back the scene as opened: saved before and after, the same bytes.
        viewer.keys("ctrl+s")
        viewer.wait_for_line(lambda l: "scene saved to" in l, 30)
        with open(saved) as f:
            as_opened = f.read()
        since = time.monotonic()
        viewer.keys("d", "d", "space", "ctrl+z", "ctrl+z", "ctrl+z", "ctrl+s")
        viewer.wait_for_line(lambda l: "scene saved to" in l, 30, since)
        with open(saved) as f:
            check(f.read() == as_opened, "after three edits and three Ctrl+Z the saved scene "
                                         "is not the one opened")
        # The list: over unsaved changes the first click only warns.
        viewer.keys("d")
        since = time.monotonic()
        viewer.keys("ctrl+o")
        time.sleep(0.5)
        viewer.click(240, 152)  # the list's first row
        viewer.wait_for_line(lambda l: "unsaved changes: open" in l and "a_other.json" in l,
                             30, since)
        viewer.keys("ctrl+o")
        time.sleep(0.5)
        since = time.monotonic()
        viewer.click(240, 152)
        viewer.wait_for_line(lambda l: "from disk" in l and "a_other.json" in l, 30, since)
        viewer.keys("F12")
        render_and_compare(exe, other, take_file(shot, 30, viewer), work, "opened")
        # Ctrl+R over a file now broken: said, and the scene stays.
        with open(other, "w") as f:
            f.write("{ not json")
        since = time.monotonic()
        viewer.keys("ctrl+r")
        viewer.wait_for_line(lambda l: "not opened:" in l and "a_other.json" in l, 30, since)
        viewer.keys("Escape")
        check(viewer.wait_exit() == 0, f"exit code {viewer.process.returncode}")
        viewer = None
        # A part of the file not drawn as written is in the panel, not only on stderr.
        coloured = os.path.join(work, "coloured.gltf")
        with open(os.path.join(SOURCE_DIR, "assets", "models", "sphere.gltf")) as f:
            model = json.load(f)
        # Its files beside it (a model's files stay in its folder: no absolute URI is read).
        for uri in [model["buffers"][0]["uri"]] + [i["uri"] for i in model.get("images", [])]:
            shutil.copy(os.path.join(SOURCE_DIR, "assets", "models", uri), work)
        model["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = 1
        with open(coloured, "w") as f:
            json.dump(model, f)
        element = "meshes[0].primitives[0].attributes.COLOR_0: vertex colours are not drawn"
        rendered = subprocess.run([exe, "render", coloured, "-o", os.path.join(work, "c.png"),
                                   "--width", "32", "--height", "32"],
                                  capture_output=True, text=True, timeout=60)
        check(rendered.returncode == 0 and element in rendered.stderr,
              f"render does not say {element}: {rendered.stderr}")
        viewer = Viewer(exe, [coloured, "--width", "640", "--height", "480"], xvfb,
                        extra_env={"PHONG_VIEWER_LAYOUT_LOG": "1"})
        viewer.wait_for_window()
        viewer.wait_for_line(lambda l: "file warning(s)" in l, 30)
        viewer.wait_for_line(lambda l: "in the File section: coloured.gltf: " + element in l, 30)
        check(any("panel: 1 file warning(s)" in l for _, l in viewer.lines),
              f"the panel's File section: {viewer.stderr_text()}")
        viewer.keys("Escape")
        check(viewer.wait_exit() == 0, f"exit code {viewer.process.returncode}")
    finally:
        if viewer is not None:
            viewer.kill()
        xvfb.stop()
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    run_test(main)
