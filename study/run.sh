#!/usr/bin/env bash
# Main job: build the FMUs and run the paper's reference case through fmpy.
# Creates .venv on first use.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r requirements.txt
cargo run --release -p fmu_build
.venv/bin/python study/reference_case.py "$@"
