#!/usr/bin/env bash
# The plugin SDK end to end, as docs/plugins.md tells a researcher to use it:
# install vppsim into a prefix, build examples/plugin/ out of tree against it
# with find_package(vppsim), and run its law through the installed vppsim.
#
#   tests/plugin_example_test.sh CMAKE BUILD_DIR SOURCE_DIR WORK_DIR
#
# Checks that the prefix holds the SDK and the scenarios, that
# `vppsim list --plugin` shows the law with its parameters, that the law
# acts (the trunk settles upright with it, and falls with its gains at 0),
# that summary.json and the sweep journal record the library's SHA-256,
# that a sweep on 2 threads writes the bytes of 1 thread, and that the
# sweep refuses to resume with another build of the library.
set -euo pipefail
cmake=$1 build=$2 src=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
fail() {
  echo "plugin_example_test: FAIL: $*" >&2
  exit 1
}
expect_in() {  # FILE TEXT: the file holds the text
  grep -qF -- "$2" "$1" || { cat "$1" >&2; fail "$1 lacks: $2"; }
}

"$cmake" --install "$build" --prefix "$prefix" >"$work/install.log"
vppsim=$prefix/bin/vppsim
[ -f "$prefix/include/vppsim/plugin.h" ] || fail "no SDK header in $prefix/include/vppsim"
[ -f "$prefix/share/vppsim/scenarios/tslip-hop-in-place.xml" ] || fail "no bundled scenarios installed"

"$cmake" -S "$src/examples/plugin" -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" || { cat "$work/configure.log"; fail "configure"; }
"$cmake" --build "$work/example" >"$work/build.log" || { cat "$work/build.log"; fail "build"; }
lib=$work/example/lab_trunk_pd.so
sha=$(sha256sum "$lib" | cut -d' ' -f1)

"$vppsim" --plugin "$lib" list >"$work/list.out" 2>"$work/list.err"
expect_in "$work/list.out" "lab.trunk_pd"
expect_in "$work/list.out" "phi_ref"
expect_in "$work/list.out" "N m s/rad"
expect_in "$work/list.err" "loaded lab-trunk-pd 1.0, laws lab.trunk_pd (hip_torque)"

# The law's effect: its scenario's <expect> holds the trunk within 0.01 rad
# of upright after 20 hops; without gains the same start falls.
"$vppsim" --plugin "$lib" check "$src/examples/plugin/trunk_pd.xml" >"$work/check.out" 2>&1 ||
  { cat "$work/check.out"; fail "the example scenario's expectations"; }
status=0
"$vppsim" --plugin "$lib" run "$src/examples/plugin/trunk_pd.xml" --no-plots --quiet --out "$work/no-gain" \
  --set control/hip_torque/lab.trunk_pd@kp=0 --set control/hip_torque/lab.trunk_pd@kd=0 \
  >"$work/no-gain.out" 2>&1 || status=$?
[ "$status" -eq 3 ] || { cat "$work/no-gain.out"; fail "without gains the trunk should fall (exit 3), got $status"; }

"$vppsim" --plugin "$lib" run "$src/examples/plugin/trunk_pd.xml" --no-plots --quiet --out "$work/run" \
  >"$work/run.out" 2>&1 || { cat "$work/run.out"; fail "run"; }
expect_in "$work/run/summary.json" "\"sha256\": \"$sha\""
expect_in "$work/run/summary.json" "\"name\": \"lab-trunk-pd\""

# The same law on 1 and on 2 threads: the same sweep.csv, byte for byte.
for threads in 1 2; do
  "$vppsim" --plugin "$lib" sweep "$src/examples/plugin/trunk_pd_sweep.xml" --no-plots --quiet \
    --threads $threads --out "$work/sweep-$threads" >"$work/sweep-$threads.out" 2>&1 ||
    { cat "$work/sweep-$threads.out"; fail "sweep on $threads threads"; }
done
cmp "$work/sweep-1/sweep.csv" "$work/sweep-2/sweep.csv" || fail "sweep.csv differs between 1 and 2 threads"
expect_in "$work/sweep-2/sweep.journal" "$sha"

# Another build of the library (one byte more) may not resume the sweep.
cp "$lib" "$work/lab_trunk_pd_rebuilt.so"
printf 'x' >>"$work/lab_trunk_pd_rebuilt.so"
status=0
"$vppsim" --plugin "$work/lab_trunk_pd_rebuilt.so" sweep "$src/examples/plugin/trunk_pd_sweep.xml" --no-plots \
  --quiet --threads 2 --out "$work/sweep-2" >"$work/resume.out" 2>&1 || status=$?
[ "$status" -eq 2 ] || { cat "$work/resume.out"; fail "resuming with another library should exit 2, got $status"; }
expect_in "$work/resume.out" "a sweep resumes only with the same plugin libraries"
echo "plugin_example_test: installed, built out of tree, ran, listed, swept and refused as expected"
