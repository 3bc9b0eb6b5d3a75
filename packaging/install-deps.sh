#!/usr/bin/env bash
# Installs the Debian 12 packages Spectramap builds and tests with, skipping those already present.
# Each package is named: a minimal Debian 12 (mmdebstrap --variant=minbase) has none of them, and recommends are
# left out, so nothing may come by luck (Qt6Charts' CMake package needs Qt6OpenGL's: libqt6opengl6-dev).
#   --hardening             adds clang and its sanitizer/libFuzzer runtimes (packaging/sanitize.sh, fuzz.sh)
#   --fresh-machine-check   adds mmdebstrap (packaging/fresh-machine-check.sh)
set -euo pipefail

# libxkbcommon-dev: Qt6Gui's CMake package looks for XKB; without it configure prints "Could NOT find XKB". The
# workstation does not build against it (the xcb platform plugin links libxkbcommon at run time), but a clean
# configure leaves no doubt on a new machine.
packages=(
  build-essential cmake ninja-build pkg-config ccache
  qt6-base-dev qt6-charts-dev qt6-svg-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libgl-dev libqt6opengl6-dev
  libxkbcommon-dev
  libopencv-core-dev libopencv-imgproc-dev libeigen3-dev libgdal-dev libgeos-dev gdal-bin libgeographiclib-dev libmatio-dev
  libgtest-dev libgmock-dev python3
  xvfb xauth
  # The team map's tests start a throw-away PostGIS server (pg_virtualenv, tests/store/postgis_tests.sh).
  postgresql postgresql-15-postgis-3 postgresql-common
)
for group in "$@"; do
  case "$group" in
    --hardening) packages+=(clang libclang-rt-14-dev llvm-14) ;;
    --fresh-machine-check) packages+=(mmdebstrap) ;;
    *) echo "install-deps: unknown option '$group'" >&2; exit 2 ;;
  esac
done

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
