#!/usr/bin/env bash
# Every test: formatting and lints, the Rust tests, both .fmu files with fmpy, fmu-
# manipulation-toolbox, libcosimpy (the bogie's .ssp), and valgrind on 10,000
# instantiate/step/free cycles.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo fmt --all --check
# The entry points are include!d by the FMU crates, so cargo fmt does not reach them.
rustfmt --check --edition 2021 src/fmi2/exports.rs
cargo clippy --workspace --all-targets --quiet -- -D warnings
cargo test --release --workspace
scripts/build_fmu.sh
scripts/setup_venv.sh
.venv/bin/python -m pytest -q tests/python
