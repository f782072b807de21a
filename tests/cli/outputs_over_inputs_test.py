#!/usr/bin/env python3
"""No output flag of any command can overwrite one of that command's inputs.

A table: every output flag of `render`, `compare` and `grade`, each pointed at every kind of
input the command reads (the scene, its model, the model's buffer and texture, a lesson, the
student's shader, a case, the data folder's shaders and mistake catalogue, compare's images).
Each run must exit 1 (compare: 2, as 1 means the images differ) with one line on stderr saying the output is an input, leave the input's
bytes as they were, and leave no temporary beside it. The data folder is a copy in a temporary
folder (PHONG_DEMO_DATA_DIR), so a regression cannot damage the source tree.

(The viewer's --save-to and --screenshot-to go through the same writer; viewer_files_test drives
its window.)

usage: outputs_over_inputs_test.py PHONG_DEMO_EXE SOURCE_DIR
"""
import hashlib
import os
import sys
import shutil
import subprocess
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from script_checks import check, run_script  # noqa: E402


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def main(exe, source):
    with tempfile.TemporaryDirectory(prefix="phong_outputs_") as tmp:
        data = os.path.join(tmp, "data")
        for folder in ("shaders", "assets"):
            shutil.copytree(os.path.join(source, folder), os.path.join(data, folder))
        env = dict(os.environ, PHONG_DEMO_DATA_DIR=data)
        scenes = os.path.join(data, "assets", "scenes")
        models = os.path.join(data, "assets", "models")
        shaders = os.path.join(data, "shaders")
        scene = os.path.join(scenes, "default.json")
        lesson = os.path.join(data, "assets", "lessons", "report.json")
        cases = os.path.join(tmp, "cases")
        os.mkdir(cases)
        case = os.path.join(cases, "one.json")
        with open(scene) as f, open(case, "w") as out:
            out.write(f.read().replace("../models/", models + "/"))
        student = os.path.join(tmp, "student.frag")
        shutil.copy(os.path.join(shaders, "phong.frag"), student)

        def run(*args):
            return subprocess.run([exe, *args], capture_output=True, text=True, timeout=120,
                                  env=env)

        expected, actual = os.path.join(tmp, "expected.png"), os.path.join(tmp, "actual.png")
        for png in (expected, actual):
            done = run("render", scene, "-o", png, "--width", "32", "--height", "24")
            check(f"setup: {os.path.basename(png)} renders", done.returncode == 0, done.stderr)

        small = ["--width", "32", "--height", "24"]
        sequence = ["--animate", "orbit:camera", "--frames", "2"] + small
        grade = ["grade", student, "--cases", cases]
        # (what, the command line with OUT where the output goes, the input OUT is set to)
        table = [
            ("render -o onto the scene", ["render", scene, "-o", "OUT"] + small, scene),
            ("render -o onto the model", ["render", scene, "-o", "OUT"] + small,
             os.path.join(models, "cube.gltf")),
            ("render -o onto the model's buffer", ["render", scene, "-o", "OUT"] + small,
             os.path.join(models, "cube.bin")),
            ("render -o onto the model's texture", ["render", scene, "-o", "OUT"] + small,
             os.path.join(models, "cube_color.png")),
            ("render -o onto the data folder's phong.frag", ["render", scene, "-o", "OUT"] + small,
             os.path.join(shaders, "phong.frag")),
            ("render -o onto the data folder's phong.vert", ["render", scene, "-o", "OUT"] + small,
             os.path.join(shaders, "phong.vert")),
            ("render --video onto the scene",
             ["render", scene, "--video", "OUT"] + sequence, scene),
            ("render --gif onto the model's texture",
             ["render", scene, "--gif", "OUT"] + sequence, os.path.join(models, "cube_color.png")),
            ("compare --diff onto EXPECTED", ["compare", expected, actual, "--diff", "OUT"],
             expected),
            ("compare --diff onto ACTUAL", ["compare", expected, actual, "--diff", "OUT"], actual),
            ("grade --junit onto the student's shader", grade + ["--junit", "OUT"], student),
            ("grade --junit onto a case", grade + ["--junit", "OUT"], case),
            ("grade --junit onto the data folder's phong.frag", grade + ["--junit", "OUT"],
             os.path.join(shaders, "phong.frag")),
            ("grade --junit onto the mistake catalogue", grade + ["--junit", "OUT"],
             os.path.join(shaders, "mistakes.json")),
            ("grade --junit onto the lesson graded on",
             ["grade", student, "--cases", lesson, "--junit", "OUT"], lesson),
        ]
        for what, args, target in table:
            before = digest(target)
            entries = sorted(os.listdir(os.path.dirname(target)))
            done = run(*[target if a == "OUT" else a for a in args])
            lines = done.stderr.strip().splitlines()
            code = 2 if args[0] == "compare" else 1  # compare: 1 means "the images differ"
            check(f"{what}: refused in one line",
                  done.returncode == code and len(lines) == 1 and "output is" in lines[0] and
                  "input" in lines[0], f"exit {done.returncode}: {done.stderr}")
            check(f"{what}: the input is unchanged", digest(target) == before)
            check(f"{what}: nothing left beside it",
                  sorted(os.listdir(os.path.dirname(target))) == entries)

        # The same files under another name: a symbolic link and a hard link to the scene.
        link = os.path.join(tmp, "link.png")
        os.symlink(scene, link)
        before = digest(scene)
        done = run("render", scene, "-o", link, *small)
        check("render -o onto a symbolic link to the scene is refused",
              done.returncode == 1 and digest(scene) == before, done.stderr)
        hard = os.path.join(tmp, "hard.png")
        os.link(scene, hard)
        done = run("render", scene, "-o", hard, *small)
        check("render -o onto a hard link to the scene is refused",
              done.returncode == 1 and digest(scene) == before, done.stderr)
        # A report folder that is a file (the student's shader) is refused by name.
        done = run(*grade, "--report", student)
        check("grade --report onto a file says it is not a folder",
              done.returncode == 1 and "not a folder" in done.stderr and
              digest(student) == digest(os.path.join(shaders, "phong.frag")), done.stderr)


if __name__ == "__main__":
    run_script(main, __doc__)
