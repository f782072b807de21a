#!/usr/bin/env bash
# The web edition beside the desktop, for the same scene at the same size (the report's scene, at
# the size an 800×600 viewer window with its panel leaves it): the site's size; the time from opening the page's address to its first frame, in
# Debian's headless Chromium; the frame time there (WebGL 2 on SwiftShader) and the desktop
# viewer's bare frame (`view --benchmark-frames`, llvmpipe, under Xvfb). Medians of RUNS runs.
# usage: bench/web_frames.sh [SITE_DIR (build-web/site)] [BUILD_DIR (build)] [RUNS (3)]
set -euo pipefail
cd "$(dirname "$0")/.."
site=$(realpath "${1:-build-web/site}")
exe=$(realpath "${2:-build}")/phong-demo
runs=${3:-3}
[ -f "$site/phong-web.wasm" ] || { echo "web_frames: no site at $site (scripts/web.sh)" >&2; exit 2; }
command -v Xvfb >/dev/null || { echo "web_frames: needs Xvfb" >&2; exit 2; }
. bench/xvfb.sh
BENCH_XVFB=
trap 'kill ${BENCH_XVFB:-} 2>/dev/null || true' EXIT
start_xvfb 1280x1024x24

echo "site: $(du -sb "$site" | cut -f1) bytes ($(du -sh "$site" | cut -f1)): $(cd "$site" && ls | tr '\n' ' ')"
# The viewer's bare frame: the scene alone at the size the viewer's panel leaves it ("bare frame:
# median 4.57 ms (219 FPS): the scene alone, 390x600, ..."); the page is then timed at that size.
native=()
size=
for _ in $(seq "$runs"); do
  line=$(DISPLAY=$BENCH_DISPLAY "$exe" view assets/scenes/report.json --benchmark-frames 200 \
    --width 800 --height 600 2>/dev/null | grep '^bare frame:')
  native+=("$(echo "$line" | awk '{ print $4 }')")
  size=$(echo "$line" | sed -E 's/.*the scene alone, ([0-9]+x[0-9]+).*/\1/')
done
python3 - "$site" "$runs" "$size" "${native[@]}" <<'PY'
import statistics, sys, time
sys.path.insert(0, "tests/support")
from chromium_page import ChromiumPage
from static_site import serve

site, runs = sys.argv[1], int(sys.argv[2])
width, height = (int(v) for v in sys.argv[3].split("x"))
native = [float(x) for x in sys.argv[4:] if x]
server, base = serve(site)
url = f"{base}?scene=scenes/report.json&width={width}&height={height}&frame=1"
first, frame = [], []
with ChromiumPage(max(width, 320), max(height, 240)) as page:
    for _ in range(runs):
        page.open(url)
        while not page.eval("document.body.dataset.ready"):
            time.sleep(0.02)
        first.append(float(page.eval("document.body.dataset.firstFrameMs")))
        frame.append(page.eval(f"phongPage.call('phong_bench', 200, {width}, {height})"))
server.shutdown()
med = statistics.median
print(f"the report's scene at {width}x{height}")
print(f"first frame (from the address opened): {med(first):.0f} ms  (runs: {', '.join(f'{x:.0f}' for x in first)})")
print(f"frame, web (SwiftShader, headless Chromium): {med(frame):.2f} ms  (runs: {', '.join(f'{x:.2f}' for x in frame)})")
if native:
    print(f"frame, desktop viewer's bare frame (llvmpipe): {med(native):.2f} ms  (runs: {', '.join(f'{x:.2f}' for x in native)})")
    print(f"web / desktop: {med(frame) / med(native):.2f}x")
PY
