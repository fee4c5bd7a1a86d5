#!/usr/bin/env bash
# scripts/release.sh VERSION: the release of a clean commit. It checks that the tree is clean,
# that VERSION is the workspace version and has a CHANGELOG.md entry, runs every test (the
# README's test command), builds every .fmu again from a fresh target directory, checks that
# each carries all three platforms and its notices, and copies them to dist/VERSION/:
#   fmi2/*.fmu, fmi3/*.fmu, SHA256SUMS, LICENSE, third-party.html, CHANGELOG.md
set -euo pipefail
cd "$(dirname "$0")/.."
version=${1:?usage: scripts/release.sh VERSION}
fail() { echo "release: $*" >&2; exit 1; }

[ -z "$(git status --porcelain)" ] || fail "the tree is not clean (git status)"
workspace=$(cargo metadata --format-version 1 --no-deps |
    python3 -c 'import json, sys; print({p["name"]: p["version"] for p in json.load(sys.stdin)["packages"]}["wheelset_hunting"])')
[ "$workspace" = "$version" ] || fail "Cargo.toml's workspace version is $workspace, not $version"
grep -q "^## \[$version\]" CHANGELOG.md || fail "CHANGELOG.md has no entry '## [$version]'"

scripts/test.sh
# The released files come from a fresh target directory: one that has built the libraries
# under other settings before can give a Windows DLL with other bytes (seen once, not yet
# explained), so a release is built the way anyone checking it would build it.
rm -rf target/release-build
CARGO_TARGET_DIR=target/release-build scripts/build_fmu.sh

dist=dist/$version
rm -rf "$dist"
mkdir -p "$dist/fmi2" "$dist/fmi3"
.venv/bin/python -m wheelset_hunting.release build/*.fmu build/fmi3/*.fmu ||
    fail "the notices, the license or the version of a .fmu are incomplete (above)"
check_platforms() {
    local fmu=$1 listing platform
    shift
    listing=$(python3 -m zipfile -l "$fmu")
    for platform in "$@"; do
        grep -q "binaries/$platform/" <<<"$listing" || fail "$fmu lacks binaries/$platform"
    done
}
for fmu in build/*.fmu; do check_platforms "$fmu" linux64 win64 aarch64-linux; done
for fmu in build/fmi3/*.fmu; do check_platforms "$fmu" x86_64-linux x86_64-windows aarch64-linux; done
cp build/*.fmu "$dist/fmi2/"
cp build/fmi3/*.fmu "$dist/fmi3/"
cp LICENSE licenses/third-party.html CHANGELOG.md "$dist/"
(cd "$dist" && sha256sum fmi2/*.fmu fmi3/*.fmu > SHA256SUMS && cat SHA256SUMS)
echo "released $version in $dist"
