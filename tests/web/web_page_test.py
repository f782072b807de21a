#!/usr/bin/env python3
"""The web edition's page (docs/web.md) in Debian's headless Chromium (WebGL 2 on SwiftShader),
served over HTTP as a static host serves it, driven by the browser's own input events:

- the frame alone (`?frame=1&width=W&height=H`) of every reference-frame case, and of the report
  scene at 640×480, against `phong-demo render` (llvmpipe): at least 98 % of pixels within 8/255,
  since SwiftShader and llvmpipe rasterise edges and round their last bits differently;
- a key (D, through the desktop viewer's own bindings) moves the selected light, and the frame
  changes with it;
- a lesson steps forward and back (Ctrl+Right, Ctrl+Left, the Next button), its caption and its
  code (the corrected lines beside the report's) with it;
- a broken edit of shade() names its line (phong.frag:LINE:) and the last good frame stays; the
  edit mended, the frame is drawn by it;
- a file the site does not hold is said by its path, and a value the ranges refuse (c0 = 0) is
  said under its field, the scene left as it was.

usage: web_page_test.py SITE_DIR PHONG_DEMO_EXE SOURCE_DIR
Exit 77 (skipped, the reason said) where the site was not built (no emscripten) or there is no
Chromium. PHONG_WEB_SHOTS=DIR keeps a screenshot of each page.
"""
import base64
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "support"))

from chromium_page import ChromiumPage, find_chromium  # noqa: E402
from script_checks import check, failures  # noqa: E402
from static_site import serve  # noqa: E402

TOLERANCE, MAX_BAD_PERCENT = 8, 2.0  # at least 98 % of pixels within 8/255


def open_page(page, url, timeout=60):
    """The page opened and its first frame drawn; its error, if it has one, is raised."""
    page.open(url)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        ready, error = page.eval("[document.body.dataset.ready, document.body.dataset.error]")
        if error:
            raise RuntimeError(f"{url}: {error}")
        if ready:
            return
        time.sleep(0.05)
    raise RuntimeError(f"{url}: no frame in {timeout} s")


def frame_png(page, path):
    data = page.eval("document.getElementById('frame').toDataURL('image/png')")
    with open(path, "wb") as f:
        f.write(base64.b64decode(data.split(",", 1)[1]))


def compare(exe, expected, actual):
    """(within the thresholds, figures) of `phong-demo compare`."""
    run = subprocess.run([exe, "compare", expected, actual, "--tolerance", str(TOLERANCE),
                          "--max-bad-percent", str(MAX_BAD_PERCENT), "--json"],
                         capture_output=True, text=True, timeout=60)
    return run.returncode == 0, json.loads(run.stdout) if run.stdout.strip() else run.stderr


def state(page):
    return page.eval("window.phongPage.state")


def check_frames(page, base, exe, source, work):
    """Every reference-frame case's frame, and the report scene's at 640×480, as render draws it."""
    with open(os.path.join(source, "tests", "frames", "cases.json")) as f:
        suite = json.load(f)
    width, height = suite["size"]
    cases = [(case["input"], width, height) for case in suite["cases"]]
    cases.append(("../../assets/scenes/report.json", 640, 480))
    worst = (100.0, None)
    for case_input, w, h in cases:
        # The suite's inputs are relative to tests/frames/: the site holds them under /phong.
        site_path = os.path.normpath(os.path.join("tests/frames", case_input))
        name = os.path.splitext(os.path.basename(case_input))[0] + f"_{w}x{h}"
        expected = os.path.join(work, name + "_render.png")
        actual = os.path.join(work, name + "_web.png")
        render = subprocess.run([exe, "render", os.path.join(source, site_path), "-o", expected,
                                 "--width", str(w), "--height", str(h)],
                                capture_output=True, text=True, timeout=120)
        if render.returncode != 0:
            check(f"render draws {site_path}", False, render.stderr)
            continue
        # ?scene= names a file under the site's assets folder.
        open_page(page, f"{base}?scene=../{site_path}&width={w}&height={h}&frame=1")
        frame_png(page, actual)
        same, figures = compare(exe, expected, actual)
        within = 100.0 - figures["bad_percent"] if isinstance(figures, dict) else 0.0
        worst = min(worst, (within, site_path))
        check(f"the page's frame of {site_path} at {w}x{h} is render's: {within:.2f} % of "
              f"pixels within {TOLERANCE}/255", same, json.dumps(figures))
    print(f"    worst: {worst[0]:.2f} % of pixels within {TOLERANCE}/255 ({worst[1]})")


