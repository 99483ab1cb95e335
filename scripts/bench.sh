#!/usr/bin/env bash
# make bench: runs every benchmark binary once and writes their tables to OUT/bench.md.
# Usage: scripts/bench.sh BUILD_DIR OUT_DIR. Numbers from one run on this machine; compare ratios
# within the run, not absolute times across runs (the machine is shared and noisy).
set -euo pipefail
build="$1"
out="$2"
mkdir -p "$out"
tmp="$(mktemp "$out/.bench.md.XXXXXX")"
trap 'rm -f "$tmp"' EXIT
{
  echo "# glassbench benchmarks"
  echo
  echo "Run on $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')."
  echo
} > "$tmp"
for bench in "$build"/bench/*_bench; do
  [ -x "$bench" ] || continue
  name="$(basename "$bench")"
  echo "bench: running $name" >&2
  {
    echo "## $name"
    echo
    echo '```'
    "$bench" --benchmark_min_time=0.2 2>/dev/null
    echo '```'
    echo
  } >> "$tmp"
done
mv "$tmp" "$out/bench.md"
trap - EXIT
echo "bench: wrote $out/bench.md" >&2
