#!/usr/bin/env bash
# Installs every Debian 12 package v3c needs to build, test and fuzz. Idempotent: packages
# already present are left alone, and apt-get is only called when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git xz-utils
  libfmt-dev nlohmann-json3-dev libgtest-dev libgmock-dev
  libdraco-dev draco
  libopenimageio-dev
  libavcodec-dev libavformat-dev libavutil-dev ffmpeg
  clang libclang-rt-14-dev clang-format
  chromium  # headless browser for the HTML report test (tests/integration/html_report_test.cpp)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