def check_key_moves_light(page, base, work):
    open_page(page, f"{base}?scene=scenes/report.json")
    box = page.eval("(() => { const b = document.getElementById('frame')"
                    ".getBoundingClientRect(); return [b.left + b.width / 2, b.top + 10]; })()")
    page.click(*box)  # the frame has the focus, as a student's click gives it
    before = state(page)
    light = before["selected_light"]
    frame_png(page, os.path.join(work, "key_before.png"))
    page.key("d", "KeyD", 68)
    after = state(page)
    frame_png(page, os.path.join(work, "key_after.png"))
    old = before["scene"]["lights"][light]
    new = after["scene"]["lights"][light]
    moved = ("position" in old and abs(new["position"][0] - old["position"][0] - 0.25) < 1e-4) or \
        ("direction" in old and new["direction"] != old["direction"])
    check("D moves the selected light (+X by one step, as the desktop's D)", moved,
          f"{old} -> {new}")
    with open(os.path.join(work, "key_before.png"), "rb") as a, \
            open(os.path.join(work, "key_after.png"), "rb") as b:
        check("the frame changes with the light", a.read() != b.read())
    field = page.eval("Array.from(document.querySelectorAll("
                      f"'[data-path=\"lights[{light}].position\"] input')).map(i => i.value)")
    check("the panel shows the light where it moved",
          "position" not in new or [float(v) for v in field] == new["position"], str(field))


def check_bad_input(page, base):
    """A file the site does not hold is said, naming it; a refused value is said by its field."""
    page.open(f"{base}?scene=scenes/missing.json")
    deadline = time.monotonic() + 60
    error = None
    while time.monotonic() < deadline and not error:
        error = page.eval("document.body.dataset.error")
        time.sleep(0.05)
    check("a scene the site does not hold is said, by its path",
          error is not None and "missing.json" in error and "not opened" in error, str(error))
    check("and shown on the page",
          page.eval("document.getElementById('status').textContent") == error)
    open_page(page, f"{base}?scene=scenes/report.json")
    before = state(page)["scene"]["lights"][0]["attenuation"]
    page.eval("(() => { const row = document.querySelector('[data-path=\"lights[0].attenuation\"]');"
              " const input = row.querySelector('input'); input.value = '0';"
              " input.dispatchEvent(new Event('change')); })()")
    said = page.eval("document.querySelector('[data-path=\"lights[0].attenuation\"] "
                     ".field-error').textContent")
    check("c0 = 0 is refused under its field, with the path and the range",
          "lights[0].attenuation" in said and "c0 > 0" in said, said)
    check("and the scene keeps its value",
          state(page)["scene"]["lights"][0]["attenuation"] == before)


def check_lesson_steps(page, base):
    open_page(page, f"{base}?lesson=lessons/report.json")
    page.click(*page.eval("(() => { const b = document.getElementById('frame')"
                          ".getBoundingClientRect(); return [b.left + 20, b.top + 20]; })()"))
    first = state(page)["lesson"]
    caption = page.eval("document.getElementById('caption').textContent")
    check("a lesson opens on its first step, its caption under the frame",
          first["step"] == 0 and caption == first["caption"] and caption, caption)
    page.key("ArrowRight", "ArrowRight", 39, modifiers=2)  # Ctrl+Right: the next step
    second = state(page)["lesson"]
    check("Ctrl+Right goes to the next step", second["step"] == 1, str(second))
    check("its caption follows",
          page.eval("document.getElementById('caption').textContent") == second["caption"])
    shown = page.eval("Array.from(document.querySelectorAll('#code figure')).map(f => ["
                      "f.querySelector('figcaption').textContent,"
                      " f.querySelectorAll('.line').length,"
                      " f.querySelectorAll('.line.highlighted').length])")
    check("its code is shown, the corrected lines beside the report's, the lines it is about "
          "marked", len(second["code"]) == 2 and
          [s[0] for s in shown] == [c["title"] for c in second["code"]] and
          all(n == len(c["lines"]) and marked > 0 for (_, n, marked), c in zip(shown, second["code"])),
          json.dumps(shown))
    page.key("ArrowLeft", "ArrowLeft", 37, modifiers=2)
    check("Ctrl+Left goes back", state(page)["lesson"]["step"] == 0)
    box = page.eval("(() => { const b = document.getElementById('next')"
                    ".getBoundingClientRect(); return [b.left + b.width / 2, b.top + b.height / 2];"
                    " })()")
    page.click(*box)
    check("the Next button steps too", state(page)["lesson"]["step"] == 1)


