#!/usr/bin/env bash
# Fuzzes the scenario reader (fuzz/fuzz_scenario.cpp) with libFuzzer:
# configures a clang build with the whole project instrumented for coverage,
# AddressSanitizer (with leak detection) and UndefinedBehaviorSanitizer,
# builds the target and runs it for SECONDS from the bundled scenarios.
#
#   tools/fuzz.sh [SECONDS] [BUILD_DIR]
#
# SECONDS defaults to 60, BUILD_DIR to build-san in the source tree, the
# build tools/sanitize.sh runs the tests in (tools/sanitized-build.sh: the
# whole project instrumented for coverage, AddressSanitizer with leak
# detection and UndefinedBehaviorSanitizer; kept, so a second run rebuilds
# only what changed). The seed corpus is copied to a temporary folder:
# scenarios/ is never written. Any crash, leak, timeout, out-of-memory,
# uncaught exception or message without file:line fails the script (exit
# 1); the input that did it is saved in BUILD_DIR/fuzz-artifacts/ and
# reproduced by `BUILD_DIR/fuzz/fuzz_scenario FILE`.
set -euo pipefail

seconds=${1:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${2:-$root/build-san}
. "$root/tools/sanitized-build.sh"
configure_sanitized_build "$root" "$build"
export_symbolizer
# The target itself adds -fsanitize=fuzzer (fuzz/CMakeLists.txt).
cmake --build "$build" --target fuzz_scenario -j"${JOBS:-2}"

work=$(mktemp -d "${TMPDIR:-/tmp}/vppsim-fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus" "$build/fuzz-artifacts"
cp "$root"/scenarios/*.xml "$root"/scenarios/studies/*.xml "$work/corpus/"
# Hostile inputs of the reader's regression tests (tests/test_scenario_reader_hostile.cpp).
cp "$root"/fuzz/hostile/*.xml "$work/corpus/"
# Leading "--set" lines are command-line overrides (fuzz/fuzz_scenario.cpp):
# one seed with two, on a comparison and on a map.
for f in tslip-fig6-compare tslip-fig4-fp-map; do
  { printf -- '--set control/leg_placement/vbla@mu=0.3\n--set control/hip_torque/hzd@kp=100\n'
    cat "$root/scenarios/$f.xml"; } >"$work/corpus/set-$f.xml"
done

# -max_len: the largest bundled scenario is about 3 kB. -timeout: reading
# one input takes milliseconds; 10 s is a hang. The reader's file name in
# messages is fuzz.xml, whatever the input file is called.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:symbolize=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
"$build/fuzz/fuzz_scenario" "$work/corpus" \
  -dict="$root/fuzz/scenario.dict" \
  -max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/" 2>"$work/log" || status=$?
tail -n 25 "$work/log"
if [ "$status" -ne 0 ]; then
  echo "fuzz: FAILED (libFuzzer exit status $status); inputs in $build/fuzz-artifacts/:" >&2
  ls -t "$build/fuzz-artifacts/" | head -n 5 >&2
  exit 1
fi
echo "fuzz: no crash, leak, hang or uncaught exception in $seconds s"
