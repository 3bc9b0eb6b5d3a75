#!/usr/bin/env python3
"""Checks the workstation's translations (ctest translations.complete).

For every .ts file given:
  * every message has a finished, non-empty translation (no type="unfinished", "vanished" or "obsolete");
  * no translation holds a literal "&amp;" (an escaped ampersand escaped again) or more than one mnemonic
    ('&' not part of '&&'), and a translation has a mnemonic exactly when its source has one;
  * the placeholders (%1, %2, %n) of source and translation are the same.
With --lupdate and --sources, lupdate is run on temporary copies of the .ts files over the GUI sources first,
so a tr() string that was added without a translation fails here too.
With --plugins, every plugin metadata file (*.json) must carry "name[<lang>]" (and "description[<lang>]"
where it has a description, also in its threshold and its declared options) for each language of the .ts
files.
"""
import argparse
import json
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

PLACEHOLDER = re.compile(r"%(\d+|n)")
# What is left of an XML entity that was escaped twice or cut ("&amp;", "amp;", "&lt;" in the parsed text).
ENTITY_REMAINS = re.compile(r"&?(amp|lt|gt|quot|apos);")


def mnemonics(text):
    """Positions of the '&' that mark a mnemonic ('&&' is a literal ampersand)."""
    found, i = [], 0
    while i < len(text):
        if text[i] == "&":
            if i + 1 < len(text) and text[i + 1] == "&":
                i += 2
                continue
            found.append(i)
        i += 1
    return found


def translation_texts(translation):
    forms = translation.findall("numerusform")
    return [f.text or "" for f in forms] if forms else [translation.text or ""]


def check_ts(path):
    problems = []
    root = ET.parse(path).getroot()
    for context in root.iter("context"):
        context_name = context.findtext("name", "")
        for message in context.iter("message"):
            source = message.findtext("source", "")
            where = f"{path.name}: {context_name}: \"{source}\""
            translation = message.find("translation")
            if translation is None:
                problems.append(f"{where}: no translation")
                continue
            kind = translation.get("type")
            if kind in ("unfinished", "vanished", "obsolete"):
                problems.append(f"{where}: translation is {kind}")
                continue
            for text in translation_texts(translation):
                if source and not text.strip():
                    problems.append(f"{where}: empty translation")
                    continue
                if ENTITY_REMAINS.search(text) and not ENTITY_REMAINS.search(source):
                    problems.append(f"{where}: \"{text}\" holds a literal &amp; (or what is left of one)")
                marks = mnemonics(text)
                if len(marks) > 1:
                    problems.append(f"{where}: \"{text}\" has {len(marks)} mnemonics")
                if bool(mnemonics(source)) != bool(marks):
                    problems.append(f"{where}: \"{text}\": the source {'has' if mnemonics(source) else 'has no'} "
                                    "mnemonic, the translation "
                                    f"{'has' if marks else 'has none'}")
                if message.get("numerus") != "yes" and \
                        sorted(PLACEHOLDER.findall(source)) != sorted(PLACEHOLDER.findall(text)):
                    problems.append(f"{where}: \"{text}\": placeholders differ from the source's")
    return problems


def languages(ts_files):
    langs = set()
    for path in ts_files:
        lang = ET.parse(path).getroot().get("language", "")
        if lang:
            langs.add(lang.split("_")[0])
    return sorted(langs)


def check_plugins(folder, langs):
    problems = []
    for path in sorted(pathlib.Path(folder).rglob("*.json")):
        meta = json.loads(path.read_text(encoding="utf-8"))
        if "id" not in meta or "kind" not in meta:
            continue  # not plugin metadata
        parts = [("", meta)] + ([("threshold.", meta["threshold"])] if isinstance(meta.get("threshold"), dict)
                                else [])
        # A source plugin's declared settings (their descriptions label the Live dialog's form).
        parts += [(f"options[{o.get('key', i)}].", o) for i, o in enumerate(meta.get("options", []))
                  if isinstance(o, dict)]
        for prefix, obj in parts:
            keys = (["name"] if not prefix else []) + (["description"] if "description" in obj else [])
            for key in keys:
                for lang in langs:
                    if not str(obj.get(f"{key}[{lang}]", "")).strip():
                        problems.append(f"{path}: no '{prefix}{key}[{lang}]'")
    return problems


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("ts", nargs="+", type=pathlib.Path)
    parser.add_argument("--lupdate", help="the lupdate program")
    parser.add_argument("--sources", help="the folder of the sources holding the tr() strings")
    parser.add_argument("--plugins", help="the folder of the plugins' metadata files")
    args = parser.parse_args()

    problems = []
    ts_files = args.ts
    with tempfile.TemporaryDirectory() as tmp:
        if args.lupdate:
            copies = []
            for path in ts_files:
                copy = pathlib.Path(tmp) / path.name
                shutil.copyfile(path, copy)
                copies.append(copy)
            run = subprocess.run([args.lupdate, args.sources, "-extensions", "cpp,h", "-no-obsolete",
                                  "-locations", "none", "-silent", "-ts", *map(str, copies)],
                                 capture_output=True, text=True)
            if run.returncode != 0:
                print(f"lupdate failed ({run.returncode}):\n{run.stdout}{run.stderr}", file=sys.stderr)
                return 2
            ts_files = copies
        for path in ts_files:
            problems += check_ts(path)
    if args.plugins:
        problems += check_plugins(args.plugins, languages(args.ts))
    for problem in problems:
        print(problem)
    print(f"{len(problems)} problem(s) in {', '.join(p.name for p in args.ts)}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
