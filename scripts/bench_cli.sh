#!/usr/bin/env bash
# Whole-process times of the commands users run most (docs/cli.md, docs/compare.md), as a markdown
# section on stdout: glassbench --help, check of two 64x64 EXRs, and compare --json of 1024x1024
# pairs (HDR: the reference EXR against the fresnel raster EXR; LDR: both as sRGB PNGs), each the
# median of 10 runs after 2 warm-up runs (hyperfine), with the shared libraries each one maps.
# Usage: scripts/bench_cli.sh BUILD_DIR WORK_DIR. The pairs are rendered by glassbench itself.
set -euo pipefail
build="$1"
work="$2"
gb="$build/apps/glassbench"
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$work"

# A scene of the default glass sphere at the given size, its environment path made absolute.
scene_of_size() {
  jq --arg env "$root/assets/env/courtyard.exr" --argjson n "$1" \
    '.environment.equirect = $env | .camera.width = $n | .camera.height = $n' \
    "$root/assets/scenes/default.json" > "$work/scene_$1.json"
}
for n in 64 1024; do
  scene_of_size "$n"
  "$gb" reference --scene "$work/scene_$n.json" -o "$work/ref_$n.exr" > /dev/null
  "$gb" raster --scene "$work/scene_$n.json" -o "$work/test_$n.exr" > /dev/null
done
"$gb" raster --scene "$work/scene_1024.json" -o "$work/test_1024.png" > /dev/null
oiiotool "$work/ref_1024.exr" --ch R,G,B --colorconvert linear sRGB -d uint8 -o "$work/ref_1024.png"
echo '{"bounds": [{"region": "image", "quantity": "flip.mean", "fail_above": 1}]}' > "$work/bounds.json"

# times NAME COMMAND...: hyperfine's median wall time and mean CPU time (user + system) in ms.
times() {
  local name="$1"
  shift
  hyperfine -N --warmup 2 --runs 10 --export-json "$work/time_$name.json" "$(printf '%q ' "$@")" > /dev/null 2>&1
  jq -r '.results[0] | "\(.median * 10000 | round / 10) | \((.user + .system) * 10000 | round / 10)"' "$work/time_$name.json"
}
# mapped NAME COMMAND...: how many shared objects the dynamic linker loads for the command.
mapped() {
  LD_DEBUG=files "$@" 2>&1 >/dev/null | grep -c 'calling init:' || true
}

echo "| command | wall, median of 10 (ms) | CPU, mean (ms) | floor (ms) | shared objects loaded |"
echo "|---|---:|---:|---:|---:|"
row() {
  local label="$1" floor="$2" name="$3"
  shift 3
  echo "| \`$label\` | $(times "$name" "$@") | $floor | $(mapped "$@") |"
}
row "glassbench --help" 30 help "$gb" --help
row "glassbench check (64x64 EXR pair)" 100 check "$gb" check --bounds "$work/bounds.json" "$work/ref_64.exr" "$work/test_64.exr"
row "glassbench compare --json (1024x1024 LDR PNG pair)" 600 ldr "$gb" compare "$work/ref_1024.png" "$work/test_1024.png" --json "$work/ldr.json"
row "glassbench compare --json (1024x1024 HDR EXR pair)" 1250 hdr "$gb" compare "$work/ref_1024.exr" "$work/test_1024.exr" --json "$work/hdr.json"
echo
echo "FLIP means of these pairs: LDR $(jq '.regions.image.maps.flip.mean' "$work/ldr.json"), HDR $(jq '.regions.image.maps.flip.mean' "$work/hdr.json")."
