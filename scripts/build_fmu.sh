#!/usr/bin/env bash
# Builds the release libraries and assembles the five FMUs of the workspace, in two editions:
#   build/WheelsetHunting.fmu  (fmus/wheelset)      the wheelset of the paper       FMI 2.0
#   build/BogieFrame.fmu       (fmus/bogie_frame)   the bogie frame for two wheelsets
#   build/BogieHunting.fmu     (fmus/bogie_hunting) the whole bogie as one unit
#   build/CarBody.fmu          (fmus/carbody)       the carbody on two bogie frames
#   build/VehicleHunting.fmu   (fmus/vehicle)       the whole vehicle as one unit
#   build/fmi3/*.fmu           the same five                                        FMI 3.0
# FMI 2.0: modelDescription.xml, model.png (its icon), documentation/index.html and the binaries
#   binaries/linux64/<modelIdentifier>.so
#   binaries/win64/<modelIdentifier>.dll          (MinGW, statically linked: imports system DLLs only)
#   binaries/aarch64-linux/<modelIdentifier>.so   (the FMI 3.0 platform name, which FMI 2.0.4 adopts)
# FMI 3.0: the same binaries under x86_64-linux, x86_64-windows and aarch64-linux, the FMI 3.0
# modelDescription.xml, and terminalsAndIcons/ (terminalsAndIcons.xml, icon.png).
# Every .fmu also carries documentation/licenses/: our LICENSE and the third-party notices of
# the crates its binaries link (licenses/third-party.html, made by scripts/licenses.sh).
# The two cross builds need scripts/setup_cross.sh (scripts/test.sh runs it); without their
# linkers the .fmu files carry linux64 alone, and the script says so.
#
# Reproducible: the same commit gives the same bytes in any folder. The descriptions' date
# and every zip entry's time are the commit's (SOURCE_DATE_EPOCH, if set, wins), entries are
# in sorted order with fixed permissions, and the Windows DLL's time stamp is the commit's.
# build/SHA256SUMS lists each .fmu's digest.
#
# FMUS="WheelsetHunting ..." builds only those (all five by default).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${SOURCE_DATE_EPOCH:-}" ]; then
    SOURCE_DATE_EPOCH=$(git log -1 --format=%ct 2>/dev/null || echo 315532800)
fi
export SOURCE_DATE_EPOCH
target_dir=${CARGO_TARGET_DIR:-target}
# modelIdentifier and crate of each FMU to build.
declare -A CRATES=([WheelsetHunting]=wheelset_hunting_fmu [BogieFrame]=bogie_frame_fmu
    [BogieHunting]=bogie_hunting_fmu [CarBody]=carbody_fmu [VehicleHunting]=vehicle_hunting_fmu)
read -r -a models <<<"${FMUS:-WheelsetHunting BogieFrame BogieHunting CarBody VehicleHunting}"
packages=()
for model_identifier in "${models[@]}"; do
    [ -n "${CRATES[$model_identifier]:-}" ] || { echo "unknown FMU $model_identifier" >&2; exit 2; }
    packages+=(-p "${CRATES[$model_identifier]}")
done

# shellcheck source=scripts/rustflags.sh
. scripts/rustflags.sh
# bogie-reference: the monolithic bogie that the co-simulation tests compare against.
# --lib: the two FMU libraries (fmus/*) and the shared rlib; --bins: model-description, bogie-reference.
cargo build --release --quiet --workspace --lib --bins

export CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc-posix
export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc
# platform folder, Rust target ("-": the host build above), library file pattern (%s: the
# crate's name), strip tool
PLATFORMS=(
    "linux64 - lib%s.so strip"
    "win64 x86_64-pc-windows-gnu %s.dll x86_64-w64-mingw32-strip"
    "aarch64-linux aarch64-unknown-linux-gnu lib%s.so aarch64-linux-gnu-strip"
)
built=()
for platform in "${PLATFORMS[@]}"; do
    read -r folder target _ strip <<<"$platform"
    if [ "$target" = - ]; then
        built+=("$platform")
        continue
    fi
    if command -v "$strip" >/dev/null && rustup target list --installed | grep -qx "$target"; then
        flags=$CARGO_ENCODED_RUSTFLAGS
        if [ "$folder" = win64 ]; then
            # GNU ld stamps the link time into a PE image (its header and export directory)
            # unless told not to.
            flags+=$'\x1f''-Clink-arg=-Wl,--no-insert-timestamp'
        fi
        # Cross-crate LTO (Cargo.toml leaves it off for the tests' sake): without it the
        # Windows DLL keeps std's unused code and imports ProcessPrng from
        # bcryptprimitives.dll, which wine 8 lacks.
        CARGO_ENCODED_RUSTFLAGS=$flags CARGO_PROFILE_RELEASE_LTO=thin \
            cargo build --release --quiet --target "$target" "${packages[@]}"
        built+=("$platform")
    else
        echo "note: no $folder binaries (run scripts/setup_cross.sh for the $target toolchain)"
    fi
done

