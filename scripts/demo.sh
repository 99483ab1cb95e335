#!/usr/bin/env bash
# make demo: renders the default scene end to end into the output directory.
# Usage: scripts/demo.sh GLASSBENCH_BINARY OUT_DIR
set -euo pipefail
bin="$1"
out="$2"
scene="assets/scenes/default.json"
mkdir -p "$out"

echo "demo: exporting the environment both renderers sample" >&2
"$bin" env --scene "$scene" --faces "$out/env.exr" --equirect "$out/env_equirect.exr" --width 2048 > /dev/null
"$bin" env --scene "$scene" --equirect "$out/env_equirect.png" --width 1024 > /dev/null

echo "demo: wrote $out/env_{px,nx,py,ny,pz,nz}.exr, $out/env_equirect.exr and $out/env_equirect.png" >&2

echo "demo: writing the live page (references for both shipped environments)" >&2
"$bin" live "$scene" -o "$out/live" --env assets/env/courtyard.exr --env assets/env/forest.exr > /dev/null
echo "demo: wrote $out/live/live.html (open it in a browser with WebGL2)" >&2
