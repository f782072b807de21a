#!/usr/bin/python3
"""End to end: the viewer in a real window under Xvfb, driven by real X key events (xdotool).

Opens a test scene, selects lights with 1 / 2 / Tab and moves them with A D Q E W S (and Shift),
saves with Ctrl+S and takes F12 screenshots; then turns the lighting model, a term, a light, a
spot's cut-off and axis, and the camera, saves and shoots again; Ctrl+F12; F11 and Shift+F11; resizes the window and
shoots again; Esc. Asserts:

- each saved light moved by exactly the expected multiples of 0.25 (1.0 with Shift), and nothing
  else moved; the other keys changed exactly their fields; the saved camera is the orbited one;
- each F12 screenshot equals `phong-demo render` of the scene saved with it, at the
  screenshot's size, within 3/255 on 99.9 % of pixels;
- Ctrl+F12 wrote the window as shown (the same size, not the 3-D view alone);
- F11 made the window the screen's size and back, the panel its full height at once, and
  Shift+F11 (the presentation) too;
- F12 is the 3-D view left of the docked panel (the whole window with the panel hidden); after a
  resize it has the new height and still equals the headless render;
- Esc ends the program with exit code 0, and no GL error was reported;
- a bare .gltf opens in its default view, and Ctrl+S writes a scene whose mesh leads back to it;
- with no scene named, Ctrl+S writes default.saved.json in the current folder (not into the data
  folder), and its mesh leads back to the default scene's model;
- a model with parts that are not drawn (a POINTS primitive) has them said on stderr, in
  `render`'s format.

usage: viewer_e2e_test.py PHONG_DEMO_EXE
"""

import json
import math
import os
import shutil
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from viewer_test_support import (Viewer, Xvfb, check, load_json, png_size, render_and_compare,  # noqa: E402
                                 require_tools, run_test, take_file)

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STEP, SHIFT_STEP = 0.25, 1.0


def test_scene(mesh):
    light = {"diffuse": [0.7, 0.7, 0.7], "specular": [0, 0, 0], "enabled": True}
    return {
        "mesh": mesh,
        "transform": {"rotation_deg": [20, 30, 0]},
        "camera": {"position": [0, 1.5, 6], "target": [0, 0, 0], "up": [0, 1, 0],
                   "fov_y_deg": 45, "near": 0.1, "far": 100},
        "ambient": [0.1, 0.1, 0.1],
        "lights": [
            dict(light, type="point", name="one", position=[2.5, -1.5, 3.0],
                 specular=[1, 1, 1]),
            dict(light, type="point", name="two", position=[-2.0, 0.5, 1.5],
                 diffuse=[1, 0.3, 0.25], attenuation=[1, 0.3, 0]),
            dict(light, type="spot", name="three", position=[0, 4, 2], direction=[0, -1, -0.4],
                 diffuse=[0.4, 1, 0.2], cutoff_deg=20, exponent=1),
            dict(light, type="directional", name="four", direction=[0, -0.8, -0.6],
                 diffuse=[0.25, 0.35, 0.9]),
        ],
        "render": {"width": 800, "height": 600, "background": [0.02, 0.02, 0.04]},
    }


# One triangle, and a POINTS primitive over the same three vertices: the viewer skips the points.
POINTS_GLTF = {
    "asset": {"version": "2.0"},
    "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,"
                 "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 4},
                               {"attributes": {"POSITION": 0}, "mode": 0}]}],
    "nodes": [{"mesh": 0}],
    "scenes": [{"nodes": [0]}],
    "scene": 0,
}


def expect_position(saved, original, index, delta):
    got = saved["lights"][index]["position"]
    want = [o + d for o, d in zip(original["lights"][index]["position"], delta)]
    check(all(abs(g - w) < 1e-5 for g, w in zip(got, want)),
          f"light {index + 1} is at {got}, expected {want} (moved by {delta})")


def angle_deg(a, b):
    dot = sum(x * y for x, y in zip(a, b))
    norm = math.sqrt(sum(x * x for x in a)) * math.sqrt(sum(y * y for y in b))
    return math.degrees(math.acos(max(-1.0, min(1.0, dot / norm))))


