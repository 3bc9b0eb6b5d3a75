#!/usr/bin/env python3
"""No include runs up the data flow.

core/'s folders, lowest first (a folder may include only from itself and the folders before it):

    util < cube < spectral < calibrate < classify < evaluate < geo < segment < map < export < flightlog < source
         < plugin < pipeline < demo

  util      errors, files, timing, colours, UTC times: what every other folder uses
  cube      cubes, label images and their file formats
  spectral  spectral libraries and resampling
  classify  per-pixel classification (the kernels and the classifier interface)
  evaluate  accuracy of a label image against truth (confusion matrix, sweeps)
  geo       camera model, frame pose, georeferencing, UTM
  segment   label image -> regions -> polygons (pixel space)
  map       the semantic map (polygons on the ground) and its evaluation
  export    map files: GeoPackage, shapefile, GeoJSON, KML, ontology
  flightlog drone flight logs (PX4 ULog, ArduPilot DataFlash, CSV records) and the track on GPS time
  source    flights, recordings, telemetry, frame sources (file formats of what a camera delivers)
  plugin    the plugin registry and the classifier/source plugin interfaces
  pipeline  frames -> map: processFlight, the live runner
  demo      the generated demo flight (uses everything below it)

Above core: plugins/ may include core; app/ may include core (app/cli and app/gui include their own files
by plain name). core/ never includes QtGui or QtWidgets (core is headless: QtCore at most).

Usage: check_includes.py REPO_ROOT [--qt-include-dir DIR]
With --qt-include-dir (Qt's include root, holding QtCore/, QtGui/, ...) a bare <QImage> in core is looked up
there too, so a QtGui class is caught whichever way it is included.
"""
import argparse
import os
import re
import sys

CORE_ORDER = ["util", "cube", "spectral", "calibrate", "classify", "evaluate", "geo", "segment", "map", "export", "store", "flightlog", "source",
              "plugin", "pipeline", "demo"]
RANK = {name: i for i, name in enumerate(CORE_ORDER)}
FORBIDDEN_QT_MODULES = ("QtGui", "QtWidgets")
SOURCE_SUFFIXES = (".h", ".hpp", ".cpp", ".cc")

QUOTED = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
ANGLED = re.compile(r'^\s*#\s*include\s*<([^>]+)>')


def source_files(root, top):
    for folder, dirs, files in os.walk(os.path.join(root, top)):
        dirs.sort()
        for name in sorted(files):
            if name.endswith(SOURCE_SUFFIXES):
                yield os.path.join(folder, name)


def qt_module_of(header, qt_include_dir):
    """The Qt module folder holding a bare Qt header such as QImage, or None."""
    if not qt_include_dir:
        return None
    for module in FORBIDDEN_QT_MODULES:
        if os.path.isfile(os.path.join(qt_include_dir, module, header)):
            return module
    return None


def check_file(root, path, qt_include_dir):
    """Yields one message per include that breaks the layering."""
    rel = os.path.relpath(path, root).replace(os.sep, "/")
    parts = rel.split("/")
    in_core = parts[0] == "core"
    own_rank = RANK.get(parts[1]) if in_core and len(parts) > 2 else None
    with open(path, encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            where = f"{rel}:{number}"
            m = QUOTED.match(line)
            if m:
                target = m.group(1)
                folder = target.split("/")[0] if "/" in target else None
                if in_core and folder in RANK and own_rank is not None and RANK[folder] > own_rank:
                    yield (f"{where}: core/{parts[1]} includes \"{target}\" from core/{folder}, "
                           f"which comes after it in the data flow")
                elif in_core and folder is not None and folder not in RANK:
                    yield f"{where}: core includes \"{target}\", which is not in core"
                elif parts[0] == "plugins" and folder == "app":
                    yield f"{where}: a plugin includes \"{target}\" from app/"
                continue
            m = ANGLED.match(line)
            if m and in_core:
                target = m.group(1)
                module = target.split("/")[0] if "/" in target else qt_module_of(target, qt_include_dir)
                if module in FORBIDDEN_QT_MODULES:
                    yield f"{where}: core includes <{target}> from {module}; core is headless (QtCore at most)"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("root", help="the repository root")
    parser.add_argument("--qt-include-dir", help="Qt's include root (holding QtGui/, QtWidgets/)")
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    unlisted = sorted(name for name in os.listdir(os.path.join(root, "core"))
                      if os.path.isdir(os.path.join(root, "core", name)) and name not in RANK)
    problems = [f"core/{name}: not in the data-flow order (CORE_ORDER in {os.path.basename(__file__)})"
                for name in unlisted]
    count = 0
    for top in ("core", "app", "plugins"):
        for path in source_files(root, top):
            count += 1
            problems.extend(check_file(root, path, args.qt_include_dir))
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} include(s) against the data flow ({' < '.join(CORE_ORDER)})")
        return 1
    print(f"{count} files: every include follows the data flow ({' < '.join(CORE_ORDER)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
