#!/usr/bin/env bash
# Regenerates licenses/third-party.html, the notices of the crates linked into the FMU
# libraries, from Cargo.lock with cargo-about (about.toml: its allow-list and settings;
# licenses/about.hbs: the page). Run it after any change of the dependencies:
# tests/python/test_release.py fails while the notices miss a linked crate.
set -euo pipefail
cd "$(dirname "$0")/.."
CARGO_ABOUT_VERSION=0.9.3
if ! cargo about --version 2>/dev/null | grep -q "$CARGO_ABOUT_VERSION"; then
    cargo install --locked cargo-about --version "$CARGO_ABOUT_VERSION" --features cli
fi
cargo about generate --workspace --fail -o licenses/third-party.html licenses/about.hbs
echo "wrote licenses/third-party.html"
