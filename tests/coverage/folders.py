#!/usr/bin/env python3
"""Lines covered per folder, from gcovr's JSON summary (./swiftlet coverage).

usage: folders.py SUMMARY.json ROOT OUT.md

A folder is components/<name>, sim, common or tools (tools/<name> for its sub-folders); each is
held against the aim of docs/testing.md (Coverage): 90 % of lines in components/ and sim/, 80 %
in common/ and tools/. Prints the table, writes it to OUT.md, and always exits 0 when the input
reads: the aims are reported, not enforced (the figure is what it is; the docs say why).
"""
import json
import os
import sys

AIMS = {"components": 90.0, "sim": 90.0, "common": 80.0, "tools": 80.0}


def folder_of(path):
    parts = path.split("/")
    if parts[0] not in AIMS:
        return None
    if parts[0] in ("components", "tools") and len(parts) > 2:
        return "/".join(parts[:2])
    return parts[0]


def tally(summary, root):
    folders, tops = {}, {}
    for f in summary.get("files", []):
        name = os.path.relpath(os.path.join(root, f["filename"]), root) if not os.path.isabs(f["filename"]) \
            else os.path.relpath(f["filename"], root)
        folder = folder_of(name)
        if folder is None:
            continue
        for table, key in ((folders, folder), (tops, folder.split("/")[0])):
            covered, total = table.get(key, (0, 0))
            table[key] = (covered + int(f["line_covered"]), total + int(f["line_total"]))
    return folders, tops


def percent(covered, total):
    return 100.0 * covered / total if total else 100.0


def table(folders, tops):
    rows = ["| folder | lines covered | of | % | aim |", "|---|---|---|---|---|"]
    for top in sorted(tops):
        covered, total = tops[top]
        p = percent(covered, total)
        verdict = "met" if p >= AIMS[top] else "missed"
        rows.append(f"| **{top}/** | {covered} | {total} | {p:.1f} | {AIMS[top]:.0f} % ({verdict}) |")
        for folder in sorted(k for k in folders if k.split("/")[0] == top and k != top):
            c, t = folders[folder]
            rows.append(f"| {folder}/ | {c} | {t} | {percent(c, t):.1f} | |")
    return "\n".join(rows) + "\n"


def main(argv):
    if len(argv) != 4:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    try:
        with open(argv[1]) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        print(f"folders.py: cannot read gcovr's summary {argv[1]}: {e}", file=sys.stderr)
        return 2
    folders, tops = tally(summary, argv[2])
    if not tops:
        print(f"folders.py: {argv[1]} covers no file of {', '.join(sorted(AIMS))}/", file=sys.stderr)
        return 2
    text = table(folders, tops)
    with open(argv[3], "w") as f:
        f.write(text)
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
