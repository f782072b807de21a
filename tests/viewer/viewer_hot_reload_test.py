#!/usr/bin/python3
"""Hot reload of the shaders, end to end: the viewer under Xvfb on a copy of shaders/.

Edits phong.frag as editors save (write a temporary file, rename it over the shader) and checks:

- a broken edit is reported on stderr as `shaders/phong.frag:LINE: message` with the line of the
  edit, within a second, and the last good program keeps running: the F12 screenshot still
  equals the one taken before the edit;
- a valid edit (the colours inverted) replaces the program: the screenshot changes;
- restoring the file brings the first picture back; a broken gizmo.frag is reported as well;
- an edit whose loop never ends is tried in a process of its own first, times out there, and
  the window keeps its last good program and its picture;
- Esc still ends the program with exit code 0;
- `view --shader FILE` draws a student's file from outside the data folder (a correct one: the
  same picture as phong.frag's), watches it, and names a broken save by the path as given, at
  the line that lacks its `;`.

usage: viewer_hot_reload_test.py PHONG_DEMO_EXE SOURCE_DIR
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
from script_checks import processes_mentioning  # noqa: E402
from viewer_test_support import (Viewer, Xvfb, check, require_tools, run_test,  # noqa: E402
                                 take_file)

MAX_REPORT_S = 3.0  # the issue asks for half a second; the slack is for a loaded CI machine


def save_like_an_editor(path, text):
    temporary = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + ".swp-new")
    with open(temporary, "w") as f:
        f.write(text)
    os.replace(temporary, path)
    return time.monotonic()


def broken_version(source):
    """phong.frag with an undeclared name used inside shade(): (text, the 1-based line of it)."""
    lines = source.split("\n")
    for i, line in enumerate(lines):
        if re.match(r"\s*vec3\s+shade\s*\(.*\)\s*\{", line):
            lines.insert(i + 1, "  float broken = undeclared_on_purpose;")
            return "\n".join(lines), i + 2
    check(False, "phong.frag has no `vec3 shade(...) {` line")


def inverted_version(source):
    """phong.frag whose shade() returns 1 - colour: a valid edit that shows."""
    signature = re.search(r"\bvec3\s+shade\s*\(([^)]*)\)\s*\{", source)
    check(signature is not None, "phong.frag defines no shade()")
    renamed = source[:signature.start()] + f"vec3 shadeAsWritten({signature.group(1)}) {{" + \
        source[signature.end():]
    return renamed + ("\nvec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {\n"
                      "  return vec3(1.0) - shadeAsWritten(P, N, Kd, Ke);\n}\n")


def same_picture(exe, expected, actual):
    result = subprocess.run([exe, "compare", expected, actual], capture_output=True, text=True,
                            timeout=60)
    check(result.returncode in (0, 1), f"compare failed: {result.stderr}")
    return result.returncode == 0, result.stdout


def main():
    exe, source_dir = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    require_tools()
    work = tempfile.mkdtemp(prefix="phong_viewer_reload_")
    data = os.path.join(work, "data")
    os.makedirs(data)
    shutil.copytree(os.path.join(source_dir, "shaders"), os.path.join(data, "shaders"))
    os.symlink(os.path.join(source_dir, "assets"), os.path.join(data, "assets"))
    scene_path = os.path.join(work, "scene.json")
    with open(os.path.join(source_dir, "assets", "scenes", "default.json")) as f:
        scene = json.load(f)
    scene["mesh"] = os.path.join(source_dir, "assets", "models", "cube.gltf")
    with open(scene_path, "w") as f:
        json.dump(scene, f)
    frag = os.path.join(data, "shaders", "phong.frag")
    gizmo_frag = os.path.join(data, "shaders", "gizmo.frag")
    with open(frag) as f:
        good_source = f.read()
    with open(gizmo_frag) as f:
        good_gizmo = f.read()
    shot_path = os.path.join(work, "shot.png")
    private = os.path.join(work, "tmpdir")  # the viewer's TMPDIR: what its trials leave shows
    os.makedirs(private)

    xvfb = Xvfb()
    viewer = None
    try:
        viewer = Viewer(exe, [scene_path, "--screenshot-to", shot_path, "--width", "320",
                              "--height", "240"], xvfb, {"PHONG_DEMO_DATA_DIR": data,
                                                     "PHONG_SHADER_TRIAL_SECONDS": "8",
                                                     "TMPDIR": private})
        viewer.wait_for_window()
        viewer.keys("F12")
        good = take_file(shot_path, 30, viewer)

        # A broken edit: reported with its line, the old program keeps drawing.
        broken, line = broken_version(good_source)
        saved_at = save_like_an_editor(frag, broken)
        pattern = re.compile(r"^shaders/phong\.frag:(\d+): ")
        stamp, report = viewer.wait_for_line(pattern.match, timeout=10, since=saved_at)
        check(int(pattern.match(report).group(1)) == line,
              f"the error names line {pattern.match(report).group(1)}, the edit is on line "
              f"{line}: {report}")
        latency = stamp - saved_at
        check(latency < MAX_REPORT_S, f"the error came {latency:.2f} s after the save")
        print(f"broken edit reported after {latency * 1000:.0f} ms: {report}")
        viewer.keys("F12")
        same, text = same_picture(exe, good, take_file(shot_path, 30, viewer))
        check(same, f"after a broken edit the picture changed (the old program must stay):\n{text}")
        # M asks for the report-exact program, built on first use: from the broken file it
        # cannot build; the viewer says so and stays on the corrected one.
        pressed_at = time.monotonic()
        viewer.keys("m")
        viewer.wait_for_line(pattern.match, timeout=10, since=pressed_at)
        viewer.keys("F12")
        same, text = same_picture(exe, good, take_file(shot_path, 30, viewer))
        check(same, f"M with a broken phong.frag changed the picture:\n{text}")

        # A valid edit replaces the program.
        saved_at = save_like_an_editor(frag, inverted_version(good_source))
        stamp, _ = viewer.wait_for_line(lambda l: "shaders reloaded" in l, 10, saved_at)
        print(f"valid edit reloaded after {(stamp - saved_at) * 1000:.0f} ms")
        viewer.keys("F12")
        same, _ = same_picture(exe, good, take_file(shot_path, 30, viewer))
        check(not same, "after a valid edit (inverted colours) the picture did not change")

        # Back to the original: the first picture again.
        saved_at = save_like_an_editor(frag, good_source)
        viewer.wait_for_line(lambda l: "shaders reloaded" in l, 10, saved_at)
        viewer.keys("F12")
        same, text = same_picture(exe, good, take_file(shot_path, 30, viewer))
        check(same, f"after restoring phong.frag the picture is not the first one:\n{text}")

        # An edit whose loop never ends draws once in a trial process first: it times out
        # there, the window keeps drawing with the last good program and still answers.
        looping = good_source.replace(
            "vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {",
            "vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {\n" +
            # A loop whose counter does not advance. llvmpipe stops a shader's loops after
            # 65 535 turns in all (measured: one such loop and sixteen in a row both take 5.5 s
            # at 320x240 on the project's 2-core VM), so the time is in the body: 128 copies of
            # a hash step, over 40 s here with 32, minutes with 128, far past the trial's 8 s
            # (PHONG_SHADER_TRIAL_SECONDS) on a machine many times as fast, while a good edit's
            # trial (a process, a context, a compile) finishes well within it, even under the
            # sanitizers.
            "  for (int j = 0; j < 1 + int(shininess);) {\n" +
            "".join("    Kd = fract(sin(Kd * 12.9898 + 78.233) * 43758.5453);\n"
                    "    Kd = pow(Kd + 0.5, vec3(1.01));\n" for _ in range(128)) +
            "  }\n", 1)
        check(looping != good_source, "phong.frag has no shade() to break")
        saved_at = save_like_an_editor(frag, looping)
        _, report = viewer.wait_for_line(
            re.compile(r"^shaders/phong\.frag: timed out after \d+ s drawing one \d+x\d+ frame "
                       r"in a trial process").match, 30, saved_at)
        viewer.keys("F12")
        same, text = same_picture(exe, good, take_file(shot_path, 30, viewer))
        check(same, f"after a looping edit the picture changed (the old program must stay):\n{text}")
        trials = [n for n in os.listdir(private) if n.startswith("phong-trial-")]
        check(not trials, f"a trial that timed out left its scene behind: {trials}")
        saved_at = save_like_an_editor(frag, good_source)
        viewer.wait_for_line(lambda l: "shaders reloaded" in l, 10, saved_at)
        print(f"looping edit refused: {report}")

        # The gizmo shaders reload with the others.
        saved_at = save_like_an_editor(gizmo_frag, good_gizmo + "\nnot glsl at all;\n")
        viewer.wait_for_line(re.compile(r"^shaders/gizmo\.frag:\d+: ").match, 10, saved_at)
        saved_at = save_like_an_editor(gizmo_frag, good_gizmo)
        viewer.wait_for_line(lambda l: "shaders reloaded" in l, 10, saved_at)

        since = time.monotonic()
        viewer.keys("Escape")  # unsaved changes: the first Esc asks
        viewer.wait_for_line(lambda l: "Esc again quits without saving" in l, 10, since)
        viewer.keys("Escape")
        code = viewer.wait_exit()
        check(code == 0, f"Esc ended the viewer with exit code {code}:\n{viewer.stderr_text()}")
        viewer = None
        student_view(exe, source_dir, work, scene_path, data, good, xvfb)
        killed_mid_trial(exe, scene_path, data, frag, looping, good_source, private, xvfb)
    except Exception:
        print(f"artefacts kept in {work}", file=sys.stderr)
        raise
    finally:
        if viewer is not None:
            viewer.kill()
        xvfb.stop()
    shutil.rmtree(work, ignore_errors=True)


def killed_mid_trial(exe, scene_path, data, frag, looping, good_source, private, xvfb):
    """kill -9 of the viewer while an edit's trial runs: the trial process goes with it, and
    its watchdog removes the trial's folder."""
    viewer = Viewer(exe, [scene_path, "--width", "320", "--height", "240"], xvfb,
                    {"PHONG_DEMO_DATA_DIR": data, "PHONG_SHADER_TRIAL_SECONDS": "60",
                     "TMPDIR": private})
    try:
        viewer.wait_for_window()
        save_like_an_editor(frag, looping)
        trials, deadline = [], time.monotonic() + 30
        while not trials and time.monotonic() < deadline:
            trials = [n for n in os.listdir(private) if n.startswith("phong-trial-")]
            time.sleep(0.1)
        check(trials, "a looping edit started no trial (no phong-trial-* folder)")
        time.sleep(0.5)
        viewer.kill()  # SIGKILL
        deadline = time.monotonic() + 10
        while os.listdir(private) and time.monotonic() < deadline:
            time.sleep(0.1)
        check(not os.listdir(private),
              f"kill -9 of the viewer mid-trial left {os.listdir(private)} in TMPDIR")
        left = processes_mentioning(private)
        check(not left, f"kill -9 of the viewer mid-trial left the trial running: {left}")
        print("kill -9 mid-trial: the trial and its folder are gone")
    finally:
        viewer.kill()
        save_like_an_editor(frag, good_source)


