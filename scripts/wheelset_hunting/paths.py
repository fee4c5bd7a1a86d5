"""Where things are in this checkout (the package is installed editable from it)."""

from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
WHEELSET_FMU = REPO / "build" / "WheelsetHunting.fmu"
FRAME_FMU = REPO / "build" / "BogieFrame.fmu"
FMI3_WHEELSET_FMU = REPO / "build" / "fmi3" / "WheelsetHunting.fmu"
FMI3_FRAME_FMU = REPO / "build" / "fmi3" / "BogieFrame.fmu"
"""The FMI 3.0 edition of the same two FMUs (same binaries), built by scripts/build_fmu.sh."""
REFERENCE_BINARY = REPO / "target" / "release" / "bogie-reference"
"""The monolithic bogie in Rust (src/bin/bogie-reference.rs), built by
`cargo build --release --bin bogie-reference`."""
OUT = REPO / "out"
