#!/usr/bin/env bash
# Coverage-guided fuzzing of the C API (cargo-fuzz, libFuzzer, AddressSanitizer), tests/fuzz:
#   scripts/fuzz.sh TARGET SECONDS     TARGET: deserialize_state | call_sequences
# Runs from the committed seeds (tests/fuzz/corpus/TARGET, read only) with a working corpus
# in tests/fuzz/target/corpus/TARGET; a crash fails with the input in tests/fuzz/artifacts/.
# Installs cargo-fuzz if it is missing. Uses the nightly toolchain where rustup has one, and
# otherwise the stable one with RUSTC_BOOTSTRAP=1 (cargo fuzz needs -Z flags; stable rustup
# toolchains ship the sanitizer runtimes).
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: scripts/fuzz.sh TARGET SECONDS}
seconds=${2:?usage: scripts/fuzz.sh TARGET SECONDS}
if ! cargo fuzz --version >/dev/null 2>&1; then
    cargo install --quiet --locked cargo-fuzz --version 0.13.2
fi
toolchain=()
if rustup toolchain list 2>/dev/null | grep -q '^nightly'; then
    toolchain=(+nightly)
else
    export RUSTC_BOOTSTRAP=1
fi
work=tests/fuzz/target/corpus/$target
mkdir -p "$work"
log=tests/fuzz/target/$target.log
status=0
cargo "${toolchain[@]}" fuzz run --fuzz-dir tests/fuzz -O "$target" "$work" \
    "tests/fuzz/corpus/$target" -- -max_total_time="$seconds" -print_final_stats=1 \
    >"$log" 2>&1 || status=$?
# The figures (executions, executions per second, coverage) and any finding.
grep -E '^(#[0-9]+ +DONE|stat::|Done |==[0-9]+==|SUMMARY|artifact_prefix|Test unit written)' "$log" || true
if [ "$status" -ne 0 ]; then
    tail -n 60 "$log"
    echo "fuzz target $target failed (exit $status); the full log is $log" >&2
fi
exit "$status"
