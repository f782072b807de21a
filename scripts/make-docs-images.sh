#!/usr/bin/env bash
# Renders the README's images with `phong-demo render` (BUILD_DIR, default build/, must hold a
# built phong-demo): the default scene and the report's scene.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${BUILD_DIR:-build}/phong-demo
"$exe" render assets/scenes/default.json -o docs/images/scene-default.png --width 640 --height 480
"$exe" render assets/scenes/report.json -o docs/images/scene-report.png --width 640 --height 480
echo "make-docs-images: wrote docs/images/scene-default.png and docs/images/scene-report.png"
# The floor shows the report's code against the corrected model best: attenuation and spot cone.
"$exe" render assets/scenes/floor.json -o docs/images/floor-corrected.png --width 480 --height 360
"$exe" render assets/scenes/floor.json -o docs/images/floor-report-exact.png --width 480 \
  --height 360 --lighting-model report-exact
echo "make-docs-images: wrote docs/images/floor-corrected.png and floor-report-exact.png"
# A sequence: the floor's point light orbiting the centre, as one looping GIF (render --animate).
"$exe" render assets/scenes/floor.json --animate 'orbit:lights[0]:axis=0,1,0:center=0,0,0' \
  --frames 30 --width 288 --height 216 --fps 10 --gif docs/images/floor-orbit.gif
# Two false-colour maps of the floor (render --show): N·L of the point light, the spot's s.
"$exe" render assets/scenes/floor.json -o docs/images/map-n_dot_l.png --show n_dot_l:0 \
  --width 320 --height 240
"$exe" render assets/scenes/floor.json -o docs/images/map-spot.png --show spot:1 --width 320 \
  --height 240
# Three slides of the report lesson (render LESSON --out-dir --captions): a grid with its
# difference map, the four attenuation curves, and the report's spot beside the corrected one.
slides=$(mktemp -d)
"$exe" render assets/lessons/report.json --out-dir "$slides" --captions --width 960 --height 540
lessons=docs/images/lessons
rm -f "$lessons"/[0-9]*.png "$lessons"/models-*.png
for step in 03-attenuation-the-light-at-0-0-6-then-twice-as-far \
            04-four-attenuation-curves-c-c0-c1-c2 \
            10-the-report-s-code-the-spot-without-n-l-or-attenuation; do
  cp "$slides/$step.png" docs/images/lessons/
done
rm -rf "$slides"
echo "make-docs-images: wrote three slides of the report lesson to docs/images/lessons/"
# A slide with its code beside it (render --code): step 7, phong.frag's lightAttenuation() over the
# report's attenuation.
slides=$(mktemp -d)
"$exe" render assets/lessons/report.json --out-dir "$slides" --captions --code --width 960 \
  --height 540
rm -f "$lessons"/code-*.png
cp "$slides/07-the-report-s-code-d-measured-from-the-eye.png" \
  "$lessons/code-07-the-report-s-code-d-measured-from-the-eye.png"
rm -rf "$slides"
echo "make-docs-images: wrote a slide with its code to docs/images/lessons/"
# The shading ladder (assets/lessons/models.json): flat beside Phong, Gouraud on the coarse
# sphere, Blinn-Phong's α, linear and sRGB.
slides=$(mktemp -d)
"$exe" render assets/lessons/models.json --out-dir "$slides" --captions --width 960 --height 540
for step in 01-flat-shading-one-normal-per-face \
            02-gouraud-the-sum-at-the-vertices-on-a-coarse-sphere \
            04-blinn-phong-at-the-alpha-that-matches-the-highlight \
            06-linear-and-srgb-output-the-report-s-dark-reds; do
  cp "$slides/$step.png" "$lessons/models-$step.png"
done
rm -rf "$slides"
echo "make-docs-images: wrote four slides of the models lesson to docs/images/lessons/"
# The web edition's page (docs/web.md) as a student sees it: the report lesson's step 4, where a
# site was built (scripts/web.sh) and Chromium is there.
if [ -f build-web/site/phong-web.wasm ] && command -v chromium >/dev/null; then
  python3 web/screenshot.py build-web/site "?lesson=lessons/report.json" 3 \
    docs/images/web-lesson.png 1366 860
  echo "make-docs-images: wrote docs/images/web-lesson.png"
else
  echo "make-docs-images: no site in build-web/site (scripts/web.sh): docs/images/web-lesson.png left as it is"
fi
