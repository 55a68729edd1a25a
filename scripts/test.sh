#!/usr/bin/env bash
# Set-up command 2: installs the dependencies, builds everything (library, tool, tests, benchmarks) and runs all
# tests, then builds and runs the tests again under AddressSanitizer + UndefinedBehaviorSanitizer.
# Safe to run again (the builds are incremental).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)

# ccache, when present, keeps a rebuild of unchanged files cheap, also from a fresh clone in another folder: paths are
# hashed relative to the top folder, and the build folder's own path is not hashed.
launcher=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
  # The CLI and the tests compile with precompiled headers; ccache caches those objects (and the headers) only
  # with this sloppiness: the header's own defines and time macros are not taken into its hash.
  export CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

echo "== Release build and tests =="
cmake -S . -B build/test -G Ninja -DCMAKE_BUILD_TYPE=Release -DCHASSIS_BUILD_BENCH=ON "${launcher[@]}"
cmake --build build/test -j "$jobs"
(cd build/test && ctest --output-on-failure -j "$jobs")

echo "== ASan + UBSan build and tests =="
# -O1 -g1 (line tables only): ASan and UBSan see the same code paths, and the Eigen-heavy files compile in a
# fraction of the time and memory they take at -O2 -g (10x measured on the kinematic solver).
cmake -S . -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCHASSIS_SANITIZE=ON "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCHASSIS_BUILD_BENCH=OFF
cmake --build build/sanitize -j "$jobs"
(cd build/sanitize && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --output-on-failure -j "$jobs")
