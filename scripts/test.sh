#!/usr/bin/env bash
# Installs what is needed, builds, and runs every test: the warnings-as-errors build, the same
# tests under AddressSanitizer and UndefinedBehaviorSanitizer, and a short fuzz run (clang).
# This is what CI runs (.ci/run). External streams: V3C_STREAMS_DIR (default ../shared/streams).
#   scripts/test.sh            everything
#   V3C_FUZZ_SECONDS=0 scripts/test.sh   skip the fuzz run
#   V3C_FUZZ_TARGETS="v3c_stream atlas_data" scripts/test.sh   fuzz only those targets
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/install-deps.sh
jobs=$(nproc)
streams=${V3C_STREAMS_DIR:-$root/../shared/streams}
if [ -f "$streams/MANIFEST.md" ]; then
  echo "== external streams: $streams"
else
  echo "== external streams NOT FOUND at $streams: the stream tests will be skipped"
fi

# -O1 without debug information keeps the CI build short on 2 cores (docs/benchmarks-build.md);
# the flow-based warnings still run at -O1. A developer's build keeps RelWithDebInfo (-O2 -g).
echo "== build (-O1, warnings as errors)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" \
  -DV3C_WERROR=ON -DV3C_BUILD_TESTS=ON -DV3C_STREAMS_DIR="$streams" >/dev/null
cmake --build build -j"$jobs"
(cd build && ctest -j"$jobs" --output-on-failure)

echo "== build with AddressSanitizer and UndefinedBehaviorSanitizer"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DV3C_SANITIZE=ON -DV3C_WERROR=ON -DV3C_BUILD_TESTS=ON \
  -DV3C_FUZZ_REPLAY=OFF -DV3C_BUILD_BENCH=OFF -DV3C_STREAMS_DIR="$streams" >/dev/null
cmake --build build-asan -j"$jobs"
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest -j"$jobs" --output-on-failure -E install_consumer)

# The fuzz targets (V3C_FUZZ_TARGETS, default all) for V3C_FUZZ_SECONDS each (default 5);
# docs/fuzzing.md has what the stage costs. The seeds come from the extractor of the test build.
seconds=${V3C_FUZZ_SECONDS:-5}
if [ "$seconds" != 0 ]; then
  read -r -a fuzz_targets <<<"${V3C_FUZZ_TARGETS:-}"
  fuzz_build=(v3c_fuzzers)
  [ ${#fuzz_targets[@]} -eq 0 ] || fuzz_build=("${fuzz_targets[@]/%/_fuzzer}")
  echo "== fuzz: ${V3C_FUZZ_TARGETS:-every target} for ${seconds}s each (clang, libFuzzer, ASan, UBSan)"
  cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only" -DV3C_FUZZ=ON -DV3C_BUILD_TESTS=OFF -DV3C_WERROR=ON -DV3C_STREAMS_DIR="$streams" >/dev/null
  cmake --build build-fuzz -j"$jobs" --target "${fuzz_build[@]}"
  V3C_STREAMS_DIR="$streams" V3C_FUZZ_SEED_EXTRACT=build/tests/fuzz/v3c_fuzz_seed_extract \
    bash scripts/fuzz.sh build-fuzz "$seconds" "${fuzz_targets[@]}"
fi
echo "== all tests passed"