def check_broken_edit(page, base, work):
    open_page(page, f"{base}?scene=scenes/report.json")
    good = os.path.join(work, "edit_good.png")
    broken = os.path.join(work, "edit_broken.png")
    # A line of its own at the top of the handout's starter, typed as a student types it.
    page.eval("(() => { const a = document.getElementById('shade'); a.focus();"
              " a.setSelectionRange(0, 0); })()")
    frame_png(page, good)
    page.type_text("float broken = ;\n")
    deadline = time.monotonic() + 20
    status = ""
    while time.monotonic() < deadline and "phong.frag:" not in status:
        time.sleep(0.1)
        status = page.eval("document.getElementById('shade-status').textContent")
    check("a broken edit names its line: phong.frag:1:", "phong.frag:1:" in status, status)
    check("the text area marks that line",
          page.eval("document.getElementById('shade').dataset.errorLine") == "1")
    frame_png(page, broken)
    with open(good, "rb") as a, open(broken, "rb") as b:
        check("the last good frame stays", a.read() == b.read())
    # Mended: the handout's starter itself (the ambient term alone) now draws the frame.
    page.eval("(() => { const a = document.getElementById('shade');"
              " a.setSelectionRange(0, a.value.indexOf('\\n') + 1); })()")
    page.call("Input.dispatchKeyEvent", {"type": "rawKeyDown", "key": "Backspace",
                                          "code": "Backspace", "windowsVirtualKeyCode": 8})
    page.call("Input.dispatchKeyEvent", {"type": "keyUp", "key": "Backspace",
                                          "code": "Backspace", "windowsVirtualKeyCode": 8})
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and not status.startswith("compiled"):
        time.sleep(0.1)
        status = page.eval("document.getElementById('shade-status').textContent")
    check("the mended edit compiles", status.startswith("compiled"), status)
    mended = os.path.join(work, "edit_mended.png")
    frame_png(page, mended)
    with open(good, "rb") as a, open(mended, "rb") as b:
        check("the starter's shade() (ambient alone) draws another frame", a.read() != b.read())


def main():
    site, exe, source = sys.argv[1:4]
    if not os.path.isfile(os.path.join(site, "phong-web.wasm")):
        print(f"web_page_test: skipped: no site at {site} (web.site builds it where emscripten "
              "is installed)")
        return 77
    if find_chromium() is None:
        print("web_page_test: skipped: chromium is not installed")
        return 77
    server, base = serve(site)
    shots = os.environ.get("PHONG_WEB_SHOTS")
    try:
        with tempfile.TemporaryDirectory(prefix="phong_web_") as work, \
                ChromiumPage(1366, 800) as page:
            for name, run in (("frames", lambda: check_frames(page, base, exe, source, work)),
                              ("keys", lambda: check_key_moves_light(page, base, work)),
                              ("lesson", lambda: check_lesson_steps(page, base)),
                              ("bad_input", lambda: check_bad_input(page, base)),
                              ("edit", lambda: check_broken_edit(page, base, work))):
                try:
                    run()
                except Exception as error:  # one part's failure is said; the others still run
                    check(f"{name}: runs", False, f"{type(error).__name__}: {error}")
                if shots:
                    os.makedirs(shots, exist_ok=True)
                    page.screenshot(os.path.join(shots, f"web_{name}.png"))
    finally:
        server.shutdown()
    for line in failures:
        print(f"FAIL {line}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