# The platform folder of each binary in each edition: FMI 2.0 names x86-64 linux64 and win64,
# FMI 3.0 names every platform by its tuple.
folder_in() {
    local edition=$1 folder=$2
    if [ "$edition" = 3 ]; then
        case $folder in
            linux64) echo x86_64-linux ;;
            win64) echo x86_64-windows ;;
            *) echo "$folder" ;;
        esac
    else
        echo "$folder"
    fi
}

# package EDITION MODEL: build/MODEL.fmu (FMI 2.0) or build/fmi3/MODEL.fmu (FMI 3.0), both
# with the same binaries (each library exports the functions of both standards).
package() {
    local edition=$1 model_identifier=$2
    local stage=build/fmu$edition-$model_identifier out=build/$model_identifier.fmu
    [ "$edition" = 3 ] && out=build/fmi3/$model_identifier.fmu
    rm -rf "$stage" "$out"
    mkdir -p "$stage/documentation" "$(dirname "$out")"
    # The descriptions and the documentation come from the binary's own variable table.
    local files=(modelDescription.xml binaries documentation)
    mkdir -p "$stage/documentation/licenses"
    cp LICENSE "$stage/documentation/licenses/LICENSE.txt"
    cp licenses/third-party.html "$stage/documentation/licenses/third-party.html"
    if [ "$edition" = 3 ]; then
        mkdir -p "$stage/terminalsAndIcons"
        "$target_dir"/release/model-description "$model_identifier" fmi3 > "$stage/modelDescription.xml"
        "$target_dir"/release/model-description "$model_identifier" terminals > "$stage/terminalsAndIcons/terminalsAndIcons.xml"
        "$target_dir"/release/model-description "$model_identifier" png > "$stage/terminalsAndIcons/icon.png"
        files+=(terminalsAndIcons)
    else
        "$target_dir"/release/model-description "$model_identifier" > "$stage/modelDescription.xml"
        "$target_dir"/release/model-description "$model_identifier" png > "$stage/model.png"
        files+=(model.png)
    fi
    "$target_dir"/release/model-description "$model_identifier" html > "$stage/documentation/index.html"
    local folder
    for folder in "${folders[@]}"; do
        mkdir -p "$stage/binaries/$(folder_in "$edition" "$folder")"
        cp build/binaries/"$folder"/"$model_identifier".* "$stage/binaries/$(folder_in "$edition" "$folder")/"
    done
    # A zip with '/' separators and modelDescription.xml at the root (Python's zipfile: no
    # dependency on the zip program, which walks each folder in sorted order), every entry
    # stamped with the commit's time and with fixed permissions.
    local archive
    archive=$(realpath -m "$out")
    find "$stage" -type d -exec chmod 755 {} + -o -type f -exec chmod 644 {} +
    find "$stage" -exec touch -h -d "@$SOURCE_DATE_EPOCH" {} +
    (cd "$stage" && python3 -m zipfile -c "$archive" "${files[@]}")
    echo "built $out"
}

# Each library, stripped once (strip stamps the time into a PE file, so both editions take
# this one copy): build/binaries/<FMI 2.0 folder>/<modelIdentifier>.<so|dll>.
rm -rf build/binaries
folders=()
strip_library() {
    local from=$1 folder=$2 model_identifier=$3 strip=$4
    mkdir -p "build/binaries/$folder"
    local to=build/binaries/$folder/$model_identifier.${from##*.}
    cp "$from" "$to"
    "$strip" --strip-debug "$to"
    if [ "${to##*.}" = dll ]; then
        # strip stamps the time of day into the PE file header (TimeDateStamp, 8 bytes into
        # the header that the 32-bit offset at 0x3c points to): the commit's time instead.
        python3 - "$to" "$SOURCE_DATE_EPOCH" <<'PY'
import struct, sys
path, stamp = sys.argv[1], int(sys.argv[2])
with open(path, "r+b") as f:
    f.seek(0x3C)
    (header,) = struct.unpack("<I", f.read(4))
    f.seek(header)
    assert f.read(4) == b"PE\0\0", f"{path} is not a PE file"
    f.seek(header + 8)
    f.write(struct.pack("<I", stamp))
PY
    fi
}
for platform in "${built[@]}"; do
    read -r folder target pattern strip <<<"$platform"
    folders+=("$folder")
    for model_identifier in "${models[@]}"; do
        crate=${CRATES[$model_identifier]}
        # shellcheck disable=SC2059
        local_dir=$target_dir/$target/release
        [ "$target" = - ] && local_dir=$target_dir/release
        strip_library "$local_dir/$(printf "$pattern" "$crate")" "$folder" \
            "$model_identifier" "$strip"
    done
done

for edition in 2 3; do
    for model_identifier in "${models[@]}"; do
        package "$edition" "$model_identifier"
    done
done

# The digests, for a user to check that a .fmu is the one built from a commit, and the commit
# ("-modified" when the tree had changes).
(cd build && sha256sum ./*.fmu fmi3/*.fmu | sed 's| \./| |' > SHA256SUMS && cat SHA256SUMS)
if commit=$(git rev-parse HEAD 2>/dev/null); then
    [ -z "$(git status --porcelain)" ] || commit+=-modified
    echo "$commit" > build/COMMIT
fi