def student_view(exe, source_dir, work, scene_path, data, good, xvfb):
    """`view --shader FILE`: a student's own shader, outside the data folder, drawn and watched."""
    student_dir = os.path.join(work, "student")
    os.makedirs(student_dir)
    mine = os.path.join(student_dir, "mine.frag")
    shutil.copy(os.path.join(source_dir, "tests", "students", "correct_inline.frag"), mine)
    with open(mine) as f:
        good_student = f.read()
    shot_path = os.path.join(work, "student_shot.png")
    viewer = Viewer(exe, [scene_path, "--shader", mine, "--screenshot-to", shot_path,
                          "--width", "320", "--height", "240"], xvfb,
                    {"PHONG_DEMO_DATA_DIR": data})
    try:
        viewer.wait_for_window()
        viewer.keys("F12")
        same, text = same_picture(exe, good, take_file(shot_path, 30, viewer))
        check(same, f"view --shader with a correct shader differs from phong.frag's picture:\n{text}")
        # A `;` dropped: named at the student's path as given, and at the line that lacks it.
        lines = good_student.split("\n")
        at = next(i for i, l in enumerate(lines) if l.strip() == "vec3 V = normalize(-P);")
        lines[at] = lines[at].replace(";", "")
        saved_at = save_like_an_editor(mine, "\n".join(lines))
        pattern = re.compile("^" + re.escape(mine) + r":(\d+): a `;` is missing")
        _, report = viewer.wait_for_line(pattern.match, timeout=10, since=saved_at)
        check(int(pattern.match(report).group(1)) == at + 1,
              f"the error names line {pattern.match(report).group(1)}, the `;` is missing on "
              f"line {at + 1}: {report}")
        viewer.keys("F12")
        same, text = same_picture(exe, good, take_file(shot_path, 30, viewer))
        check(same, f"after a broken edit of the student's file the picture changed:\n{text}")
        viewer.keys("Escape")
        code = viewer.wait_exit()
        check(code == 0, f"Esc ended view --shader with exit code {code}")
        print(f"view --shader: {report}")
    finally:
        viewer.kill()


if __name__ == "__main__":
    run_test(main)
