#!/usr/bin/env bash
# All tests: sets everything up, builds, runs the suite with ctest (including the browser
# test and the committed report's reproduction) while the AddressSanitizer +
# UndefinedBehaviorSanitizer build compiles beside it, then the suite again under the
# sanitizers, without the report (skip that pass with STABGEOM_NO_SANITIZE=1).
#   bash tools/test.sh
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)

# The browser test renders the HTML report in Debian's chromium (and a font for its text).
bash "$root/tools/install-deps.sh" chromium fonts-dejavu-core
bash "$root/tools/build.sh" "$root/build"

# The sanitizer build starts at once, beside the Release tests (CPU that the tests' serial
# tail leaves idle); its tests run after both.
asan_pid=
if [[ "${STABGEOM_NO_SANITIZE:-0}" != 1 ]]; then
  # RelWithDebInfo at -O1: asserts stay on (no NDEBUG), stacks stay readable; -g1 (lines
  # only) halves the debug information CGAL's templates cost.
  bash "$root/tools/build.sh" "$root/build-asan" -DSTABGEOM_SANITIZE=address,undefined \
       -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
       -DSTABGEOM_BUILD_BENCH=OFF &
  asan_pid=$!
fi
# A test without its own TIMEOUT gets 900 s (the slowest takes 150 s under the sanitizers):
# a hang fails that test instead of holding the whole run until CI gives up.
timeout=900
status=0
ctest --test-dir "$root/build" -j"$jobs" --timeout "$timeout" --output-on-failure || status=$?
if [[ -n "$asan_pid" ]]; then
  wait "$asan_pid" || { echo "stabgeom: the sanitizer build failed" >&2; exit 1; }
  [[ $status == 0 ]] || exit "$status"
  echo "== the same suite under ASan + UBSan =="
  STABGEOM_TEST_SCALE=0.1 ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS=suppressions="$root/tools/lsan.supp":print_suppressions=0 \
    ctest --test-dir "$root/build-asan" -j"$jobs" --timeout "$timeout" --output-on-failure -LE "report|mpi"  # the report and mpirun: once is enough
fi
exit "$status"
