#!/usr/bin/env bash
# Coverage-guided fuzzing of the track FMU's C functions: the two targets in
# fuzz/ under cargo-fuzz (libFuzzer with AddressSanitizer), each for
# FUZZ_SECONDS (default 60). Needs nightly Rust and cargo-fuzz
# (`cargo install cargo-fuzz`); without them it says so and stops, since
# tests/fuzz_corpus.rs already ran the same bodies on stable.
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
if ! rustup run nightly rustc --version > /dev/null 2>&1; then
    echo "fuzz: no nightly Rust toolchain here: coverage-guided fuzzing skipped"
    exit 0
fi
if ! cargo fuzz --version > /dev/null 2>&1; then
    echo "fuzz: cargo-fuzz is not installed: coverage-guided fuzzing skipped"
    exit 0
fi
for target in deserialize_state parameter_set; do
    cargo +nightly fuzz run "$target" -- -max_total_time="${FUZZ_SECONDS:-60}" -max_len=400 -rss_limit_mb=4096 -print_final_stats=1
done
