# Sourced by scripts/test.sh and scripts/build_fmu.sh: the compiler flags of every build whose
# libraries go into a .fmu, so that the tests' build and the packaged one are the same build.
# The registry's sources are named where Cargo keeps them, and their panic messages would
# carry this machine's CARGO_HOME: they are remapped to /cargo/registry/src. (Our own sources
# are passed by relative paths.) A build without these flags compiles everything again.
registry=$(realpath -m "${CARGO_HOME:-$HOME/.cargo}/registry/src")
export CARGO_ENCODED_RUSTFLAGS="--remap-path-prefix=$registry=/cargo/registry/src"
unset registry
