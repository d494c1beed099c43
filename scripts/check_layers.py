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
    """The "depends on" column names a folder's direct dependencies; what they depend on in turn
    is implied, so the folders a row allows are the closure of its names over the other rows."""
    problems = []
    path = os.path.join(root, "docs", "ARCHITECTURE.md")
    with open(path) as f:
        lines = f.readlines()
    studies = {name for name in layers if name.startswith("studies/")}
    simulation = {name for name in layers if "/" not in name}
    rows = {}
    for number, line in enumerate(lines, 1):
        m = re.match(r"^\| `([a-z_]+(?:/[a-z_]+)?)/` \|.*\| ([^|]*) \|\s*$", line)
        if not m or m.group(1) not in layers:
            continue
        folder, column = m.group(1), m.group(2)
        if folder in simulation:
            named = set(re.findall(r"[a-z_]+", column)) & simulation
        elif "all of studies" in column:
            named = studies - {folder}
        else:
            named = {"studies/" + w for w in re.findall(r"[a-z_]+", column)} & studies
        rows[folder] = (number, named - {folder})

    def closure(folder, seen):
        found = set()
        for used in rows.get(folder, (0, set()))[1]:
            if used not in seen:
                found |= {used} | closure(used, seen | {used})
        return found

    for folder, (number, _) in sorted(rows.items()):
        scope = simulation if folder in simulation else studies
        by_document = closure(folder, {folder}) & scope
        by_build = (layers[folder] - {folder}) & scope
        if by_document != by_build:
            problems.append("docs/ARCHITECTURE.md:%d: %s may use %s by the document, %s by the build" % (
                number, folder, ", ".join(sorted(by_document)) or "nothing", ", ".join(sorted(by_build)) or "nothing"))
    for folder in sorted(set(layers) - set(rows)):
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
            f.write("| `studies/low/` | x | nothing |\n| `studies/high/` | y | low |\n"
                    "| `studies/top/` | z | high |\n| `studies/odd/` | w | low |\n")
        # top's row names high only and may use low through it; odd's row lacks high
        layers = {"studies/low": set(), "studies/high": {"studies/low"}, "studies/top": {"studies/high", "studies/low"},
                  "studies/odd": {"studies/high", "studies/low"}}
        found = check_includes(root, layers) + check_document(root, layers)
        wanted = ["studies/low/a.hpp:1: studies/low includes studies/high", "docs/ARCHITECTURE.md:4: studies/odd"]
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
