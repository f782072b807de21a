#!/usr/bin/env python3
"""A screenshot of the web edition's page as a student sees it: the site served over HTTP, the
page opened in Debian's headless Chromium at W×H, the frame clicked, Ctrl+Right pressed STEPS
times (a lesson's step), then the page captured. scripts/make-docs-images.sh makes
docs/images/web-lesson.png with it.

usage: web/screenshot.py SITE_DIR ADDRESS STEPS OUT.png [WIDTH HEIGHT]
       (ADDRESS: the part after the site's root, e.g. "?lesson=lessons/report.json")
"""
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests",
                                "support"))
from chromium_page import ChromiumPage  # noqa: E402
from static_site import serve  # noqa: E402


def main():
    site, address, steps, out = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
    width, height = (int(sys.argv[5]), int(sys.argv[6])) if len(sys.argv) > 6 else (1366, 860)
    server, base = serve(site)
    try:
        with ChromiumPage(width, height) as page:
            page.open(base + address)
            deadline = time.monotonic() + 60
            while not page.eval("document.body.dataset.ready || document.body.dataset.error"):
                if time.monotonic() > deadline:
                    sys.exit(f"web/screenshot.py: {address}: no frame in 60 s")
                time.sleep(0.05)
            error = page.eval("document.body.dataset.error")
            if error:
                sys.exit(f"web/screenshot.py: {address}: {error}")
            page.click(width // 4, height // 4)
            for _ in range(steps):
                page.key("ArrowRight", "ArrowRight", 39, modifiers=2)  # Ctrl+Right
            page.eval("document.activeElement.blur()")  # no focus ring in the picture
            page.screenshot(out)
    finally:
        server.shutdown()


if __name__ == "__main__":
    main()
