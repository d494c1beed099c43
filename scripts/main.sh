#!/usr/bin/env bash
# The main job: set up, build, and run the paper's section 5.1 scenario into results/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
build/usvtrack run --config configs/paper-5.1.ini --controller pt-ntsmc --out results/paper-5.1 --force
