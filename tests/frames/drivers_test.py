#!/usr/bin/env python3
"""The frame suite holds on every driver and still catches every shading change (issue 37).

On each driver Mesa offers here: llvmpipe at its native vector width, llvmpipe at 128 bits
(LP_NATIVE_VECTOR_WIDTH=128) and softpipe (GALLIUM_DRIVER=softpipe), which rasterises edges and
filters textures differently:
- the suite as it is, with the project's shaders, passes against the one reference set;
- each of the shading changes below, made to shaders/phong.frag in a copy of the data folder,
  fails at least one case, and the run names the cases that failed.

The changes: every mistake of the grader's catalogue (shaders/mistakes.json, each applied as its
text replacements), and a few single edits a refactoring makes (α halved, attenuation or the
ambient term dropped, a sign flipped). The comparison that lets softpipe's edges through
(cases.json's "edges": pixels on an edge of either frame judged apart) must not let these through.

usage: drivers_test.py            (PHONG_DEMO names the program; DRIVERS_TEST_TMP where scratch goes)
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
FRAMES = os.path.join(HERE, "frames.py")
PHONG_DEMO = os.environ.get("PHONG_DEMO", os.path.join(REPO, "build", "phong-demo"))

# (name, environment, what GL_RENDERER must say)
DRIVERS = [
    ("llvmpipe", {}, "llvmpipe"),
    ("llvmpipe-128", {"LP_NATIVE_VECTOR_WIDTH": "128"}, "128 bits"),
    ("softpipe", {"GALLIUM_DRIVER": "softpipe"}, "softpipe"),
]

# Single edits beside the catalogue's: (name, [(old, new), ...]) on shaders/phong.frag.
EDITS = [
    ("shininess_halved", [("pow(max(dot(R, V), 0.0), shininess)",
                           "pow(max(dot(R, V), 0.0), shininess * 0.5)")]),
    ("attenuation_dropped", [("return attenuation(light.attenuation, distance(Pl, P));",
                              "return 1.0;")]),
    ("ambient_dropped", [("if (useAmbient) color += ambient * Kd;", "")]),
    ("emissive_dropped", [("if (useEmissive) color += Ke;", "")]),
    ("view_vector_flipped", [("vec3 V = normalize(-P);", "vec3 V = normalize(P);")]),
]


def catalogue_edits():
    with open(os.path.join(REPO, "shaders", "mistakes.json"), encoding="utf-8") as f:
        mistakes = json.load(f)["mistakes"]
    return [(m["name"], [tuple(pair) for pair in m["replace"]]) for m in mistakes]


def data_dir(base, name, edits):
    """shaders/ with the edits made, assets/ beside it: a PHONG_DEMO_DATA_DIR. An edit is made in
    every shader file that holds its text (phong.frag, or the harness for the normal's slip)."""
    data = os.path.join(base, name)
    shutil.copytree(os.path.join(REPO, "shaders"), os.path.join(data, "shaders"))
    os.symlink(os.path.join(REPO, "assets"), os.path.join(data, "assets"))
    sources = [os.path.join(folder, file)
               for folder, _, files in os.walk(os.path.join(data, "shaders"))
               for file in files if file.endswith((".frag", ".vert", ".glsl"))]
    texts = {}
    for path in sources:
        with open(path, encoding="utf-8") as f:
            texts[path] = f.read()
    for old, new in edits:
        holding = [path for path, text in texts.items() if old in text]
        if not holding:
            raise AssertionError(f"{name}: '{old}' is in no shader file: update the edit")
        for path in holding:
            texts[path] = texts[path].replace(old, new)
    for path, text in texts.items():
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
    return data


def run_suite(base, label, driver_env, data, cases=()):
    work = os.path.join(base, "work-" + label)
    env = dict(os.environ)
    env.pop("UPDATE_REFERENCES", None)
    env.update(driver_env)
    command = [sys.executable, FRAMES, "run", "--phong-demo", PHONG_DEMO, "--work-dir", work]
    if data:
        command += ["--data-dir", data]
    for case in cases:
        command += ["--case", case]
    done = subprocess.run(command, env=env, capture_output=True, text=True, timeout=600)
    failed = []
    results = os.path.join(work, "results")
    if os.path.isdir(results):
        for file in sorted(os.listdir(results)):
            with open(os.path.join(results, file), encoding="utf-8") as f:
                result = json.load(f)
            if result.get("status") not in ("passed", "updated", "added"):
                failed.append(f"{result.get('name')} ({result.get('status')})")
    renderer = ""
    if os.path.isfile(os.path.join(work, "gl.json")):
        with open(os.path.join(work, "gl.json"), encoding="utf-8") as f:
            renderer = json.load(f).get("gl_renderer", "")
    shutil.rmtree(work, ignore_errors=True)
    return done.returncode, failed, renderer, done.stdout + done.stderr


def main():
    base = os.environ.get("DRIVERS_TEST_TMP")
    if base:
        os.makedirs(base, exist_ok=True)
    base = tempfile.mkdtemp(prefix="drivers-", dir=base)
    problems = []
    try:
        changes = catalogue_edits() + EDITS
        dirs = {name: data_dir(base, name, edits) for name, edits in changes}
        # The cases each change fails on the first driver: the others are run on those only
        # (a change caught there must be caught on each driver too; the whole suite on every
        # driver for every change would take minutes).
        caught_on_first = {}
        for driver, env, says in DRIVERS:
            code, failed, renderer, output = run_suite(base, driver, env, "")
            if says not in renderer:
                problems.append(f"{driver}: GL_RENDERER is '{renderer}', not {says}: {output}")
                continue
            if code != 0:
                problems.append(f"{driver} ({renderer}): the project's own shaders fail "
                                f"{', '.join(failed)}\n{output}")
            else:
                print(f"ok  {driver} ({renderer}): the suite passes with the project's shaders")
            for name, _ in changes:
                cases = caught_on_first.get(name, ())
                code, failed, _, output = run_suite(base, f"{driver}-{name}", env, dirs[name],
                                                    cases)
                compared = [f for f in failed if f.endswith("(failed)")]
                if code != 1 or not compared:
                    problems.append(f"{driver}: the change {name} is not caught as a failure "
                                    f"(exit {code}, {failed or 'every case passed'})\n{output}")
                    continue
                if name not in caught_on_first:
                    caught_on_first[name] = [f.split(" ")[0] for f in compared]
                print(f"ok  {driver}: {name} fails {len(compared)} of "
                      f"{len(cases) or 'all the'} case(s) run: "
                      f"{', '.join(f.split(' ')[0] for f in compared[:4])}"
                      f"{' …' if len(compared) > 4 else ''}")
    finally:
        shutil.rmtree(base, ignore_errors=True)
    for problem in problems:
        print("FAIL:", problem[:4000])
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
