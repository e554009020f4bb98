#!/usr/bin/env bash
# Builds the libFuzzer targets (clang++, ASan + UBSan) and fuzzes the NMEA and CSV parsers and the YAML config
# loader for a bounded time,
# starting from the committed corpus (tests/fuzz/corpus). Exits non-zero on a crash or a broken invariant; the
# crashing input is left as build-fuzz/crash-* (add it to the corpus as regress_<what> after the fix).
#   FUZZ_SECONDS  seconds per target (default 60)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
BUILD_DIR=${BUILD_DIR:-build-fuzz}
if ! command -v clang++ >/dev/null; then
  echo "fuzz.sh: clang++ is missing (scripts/setup.sh installs clang and libclang-rt-14-dev)" >&2
  exit 2
fi
# -O1 -g1 (clang: line tables only), as in the sanitizer build of scripts/test.sh: the instrumented config sources
# compile in about half the time of RelWithDebInfo's -O2 -g, and -O1 is what libFuzzer's documentation uses.
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DSHIPNAV_FUZZ=ON -DSHIPNAV_BUILD_TESTS=OFF -DSHIPNAV_BUILD_BENCHMARKS=OFF -DSHIPNAV_WITH_DDS=OFF >/dev/null
cmake --build "$BUILD_DIR" --target fuzz_nmea fuzz_csv fuzz_config
dir="$BUILD_DIR/tests/fuzz"
fuzz_one() {  # fuzz_one <target>: one libFuzzer process for FUZZ_SECONDS; its output in $dir/fuzz_<target>.log
  local t=$1 max_len=4096
  mkdir -p "$dir/work_$t" "$dir/artifacts_$t"  # new inputs land in work_*; the committed corpus is only read
  [ "$t" = config ] && max_len=16384  # the seed configs are up to 9 KB (the default file without comments)
  "$dir/fuzz_$t" -max_total_time="$FUZZ_SECONDS" -max_len="$max_len" -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$dir/artifacts_$t/" "$dir/work_$t" "tests/fuzz/corpus/$t" 2>"$dir/fuzz_$t.log"
}
# Each target is one single-threaded process: two run side by side on a 2-core machine (nmea and csv, then config),
# each for the full FUZZ_SECONDS of wall time on its own core.
JOBS=${JOBS:-$(nproc)}
pids=() names=()
for t in nmea csv config; do
  echo "fuzz.sh: fuzz_$t for ${FUZZ_SECONDS} s"
  fuzz_one "$t" & pids+=($!) names+=("$t")
  if (( ${#pids[@]} >= JOBS )) || [ "$t" = config ]; then
    for i in "${!pids[@]}"; do
      t2=${names[$i]}
      wait "${pids[$i]}" || {
        tail -40 "$dir/fuzz_$t2.log" >&2
        echo "fuzz.sh: fuzz_$t2 failed; the input is in $dir/artifacts_$t2/" >&2
        kill "${pids[@]}" 2>/dev/null || true
        exit 1
      }
      grep -E "^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)" "$dir/fuzz_$t2.log" \
        | sed "s/^/fuzz_$t2 /"
    done
    pids=() names=()
  fi
done
echo "fuzz.sh: no crash, no broken invariant"
