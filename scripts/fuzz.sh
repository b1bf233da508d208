#!/usr/bin/env bash
# Runs lpctl's libFuzzer targets (tests/fuzz) for a bounded time each, as CI does (.ci/run).
#   scripts/fuzz.sh BUILD_DIR [SECONDS]     BUILD_DIR configured with CXX=clang++-14 -DLPCTL_FUZZ=ON
# Each target starts from its seeds (tests/fuzz/corpus/<target>) and kept findings
# (tests/fuzz/regressions/<target>), in a scratch corpus under BUILD_DIR/fuzz-work. A crash, an
# uncaught exception, a sanitizer report (ASan, UBSan), a leak, an input slower than 10 s (a
# hang) or more than 2 GB ends the target with the input saved as BUILD_DIR/fuzz-artifacts/<target>/...,
# and this script fails. Keep a finding: fix it, then copy the input into
# tests/fuzz/regressions/<target>/ so ctest replays it (<target>_inputs).
set -uo pipefail
build=${1:?usage: scripts/fuzz.sh BUILD_DIR [SECONDS]}
seconds=${2:-60}
src="$(cd "$(dirname "$0")/.." && pwd)/tests/fuzz"
failed=()
for target in fuzz_mps fuzz_config fuzz_plot_csv fuzz_urdf; do
  work="$build/fuzz-work/$target"
  artifacts="$build/fuzz-artifacts/$target/"
  mkdir -p "$work" "$artifacts" "$src/regressions/$target"
  echo "fuzz: $target for ${seconds} s"
  # libFuzzer stops at the first finding and saves its input under -artifact_prefix.
  if ! "$build/tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$artifacts" "$work" "$src/corpus/$target" \
      "$src/regressions/$target" > "$build/fuzz-work/$target.log" 2>&1; then
    failed+=("$target")
    echo "fuzz: $target FAILED; last lines of $build/fuzz-work/$target.log:"
    tail -n 40 "$build/fuzz-work/$target.log"
    ls -l "$artifacts"
  else
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+.*DONE" "$build/fuzz-work/$target.log" | tr '\n' ' '
    echo
  fi
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz: findings in ${failed[*]} (inputs under $build/fuzz-artifacts/)"
  exit 1
fi
echo "fuzz: no findings"
