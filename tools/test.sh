#!/usr/bin/env bash
# All tests: sets everything up, builds, runs the suite with ctest (including the browser
# test and the committed report's reproduction) while the AddressSanitizer +
# UndefinedBehaviorSanitizer build compiles beside it, then the suite again under the
# sanitizers, without the report (skip that pass with STABGEOM_NO_SANITIZE=1). Ends with
# the wall time of each phase.
#   bash tools/test.sh
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)

# The wall time of each phase, printed at the end (also when a phase fails).
phases=()
phase_start=$SECONDS
phase_done() {
  phases+=("$(printf '  %-42s %6d s' "$1" $((SECONDS - phase_start)))")
  phase_start=$SECONDS
}
print_phases() {
  local status=$?
  echo "== phase timings (wall) =="
  printf '%s\n' "${phases[@]}"
  if [[ -s "$root/build-asan/phase-seconds" ]]; then
    printf '  %-42s %6d s\n' "(beside them) the sanitizer build" "$(cat "$root/build-asan/phase-seconds")"
  fi
  printf '  %-42s %6d s\n' "total" "$SECONDS"
  return "$status"
}
trap print_phases EXIT

# The browser test renders the HTML report in Debian's chromium (and a font for its text).
bash "$root/tools/install-deps.sh" chromium fonts-dejavu-core
phase_done "packages"
# The tests' Release tree keeps assertions (CGAL's preconditions among them); build/ (the
# main job's, tools/run.sh, and the benchmarks') stays without them.
bash "$root/tools/build.sh" "$root/build-test" -DSTABGEOM_ASSERTIONS=ON
phase_done "the Release build (assertions on)"

# The sanitizer build starts at once, beside the Release tests (CPU that the tests' serial
# tail leaves idle); its tests run after both.
asan_pid=
rm -f "$root/build-asan/phase-seconds"
if [[ "${STABGEOM_NO_SANITIZE:-0}" != 1 ]]; then
  # RelWithDebInfo at -O1: asserts stay on (no NDEBUG), stacks stay readable; -g1 (lines
  # only) halves the debug information CGAL's templates cost.
  ( start=$SECONDS
    bash "$root/tools/build.sh" "$root/build-asan" -DSTABGEOM_SANITIZE=address,undefined \
         -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
         -DSTABGEOM_BUILD_BENCH=OFF
    echo $((SECONDS - start)) > "$root/build-asan/phase-seconds" ) &
  asan_pid=$!
fi
# A test without its own TIMEOUT gets 900 s (the slowest takes 150 s under the sanitizers):
# a hang fails that test instead of holding the whole run until CI gives up.
timeout=900
status=0
ctest --test-dir "$root/build-test" -j"$jobs" --timeout "$timeout" --output-on-failure || status=$?
phase_done "the Release tests (sanitizer build beside)"
if [[ -n "$asan_pid" ]]; then
  wait "$asan_pid" || { echo "stabgeom: the sanitizer build failed" >&2; exit 1; }
  phase_done "waiting for the sanitizer build"
  [[ $status == 0 ]] || exit "$status"
  echo "== the same suite under ASan + UBSan =="
  # The Release pass's timings order the sanitizer pass too (longest first), so that no
  # slow test starts last and runs alone; a fresh build-asan has none of its own.
  if [[ ! -s "$root/build-asan/Testing/Temporary/CTestCostData.txt" && -s "$root/build-test/Testing/Temporary/CTestCostData.txt" ]]; then
    mkdir -p "$root/build-asan/Testing/Temporary"
    cp "$root/build-test/Testing/Temporary/CTestCostData.txt" "$root/build-asan/Testing/Temporary/"
  fi
  # Once is enough for the report, mpirun and chromium, and for the two tests that only rerun
  # the committed proofs' solver inputs in plain z3 and qepcad (none of stabgeom's code runs
  # there); and for the tests of the process protocol: kills, signals, concurrent runs, the
  # report swap and the refused paths, whose work is a few verify runs (the same code as the
  # other tests run under the sanitizers) around sleeps, signals and file checks, and whose
  # timing the sanitizers only stretch (F14 once failed that way). Tests that feed hostile
  # input (edited and forged checkpoints, claim strings, paths) stay in this pass.
  once="reruns in plain (z3|qepcad)\$|^a kill at any point of the swap|^concurrent runs with one --out DIR"
  once+="|^a resumed run writes the same report|^stabgeom verify --checkpoint resumes|never touches a user's DIR.tmp"
  once+="|^F1: |^F2: |^F10, F17: |^F14: |^F16: |^F19: "
  # ASan's defaults fill every new block (up to 4 KiB) with 0xbe and hold 256 MB of freed
  # blocks in quarantine: with GMP's many small rationals, a third of the pass went to that
  # memset and to page faults. Uninitialised reads are MSan's to find, not ASan's; 32 MB of
  # quarantine still catches a use after a recent free. The stacks stay full (malloc_context_size
  # as default), so the leak suppressions' frames are still seen.
  STABGEOM_TEST_SCALE=0.1 ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:max_malloc_fill_size=0:quarantine_size_mb=32 \
    UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS=suppressions="$root/tools/lsan.supp":print_suppressions=0 \
    ctest --test-dir "$root/build-asan" -j"$jobs" --timeout "$timeout" --output-on-failure -LE "report|mpi|browser" \
          -E "$once" || status=$?
  phase_done "the sanitizer tests"
fi
exit "$status"
