"""Two study folders hold the same run folders with the same summary.json, apart from wall-clock
times and the machine (keys naming wall, host or date). A run folder is any folder under runs/ that
holds a summary.json (runs/007/, or runs/007/<controller>/ of an ensemble's paired comparison).
usage: same_summaries.py DIR_A DIR_B RUNS"""
import json
import os
import sys


def without_timing(x):
    if isinstance(x, dict):
        return {k: without_timing(v) for k, v in x.items() if not any(w in k for w in ("wall", "host", "date"))}
    if isinstance(x, list):
        return [without_timing(v) for v in x]
    return x


def run_folders(study):
    root = os.path.join(study, "runs")
    return sorted(os.path.relpath(d, root) for d, _, files in os.walk(root) if "summary.json" in files)


def main():
    a, b, runs = sys.argv[1], sys.argv[2], int(sys.argv[3])
    folders = run_folders(a)
    if len(folders) != runs or run_folders(b) != folders:
        sys.exit("the run folders differ: %s" % folders)
    for f in folders:
        sa, sb = (without_timing(json.load(open(os.path.join(d, "runs", f, "summary.json")))) for d in (a, b))
        if sa != sb:
            sys.exit("runs/%s/summary.json differs" % f)


main()
