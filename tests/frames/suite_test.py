#!/usr/bin/env python3
"""Tests of the frame suite itself: determinism, that it catches a real regression in shade(), that
a missing reference fails (and is not created), that updates rewrite only changed frames, and the
renderer note. PHONG_DEMO names the program; SUITE_TEST_TMP (optional) where scratch files go."""

import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
FRAMES = os.path.join(HERE, "frames.py")
REFERENCES = os.path.join(REPO, "tests", "references")
PHONG_DEMO = os.environ.get("PHONG_DEMO", os.path.join(REPO, "build", "phong-demo"))

# The deliberate regression: L left unnormalised in the corrected model's lights (corrected() in
# shaders/phong.frag), the classic slip the suite exists to catch.
MUTATION = ("return normalize(Pl.xyz - P * Pl.w);", "return Pl.xyz - P * Pl.w;")


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def references_digest():
    return {name: digest(os.path.join(REFERENCES, name)) for name in sorted(os.listdir(REFERENCES))}


class SuiteTest(unittest.TestCase):
    def setUp(self):
        base = os.environ.get("SUITE_TEST_TMP")
        if base:
            os.makedirs(base, exist_ok=True)
        self.tmp = tempfile.mkdtemp(prefix=self._testMethodName + "-", dir=base)
        self.addCleanup(shutil.rmtree, self.tmp, True)
        self.env = dict(os.environ)
        self.env.pop("UPDATE_REFERENCES", None)  # nothing here may touch tests/references

    def frames(self, *args, env=None):
        command = [sys.executable, FRAMES, *args, "--phong-demo", PHONG_DEMO]
        done = subprocess.run(command, env=env or self.env, capture_output=True, text=True)
        return done.returncode, done.stdout + done.stderr

    def render(self, inputs, out_dir):
        os.makedirs(out_dir)
        done = subprocess.run([PHONG_DEMO, "render", *inputs, "--out-dir", out_dir,
                               "--width", "320", "--height", "240"], capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)

    def data_dir(self, name, mutate=False):
        """A copy of shaders/ (mutated or not) with assets/ beside it, for PHONG_DEMO_DATA_DIR."""
        data = os.path.join(self.tmp, name)
        shutil.copytree(os.path.join(REPO, "shaders"), os.path.join(data, "shaders"))
        os.symlink(os.path.join(REPO, "assets"), os.path.join(data, "assets"))
        if mutate:
            shader = os.path.join(data, "shaders", "phong.frag")
            with open(shader, encoding="utf-8") as f:
                text = f.read()
            self.assertGreaterEqual(text.count(MUTATION[0]), 1,
                                    f"{shader}: the mutation's target is gone; update MUTATION")
            with open(shader, "w", encoding="utf-8") as f:
                f.write(text.replace(*MUTATION))
        return data

    def results(self, work):
        folder = os.path.join(work, "results")
        out = {}
        for file in os.listdir(folder):
            with open(os.path.join(folder, file), encoding="utf-8") as f:
                data = json.load(f)
            out[data["name"]] = data
        return out

    def test_determinism(self):
        """The same scene twice on one machine: byte-identical PNGs, across processes and within
        one process after other scenes have been drawn."""
        scene = os.path.join(HERE, "scenes", "report_all.json")
        with open(scene, encoding="utf-8") as f:
            again = json.load(f)
        again["mesh"] = os.path.join(REPO, "assets", "models", "sphere.gltf")
        again_path = os.path.join(self.tmp, "report_all_again.json")
        with open(again_path, "w", encoding="utf-8") as f:
            json.dump(again, f)
        inputs = [scene, os.path.join(HERE, "scenes", "spots_several.json"),
                  os.path.join(REPO, "assets", "models", "cube.gltf"), again_path]
        first, second = os.path.join(self.tmp, "first"), os.path.join(self.tmp, "second")
        self.render(inputs, first)
        self.render(inputs, second)
        for name in ("report_all", "spots_several", "cube", "report_all_again"):
            self.assertEqual(digest(os.path.join(first, name + ".png")),
                             digest(os.path.join(second, name + ".png")), f"{name}: two processes")
        self.assertEqual(digest(os.path.join(first, "report_all.png")),
                         digest(os.path.join(first, "report_all_again.png")),
                         "the same scene drawn again later in one process")

    def test_mutated_shader(self):
        """An unnormalised L in shade() fails several cases; the unchanged shader passes all."""
        before = references_digest()
        work = os.path.join(self.tmp, "unchanged")
        code, output = self.frames("run", "--work-dir", work, "--data-dir", self.data_dir("same"))
        self.assertEqual(code, 0, output)
        self.assertTrue(all(r["status"] == "passed" for r in self.results(work).values()), output)

        work = os.path.join(self.tmp, "mutated")
        code, output = self.frames("run", "--work-dir", work,
                                   "--data-dir", self.data_dir("mutated", mutate=True))
        self.assertEqual(code, 1, output)
        results = self.results(work)
        failed = sorted(name for name, r in results.items() if r["status"] == "failed")
        print(f"\nmutated shader: {len(failed)} of {len(results)} cases failed: "
              f"{', '.join(failed)}")
        self.assertGreaterEqual(len(failed), 5, output)
        # Cases whose lights never reach that line must not move: the suite says where it broke
        # (no lights at all). The report's directional light, written as the report writes it,
        # (0, 0, -6), is not of unit length, so the report-exact cases do reach it.
        for name in ("ambient_only", "emissive_only"):
            self.assertEqual(results[name]["status"], "passed", name)
        # Each failure leaves its evidence and the one command that accepts it.
        for name in failed:
            for role in ("expected", "actual", "diff"):
                self.assertTrue(os.path.isfile(os.path.join(work, "failures", name, role + ".png")))
        with open(os.path.join(work, "report.html"), encoding="utf-8") as f:
            report = f.read()
        for name in failed:
            self.assertIn(f"id='{name}'", report)
        # The summary table first, a row per case; the slider on each failing case.
        self.assertLess(report.index("<table class='summary'"), report.index("<h2>Failing</h2>"))
        for name in results:
            self.assertIn(f"<tr data-case='{name}'", report)
        self.assertEqual(report.count("<div class='compare' data-compare>"), len(failed))
        self.assertIn("max channel difference", output)
        self.assertIn("accept this frame:", output)
        self.assertIn(os.path.join(work, "report.html"), output)
        self.assertEqual(references_digest(), before, "a failing run must not touch the references")

    def test_compile_error_is_one_failure(self):
        """A shader that does not build is one failure with the compiler's file and line, on the
        terminal, in the report and in JUnit: not a failure per case, and no accept command."""
        data = self.data_dir("broken")
        shader = os.path.join(data, "shaders", "phong.frag")
        with open(shader, encoding="utf-8") as f:
            text = f.read()
        with open(shader, "w", encoding="utf-8") as f:
            f.write(text.replace("vec3 V = normalize(-P);", "vec3 V = normalize(-P)"))
        work = os.path.join(self.tmp, "broken-run")
        junit = os.path.join(self.tmp, "broken.xml")
        code, output = self.frames("run", "--work-dir", work, "--data-dir", data, "--junit", junit)
        self.assertEqual(code, 1, output)
        self.assertIn("frames: the shaders do not build, no case was drawn:", output)
        self.assertRegex(output, r"phong\.frag:\d+")
        self.assertNotIn("NOT-RENDERED", output)
        self.assertNotIn("accept", output)
        with open(os.path.join(work, "report.html"), encoding="utf-8") as f:
            self.assertRegex(f.read(), r"The render failed</h2><pre class='failed'>[^<]*phong\.frag:")
        root = ET.parse(junit).getroot()
        self.assertEqual(root.get("tests"), "1")
        failure = root.find("testcase[@name='render']/failure")
        self.assertRegex(failure.get("message"), r"phong\.frag:\d+")

    def test_says_what_it_tested_and_speaks_junit(self):
        """The run names the shader and data folder it drew with; a checkout's suite refuses a
        program that draws another folder's shaders; JUnit names each failing case's figures."""
        work = os.path.join(self.tmp, "said")
        code, output = self.frames("run", "--work-dir", work, "--case", "point_only")
        self.assertEqual(code, 0, output)
        self.assertIn(f"frames: drew with {os.path.join(REPO, 'shaders', 'phong.frag')} (data "
                      f"folder {REPO})", output)
        elsewhere = self.data_dir("elsewhere")
        env = dict(self.env, PHONG_DEMO_DATA_DIR=elsewhere)
        code, output = self.frames("run", "--work-dir", work, "--case", "point_only", env=env)
        self.assertEqual(code, 2, output)
        self.assertIn(f"draws with the shaders of {elsewhere}, not this checkout's", output)
        self.assertIn(f"--data-dir {REPO}", output)
        junit = os.path.join(self.tmp, "mutated.xml")
        code, output = self.frames("run", "--work-dir", work, "--data-dir",
                                   self.data_dir("mutated", mutate=True), "--junit", junit,
                                   "--case", "point_only", "--case", "ambient_only")
        self.assertEqual(code, 1, output)
        root = ET.parse(junit).getroot()
        self.assertEqual((root.get("tests"), root.get("failures")), ("2", "1"))
        failure = root.find("testcase[@name='point_only']/failure")
        self.assertRegex(failure.get("message"), r"max difference \d+/255 \(tolerance 3\), "
                                                 r"[0-9.]+% of pixels over it off the edges")
        self.assertIsNone(root.find("testcase[@name='ambient_only']/failure"))
        self.assertIn("--data-dir", failure.text)

    def test_renderer_set(self):
        """Where no tolerance bridges two renderers (here: softpipe, compared strictly, with no
        edges judged apart), `update --renderer-set` writes that renderer's own set; a run on it
        then compares with that set and says so, a run on llvmpipe keeps the default set."""
        with open(os.path.join(HERE, "cases.json"), encoding="utf-8") as f:
            manifest = json.load(f)
        manifest["defaults"] = {"tolerance": 3, "max_bad_percent": 0.1}  # strict: no edges
        manifest["cases"] = [dict(c, input=os.path.join(HERE, c["input"]))
                             for c in manifest["cases"]
                             if c["input"].endswith(("directionals_several.json",
                                                      "point_only.json"))]
        strict = os.path.join(self.tmp, "strict.json")
        with open(strict, "w", encoding="utf-8") as f:
            json.dump(manifest, f)
        references = os.path.join(self.tmp, "references")
        shutil.copytree(REFERENCES, references)
        softpipe = dict(self.env, GALLIUM_DRIVER="softpipe")
        common = ["--manifest", strict, "--references", references]
        work = os.path.join(self.tmp, "soft")
        code, output = self.frames("run", "--work-dir", work, *common, env=softpipe)
        self.assertEqual(code, 1, output)  # strictly, softpipe's edges fail
        self.assertIn("none is kept for softpipe", output)
        code, output = self.frames("update", "--renderer-set", "--work-dir", work, *common,
                                   env=softpipe)
        self.assertEqual(code, 0, output)
        sets = os.path.join(references, "sets")
        (key,) = os.listdir(sets)
        self.assertTrue(key.startswith("softpipe-3-3-core-profile-mesa-"), key)
        self.assertIn("directionals_several.png", os.listdir(os.path.join(sets, key)))
        self.assertIn("renderer.json", os.listdir(os.path.join(sets, key)))
        code, output = self.frames("run", "--work-dir", work, *common, env=softpipe)
        self.assertEqual(code, 0, output)
        self.assertIn(f"references: the set of softpipe / ", output)
        self.assertIn(os.path.join(sets, key), output)
        code, output = self.frames("run", "--work-dir", os.path.join(self.tmp, "llvm"), *common)
        self.assertEqual(code, 0, output)
        self.assertIn("references: the default set", output)
        self.assertEqual(digest(os.path.join(references, "directionals_several.png")),
                         digest(os.path.join(REFERENCES, "directionals_several.png")))

    def test_missing_reference(self):
        """A case without a reference fails as 'missing' and no reference is created, both in
        `run` and in ctest's per-case `check`."""
        refs = os.path.join(self.tmp, "refs")
        shutil.copytree(REFERENCES, refs)
        os.remove(os.path.join(refs, "report_spot.png"))
        work = os.path.join(self.tmp, "work")
        code, output = self.frames("run", "--work-dir", work, "--references", refs,
                                   "--case", "report_spot", "--case", "report_all")
        self.assertEqual(code, 1, output)
        self.assertIn("report_spot.png: missing reference", output)
        self.assertIn("frames.report_all: passed", output)
        self.assertFalse(os.path.exists(os.path.join(refs, "report_spot.png")))

        code, output = self.frames("render", "--work-dir", work, "--references", refs)
        self.assertEqual(code, 0, output)
        code, output = self.frames("check", "report_spot", "--work-dir", work, "--references", refs)
        self.assertEqual(code, 1, output)
        self.assertIn("MISSING", output)
        self.assertIn("report.html", output)
        self.assertFalse(os.path.exists(os.path.join(refs, "report_spot.png")))

    def test_update_rewrites_only_changed(self):
        """update rewrites what is missing or beyond tolerance, says which, leaves the rest."""
        refs = os.path.join(self.tmp, "refs")
        shutil.copytree(REFERENCES, refs)
        shutil.copyfile(os.path.join(refs, "report_spot.png"), os.path.join(refs, "report_all.png"))
        os.remove(os.path.join(refs, "cube.png"))
        changed = ("report_all.png", "renderer.json")
        untouched = {name: os.stat(os.path.join(refs, name)).st_mtime_ns
                     for name in os.listdir(refs) if name not in changed}
        work = os.path.join(self.tmp, "work")
        code, output = self.frames("update", "--work-dir", work, "--references", refs)
        self.assertEqual(code, 0, output)
        self.assertIn("rewrote 2 reference(s): report_all, cube", output)
        self.assertIn("frames.report_all: updated", output)
        self.assertIn("frames.cube: added", output)
        for name, mtime in untouched.items():
            self.assertEqual(os.stat(os.path.join(refs, name)).st_mtime_ns, mtime, name)
        # The rewritten frame is this machine's render: the committed reference's pixels, within
        # the suite's tolerance (bytes may differ: other CPUs, Mesa versions, PNG encoders).
        same = subprocess.run([PHONG_DEMO, "compare", os.path.join(REFERENCES, "report_all.png"),
                               os.path.join(refs, "report_all.png")], capture_output=True, text=True)
        self.assertEqual(same.returncode, 0, same.stdout + same.stderr)
        code, output = self.frames("run", "--work-dir", work, "--references", refs)
        self.assertEqual(code, 0, output)

        # ctest's form: UPDATE_REFERENCES=1 makes the per-case check accept its frame.
        os.remove(os.path.join(refs, "point_only.png"))
        code, output = self.frames("render", "--work-dir", work, "--references", refs)
        self.assertEqual(code, 0, output)
        env = dict(self.env, UPDATE_REFERENCES="1")
        code, output = self.frames("check", "point_only", "--work-dir", work, "--references", refs,
                                   env=env)
        self.assertEqual(code, 0, output)
        self.assertIn("added", output)
        self.assertTrue(os.path.isfile(os.path.join(refs, "point_only.png")))

    def test_renderer_note(self):
        """A run under another GL_RENDERER/GL_VERSION than the references' says so."""
        refs = os.path.join(self.tmp, "refs")
        shutil.copytree(REFERENCES, refs)
        record = os.path.join(refs, "renderer.json")
        with open(record, encoding="utf-8") as f:
            stored = json.load(f)
        self.assertNotEqual(stored.get("gl_renderer", "unknown"), "unknown")
        stored["gl_renderer"] = "SomeOtherGPU"
        stored["cases"] = {name: "SomeOtherGPU / 9.9" for name in stored.get("cases", {})}
        with open(record, "w", encoding="utf-8") as f:
            json.dump(stored, f)
        work = os.path.join(self.tmp, "work")
        code, output = self.frames("run", "--work-dir", work, "--references", refs,
                                   "--case", "report_all")
        self.assertEqual(code, 0, output)
        self.assertIn("note: the references were made by SomeOtherGPU", output)

    def test_bad_manifest(self):
        """A broken cases.json is one line naming the file and the entry, exit 2."""
        scene = os.path.join(HERE, "scenes", "report_all.json")
        for entry, expected in (
                ({"input": scene, "tolerence": 3}, "cases[0].tolerence: unknown key"),
                ({"input": scene, "tolerance": 4}, "cases[0].why: a case that states its own"),
                ({"input": "nope.json"}, "cases[0].input: file not found"),
                ({"shows": "no input"}, "cases[0].input: is required")):
            manifest = os.path.join(self.tmp, "cases.json")
            with open(manifest, "w", encoding="utf-8") as f:
                json.dump({"cases": [entry]}, f)
            code, output = self.frames("run", "--manifest", manifest,
                                       "--work-dir", os.path.join(self.tmp, "work"))
            self.assertEqual(code, 2, output)
            self.assertIn(f"{manifest}: {expected}", output)
            self.assertEqual(len(output.strip().splitlines()), 1, output)

        code, output = self.frames("check", "no_such_case", "--work-dir", self.tmp)
        self.assertEqual(code, 2, output)
        self.assertIn("no case named no_such_case", output)


if __name__ == "__main__":
    unittest.main()
