#!/usr/bin/env bash
# install_test.sh BUILD_DIR WORK_DIR: installs into a temporary prefix and runs the installed programs, which must
# find their plugins without SPECTRAMAP_PLUGIN_PATH.
set -euo pipefail
build="$1"; work="$2"
prefix="$work/install-prefix"
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
unset SPECTRAMAP_PLUGIN_PATH
cli="$prefix/bin/spectramap-cli"
"$cli" plugins | grep -q "classifiers.sam .*loaded" || { echo "installed CLI did not load classifiers.sam"; "$cli" plugins; exit 1; }
"$cli" plugins | grep -q "$prefix/lib/spectramap/plugins/libspectramap_classifier_sam.so" \
  || { echo "installed CLI loaded plugins from outside its prefix"; "$cli" plugins; exit 1; }
"$cli" demo-data --out "$work/install-demo" --frames 1 --size 40x40 --bands 30 > /dev/null
"$cli" classify --cube "$work/install-demo/frames/frame_000.img" --library "$work/install-demo/library.json" \
  --out "$work/install-demo/labels.tif" | grep -q "classified"
test -f "$prefix/share/applications/org.spectramap.Spectramap.desktop"
# A file manager passes the chosen files (%F) for the types the workstation opens; ours are declared.
grep -q '^Exec=spectramap %F$' "$prefix/share/applications/org.spectramap.Spectramap.desktop"
grep -q '^MimeType=.*application/x-spectramap-flight;' "$prefix/share/applications/org.spectramap.Spectramap.desktop"
grep -q 'type="application/x-spectramap-flight"' "$prefix/share/mime/packages/org.spectramap.Spectramap.xml"
if [ -x "$build/bin/spectramap" ]; then test -x "$prefix/bin/spectramap"; fi  # GUI builds only
echo "installed programs work from $prefix"
