#!/usr/bin/env bash
# Builds vppsim and its tests with AddressSanitizer (leak detection on) and
# UndefinedBehaviorSanitizer and runs the whole ctest suite under them.
#
#   tools/sanitize.sh [BUILD_DIR]
#
# BUILD_DIR defaults to build-san in the source tree (kept, so a second run
# rebuilds only what changed); tools/fuzz.sh uses the same build
# (tools/sanitized-build.sh: clang, -O1, ASan + UBSan). Only our code is
# instrumented: Debian's libSimTK is not, so memory errors inside it go
# unseen unless they touch our memory, and its leaks are reported only
# through the suppressions in tools/lsan.supp. Any sanitizer report makes the
# test that triggered it fail, and then the script (exit 1).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-san}
. "$root/tools/sanitized-build.sh"
configure_sanitized_build "$root" "$build"
export_symbolizer

# Set before the build: gtest_discover_tests runs the test binary.
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1
export LSAN_OPTIONS=suppressions=$root/tools/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=suppressions=$root/tools/ubsan.supp:print_stacktrace=1:halt_on_error=1

start=$(date +%s)
cmake --build "$build" -j"${JOBS:-2}"
built=$(date +%s)
status=0
ctest --test-dir "$build" --output-on-failure -j"${JOBS:-2}" -E '^sweep\.mpi' || status=$?
# Open MPI's own leaks are recognised by their frames in MPI_Init and
# MPI_Finalize (tools/lsan.supp), which only full unwinding finds; it costs
# about 7x on malloc-heavy tests, so only the MPI tests get it.
ASAN_OPTIONS=$ASAN_OPTIONS:fast_unwind_on_malloc=0 \
  ctest --test-dir "$build" --output-on-failure -R '^sweep\.mpi' --no-tests=ignore || status=$?
done_at=$(date +%s)
echo "sanitize: build $((built - start)) s, tests $((done_at - built)) s"
if [ "$status" -ne 0 ]; then
  echo "sanitize: FAILED: a test failed or a sanitizer reported an error (see above)" >&2
  exit 1
fi
echo "sanitize: every test passed under ASan + UBSan"
