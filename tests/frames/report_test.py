#!/usr/bin/env python3
"""frames_report.write_report on its own, without phong-demo: the summary table comes first with a
row per case, each failing case with both frames gets the slider and flicker view, and the style
and script are assets/report/'s, inlined (the one copy `phong-demo grade --report` inlines too)."""

import os
import re
import shutil
import struct
import sys
import tempfile
import unittest
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from frames_common import REPO, Paths, Result  # noqa: E402
from frames_report import write_combined_report, write_report  # noqa: E402


def tiny_png(path):
    """A 1×1 RGBA PNG, enough for a file the report links to."""
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" +
                chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 6, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(b"\x00\xff\x00\x00\xff")) + chunk(b"IEND", b""))


class ReportTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="frames_report_test-")
        self.addCleanup(shutil.rmtree, self.tmp, True)

    def test_summary_and_slider(self):
        figures = {"same_size": True, "max_channel_diff": 120, "bad_pixels": 613,
                   "total_pixels": 76800, "bad_percent": 0.8, "rmse": 3.0, "psnr_db": 30.0,
                   "changed_region": {"x0": 1, "y0": 2, "x1": 3, "y1": 4}}
        images = {role: os.path.join(self.tmp, "failures", "spot_only", role + ".png")
                  for role in ("expected", "actual", "diff")}
        for path in images.values():
            tiny_png(path)
        missing = {"actual": os.path.join(self.tmp, "failures", "point_only", "actual.png")}
        tiny_png(missing["actual"])
        results = [
            Result("ambient_only", "passed", 3, 0.1, figures={"max_channel_diff": 0,
                                                              "bad_pixels": 0, "bad_percent": 0}),
            Result("spot_only", "failed", 3, 0.1, figures=figures, images=images),
            Result("point_only", "missing", 3, 0.1, images=missing, message="missing reference"),
        ]
        report = os.path.join(self.tmp, "report.html")
        write_report(report, results, Paths("phong-demo", self.tmp), {}, "")
        with open(report, encoding="utf-8") as f:
            text = f.read()

        summary = text.index("<table class='summary'")
        self.assertLess(summary, text.index("<h2>Failing</h2>"), "the summary table comes first")
        rows = re.findall(r"<tr data-case='(\w+)'", text)
        self.assertEqual(rows, ["ambient_only", "spot_only", "point_only"])
        self.assertIn("<a href='#spot_only'>spot_only</a>", text)
        self.assertIn("<td class='number'>120/255</td><td class='number'>613 (0.8000%)</td>",
                      text)
        # The slider where there are two frames to compare; not for a missing reference.
        self.assertEqual(text.count("<div class='compare' data-compare>"), 1)
        block = text[text.index("id='spot_only'"):text.index("id='point_only'")]
        self.assertIn("class='compare-slider'", block)
        self.assertIn("class='compare-flicker'", block)
        self.assertIn("src='failures/spot_only/expected.png' alt='expected' "
                      "class='compare-expected'", block)
        for name in ("report.css", "compare.js"):
            with open(os.path.join(REPO, "assets", "report", name), encoding="utf-8") as f:
                self.assertIn(f.read(), text, f"assets/report/{name}, inlined")

    def test_every_backend_on_one_page(self):
        """ctest's EGL and OSMesa runs on one page: each run's failing cases with their accept
        command (wrapped, not scrolled), and the figures off and on the edges."""
        figures = {"same_size": True, "max_channel_diff": 40, "bad_pixels": 900,
                   "total_pixels": 76800, "bad_percent": 1.2, "rmse": 2.0, "psnr_db": 40.0,
                   "changed_region": None, "interior_bad_pixels": 700,
                   "interior_bad_percent": 0.91, "interior_max_diff": 40, "edge_pixels": 9000,
                   "edge_bad_pixels": 200, "edge_bad_percent": 0.26, "max_edge_percent": 1}
        egl = Paths("phong-demo", os.path.join(self.tmp, "frames"))
        osmesa = Paths("phong-demo", os.path.join(self.tmp, "frames", "osmesa"), backend="osmesa")
        runs = [("EGL", [Result("spot_only", "failed", 3, 0.1, figures=figures)], egl,
                 {"gl_renderer": "llvmpipe", "gl_version": "4.5",
                  "fragment_shader": "/src/shaders/phong.frag"}),
                ("OSMesa", [Result("cube", "failed", 3, 0.1, figures=figures),
                            Result("sphere", "passed", 3, 0.1)], osmesa, {})]
        page = os.path.join(self.tmp, "frames", "every-backend.html")
        os.makedirs(os.path.dirname(page))
        write_combined_report(page, runs)
        with open(page, encoding="utf-8") as f:
            text = f.read()
        self.assertIn("<h2>EGL: 1 failing of 1</h2>", text)
        self.assertIn("<h2>OSMesa: 1 failing of 2</h2>", text)
        self.assertIn("drawn with /src/shaders/phong.frag", text)
        self.assertLess(text.index("id='spot_only'"), text.index("id='cube'"))
        self.assertNotIn("id='sphere'", text)
        self.assertIn("--backend osmesa --case cube</pre>", text)
        self.assertIn("<pre class='accept'>", text)
        self.assertIn("700 over the tolerance (0.9100%), largest 40/255", text)
        self.assertIn("200 of 9000 outside their neighbourhood (0.2600% of all, at most 1%)", text)


if __name__ == "__main__":
    unittest.main()
