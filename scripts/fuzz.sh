#!/usr/bin/env bash
# The CI fuzz stage (issue 13): builds the libFuzzer targets of fuzz/ with clang under
# AddressSanitizer + UndefinedBehaviorSanitizer and runs each for a fixed time from its seed
# corpus (examples/, tests/data/, tests/data/fuzz/). Any finding (crash, sanitizer report,
# escaped exception, broken reader promise, 10 s on one input) fails the stage and leaves the
# reproducer in BUILD_DIR/findings/<target>/: add it to tests/data/fuzz/<target>/ with the fix.
# Usage: scripts/fuzz.sh [BUILD_DIR [SECONDS_PER_TARGET]]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${1:-build-fuzz}"
budget="${2:-30}"
scripts/setup-debian.sh --fuzz
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCALIBER_FUZZ=ON \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
targets=(motor drag aero_tables datcom atmosphere ork config set)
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
  echo "== fuzz_$t: $(ls "$corpus" | wc -l) seeds, ${budget} s"
  if ! "$build_dir/fuzz/fuzz_$t" -max_total_time="$budget" -timeout=10 -rss_limit_mb=2048 \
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
echo "fuzz: ${#targets[@]} targets, ${budget} s each, no findings"
