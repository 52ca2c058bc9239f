#!/usr/bin/env bash
# The whole test suite: formatting, lints, Rust tests (release, as the
# slow physics tests expect), the FMU build, the fmpy and libcosim tests
# against the built FMUs, and the Rust importer's. Run from anywhere;
# creates .venv on first use.
set -euo pipefail
cd "$(dirname "$0")/.."
# Where the run's time goes: each phase's start, in seconds from the start.
phase() { echo "run_all: ${SECONDS} s: $1"; }

if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
phase "Python packages and cross tools"
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r requirements.txt
bash tests/install_cross_tools.sh

phase "formatting, lints and documentation"
cargo fmt --all --check
cargo clippy --all-targets -- -D warnings
cargo clippy -p rust_importer --all-targets -- -D warnings
cargo clippy -p ssp_run --all-targets -- -D warnings
# The physics as the FMUs build it: without faer's supernodal factor.
cargo clippy -p track_subgrade --no-default-features --all-targets -- -D warnings
# The documentation builds without a broken or private link.
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --workspace --quiet
phase "Rust tests"
cargo test --release
# The study's compiled master: its reading of system files (its runs are
# tested in pytest, against coupling.py's exchange).
cargo test --release -p ssp_run
# A 64-wheel build (16 cars) of the track FMU through its C functions.
cargo test --release -p track_fmu --no-default-features --features wheels-64 --test trains
phase "the C boundary under valgrind"
# The C boundary once more under valgrind, where installed: invalid reads,
# writes and leaks behind the exported functions fail the run.
if command -v valgrind > /dev/null; then
    CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUNNER="valgrind -q --error-exitcode=9 --leak-check=full --errors-for-leak-kinds=definite" \
        FMI_RANDOM_SEQUENCES=40 cargo test --release -p track_fmu --test fmi2_calls --test fmi2_fmu_state --test fmi2_stepping \
        --test fmi2_random_calls -- --test-threads=2
else
    echo "valgrind not installed: skipping the memory check of the FMI boundary"
fi
phase "fuzzing"
# Coverage-guided fuzzing, only where nightly Rust and cargo-fuzz are
# installed (it says so otherwise); tests/fuzz_corpus.rs ran the same bodies.
FUZZ_SECONDS="${FUZZ_SECONDS:-30}" bash tests/fuzz.sh
phase "FMU builds"
cargo run --release -p fmu_build
# A 64-wheel track beside them, for the test of a train's build in fmpy,
# and the train pairs of two cars (an 8-wheel contact track and a two-car
# force-in vehicle; an 8-wheel track and a two-car rail-in vehicle).
cargo run --release -p fmu_build -- --wheels 64 --linux-only
cargo run --release -p fmu_build -- --cars 2 --linux-only
phase "pytest"
# fmu_build writes the FMUs and the SSP to <workspace>/target/fmu whatever
# CARGO_TARGET_DIR is.
TRACK_FMU="$PWD/target/fmu/TrackSubgrade.fmu" VEHICLE_FMU="$PWD/target/fmu/VehicleCRH2C.fmu" \
    VEHICLE_TRACK_SSP="$PWD/target/fmu/VehicleTrack.ssp" CONTACT_FMU="$PWD/target/fmu/TrackSubgradeContact.fmu" \
    VEHICLE_TRACK_CONTACT_SSP="$PWD/target/fmu/VehicleTrackContact.ssp" \
    .venv/bin/python -m pytest tests/python
phase "the Rust importer's tests"
# The third importer (the Rust fmu-runner crate) on the compatibility
# information fmu_build wrote.
cargo test --release -p rust_importer
phase "done"
