#!/usr/bin/env bash
# A million-triangle model, measured as a user meets it (issue 14): a torus of 1,000,000
# triangles written by build/make_big_mesh, once with positions + texcoords + u32 indices only
# (22 MB; the loader computes flat normals, so each triangle gets three vertices of its own) and
# once with smooth normals as well (28 MB).
#
# - `render` from process start to the PNG at 800×600, beside the default scene, with Mesa's shader
#   cache on and off, interleaved RUNS times (medians), and the stage times `render --verbose`
#   prints for the big model (load: read, parse, validate, bake; upload; the first draw, which
#   includes llvmpipe's JIT);
# - the viewer at 1280×720 (`view --benchmark-frames`, under Xvfb), with the bare frame beside
#   it: the same mesh and program, draw and present only. On llvmpipe the vertex stage (one
#   thread: vertex shader, clipping, triangle setup and binning) is the limit of that bare frame.
#
# usage: bench/big_model_bench.sh [BUILD_DIR (default build)] [RUNS (default 5)] [FRAMES (30)]
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build}")
runs=${2:-5}
frames=${3:-30}
exe=$build/phong-demo
work=$(mktemp -d /tmp/phong_big_model.XXXXXX)
trap 'kill ${BENCH_XVFB:-} 2>/dev/null || true; rm -rf "$work"' EXIT
"$build/make_big_mesh" "$work/flat.gltf" 1000000
"$build/make_big_mesh" "$work/smooth.gltf" 1000000 --normals

ms_of() { # command...: wall time in ms
  local start end
  start=$(date +%s%N)
  "$@" >/dev/null 2>&1
  end=$(date +%s%N)
  echo $(((end - start) / 1000000))
}
median() { sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
results=$work/results
# Mesa's on-disk shader cache on (a second run: llvmpipe's machine code comes from the cache) and
# off (a first run: it is generated at the first draw, about 0.15 s for the Phong program).
for run in $(seq "$runs"); do
  for cache in on off; do
    for input in assets/scenes/default.json "$work/flat.gltf" "$work/smooth.gltf"; do
      disable=false
      [ "$cache" = off ] && disable=true
      echo "$cache $(basename "$input") $(ms_of env MESA_SHADER_CACHE_DISABLE=$disable "$exe" \
        render "$input" -o "$work/out.png")" >>"$results"
    done
  done
done
for cache in on off; do
  echo "render, process start to PNG, 800x600, shader cache $cache, median of $runs:"
  default_ms=$(awk -v c="$cache" '$1 == c && $2 == "default.json" { print $3 }' "$results" | median)
  for name in default.json flat.gltf smooth.gltf; do
    ms=$(awk -v c="$cache" -v n="$name" '$1 == c && $2 == n { print $3 }' "$results" | median)
    awk -v n="$name" -v ms="$ms" -v d="$default_ms" \
      'BEGIN { printf "  %-13s %5d ms  (%.1f x the default scene)\n", n, ms, ms / d }'
  done
done
for name in flat smooth; do
  echo "render --verbose, $name.gltf (one run):"
  "$exe" render "$work/$name.gltf" -o "$work/out.png" --verbose 2>&1 >/dev/null |
    grep -E "mesh load|upload|driver code" | sed "s|$work/||; s/^/  /"
done

if command -v Xvfb >/dev/null; then
  . bench/xvfb.sh
  start_xvfb 1600x1000x24
  for name in flat smooth; do
    echo "viewer, $name.gltf, 1280x720, $frames frames:"
    DISPLAY=$BENCH_DISPLAY "$exe" view "$work/$name.gltf" --benchmark-frames "$frames" 2>/dev/null |
      grep -E "^frame time|^bare frame|^viewer overhead" | sed 's/^/  /'
  done
else
  echo "viewer: skipped (no Xvfb)"
fi
