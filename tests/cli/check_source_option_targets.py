#!/usr/bin/env python3
"""Runs `spectramap-cli sources --json` and checks what each Cuvis option says it is for: factory-dir a live
camera's only, the trigger and frame rate a camera's or a simulation's, settings-dir every target's."""
import json
import subprocess
import sys

listing = json.loads(subprocess.run([sys.argv[1], "sources", "--json"], check=True, capture_output=True,
                                    text=True).stdout)
cuvis = [plugin for plugin in listing if plugin["id"] == "sources.cuvis"]
if not cuvis:
    sys.exit("no sources.cuvis in the listing (is the fake-SDK plugin on SPECTRAMAP_PLUGIN_PATH?)")
targets = {option["key"]: option.get("targets") for option in cuvis[0]["options"]}
expected = {"factory-dir": ["camera"], "fps": ["camera", "simulated-camera"], "settings-dir": None,
            "height-agl": None}
wrong = {key: targets.get(key, "missing") for key, want in expected.items() if targets.get(key, "missing") != want}
if wrong:
    sys.exit(f"option targets not as declared: {wrong}")
print("option targets:", targets)
