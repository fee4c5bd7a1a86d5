"""The Python tools as one installed package: nothing finds its modules by editing the import
path, and the bogie's defaults come from the frame FMU, not from a copy in Python."""

import subprocess
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

from wheelset_hunting import bogie_cosim, bogie_ssp, coupling, topology
from wheelset_hunting.paths import REFERENCE_BINARY, REPO

NEEDLE = "sys" + ".path"  # spelled apart so that this file does not contain it


def test_no_file_edits_the_import_path():
    """Scripts and tests import the installed package: no file under scripts/ or
    tests/python mentions the interpreter's import path."""
    offenders = [str(path.relative_to(REPO))
                 for folder in ("scripts", "tests/python")
                 for path in sorted((REPO / folder).rglob("*"))
                 if path.is_file() and "__pycache__" not in path.parts
                 and NEEDLE in path.read_text(errors="replace")]
    assert offenders == []


def test_the_package_is_installed_from_this_checkout():
    import wheelset_hunting

    assert wheelset_hunting.__file__.startswith(str(REPO / "scripts" / "wheelset_hunting"))


def frame_start_values(frame_fmu):
    """The frame FMU's parameter start values, read from its modelDescription.xml here
    (xml.etree, not fmpy)."""
    with zipfile.ZipFile(frame_fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    return {v.get("name"): float(v.find("Real").get("start"))
            for v in root.iter("ScalarVariable") if v.get("causality") == "parameter"}


def test_frame_defaults_of_the_bogie_masters_are_the_fmu_start_values(frame_fmu):
    """The frame parameters the masters, the reference runs and the .ssp use are the frame
    FMU's start values, every one of them except the initial states."""
    starts = frame_start_values(frame_fmu)
    used = bogie_cosim.frame_parameters(frame_fmu=frame_fmu)
    initial_states = {f"{name}0" for name in topology.FRAME_STATES}
    assert set(used) == set(starts) - initial_states
    assert used == {name: starts[name] for name in used}
    assert used["mass"] > 0 and used["a"] > 0, "read, not defaulted to 0"
    assert bogie_ssp.parameter_sets(frame_fmu=frame_fmu)[topology.FRAME] == used
    # An override changes only its own value.
    assert bogie_cosim.frame_parameters({"cx2": 2e5}, frame_fmu) == {**used, "cx2": 2e5}
    # The generic master's frame gets no start values: it runs on the FMU's defaults too.
    assert coupling.bogie_units(frame_fmu=frame_fmu)[topology.FRAME].start_values == {}


def test_the_reference_binary_defaults_are_the_frame_fmu_start_values():
    """bogie-reference run without frame arguments (FrameParams::default()) repeats the run
    with the frame FMU's start values passed explicitly, as the masters pass them."""
    assert REFERENCE_BINARY.exists(), "build it: cargo build --release --bin bogie-reference"

    def run(*extra):
        text = subprocess.run([str(REFERENCE_BINARY), "t_end=1.0", "dt=0.01", "v=30.0",
                               "front_y0=0.005", *extra], check=True, capture_output=True,
                              text=True).stdout
        return np.genfromtxt(text.splitlines(), delimiter=",", names=True, deletechars="")

    explicit = [f"frame.{k}={x!r}" for k, x in bogie_cosim.frame_parameters().items()]
    implicit, given = run(), run(*explicit)
    for name in ("front.y", "rear.y", "frame.y", "frame.psi"):
        np.testing.assert_array_equal(implicit[name], given[name], err_msg=name)
    # Not vacuous: another frame moves differently.
    other = run("frame.cy2=40000.0")
    assert np.abs(other["frame.y"] - given["frame.y"]).max() > 1e-6


def test_topology_connects_every_frame_port_once():
    """12 connections, each wheelset input and frame input driven exactly once."""
    links = topology.connections()
    assert len(links) == 12
    targets = [(c.target, c.input) for c in links]
    assert len(set(targets)) == 12
    for side in topology.SIDES:
        assert {(side, name) for name in topology.wheelset_inputs()} <= set(targets)
        assert {(topology.FRAME, name) for name in topology.frame_reactions_at(side)} <= set(targets)


@pytest.mark.parametrize("text, expected", [
    ("frame.front_y", ("frame", "front_y")), ("front.frame_force_y", ("front", "frame_force_y"))])
def test_a_connection_parses_from_dotted_names(text, expected):
    link = topology.Connection.parse(text, "x.y")
    assert (link.source, link.output) == expected
