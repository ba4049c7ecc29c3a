#!/usr/bin/env bash
# Installs every Debian package vppsim needs to build, test and plot.
# Idempotent: packages already present are left alone. Runs as root, or
# through sudo when invoked by another user.
set -euo pipefail

packages=(
  build-essential cmake pkg-config  # compiler and build system
  libsimbody-dev                    # multibody dynamics (Simbody 3.7)
  libeigen3-dev                     # linear algebra: eigenvalues, LQR
  libtinyxml2-dev                   # scenario XML reader
  libcli11-dev                      # command line parsing
  nlohmann-json3-dev                # summary.json writer
  libgtest-dev                      # GoogleTest, run through ctest
  libbenchmark-dev                  # Google Benchmark for bench/
  gnuplot-nox                       # PNG plots of every run
  libopenmpi-dev openmpi-bin        # MPI for distributed sweeps (mpirun); vppsim builds without it
  clang libclang-rt-14-dev          # libFuzzer and its sanitizer runtimes (tools/fuzz.sh)
  llvm-14                           # llvm-symbolizer: sanitizer stacks with names (tools/lsan.supp matches them)
  pybind11-dev python3-dev          # the Python module vppsim (python/), for /usr/bin/python3
  python3-numpy python3-pytest      # its arrays and its tests (tests/python/)
  python3-matplotlib                # the plots of docs/python.md
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
