#!/usr/bin/env bash
# Sets everything up and runs the whole test suite: the Release build, then the ASan + UBSan build.
#   SKIP_SANITIZE=1  run only the Release suite
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
JOBS=${JOBS:-$(nproc)}

# Tests that open sockets (UDP on 127.0.0.1, Fast DDS) must never reach another host: when we are root and
# unshare works, the suite runs in a private network namespace that has only a loopback interface.
run_ctest() {
  if [ "$(id -u)" = 0 ] && unshare -n true 2>/dev/null; then
    unshare -n sh -c 'ip link set lo up && exec "$@"' sh ctest "$@"
  else
    ctest "$@"
  fi
}
clean_shm() { if command -v fastdds >/dev/null; then fastdds shm clean >/dev/null 2>&1 || true; fi; }

stage0=$(date +%s)
BUILD_DIR=build bash scripts/setup.sh
clean_shm
run_ctest --test-dir build --output-on-failure -j "$JOBS" --timeout 900
clean_shm
release_s=$(( $(date +%s) - stage0 ))
echo "test.sh: Release build and suite took ${release_s} s"

# SHIPNAV_TEST_DEADLINE (epoch seconds, set by .ci/run from the CI time limit): the sanitizer stage costs about
# 1.5x the Release stage (its build at -O1 -g1 is heavier than the Release build; its suite, without the monte_carlo
# and slow labels, should take about 5 min), so it starts only when 2x the Release stage's time, measured just
# above on this machine, is left before the deadline. Otherwise it is skipped and says so; it never runs into the CI limit half-way.
if [ "${SKIP_SANITIZE:-0}" != 1 ] && [ -n "${SHIPNAV_TEST_DEADLINE:-}" ]; then
  left=$(( SHIPNAV_TEST_DEADLINE - $(date +%s) ))
  if (( left < 2 * release_s )); then
    echo "test.sh: SANITIZER STAGE SKIPPED: ${left} s left before the CI deadline, the Release stage took" \
         "${release_s} s here and the sanitizer stage needs about as much again (run it by hand: bash scripts/test.sh)"
    SKIP_SANITIZE=1
  fi
fi

if [ "${SKIP_SANITIZE:-0}" != 1 ]; then
  # Only what the sanitizer run executes is built: no benchmarks, no monte_carlo executables. RelWithDebInfo is
  # -O1 -g1 here (cmake/ShipnavOptions.cmake): line tables for the reports at a third of the compile time of -O2 -g.
  # Warnings are enforced (-Werror) by the Release build above; GCC's flow-analysis warnings are unreliable
  # under ASan instrumentation (false -Wmaybe-uninitialized in std::variant copies), so they do not fail here.
  BUILD_DIR=build-asan BUILD_TYPE=RelWithDebInfo SANITIZE=ON \
    CMAKE_EXTRA="-DSHIPNAV_BUILD_BENCHMARKS=OFF -DSHIPNAV_MONTE_CARLO_TESTS=OFF -DSHIPNAV_WERROR=OFF" \
    bash scripts/setup.sh
  # NOTE: Debian's Fast DDS 2.9 (libfastrtps) itself trips two checks, both inside the library:
  # new-delete-type-mismatch in RTPSReader::~RTPSReader (found by tests/dds under ASan) and process-lifetime
  # singletons reported as leaks. The first check is off for the run, the leaks of the two libraries are
  # suppressed (tests/sanitizers/lsan.supp); everything else stays fatal.
  # The Monte-Carlo accuracy executables (label monte_carlo: ten seeds of 30-minute voyages) and the tests labelled
  # `slow` (long voyages or many EKF re-runs over code paths that shorter tests of their folder run; the list and
  # why each is covered are in tests/CMakeLists.txt) ran in the Release suite above; the sanitizer run leaves them
  # out.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:new_delete_type_mismatch=0 \
  LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    run_ctest --test-dir build-asan --output-on-failure -j "$JOBS" --timeout 1800 -LE "monte_carlo|slow"
  clean_shm
  echo "test.sh: sanitizer build and suite took $(( $(date +%s) - stage0 - release_s )) s"
fi
echo "test.sh: all tests passed"
