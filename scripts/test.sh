#!/usr/bin/env bash
# Installs what is needed, builds, and runs every test: the warnings-as-errors build, the same
# tests under AddressSanitizer and UndefinedBehaviorSanitizer, and a short fuzz run (clang).
# This is what CI runs (.ci/run). External streams: V3C_STREAMS_DIR (default ../shared/streams).
#   scripts/test.sh            everything
#   V3C_FUZZ_SECONDS=0 scripts/test.sh   skip the fuzz run
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/install-deps.sh
jobs=$(nproc)
streams=${V3C_STREAMS_DIR:-$root/../shared/streams}
if [ -f "$streams/MANIFEST.md" ]; then
  echo "== external streams: $streams"
else
  echo "== external streams NOT FOUND at $streams: the conformance tests will be skipped"
fi

echo "== build (RelWithDebInfo, warnings as errors)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DV3C_WERROR=ON -DV3C_BUILD_TESTS=ON -DV3C_STREAMS_DIR="$streams" >/dev/null
cmake --build build -j"$jobs"
(cd build && ctest -j"$jobs" --output-on-failure)

echo "== build with AddressSanitizer and UndefinedBehaviorSanitizer"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DV3C_SANITIZE=ON -DV3C_WERROR=ON -DV3C_BUILD_TESTS=ON \
  -DV3C_STREAMS_DIR="$streams" >/dev/null
cmake --build build-asan -j"$jobs"
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest -j"$jobs" --output-on-failure -E install_consumer)

seconds=${V3C_FUZZ_SECONDS:-60}
if [ "$seconds" != 0 ]; then
  echo "== fuzz: parse_fuzzer for ${seconds}s (clang, libFuzzer, ASan, UBSan)"
  cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DV3C_FUZZ=ON -DV3C_BUILD_TESTS=OFF -DV3C_WERROR=ON >/dev/null
  cmake --build build-fuzz -j"$jobs" --target parse_fuzzer
  bash scripts/fuzz.sh build-fuzz "$seconds"
fi
echo "== all tests passed"
