#!/usr/bin/env bash
# The main job: set up, build, and reproduce the paper's section 5 into results/ (results/REPORT.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
build/usvtrack reproduce --out results --force
