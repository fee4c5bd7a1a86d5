#!/usr/bin/env bash
# The cross toolchains for the win64 and aarch64-linux binaries in the .fmu files, and the
# emulators their tests run under (wine, qemu-user): Debian packages and rustup targets,
# installed when missing. Fails, saying what is missing, when they cannot be installed.
set -euo pipefail
packages=()
command -v x86_64-w64-mingw32-gcc-posix >/dev/null || packages+=(gcc-mingw-w64-x86-64-posix)
command -v aarch64-linux-gnu-gcc >/dev/null || packages+=(gcc-aarch64-linux-gnu)
command -v qemu-aarch64 >/dev/null || packages+=(qemu-user)
command -v wine >/dev/null || packages+=(wine64 wine)
if [ ${#packages[@]} -gt 0 ]; then
    sudo=$([ "$(id -u)" = 0 ] || echo sudo)
    install() { $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${packages[@]}"; }
    if ! { install || { $sudo apt-get update -qq && install; }; } >/tmp/setup_cross.log 2>&1; then
        echo "setup_cross.sh: cannot install the Debian packages ${packages[*]}" \
             "(see /tmp/setup_cross.log); the win64 and aarch64-linux binaries need them" >&2
        exit 1
    fi
fi
installed=$(rustup target list --installed)
for target in x86_64-pc-windows-gnu aarch64-unknown-linux-gnu; do
    grep -qx "$target" <<<"$installed" || rustup target add "$target" >/dev/null
done
