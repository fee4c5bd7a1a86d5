"""Where things are in this checkout (the package is installed editable from it)."""

from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
WHEELSET_FMU = REPO / "build" / "WheelsetHunting.fmu"
FRAME_FMU = REPO / "build" / "BogieFrame.fmu"
REFERENCE_BINARY = REPO / "target" / "release" / "bogie-reference"
"""The monolithic bogie in Rust (src/bin/bogie-reference.rs), built by
`cargo build --release --bin bogie-reference`."""
OUT = REPO / "out"