def main():
    exe = os.path.abspath(sys.argv[1])
    require_tools()
    work = tempfile.mkdtemp(prefix="phong_viewer_e2e_")
    scene_path = os.path.join(work, "e2e.json")
    with open(scene_path, "w") as f:
        json.dump(test_scene(os.path.join(SOURCE_DIR, "assets", "models", "cube.gltf")), f)
    original = load_json(scene_path)
    saved_path = os.path.join(work, "saved.json")
    shot_path = os.path.join(work, "shot.png")
    window_path = os.path.join(work, "window.png")

    xvfb = Xvfb()
    viewer = None
    try:
        viewer = Viewer(exe, [scene_path, "--save-to", saved_path, "--screenshot-to", shot_path,
                              "--window-screenshot-to", window_path, "--width", "640",
                              "--height", "480"], xvfb,
                        extra_env={"PHONG_VIEWER_LAYOUT_LOG": "1"})
        viewer.wait_for_window()

        # Phase 1: select and move.
        viewer.keys("1", "d", "d", "d", "shift+e", "w",
                    "2", "a", "a", "shift+s", "q",
                    "Tab", "e", "e",
                    "ctrl+s")
        saved1 = take_file(saved_path, 30, viewer)
        viewer.keys("F12")
        shot1 = take_file(shot_path, 30, viewer)
        s1 = load_json(saved1)
        expect_position(s1, original, 0, [3 * STEP, SHIFT_STEP, -STEP])
        expect_position(s1, original, 1, [-2 * STEP, -STEP, SHIFT_STEP])
        expect_position(s1, original, 2, [0, 2 * STEP, 0])
        check(s1["lights"][3]["direction"] == original["lights"][3]["direction"],
              "the directional light turned, but no key was meant to turn it")
        check(s1["camera"] == original["camera"], "the camera moved without a camera key")
        check(s1["lighting_model"] == "corrected", "the lighting model changed on its own")
        check(os.path.exists(os.path.join(work, os.path.normpath(s1["mesh"]))),
              f"the saved mesh path {s1['mesh']} does not lead to the model from {work}")
        # The panel is docked: the 3-D view, and so F12, is the window left of it.
        width1, height1 = png_size(shot1)
        check(height1 == 480 and 160 <= width1 < 640,
              f"F12 shot is {png_size(shot1)}, not the 3-D view left of the docked panel")
        # The line follows the file: the PNG is renamed into place, then the viewer says so.
        shot_line = f"3-D view {width1}x{height1} written to"
        viewer.wait_for_line(lambda line: shot_line in line, 10)
        render_and_compare(exe, saved1, shot1, work, "phase1")

        # Phase 2: the other keys. M report-exact, Z ambient off, 3 + ] ] cut-off +2, Alt+D spot
        # axis 5 degrees towards +X, 2 + Space light two off, Right arrow orbits the camera.
        viewer.keys("m", "z", "3", "bracketright", "bracketright", "alt+d", "2", "space", "Right",
                    "ctrl+s")
        saved2 = take_file(saved_path, 30, viewer)
        viewer.keys("F12")
        shot2 = take_file(shot_path, 30, viewer)
        s2 = load_json(saved2)
        check(s2["lighting_model"] == "report-exact", "M did not switch to report-exact")
        check(s2["terms"]["ambient"] is False and s2["terms"]["diffuse"] is True,
              f"Z did not turn exactly the ambient term off: {s2['terms']}")
        spot1, spot2 = s1["lights"][2], s2["lights"][2]
        check(abs(spot2["cutoff_deg"] - (spot1["cutoff_deg"] + 2)) < 1e-4,
              f"] ] made the cut-off {spot2['cutoff_deg']}, not {spot1['cutoff_deg'] + 2}")
        check(spot2["position"] == spot1["position"], "Alt+D moved the spot instead of turning it")
        turned = angle_deg(spot1["direction"], spot2["direction"])
        check(abs(turned - 5.0) < 1e-3 and spot2["direction"][0] > spot1["direction"][0],
              f"Alt+D turned the spot axis {turned} degrees (towards +X expected, 5 degrees)")
        check(s2["lights"][1]["enabled"] is False and s2["lights"][0]["enabled"] is True,
              "Space did not switch exactly light 2 off")
        cam1, cam2 = s1["camera"], s2["camera"]
        check(cam2["position"] != cam1["position"], "the Right arrow did not orbit the camera")
        distance = [math.dist(c["position"], c["target"]) for c in (cam1, cam2)]
        check(abs(distance[0] - distance[1]) < 1e-4, f"orbiting changed the distance {distance}")
        render_and_compare(exe, saved2, shot2, work, "phase2")

        viewer.keys("ctrl+F12")
        window_shot = take_file(window_path, 30, viewer)
        check(png_size(window_shot) == (640, 480), "Ctrl+F12 shot is not the window's size")

        # F11: full screen, the X screen's size, and back to the window as it was; Shift+F11,
        # the presentation, the same with the panel hidden, and back with the panel.
        for key, what in (("F11", "full screen"), ("shift+F11", "the presentation")):
            since = time.monotonic()
            viewer.keys(key)
            viewer.keys("ctrl+F12")
            shot = take_file(window_path, 30, viewer)
            check(png_size(shot) == (1600, 1000),
                  f"{key}: {what} is {png_size(shot)}, not the screen's 1600x1000")
            if key == "F11":
                # The panel follows the window: its full height at once, no gap below it.
                viewer.wait_for_line(lambda l: "layout: the panel from" in l and
                                     "y 10 to 990, of 1600x1000" in l, 30, since=since)
            viewer.keys(key)
            viewer.keys("ctrl+F12")
            shot = take_file(window_path, 30, viewer)
            check(png_size(shot) == (640, 480), f"{key} again: the window is {png_size(shot)}")

        # Phase 3: a resized window renders at its new framebuffer size, and F12 follows it.
        viewer.resize(480, 360)
        viewer.keys("F12")
        shot3 = take_file(shot_path, 30, viewer)
        width3, height3 = png_size(shot3)
        check(height3 == 360 and 120 <= width3 < 480,
              f"after resizing to 480x360 the F12 shot is {png_size(shot3)}")
        # With the panel hidden the 3-D view is the whole window.
        viewer.keys("p", "F12")
        check(png_size(take_file(shot_path, 30, viewer)) == (480, 360),
              "with the panel hidden F12 is not the whole 480x360 window")
        viewer.keys("p")
        render_and_compare(exe, saved2, shot3, work, "resized")

        viewer.keys("Escape")
        code = viewer.wait_exit()
        check(code == 0, f"Esc ended the viewer with exit code {code}:\n{viewer.stderr_text()}")
        check("GL error" not in viewer.stderr_text(),
              f"the viewer reported GL errors:\n{viewer.stderr_text()}")

        # A bare model: the default view for it, and a saved scene that points back at it.
        model_save = os.path.join(work, "model.saved.json")
        viewer = Viewer(exe, [os.path.join(SOURCE_DIR, "assets", "models", "cube.gltf"),
                              "--save-to", model_save, "--screenshot-to", shot_path,
                              "--width", "320", "--height", "240"], xvfb)
        viewer.wait_for_window()
        viewer.keys("ctrl+s")
        before = load_json(take_file(model_save, 30, viewer))
        viewer.keys("1", "d", "ctrl+s")
        after_path = take_file(model_save, 30, viewer)
        after = load_json(after_path)
        expect_position(after, before, 0, [STEP, 0, 0])
        mesh = os.path.normpath(os.path.join(work, after["mesh"]))
        check(os.path.samefile(mesh, os.path.join(SOURCE_DIR, "assets", "models", "cube.gltf")),
              f"the scene saved from cube.gltf names {after['mesh']}")
        viewer.keys("F12")
        render_and_compare(exe, after_path, take_file(shot_path, 30, viewer), work, "model")
        viewer.keys("Escape")
        check(viewer.wait_exit() == 0, "Esc did not end the model viewer with 0")

        # The built-in default scene: saved in the current folder, never into the data folder.
        data_saved = os.path.join(SOURCE_DIR, "assets", "scenes", "default.saved.json")
        data_saved_before = os.path.exists(data_saved) and os.stat(data_saved).st_mtime_ns
        here = os.path.join(work, "here")
        os.makedirs(here)
        viewer = Viewer(exe, ["--width", "320", "--height", "240"], xvfb, cwd=here)
        viewer.wait_for_window()
        viewer.keys("ctrl+s")
        default_saved = load_json(take_file(os.path.join(here, "default.saved.json"), 30, viewer))
        viewer.keys("Escape")
        check(viewer.wait_exit() == 0, "Esc did not end the default-scene viewer with 0")
        mesh = os.path.normpath(os.path.join(here, default_saved["mesh"]))
        check(os.path.samefile(mesh, os.path.join(SOURCE_DIR, "assets", "models", "cube.gltf")),
              f"the default scene saved in {here} names {default_saved['mesh']}")
        check((os.path.exists(data_saved) and os.stat(data_saved).st_mtime_ns) ==
              data_saved_before, f"Ctrl+S on the default scene wrote {data_saved}")

        # A model's warnings go to stderr, as `render` prints them.
        points = os.path.join(work, "points.gltf")
        with open(points, "w") as f:
            json.dump(POINTS_GLTF, f)
        viewer = Viewer(exe, [points, "--width", "320", "--height", "240"], xvfb)
        viewer.wait_for_window()
        viewer.keys("Escape")
        check(viewer.wait_exit() == 0, "Esc did not end the points viewer with 0")
        warning = f"phong-demo: warning: {points}: "
        check(any(line.startswith(warning) and "POINTS" in line
                  for line in viewer.stderr_text().splitlines()),
              f"no '{warning}...POINTS...' line on stderr:\n{viewer.stderr_text()}")
    except Exception:
        print(f"artefacts kept in {work}", file=sys.stderr)
        raise
    finally:
        if viewer is not None:
            viewer.kill()
        xvfb.stop()
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    run_test(main)
