#!/usr/bin/env python3
"""scripts/update_regression_answers.sh: without --reason it refuses and changes nothing; its second
half (scripts/regression_answers.py) prints each number that moves with its relative change and
records the reason, the changes and the digest of the new answers in REASONS.md.
usage: regression_answers_test.py SOURCE_DIR"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

source = sys.argv[1]
sys.path.insert(0, os.path.join(source, "scripts"))
import regression_answers  # noqa: E402

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


# No reason: refused with exit status 2 before anything is run or written.
answers = os.path.join(source, "tests", "regression", "answers")
before = {n: open(os.path.join(answers, n), "rb").read() for n in os.listdir(answers)}
for args in ([], ["--reason", "  "]):
    r = subprocess.run(["bash", os.path.join(source, "scripts", "update_regression_answers.sh")] + args,
                       capture_output=True, text=True)
    check(r.returncode == 2, "no reason %r: exit %d" % (args, r.returncode))
    check("--reason" in r.stderr, "no reason %r: the message names --reason: %r" % (args, r.stderr))
after = {n: open(os.path.join(answers, n), "rb").read() for n in os.listdir(answers)}
check(before == after, "a refused update changed the answers")

with tempfile.TemporaryDirectory() as scratch:
    old = os.path.join(scratch, "answers")
    shutil.copytree(answers, old)
    # A fresh summary of one case with one IAE moved by 1e-3 relative and one settling time censored.
    name = "paper-5.1-pt-ntsmc"
    doc = json.load(open(os.path.join(old, name + ".json")))
    iae = doc["metrics"]["iae"][1]
    doc["metrics"]["iae"][1] = iae * 1.001
    doc["metrics"]["convergence_time"][0] = None
    fresh = os.path.join(scratch, "fresh", name)
    os.makedirs(fresh)
    json.dump(doc, open(os.path.join(fresh, "summary.json"), "w"), indent=2)
    r = subprocess.run([sys.executable, os.path.join(source, "scripts", "regression_answers.py"), old,
                        os.path.join(scratch, "fresh"), "IAE of y checked by hand"], capture_output=True, text=True)
    check(r.returncode == 0, "regression_answers.py failed: " + r.stderr)
    moved = [line for line in r.stdout.splitlines() if "->" in line]
    check(len(moved) == 2, "two numbers moved, printed: %r" % moved)
    check(any("metrics.iae[1]" in line and "+0.001 relative" in line for line in moved), "the IAE change: %r" % moved)
    check(any("metrics.convergence_time[0]" in line and "None" in line for line in moved), "the censored time: %r" % moved)
    reasons = open(os.path.join(old, "REASONS.md")).read()
    last = reasons[reasons.rindex("\n## "):]
    check("Reason: IAE of y checked by hand" in last, "the reason is recorded")
    check("metrics.iae[1]" in last, "the change is recorded")
    check(("Digest of the answers: %s" % regression_answers.digest(old)) in last, "the new digest is recorded")
    check(regression_answers.digest(old) != regression_answers.digest(answers), "the digest sees the change")

for f in failures:
    print("FAILED: " + f)
sys.exit(1 if failures else 0)
