# Sourced by tools/sanitize.sh and tools/fuzz.sh: configures the one clang
# build they share, so that CI compiles the project once for both.
#
#   configure_sanitized_build SOURCE_DIR BUILD_DIR
#
# Every file is instrumented for AddressSanitizer (leak detection included),
# UndefinedBehaviorSanitizer (any report is fatal) and libFuzzer's coverage
# (-fsanitize=fuzzer-no-link: the fuzzer sees the reader's branches; the
# tests run with it too, it only counts). -O1 with line tables only: the
# build takes about 4 minutes on 2 cores against 33 for gcc's -O2 -g, and
# the stacks still name file and line. CMakeLists.txt strips -DNDEBUG, as
# libSimTK needs. Google Benchmark is left out, and so is the Python
# module: an instrumented extension needs the ASan runtime preloaded into
# /usr/bin/python3, which is not instrumented (the pytest suite runs in the
# plain build).
configure_sanitized_build() {
  local root=$1 build=$2
  local cxx=${CXX_SANITIZE:-clang++} cc=${CC_SANITIZE:-clang}
  command -v "$cxx" >/dev/null || {
    echo "$cxx not found (tools/install-deps.sh installs clang)" >&2
    return 1
  }
  local sanitize="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
    -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link $sanitize" \
    -DCMAKE_EXE_LINKER_FLAGS="$sanitize" \
    -DVPPSIM_FUZZ=ON -DVPPSIM_BUILD_TESTS=ON -DVPPSIM_BUILD_BENCH=OFF -DVPPSIM_BUILD_PYTHON=OFF >/dev/null
}

# The sanitizer runtimes name the frames of a report through llvm-symbolizer.
# Without it the frames are bare addresses, and tools/lsan.supp, which
# recognises third-party leaks by function name, matches nothing: a leak in
# Open MPI then fails the suite. It is looked up at a fixed place (llvm-14,
# installed by tools/install-deps.sh) rather than on PATH, and exported as
# ASAN_SYMBOLIZER_PATH; missing, it is an error that says what to install.
export_symbolizer() {
  local candidate
  for candidate in ${ASAN_SYMBOLIZER_PATH:-} /usr/lib/llvm-14/bin/llvm-symbolizer /usr/bin/llvm-symbolizer-14; do
    if [ -x "$candidate" ]; then
      export ASAN_SYMBOLIZER_PATH=$candidate
      return 0
    fi
  done
  echo "llvm-symbolizer not found (looked for /usr/lib/llvm-14/bin/llvm-symbolizer):" \
    "without it sanitizer reports have no function names and tools/lsan.supp cannot match;" \
    "tools/install-deps.sh installs it (Debian package llvm-14)" >&2
  return 1
}
