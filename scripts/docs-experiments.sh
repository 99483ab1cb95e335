#!/usr/bin/env bash
# Re-runs the cheap experiments whose charts docs/experiments.md shows (small resolutions, a few
# minutes on 2 cores): the error-vs-tessellation sweep and the error budget of a dispersive sphere,
# and copies their PNG charts into docs/experiments/. Prints the tables the page quotes.
# Usage: scripts/docs-experiments.sh GLASSBENCH_BINARY OUT_DIR
set -euo pipefail
bin="$1"
out="$2"
mkdir -p "$out/tessellation" "$out/budget_dispersion"

echo "docs: tessellation sweep (assets/sweeps/tessellation.json)" >&2
"$bin" sweep assets/sweeps/tessellation.json -o "$out/tessellation" > /dev/null
cp "$out/tessellation/charts/04_tessellation.png" docs/experiments/04_tessellation.png
# One line per point: method, geometry, segments and the object region's mean |error|.
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
         $col["region"] == "object" { print $col["method"], $col["raster.geometry"], $col["sphere.tessellation.segments"], $col["abs_mean"] }' \
    "$out/tessellation/results.csv"

echo "docs: error budget of the dispersive courtyard scene at 64 x 64" >&2
"$bin" budget --scene assets/scenes/courtyard_dispersion.json --size 64 -o "$out/budget_dispersion"
cp "$out/budget_dispersion/charts/05_error_budget.png" docs/experiments/05_error_budget_dispersion.png
