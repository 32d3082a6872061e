#!/usr/bin/env bash
# Installs what is needed, builds v3c, and parses the bundled example stream to JSON.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DV3C_BUILD_TESTS=OFF >/dev/null
cmake --build build -j"$(nproc)" --target v3c_cli
./build/cli/v3c parse streams/example/example.v3c
