#!/usr/bin/env bash
# make demo: renders the default scene (courtyard, crown glass) with the reference and every raster
# method, compares them (out/compare: sheet.png is the README's picture, docs/images/demo.png), runs a
# small sweep, writes the HTML reports of the comparison and the sweep and the live page.
# Usage: scripts/demo.sh GLASSBENCH_BINARY OUT_DIR
set -euo pipefail
bin="$1"
out="$2"
scene="assets/scenes/default.json"
mkdir -p "$out/sweep"

step() { echo "demo: $*" >&2; }

step "exporting the raster's cube map and its resampling error against the source (env_resampling.json)"
"$bin" env --scene "$scene" --faces "$out/env.exr" --equirect "$out/env_equirect.png" --width 1024 \
  --json "$out/env_resampling.json" > /dev/null

# Matched footprints: the reference's 4x4 grid and the raster's 4x4 supersampling are the same
# sub-pixel centres, so the comparison's background error is the cube map's and nothing else.
step "reference (Embree, exact Fresnel, every internal bounce) and the seed's fresnel program"
"$bin" reference --scene "$scene" --spp 16 --sampling grid -o "$out/reference.exr" > /dev/null
"$bin" raster --scene "$scene" --ssaa 4 -o "$out/raster_fresnel.exr" > /dev/null
"$bin" compare "$out/reference.exr" "$out/raster_fresnel.exr" -o "$out/compare" > /dev/null
# compare.json names the inputs relative to its own directory, so the report finds them from anywhere.
"$bin" report "$out/compare" --title "glassbench: reference vs fresnel" > /dev/null

step "sweep: the default glass and a glass beside a chrome sphere x every raster method x 3 IORs, infinitely distant and as a nearby room, against the reference (assets/sweeps/demo.json)"
"$bin" sweep assets/sweeps/demo.json -o "$out/sweep" > /dev/null

step "live page (references for both shipped environments)"
"$bin" live --scene "$scene" -o "$out/live" --env assets/env/courtyard.exr --env assets/env/forest.exr > /dev/null

step "report"
"$bin" report "$out/sweep" -o "$out/report.html" --max-image-size 256 --live "$out/live/live.html" > /dev/null
echo "demo: open $out/report.html and $out/compare/report.html (and $out/live/live.html in a browser with WebGL2)" >&2
