#!/bin/sh
# tests/sanitize/run.sh [BUILD_DIR]: builds everything with AddressSanitizer + UndefinedBehavior-
# Sanitizer (GRASPBENCH_SANITIZE=address,undefined) in BUILD_DIR (default build-asan) and runs the
# default test set there, then prints the wall time of each half. Not part of CI: the build alone
# takes about as long as the whole CI budget on two cores (docs/hardening.md).
#   JOBS=2 (parallel jobs), CTEST_ARGS (extra ctest arguments, e.g. -R hardening)
set -eu
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$src/build-asan}
jobs=${JOBS:-2}
t0=$(date +%s)
# -O1, as the sanitizers' authors advise: instrumented -O3 (Release) took 90 s for merge.cpp on
# the loaded 2 cores, -O1 35 s, with the same checks.
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGRASPBENCH_SANITIZE=address,undefined \
      -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DCMAKE_C_FLAGS_RELEASE="-O1 -DNDEBUG" \
      -DGRASPBENCH_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"$jobs"
t1=$(date +%s)
# handle_segv/sigbus/abort=0: the crash-isolation tests need a plugin's SIGSEGV to kill its worker
# with that signal (ASan's handler would turn it into exit 1). Memory errors are still caught by
# the instrumentation before they fault. Leaks: third-party ones are listed in lsan.supp.
export ASAN_OPTIONS="handle_segv=0:handle_sigbus=0:handle_abort=0:detect_leaks=1:abort_on_error=0:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$src/tests/sanitize/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$src/tests/sanitize/ubsan.supp"
status=0
# shellcheck disable=SC2086
ctest --test-dir "$build" -LE long -j"$jobs" --output-on-failure ${CTEST_ARGS:-} || status=$?
t2=$(date +%s)
echo "sanitizer build: $((t1 - t0)) s, default tests under ASan+UBSan: $((t2 - t1)) s (exit $status)"
exit $status
