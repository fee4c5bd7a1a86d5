#!/usr/bin/env bash
# Every test: formatting and lints, the Rust tests, the cross toolchains (scripts/setup_cross.sh)
# and the win64 and aarch64-linux binaries under wine and qemu, both .fmu files with fmpy, fmu-
# manipulation-toolbox, libcosimpy (the bogie's .ssp), C masters under valgrind and
# AddressSanitizer, and a 60 s smoke run of the coverage-guided fuzzers (30 s per target,
# beside pytest).
set -euo pipefail
cd "$(dirname "$0")/.."
# The flags of the packaged libraries, so that the tests' build is the one that gets packaged.
# shellcheck source=scripts/rustflags.sh
. scripts/rustflags.sh
cargo fmt --all --check
cargo fmt --manifest-path tests/fuzz/Cargo.toml --check
cargo clippy --workspace --all-targets --quiet -- -D warnings
cargo test --release --workspace
scripts/setup_cross.sh
scripts/build_fmu.sh
scripts/setup_venv.sh
# The fuzzers run beside pytest, which mostly leaves one core idle; their report follows.
(
    # cargo-fuzz sets its own flags (coverage, sanitizer): ours would replace them.
    unset CARGO_ENCODED_RUSTFLAGS
    scripts/fuzz.sh deserialize_state 30
    scripts/fuzz.sh call_sequences 30
) >build/fuzz.log 2>&1 &
fuzzing=$!
trap 'kill "$fuzzing" 2>/dev/null || true' EXIT
.venv/bin/python -m pytest -q tests/python
status=0
wait "$fuzzing" || status=$?
cat build/fuzz.log
exit "$status"
