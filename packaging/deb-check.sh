#!/usr/bin/env bash
# Makes the .deb from build/ (override with SPECTRAMAP_BUILD_DIR), installs it with apt (its declared
# dependencies), runs the installed CLI on a small demo flight with no environment variable pointing at plugins,
# and removes it again, checking that nothing of it stays.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SPECTRAMAP_BUILD_DIR:-$root/build}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
rm -rf "$build/deb-check" && mkdir -p "$build/deb-check"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$build/deb-check" > "$build/deb-check/cpack.log"
deb="$(ls "$build"/deb-check/spectramap_*.deb)"
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "$deb"
demo="$(mktemp -d)"
trap '$sudo dpkg -r spectramap >/dev/null 2>&1 || true; rm -rf "$demo"' EXIT
(
  unset SPECTRAMAP_PLUGIN_PATH
  cd "$demo"
  /usr/bin/spectramap-cli plugins | tee plugins.txt
  grep -Eq "loaded +/usr/lib/spectramap/plugins/libspectramap_classifier_sam.so" plugins.txt
  /usr/bin/spectramap-cli demo-data --out "$demo/flight" --frames 2 --size 48x48 --bands 40
  /usr/bin/spectramap-cli process --flight "$demo/flight" --min-area-m2 0.1 --out "$demo/map.gpkg"
  test -s "$demo/map.gpkg"
)
$sudo dpkg -r spectramap
! dpkg-query -W -f='${Status}' spectramap 2>/dev/null | grep -q "install ok installed"
test ! -e /usr/bin/spectramap-cli
echo "deb-check: $(basename "$deb") installed, ran on a demo flight and removed"
