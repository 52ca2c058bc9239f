#!/usr/bin/env bash
# The whole test suite: formatting, lints, Rust tests (release, as the
# slow physics tests expect), the FMU build, and the fmpy tests against the
# built FMU. Run from anywhere; creates .venv on first use.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r requirements.txt

cargo fmt --check
cargo clippy --all-targets -- -D warnings
cargo test --release
cargo run --release -p fmu_build
# fmu_build writes the FMU to <workspace>/target/fmu whatever CARGO_TARGET_DIR is.
TRACK_FMU="$PWD/target/fmu/TrackSubgrade.fmu" .venv/bin/python -m pytest tests/python
