#!/usr/bin/env python3
"""The second half of scripts/update_regression_answers.sh: compares the fresh summaries in
SCRATCH with the answers in ANSWERS number by number, prints what moves, copies the fresh ones in,
and appends REASON, the changes and the new digest to ANSWERS/REASONS.md.

The digest is the FNV-1a 64-bit hash of the answer files' bytes, in the order of their names,
each preceded by its name and a newline (tests/regression/regression_test.cpp computes the same).
"""
import datetime
import json
import os
import shutil
import sys

PATHS = ["metrics.iae", "metrics.itae", "metrics.control_energy", "metrics.convergence_time", "metrics.duration",
         "metrics.convergence_time_overall", "final_state.eta", "final_state.nu", "final_state.eta_e",
         "final_state.controller_state"]


def at(doc, path):
    for part in path.split("."):
        doc = doc.get(part) if isinstance(doc, dict) else None
    return doc


def flat(v):
    return v if isinstance(v, list) else [v]


def digest(folder):
    h = 14695981039346656037
    for name in sorted(n for n in os.listdir(folder) if n.endswith(".json")):
        with open(os.path.join(folder, name), "rb") as f:
            data = name.encode() + b"\n" + f.read()
        for byte in data:
            h ^= byte
            h = (h * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return "%016x" % h


def main(answers, scratch, reason):
    changes = []
    for name in sorted(os.listdir(scratch)):
        fresh_path = os.path.join(scratch, name, "summary.json")
        old_path = os.path.join(answers, name + ".json")
        with open(fresh_path) as f:
            fresh = json.load(f)
        old = json.load(open(old_path)) if os.path.exists(old_path) else {}
        for path in PATHS:
            a, b = flat(at(old, path)), flat(at(fresh, path))
            for i in range(max(len(a), len(b))):
                x = a[i] if i < len(a) else "(absent)"
                y = b[i] if i < len(b) else "(absent)"
                if x == y:
                    continue
                rel = ""
                if isinstance(x, (int, float)) and isinstance(y, (int, float)) and x != 0:
                    rel = " (%+.3g relative)" % ((y - x) / abs(x))
                changes.append("%s %s[%d]: %s -> %s%s" % (name, path, i, x, y, rel))
        shutil.copyfile(fresh_path, old_path + ".tmp")
        os.replace(old_path + ".tmp", old_path)
    for line in changes:
        print("update_regression_answers: " + line)
    if not changes:
        print("update_regression_answers: no compared number moves")
    entry = "\n## %s\n\nReason: %s\n\n%s\nDigest of the answers: %s\n" % (
        datetime.date.today().isoformat(), reason.strip(),
        "".join("- %s\n" % c for c in changes) if changes else "No compared number moved.\n", digest(answers))
    with open(os.path.join(answers, "REASONS.md"), "a") as f:
        f.write(entry)
    print("update_regression_answers: wrote %d answers and their reason in %s/REASONS.md" %
          (len(os.listdir(scratch)), answers))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3])
