"""Where things are in this checkout (the package is installed editable from it)."""

from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
WHEELSET_FMU = REPO / "build" / "WheelsetHunting.fmu"
FRAME_FMU = REPO / "build" / "BogieFrame.fmu"
MONOLITHIC_FMU = REPO / "build" / "BogieHunting.fmu"
"""The monolithic bogie as an FMU: the model of `bogie-reference` (below)."""
CARBODY_FMU = REPO / "build" / "CarBody.fmu"
"""The carbody on the secondary suspensions of two bogie frames."""
VEHICLE_FMU = REPO / "build" / "VehicleHunting.fmu"
"""The whole vehicle (carbody, two bogies, four wheelsets) as one unit."""
FMI3_BUILD = REPO / "build" / "fmi3"
"""The FMI 3.0 edition of the same two FMUs (same file names, same binaries), built by
scripts/build_fmu.sh."""
FMI3_WHEELSET_FMU = FMI3_BUILD / WHEELSET_FMU.name
FMI3_FRAME_FMU = FMI3_BUILD / FRAME_FMU.name
FMI3_CARBODY_FMU = FMI3_BUILD / CARBODY_FMU.name
FMI3_VEHICLE_FMU = FMI3_BUILD / VEHICLE_FMU.name
REFERENCE_BINARY = REPO / "target" / "release" / "bogie-reference"
"""The monolithic bogie in Rust (src/bin/bogie-reference.rs), built by
`cargo build --release --bin bogie-reference`."""
OUT = REPO / "out"
