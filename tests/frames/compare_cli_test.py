#!/usr/bin/env python3
"""`phong-demo compare` as a user runs it: exit codes 0/1/2, tolerance and max-bad-percent, sizes
that differ, the --json fields, the --diff PNG, and errors that name the file. PHONG_DEMO names
the program."""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from pngio import read_png, write_png  # noqa: E402

PHONG_DEMO = os.environ.get("PHONG_DEMO", "phong-demo")
W, H = 100, 80  # 8000 pixels: one pixel is 0.0125 %


def grey(value=100):
    return bytearray([value, value, value, 255] * (W * H))


def poke(pixels, x, y, delta, width=W):
    i = (y * width + x) * 4
    pixels[i] = max(0, min(255, pixels[i] + delta))


class CompareTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="compare-")
        self.addCleanup(shutil.rmtree, self.tmp, True)
        self.expected = self.png("expected.png", grey())

    def png(self, name, pixels, width=W, height=H):
        path = os.path.join(self.tmp, name)
        write_png(path, width, height, pixels)
        return path

    def compare(self, *args):
        done = subprocess.run([PHONG_DEMO, "compare", *args], capture_output=True, text=True)
        return done.returncode, done.stdout, done.stderr

    def figures(self, *args):
        code, out, err = self.compare(*args, "--json")
        return code, json.loads(out)

    def test_identical_is_exit_0(self):
        code, out, _ = self.compare(self.expected, self.png("same.png", grey()))
        self.assertEqual(code, 0)
        self.assertIn("max channel difference: 0/255", out)
        self.assertIn("PSNR: inf", out)
        self.assertIn("changed region: none", out)

    def test_tolerance_is_per_channel_and_inclusive(self):
        within = grey(103)  # every pixel off by exactly the default tolerance 3
        code, f = self.figures(self.expected, self.png("within.png", within))
        self.assertEqual((code, f["bad_pixels"], f["max_channel_diff"]), (0, 0, 3))
        code, f = self.figures(self.expected, self.png("over.png", grey(104)))
        self.assertEqual((code, f["bad_pixels"]), (1, W * H))
        code, f = self.figures(self.expected, self.png("over.png", grey(104)), "--tolerance", "4")
        self.assertEqual(code, 0)

    def test_max_bad_percent(self):
        actual = grey()
        for x in range(8):  # 8 of 8000 pixels = 0.1 %: exactly the default, still the same
            poke(actual, 10 + x, 20, 50)
        path = self.png("eight.png", actual)
        self.assertEqual(self.compare(self.expected, path)[0], 0)
        poke(actual, 30, 40, 50)  # 9 pixels = 0.1125 %: over
        path = self.png("nine.png", actual)
        code, f = self.figures(self.expected, path)
        self.assertEqual(code, 1)
        self.assertEqual(f["bad_pixels"], 9)
        self.assertAlmostEqual(f["bad_percent"], 0.1125)
        self.assertEqual(f["changed_region"], {"x0": 10, "y0": 20, "x1": 30, "y1": 40})
        self.assertEqual(self.compare(self.expected, path, "--max-bad-percent", "0.2")[0], 0)
        self.assertEqual(self.compare(self.expected, path, "--max-bad-percent", "0")[0], 1)

    def test_json_fields(self):
        actual = grey()
        poke(actual, 5, 6, 40)
        code, f = self.figures(self.expected, self.png("one.png", actual), "--tolerance", "2",
                               "--max-bad-percent", "0")
        self.assertEqual(code, 1)
        for key in ("same_size", "expected_size", "actual_size", "tolerance", "max_bad_percent",
                    "max_channel_diff", "bad_pixels", "total_pixels", "bad_percent", "rmse",
                    "psnr_db", "changed_region", "passed"):
            self.assertIn(key, f)
        self.assertEqual(f["tolerance"], 2)
        self.assertEqual(f["max_channel_diff"], 40)
        self.assertEqual(f["total_pixels"], W * H)
        self.assertEqual(f["expected_size"], [W, H])
        # RMSE over the RGB channels: one channel of one pixel off by 40.
        self.assertAlmostEqual(f["rmse"], (40 * 40 / (3 * W * H)) ** 0.5, places=6)
        self.assertGreater(f["psnr_db"], 0)
        self.assertIs(f["passed"], False)
        code, f = self.figures(self.expected, self.png("same.png", grey()))
        self.assertIsNone(f["psnr_db"])  # infinite
        self.assertIsNone(f["changed_region"])
        self.assertIs(f["passed"], True)

    def test_sizes_differ_is_a_difference_said_as_such(self):
        small = self.png("small.png", bytearray([100, 100, 100, 255] * (50 * 40)), 50, 40)
        code, out, _ = self.compare(self.expected, small)
        self.assertEqual(code, 1)
        self.assertIn("sizes differ", out)
        self.assertIn(f"{self.expected} is {W}x{H}", out)
        self.assertIn(f"{small} is 50x40", out)
        code, f = self.figures(self.expected, small)
        self.assertEqual(code, 1)
        self.assertIs(f["same_size"], False)
        self.assertEqual(f["actual_size"], [50, 40])
        self.assertIsNone(f["rmse"])

    def test_diff_writes_a_heat_map_png(self):
        actual = grey()
        poke(actual, 7, 9, 60)
        diff = os.path.join(self.tmp, "diff.png")
        code, _, _ = self.compare(self.expected, self.png("a.png", actual), "--diff", diff)
        self.assertEqual(code, 0)  # one pixel is within 0.1 %, but the map still shows it
        width, height, pixels = read_png(diff)
        self.assertEqual((width, height), (W, H))
        hot = pixels[(9 * W + 7) * 4:(9 * W + 7) * 4 + 4]
        cold = pixels[0:4]
        self.assertEqual(hot[0], 255)  # the changed pixel is marked in red/yellow/white
        self.assertLess(cold[0], 100 // 2)  # the rest is a dimmed copy of the expected frame
        self.assertEqual(cold[0], cold[1])

    def test_unreadable_files_are_exit_2_and_named(self):
        missing = os.path.join(self.tmp, "nope.png")
        code, out, err = self.compare(self.expected, missing)
        self.assertEqual(code, 2)
        self.assertIn(missing, err)
        self.assertEqual(out, "")
        text = os.path.join(self.tmp, "text.png")
        with open(text, "w") as f:
            f.write("not an image\n")
        code, _, err = self.compare(text, self.expected)
        self.assertEqual(code, 2)
        self.assertIn(f"{text}: not a PNG", err)
        truncated = os.path.join(self.tmp, "truncated.png")
        with open(self.expected, "rb") as f, open(truncated, "wb") as g:
            g.write(f.read()[:60])
        code, _, err = self.compare(self.expected, truncated)
        self.assertEqual(code, 2)
        self.assertIn(truncated, err)
        self.assertEqual(len(err.strip().splitlines()), 1)

    def test_unwritable_diff_is_exit_2_and_leaves_nothing(self):
        diff = os.path.join(self.tmp, "no-such-dir", "diff.png")
        code, _, err = self.compare(self.expected, self.png("b.png", grey()), "--diff", diff)
        self.assertEqual(code, 2)
        self.assertIn(diff, err)
        self.assertFalse(os.path.exists(os.path.dirname(diff)))

    def test_bad_usage_is_exit_2(self):
        self.assertEqual(self.compare(self.expected)[0], 2)
        self.assertEqual(self.compare(self.expected, self.expected, "--bogus")[0], 2)
        self.assertEqual(self.compare(self.expected, self.expected, "--tolerance", "300")[0], 2)
        self.assertEqual(self.compare(self.expected, self.expected, "--max-bad-percent")[0], 2)


if __name__ == "__main__":
    unittest.main()
