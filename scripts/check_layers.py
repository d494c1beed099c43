#!/usr/bin/env python3
"""The layers the build enforces, checked once more over every source file and against docs/ARCHITECTURE.md.

The build gives each folder's object library the include roots of the folders it may use and no
others (CMakeLists.txt, studies/CMakeLists.txt), so a forbidden #include does not compile. This check
covers what a compiler never sees (a header no source includes) and keeps the document true: it reads
the table of allowed folders that CMake wrote (LAYERS: one line per folder, "folder: allowed ..."),
and fails, naming the file and line, when
  - a file of a folder includes "usvtrack/<other>/..." for a folder it may not use, or
  - the "depends on" column of docs/ARCHITECTURE.md's table for a studies/ folder names other folders
    of studies/ than the table allows.
With --self-test it runs itself on a small tree with one forbidden include and one wrong row, and
fails unless it finds both.
"""
import argparse
import os
import re
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]usvtrack/([a-z_]+)/')
SOURCES = (".hpp", ".cpp", ".h", ".hpp.in")


def read_layers(path):
    layers = {}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            name, _, allowed = line.partition(":")
            layers[name.strip()] = set(allowed.split())
    return layers


def folder_of(relative):
    """The layer a file belongs to: 'core', 'models', ..., or 'studies/<folder>'."""
    parts = relative.split(os.sep)
    if parts[0] == "studies" and len(parts) > 2:
        return "studies/" + parts[1]
    return parts[0]


def included_layer(line_folder, target, rest):
    """The layer an include names: usvtrack/<target>/... ; under studies the next folder."""
    if target == "studies":
        m = re.match(r"([a-z_]+)/", rest)
        return "studies/" + m.group(1) if m else "studies"
    return target


def check_includes(root, layers):
    problems = []
    for layer in layers:
        base = os.path.join(root, layer)
        for folder, _, files in os.walk(base):
            for name in files:
                if not name.endswith(SOURCES):
                    continue
                path = os.path.join(folder, name)
                relative = os.path.relpath(path, root)
                own = folder_of(relative)
                if own != layer:
                    continue  # a deeper layer walks it
                with open(path, errors="replace") as f:
                    for number, text in enumerate(f, 1):
                        m = re.match(r'^\s*#\s*include\s*[<"]usvtrack/([a-z_]+)/(.*)', text)
                        if not m:
                            continue
                        target = included_layer(own, m.group(1), m.group(2))
                        if target == own or target in layers[own]:
                            continue
                        if target not in layers:
                            continue  # build_info.hpp and the like
                        problems.append("%s:%d: %s includes %s, which it may not use (allowed: %s)" % (
                            relative, number, own, target, ", ".join(sorted(layers[own])) or "none"))
    return problems


def check_document(root, layers):
    problems = []
    path = os.path.join(root, "docs", "ARCHITECTURE.md")
    with open(path) as f:
        lines = f.readlines()
    studies = {name for name in layers if name.startswith("studies/")}
    seen = set()
    for number, line in enumerate(lines, 1):
        m = re.match(r"^\| `(studies/[a-z_]+)/` \|.*\| ([^|]*) \|\s*$", line)
        if not m or m.group(1) not in studies:
            continue
        folder = m.group(1)
        seen.add(folder)
        column = m.group(2)
        if "all of studies" in column:
            named = studies - {folder}
        else:
            named = {"studies/" + w for w in re.findall(r"[a-z_]+", column)} & studies
        allowed = layers[folder] & studies
        if named != allowed:
            problems.append("docs/ARCHITECTURE.md:%d: %s depends on %s by the document, %s by the build" % (
                number, folder, ", ".join(sorted(named)) or "no studies folder",
                ", ".join(sorted(allowed)) or "no studies folder"))
    for folder in sorted(studies - seen):
        problems.append("docs/ARCHITECTURE.md: no row for %s" % folder)
    return problems


def self_test():
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "studies", "low"))
        os.makedirs(os.path.join(root, "studies", "high"))
        os.makedirs(os.path.join(root, "docs"))
        with open(os.path.join(root, "studies", "low", "a.hpp"), "w") as f:
            f.write('#include "usvtrack/studies/high/b.hpp"\n')
        with open(os.path.join(root, "studies", "high", "b.hpp"), "w") as f:
            f.write('#include "usvtrack/studies/low/a.hpp"\n')
        with open(os.path.join(root, "docs", "ARCHITECTURE.md"), "w") as f:
            f.write("| `studies/low/` | x | nothing |\n| `studies/high/` | y | low, high |\n")
        layers = {"studies/low": set(), "studies/high": {"studies/low"}}
        found = check_includes(root, layers) + check_document(root, layers)
        wanted = ["studies/low/a.hpp:1: studies/low includes studies/high", "docs/ARCHITECTURE.md:2: studies/high"]
        missing = [w for w in wanted if not any(p.startswith(w) for p in found)]
        if missing or len(found) != 2:
            print("check_layers self-test: expected exactly %s, found %s" % (wanted, found))
            return 1
    return 0


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--layers", help="the table CMake wrote (build/generated/layers.txt)")
    parser.add_argument("--source", default=os.path.join(os.path.dirname(__file__), ".."))
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    layers = read_layers(args.layers)
    problems = check_includes(args.source, layers) + check_document(args.source, layers)
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
