#!/usr/bin/env bash
# Builds the release libraries and assembles the two FMUs of the workspace:
#   build/WheelsetHunting.fmu  (fmus/wheelset)      the wheelset of the paper
#   build/BogieFrame.fmu       (fmus/bogie_frame)   the bogie frame for two wheelsets
# each with modelDescription.xml, model.png (its icon), documentation/index.html and the binaries
#   binaries/linux64/<modelIdentifier>.so
#   binaries/win64/<modelIdentifier>.dll          (MinGW, statically linked: imports system DLLs only)
#   binaries/aarch64-linux/<modelIdentifier>.so   (the FMI 3.0 platform name, which FMI 2.0.4 adopts)
# The two cross builds need scripts/setup_cross.sh (scripts/test.sh runs it); without their
# linkers the .fmu files carry linux64 alone, and the script says so.
set -euo pipefail
cd "$(dirname "$0")/.."

# bogie-reference: the monolithic bogie that the co-simulation tests compare against.
# --lib: the two FMU libraries (fmus/*) and the shared rlib; --bins: model-description, bogie-reference.
cargo build --release --quiet --workspace --lib --bins

export CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc-posix
export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc
# platform folder, Rust target, library file pattern (%s: the crate's name), strip tool
PLATFORMS=(
    "win64 x86_64-pc-windows-gnu %s.dll x86_64-w64-mingw32-strip"
    "aarch64-linux aarch64-unknown-linux-gnu lib%s.so aarch64-linux-gnu-strip"
)
cross=()
for platform in "${PLATFORMS[@]}"; do
    read -r folder target _ strip <<<"$platform"
    if command -v "$strip" >/dev/null && rustup target list --installed | grep -qx "$target"; then
        cargo build --release --quiet --target "$target" -p wheelset_hunting_fmu -p bogie_frame_fmu
        cross+=("$platform")
    else
        echo "note: no $folder binaries (run scripts/setup_cross.sh for the $target toolchain)"
    fi
done

package() {
    local model_identifier=$1 library=$2
    local stage=build/fmu-$model_identifier
    rm -rf "$stage" "build/$model_identifier.fmu"
    mkdir -p "$stage/binaries/linux64" "$stage/documentation"
    # The description and the documentation come from the binary's own variable table.
    ./target/release/model-description "$model_identifier" > "$stage/modelDescription.xml"
    ./target/release/model-description "$model_identifier" html > "$stage/documentation/index.html"
    ./target/release/model-description "$model_identifier" png > "$stage/model.png"
    cp "target/release/$library" "$stage/binaries/linux64/$model_identifier.so"
    strip --strip-debug "$stage/binaries/linux64/$model_identifier.so" 2>/dev/null || true
    local crate=${library#lib}
    crate=${crate%.so}
    for platform in "${cross[@]}"; do
        read -r folder target pattern strip <<<"$platform"
        local file
        # shellcheck disable=SC2059
        file=$(printf "$pattern" "$crate")
        mkdir -p "$stage/binaries/$folder"
        cp "target/$target/release/$file" "$stage/binaries/$folder/$model_identifier.${file##*.}"
        "$strip" --strip-debug "$stage/binaries/$folder/$model_identifier.${file##*.}"
    done
    # A zip with '/' separators and modelDescription.xml at the root (Python's zipfile: no
    # dependency on the zip program).
    (cd "$stage" && python3 -m zipfile -c "../$model_identifier.fmu" modelDescription.xml model.png binaries documentation)
    echo "built build/$model_identifier.fmu"
}

package WheelsetHunting libwheelset_hunting_fmu.so
package BogieFrame libbogie_frame_fmu.so
