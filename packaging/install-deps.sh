#!/usr/bin/env bash
# Installs the Debian 12 packages Spectramap builds and tests with, skipping those already present.
# --hardening adds clang and its sanitizer/libFuzzer runtimes for packaging/sanitize.sh and packaging/fuzz.sh.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  qt6-base-dev qt6-charts-dev qt6-svg-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libgl-dev
  libopencv-dev libeigen3-dev libgdal-dev gdal-bin libgeographiclib-dev libmatio-dev
  libgtest-dev libgmock-dev
  xvfb xauth
)
if [ "${1:-}" = "--hardening" ]; then
  packages+=(clang libclang-rt-14-dev llvm-14)
fi

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
