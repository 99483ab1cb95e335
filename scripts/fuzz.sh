#!/usr/bin/env bash
# Runs every libFuzzer target in BUILD_DIR for SECONDS each, starting from the seed corpus in
# tests/fuzz/corpus/<target>/. New inputs go to BUILD_DIR/fuzz-corpus/<target>/ (never into the
# source tree); a crash leaves BUILD_DIR/fuzz-artifacts/<target>-crash-* and fails the run.
# To keep a finding as a regression test, copy the artifact into tests/fuzz/corpus/<target>/.
set -euo pipefail
build_dir=${1:?usage: fuzz.sh BUILD_DIR [SECONDS]}
seconds=${2:-20}
src=$(cd "$(dirname "$0")/.." && pwd)
# intercept_tls_get_addr=0 as in make test-asan (Makefile): the OIIO module is dlopen'ed.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:intercept_tls_get_addr=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
# The third-party leaks `make test-asan` suppresses (tests/sanitizers/lsan.supp) are not findings here either.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$src/tests/sanitizers/lsan.supp:print_suppressions=0}
# libFuzzer stops a run at 2 GB (-rss_limit_mb below): the project's memory guard (memory_budget.h)
# must refuse what would pass it, so it runs at half that.
export GLASSBENCH_MEMORY_BUDGET=${GLASSBENCH_MEMORY_BUDGET:-1G}
status=0
for exe in "$build_dir"/tests/fuzz/fuzz_*; do
  [ -x "$exe" ] || continue
  target=$(basename "$exe"); target=${target#fuzz_}
  work="$build_dir/fuzz-corpus/$target"; artifacts="$build_dir/fuzz-artifacts"
  mkdir -p "$work" "$artifacts"
  dict=(); [ -f "$src/tests/fuzz/$target.dict" ] && dict=(-dict="$src/tests/fuzz/$target.dict")
  echo "fuzz: $target for ${seconds} s" >&2
  if ! "$exe" "$work" "$src/tests/fuzz/corpus/$target" -max_total_time="$seconds" -timeout=10 "${dict[@]}" \
       -rss_limit_mb=2048 -artifact_prefix="$artifacts/$target-" -print_final_stats=1 \
       > "$build_dir/fuzz-$target.log" 2>&1; then
    echo "fuzz: $target FOUND A PROBLEM, log: $build_dir/fuzz-$target.log, inputs: $artifacts/$target-*" >&2
    grep -E "fuzz finding|ERROR: |SUMMARY" "$build_dir/fuzz-$target.log" | head -5 >&2 || true
    status=1
  else
    grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$build_dir/fuzz-$target.log" \
      | sed "s/^/fuzz: $target: /" >&2
  fi
done
exit $status
