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
