#!/usr/bin/env bash
# The CI fuzz stage (issue 13): builds the libFuzzer targets of fuzz/ with clang under
# AddressSanitizer + UndefinedBehaviorSanitizer and runs each from its seed corpus (examples/,
# tests/data/, tests/data/fuzz/) for a fixed number of inputs from a fixed seed, so that the
# stage is the same on every machine: CI replays a campaign that was run clean before it
# landed, instead of drawing a new one each time (a time budget alone made CI a lottery on
# whatever a new draw found). The counts are about 15 s per target on the CI machine;
# SECONDS_PER_TARGET caps a slower machine (it then runs a prefix of the same sequence).
# Exploring beyond it: FUZZ_SEED=<n> FUZZ_SCALE=<k> scripts/fuzz.sh (k times the inputs).
# Any finding (crash, sanitizer report, escaped exception, broken reader promise, 10 s on one
# input) fails the stage and leaves the reproducer in BUILD_DIR/findings/<target>/: add it to
# tests/data/fuzz/<target>/ with the fix.
# Usage: scripts/fuzz.sh [BUILD_DIR [SECONDS_PER_TARGET]]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${1:-build-fuzz}"
budget="${2:-120}"
fuzz_seed="${FUZZ_SEED:-1}"
scale="${FUZZ_SCALE:-1}"
scripts/setup-debian.sh --fuzz
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCALIBER_FUZZ=ON \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
targets=(motor drag aero_tables datcom atmosphere ork config set)
# Inputs per target (about 20 s each at the CI machine's measured rates).
declare -A runs=([motor]=400000 [drag]=200000 [aero_tables]=100000 [datcom]=6000
  [atmosphere]=80000 [ork]=60000 [config]=8000 [set]=6000)
cmake --build "$build_dir" -j "$(nproc)" --target "${targets[@]/#/fuzz_}"

export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=()
for t in "${targets[@]}"; do
  corpus="$build_dir/corpus/$t"
  findings="$build_dir/findings/$t"
  rm -rf "$corpus" "$findings"
  mkdir -p "$corpus" "$findings"
  # libFuzzer takes folders: copy the seed files (and folders' files under 1 MiB; find's
  # -size -1M would round up and keep only empty files) into the corpus.
  while IFS= read -r seed; do
    [ -z "$seed" ] && continue
    if [ -d "$seed" ]; then
      find "$seed" -type f -size -1024k -exec cp -t "$corpus" {} + 2>/dev/null || true
    elif [ -f "$seed" ]; then
      cp "$seed" "$corpus/"
    fi
  done < "$build_dir/fuzz/seeds_$t.txt"
  n=$((runs[$t] * scale))
  echo "== fuzz_$t: $(ls "$corpus" | wc -l) seeds, $n inputs from seed $fuzz_seed (at most ${budget} s)"
  if ! "$build_dir/fuzz/fuzz_$t" -seed="$fuzz_seed" -runs="$n" -max_total_time="$budget" \
      -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" \
      > "$build_dir/fuzz_$t.log" 2>&1; then
    failed+=("$t")
    tail -n 60 "$build_dir/fuzz_$t.log"
  fi
  grep -E "^stat::number_of_executed_units|^#.*DONE" "$build_dir/fuzz_$t.log" | tail -n 2 || true
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]} (reproducers in $build_dir/findings/)" >&2
  exit 1
fi
echo "fuzz: ${#targets[@]} targets from seed $fuzz_seed, no findings"
