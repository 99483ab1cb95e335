#!/usr/bin/env bash
# make bench: runs every benchmark binary once and writes their tables, then the ratios issue 7
# asks for (reference vs bare Embree, each raster program vs the bare GL program at the same size
# and MSAA, each compare metric vs the 0.5 s budget), whole-command times (bench_cli.sh) and the
# reference's error against its render time per sampling choice (OUT/time_to_accuracy), to
# OUT/bench.md.
# Usage: scripts/bench.sh BUILD_DIR OUT_DIR. Numbers from one run on this machine; compare ratios
# within the run, not absolute times across runs (the machine is shared and noisy).
set -euo pipefail
build="$1"
out="$2"
mkdir -p "$out"
tmp="$(mktemp -d "$out/.bench.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
{
  echo "# glassbench benchmarks"
  echo
  echo "Run on $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load average $(cut -d' ' -f1-3 /proc/loadavg)."
  echo
} > "$tmp/bench.md"
echo "bench: timing whole commands (scripts/bench_cli.sh)" >&2
{
  echo "## Whole commands (scripts/bench_cli.sh)"
  echo
  "$(dirname "$0")/bench_cli.sh" "$build" "$tmp/cli"
  echo
} >> "$tmp/bench.md"
for bench in "$build"/bench/*_bench; do
  [ -x "$bench" ] || continue
  name="$(basename "$bench")"
  echo "bench: running $name" >&2
  {
    echo "## $name"
    echo
    echo '```'
    "$bench" --benchmark_min_time=0.2 --benchmark_out="$tmp/$name.json" --benchmark_out_format=json 2>/dev/null
    echo '```'
    echo
    if [ "$name" = compare_bench ]; then
      # The same metrics on glassbench's own 1024x1024 pairs, rendered by bench_cli.sh above.
      echo "## compare_bench on the rendered pairs (GLASSBENCH_BENCH_PAIRS)"
      echo
      echo '```'
      GLASSBENCH_BENCH_PAIRS="$tmp/cli" "$bench" --benchmark_min_time=0.2 2>/dev/null
      echo '```'
      echo
    fi
  } >> "$tmp/bench.md"
done
echo "bench: reference time to accuracy (assets/sweeps/convergence.json)" >&2
{
  echo "## Reference time to accuracy (assets/sweeps/convergence.json)"
  echo
  echo "256², courtyard, glass n = 1.5, against a 4096-spp grid truth; chart: time_to_accuracy/charts/09_time_to_accuracy.png"
  echo
  "$build/apps/glassbench" sweep assets/sweeps/convergence.json -o "$out/time_to_accuracy" --quiet > /dev/null
  echo "| sampling | spp | render time (s) | image mean abs error |"
  echo "|---|---:|---:|---:|"
  jq -r '.rows[] | "| \(.params["reference.sampling"]) | \(.params["reference.spp"]) | \(.timings.approx_ms / 1000 * 1000 | round / 1000) | \(.stats.image.abs.mean) |"' \
    "$out/time_to_accuracy/results.json"
  echo
} >> "$tmp/bench.md"
{
  echo "## Ratios (this run)"
  echo
  jq --slurp --raw-output -f "$(dirname "$0")/bench_ratios.jq" "$tmp"/*_bench.json
} >> "$tmp/bench.md"
mv "$tmp/bench.md" "$out/bench.md"
echo "bench: wrote $out/bench.md" >&2
