#!/usr/bin/env bash
# The .deb of `cpack -G DEB`: its dependencies are Debian 12's runtime
# packages, and its vppsim, unpacked elsewhere than /usr, runs the default
# job, finding libvppsim and the bundled scenarios from its own place.
#
#   tests/deb_package_test.sh CPACK BUILD_DIR WORK_DIR
set -euo pipefail
cpack=$1 build=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail() {
  echo "deb_package_test: FAIL: $*" >&2
  exit 1
}
"$cpack" -G DEB --config "$build/CPackConfig.cmake" -B "$work" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack"; }
deb=$(ls "$work"/vppsim_*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
for package in libsimbody3.7 libtinyxml2-9 libstdc++6; do
  [[ $depends == *"$package"* ]] || fail "Depends ($depends) lacks $package"
done
dpkg-deb -x "$deb" "$work/root"
for file in usr/bin/vppsim usr/include/vppsim/plugin.h usr/lib/cmake/vppsim/vppsimConfig.cmake \
  usr/share/vppsim/scenarios/tslip-fig6-compare.xml usr/share/doc/vppsim/plugins.md; do
  [ -e "$work/root/$file" ] || fail "the package lacks /$file"
done
ls "$work"/root/usr/lib/libvppsim.so.0 >/dev/null || fail "the package lacks libvppsim.so.0"
(cd "$work" && "$work/root/usr/bin/vppsim" --force >"$work/default.out" 2>&1) ||
  { cat "$work/default.out"; fail "the default job"; }
grep -q "scenario  tslip-fig6-compare" "$work/default.out" || { cat "$work/default.out"; fail "default job's summary"; }
[ -f "$work/vppsim-out/compare.csv" ] || fail "the default job wrote no compare.csv"
echo "deb_package_test: $(basename "$deb") depends on $depends; its vppsim ran the default job"
