#!/usr/bin/env bash
# Builds the release libraries and assembles the two FMUs of the workspace:
#   build/WheelsetHunting.fmu  (fmus/wheelset)      the wheelset of the paper
#   build/BogieFrame.fmu       (fmus/bogie_frame)   the bogie frame for two wheelsets
# each with modelDescription.xml, binaries/linux64/<modelIdentifier>.so, documentation/index.html.
set -euo pipefail
cd "$(dirname "$0")/.."

# bogie-reference: the monolithic bogie that the co-simulation tests compare against.
# --lib: the two FMU libraries (fmus/*) and the shared rlib; --bins: model-description, bogie-reference.
cargo build --release --quiet --workspace --lib --bins

package() {
    local model_identifier=$1 library=$2
    local stage=build/fmu-$model_identifier
    rm -rf "$stage" "build/$model_identifier.fmu"
    mkdir -p "$stage/binaries/linux64" "$stage/documentation"
    # The description and the documentation come from the binary's own variable table.
    ./target/release/model-description "$model_identifier" > "$stage/modelDescription.xml"
    ./target/release/model-description "$model_identifier" html > "$stage/documentation/index.html"
    cp "target/release/$library" "$stage/binaries/linux64/$model_identifier.so"
    strip --strip-debug "$stage/binaries/linux64/$model_identifier.so" 2>/dev/null || true
    # A zip with '/' separators and modelDescription.xml at the root (Python's zipfile: no
    # dependency on the zip program).
    (cd "$stage" && python3 -m zipfile -c "../$model_identifier.fmu" modelDescription.xml binaries documentation)
    echo "built build/$model_identifier.fmu"
}

package WheelsetHunting libwheelset_hunting_fmu.so
package BogieFrame libbogie_frame_fmu.so
