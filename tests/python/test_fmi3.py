"""The FMI 3.0 edition (build/fmi3/*.fmu) as fmpy, lxml, Pillow, a C compiler and ctypes see
it: validation, the same results as the FMI 2.0 edition bit for bit (the two editions share
their binaries), the terminals and the icon, the header against the standard's, directional
and adjoint derivatives, the refusal of an instance of the other standard, and FMU states."""

import ctypes
import io
import re
import subprocess
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import fmi2Error as FMI2_ERROR
from fmpy.fmi3 import FMU3Slave
from fmpy.fmi3 import fmi3Error as FMI3_ERROR
from fmpy.validation import validate_fmu
from lxml import etree
from PIL import Image

from wheelset_hunting.fmi_standard import standard_functions
from wheelset_hunting.paths import (CARBODY_FMU, FMI3_CARBODY_FMU, FMI3_FRAME_FMU,
                                    FMI3_VEHICLE_FMU, FMI3_WHEELSET_FMU, FRAME_FMU, REPO,
                                    VEHICLE_FMU, WHEELSET_FMU)

FMPY = Path(fmpy.__file__).parent
EDITIONS = {  # model identifier: (FMI 2.0 edition, FMI 3.0 edition)
    "WheelsetHunting": (WHEELSET_FMU, FMI3_WHEELSET_FMU),
    "BogieFrame": (FRAME_FMU, FMI3_FRAME_FMU),
    "CarBody": (CARBODY_FMU, FMI3_CARBODY_FMU),
    "VehicleHunting": (VEHICLE_FMU, FMI3_VEHICLE_FMU),
}
MODELS = sorted(EDITIONS)
WITHOUT_TERMINALS = {"VehicleHunting"}
"""The vehicle as one unit connects to no other FMU: no terminals (and no empty Terminals
element, which the schema refuses)."""


def fmi3_path(model):
    path = EDITIONS[model][1]
    assert path.exists(), f"{path} is missing: run scripts/build_fmu.sh first"
    return path


def read(fmu, name):
    with zipfile.ZipFile(fmu) as z:
        return z.read(name)


def variables(fmu):
    """name: causality, from the FMU's modelDescription.xml."""
    return {v.name: v.causality for v in fmpy.read_model_description(str(fmu)).modelVariables}


@pytest.fixture(scope="module")
def unpacked3(tmp_path_factory):
    """Each FMI 3.0 .fmu extracted once, by model identifier."""
    folders = {}
    for model in MODELS:
        folder = tmp_path_factory.mktemp(f"fmi3-{model}")
        with zipfile.ZipFile(fmi3_path(model)) as z:
            z.extractall(folder)
        folders[model] = folder
    return folders


# -- 1. validation --------------------------------------------------------------------------

@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validates_the_fmi3_fmu(model):
    description = fmpy.read_model_description(str(fmi3_path(model)))
    assert description.fmiVersion == "3.0"
    assert validate_fmu(str(fmi3_path(model))) == []


# -- 2. the same results as the FMI 2.0 edition ---------------------------------------------

def assert_bit_identical(fmi2_result, fmi3_result):
    assert fmi2_result.dtype.names == fmi3_result.dtype.names
    assert len(fmi2_result) == len(fmi3_result)
    for name in fmi2_result.dtype.names:
        assert fmi2_result[name].tobytes() == fmi3_result[name].tobytes(), \
            (name, np.max(np.abs(fmi2_result[name] - fmi3_result[name])))


def test_co_simulation_default_experiment_is_bit_identical_to_fmi2():
    experiment = fmpy.read_model_description(str(FMI3_WHEELSET_FMU)).defaultExperiment
    step = float(experiment.stepSize)
    runs = [fmpy.simulate_fmu(str(fmu), output_interval=step, output=["y", "psi", "E_diss"])
            for fmu in EDITIONS["WheelsetHunting"]]
    assert runs[1]["time"][-1] == float(experiment.stopTime) == 20.0
    assert len(runs[1]) == 20001
    assert np.max(np.abs(runs[1]["y"])) > 1e-3, "a motion, not a rest"
    assert_bit_identical(*runs)


def test_model_exchange_is_bit_identical_to_fmi2():
    runs = [fmpy.simulate_fmu(str(fmu), fmi_type="ModelExchange", solver="CVode", stop_time=2.0,
                              output=["y", "psi", "Fy"])
            for fmu in EDITIONS["WheelsetHunting"]]
    assert runs[1]["time"][-1] == 2.0
    assert np.max(np.abs(runs[1]["y"])) > 1e-3
    assert_bit_identical(*runs)


def test_frame_with_inputs_is_bit_identical_to_fmi2():
    t = np.linspace(0.0, 3.0, 301)
    signals = np.zeros(len(t), dtype=[("time", float), ("front_force_y", float),
                                       ("front_moment_z", float), ("rear_force_y", float),
                                       ("rear_moment_z", float)])
    signals["time"] = t
    signals["front_force_y"] = 2e3 * np.sin(2 * np.pi * 1.5 * t)
    signals["front_moment_z"] = 400.0 * np.sin(2 * np.pi * 0.8 * t)
    signals["rear_force_y"] = -1e3 * np.sin(2 * np.pi * 2.2 * t)
    signals["rear_moment_z"] = 300.0 * t
    runs = [fmpy.simulate_fmu(str(fmu), stop_time=3.0, output_interval=1e-3, input=signals)
            for fmu in EDITIONS["BogieFrame"]]
    assert runs[1]["time"][-1] == 3.0
    assert np.max(np.abs(runs[1]["y"])) > 1e-4 and np.max(np.abs(runs[1]["psi"])) > 1e-4, \
        "the inputs move the frame"
    assert_bit_identical(*runs)


def test_carbody_with_inputs_is_bit_identical_to_fmi2():
    t = np.linspace(0.0, 3.0, 301)
    names = ("front_frame_y", "front_frame_yd", "rear_frame_y", "rear_frame_psi")
    signals = np.zeros(len(t), dtype=[("time", float)] + [(n, float) for n in names])
    signals["time"] = t
    signals["front_frame_y"] = 2e-3 * np.sin(2 * np.pi * 0.7 * t)
    signals["front_frame_yd"] = 2e-3 * 2 * np.pi * 0.7 * np.cos(2 * np.pi * 0.7 * t)
    signals["rear_frame_y"] = -1e-3 * np.sin(2 * np.pi * 1.1 * t)
    signals["rear_frame_psi"] = 5e-4 * t
    runs = [fmpy.simulate_fmu(str(fmu), stop_time=3.0, output_interval=1e-3, input=signals,
                              output=["y", "psi", "phi", "front_frame_force_y"])
            for fmu in EDITIONS["CarBody"]]
    assert runs[1]["time"][-1] == 3.0
    assert np.max(np.abs(runs[1]["y"])) > 1e-4 and np.max(np.abs(runs[1]["phi"])) > 1e-5, \
        "the inputs move the carbody"
    assert_bit_identical(*runs)


# -- 3. terminals ---------------------------------------------------------------------------

def terminals(fmu):
    """The parsed terminalsAndIcons.xml: {terminal name: (element, {memberName: variableName})}."""
    root = etree.fromstring(read(fmu, "terminalsAndIcons/terminalsAndIcons.xml"))
    return {t.get("name"): (t, {m.get("memberName"): m.get("variableName")
                                for m in t.iter("TerminalMemberVariable")})
            for t in root.iter("Terminal")}


@pytest.mark.parametrize("model", MODELS)
def test_terminals_validate_against_the_schema(model):
    xsd = FMPY / "schema" / "fmi3" / "fmi3TerminalsAndIcons.xsd"
    schema = etree.XMLSchema(etree.parse(str(xsd)))
    document = etree.fromstring(read(fmi3_path(model), "terminalsAndIcons/terminalsAndIcons.xml"))
    assert schema.validate(document), schema.error_log
    names = variables(fmi3_path(model))
    members = [m.get("variableName") for m in document.iter("TerminalMemberVariable")]
    if model in WITHOUT_TERMINALS:
        assert document.find("Terminals") is None and not members
        return
    assert members, "terminals with members"
    assert [name for name in members if name not in names] == []


OPPOSITE = {"input": "output", "output": "input"}


@pytest.mark.parametrize("side", ["front", "rear"])
def test_wheelset_frame_terminal_plugs_into_each_frame_terminal(side):
    wheelset = terminals(FMI3_WHEELSET_FMU)["frame"]
    frame = terminals(FMI3_FRAME_FMU)[side]
    wheelset_causality, frame_causality = variables(FMI3_WHEELSET_FMU), variables(FMI3_FRAME_FMU)
    for attribute in ("terminalKind", "matchingRule"):
        assert wheelset[0].get(attribute) == frame[0].get(attribute), attribute
    assert set(wheelset[1]) == set(frame[1]) and len(wheelset[1]) == 6
    for member, name in wheelset[1].items():
        mine, theirs = wheelset_causality[name], frame_causality[frame[1][member]]
        assert mine in OPPOSITE and theirs == OPPOSITE[mine], (member, name, mine, theirs)


@pytest.mark.parametrize("side", ["front", "rear"])
def test_each_carbody_terminal_plugs_into_the_frame_carbody_terminal(side):
    carbody = terminals(FMI3_CARBODY_FMU)[side]
    frame = terminals(FMI3_FRAME_FMU)["carbody"]
    carbody_causality, frame_causality = variables(FMI3_CARBODY_FMU), variables(FMI3_FRAME_FMU)
    for attribute in ("terminalKind", "matchingRule"):
        assert carbody[0].get(attribute) == frame[0].get(attribute), attribute
    assert set(carbody[1]) == set(frame[1]) and len(carbody[1]) == 8
    for member, name in carbody[1].items():
        mine, theirs = carbody_causality[name], frame_causality[frame[1][member]]
        assert mine in OPPOSITE and theirs == OPPOSITE[mine], (member, name, mine, theirs)


def test_wheelset_track_terminal_holds_the_track_inputs():
    track = terminals(FMI3_WHEELSET_FMU)["track"][1]
    assert set(track.values()) == {"track_y", "track_yd"}
    causality = variables(FMI3_WHEELSET_FMU)
    assert {causality[name] for name in track.values()} == {"input"}


# -- 4. icon --------------------------------------------------------------------------------

@pytest.mark.parametrize("model", MODELS)
def test_icon_is_the_fmi2_editions_picture(model):
    fmi2, fmi3 = EDITIONS[model]
    with zipfile.ZipFile(fmi3) as z:
        assert "model.png" not in z.namelist()
        icon = z.read("terminalsAndIcons/icon.png")
    picture = Image.open(io.BytesIO(icon))
    assert picture.format == "PNG"
    picture.load()
    assert picture.width >= 100 and picture.height >= 100, picture.size
    assert icon == read(fmi2, "model.png")


# -- 5. binaries ----------------------------------------------------------------------------

PLATFORMS = {"x86_64-linux": ("linux64", "so"), "x86_64-windows": ("win64", "dll"),
             "aarch64-linux": ("aarch64-linux", "so")}


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("platform", sorted(PLATFORMS))
def test_binaries_are_the_fmi2_editions(model, platform):
    folder, extension = PLATFORMS[platform]
    fmi2, fmi3 = EDITIONS[model]
    binary = read(fmi3, f"binaries/{platform}/{model}.{extension}")
    reference = read(fmi2, f"binaries/{folder}/{model}.{extension}")
    assert len(binary) > 100_000 and len(binary) == len(reference)
    differing = np.flatnonzero(np.frombuffer(binary, np.uint8)
                               != np.frombuffer(reference, np.uint8))
    assert differing.size == 0, \
        f"{differing.size} bytes differ, at offsets {differing[:8].tolist()}"


# -- 6. the header --------------------------------------------------------------------------

HEADER = REPO / "include" / "wheelset_hunting_fmi3.h"


def compile_header(include_dir, tmp_path):
    source = tmp_path / "both.c"
    source.write_text('#include "fmi3Functions.h"\n#include "wheelset_hunting_fmi3.h"\n')
    return subprocess.run(["cc", "-std=c11", "-Wall", "-Werror", "-fsyntax-only",
                           "-I", str(include_dir), "-I", str(FMPY / "c-code"), str(source)],
                          capture_output=True, text=True)


def test_header_agrees_with_the_standards_declarations(tmp_path):
    run = compile_header(HEADER.parent, tmp_path)
    assert run.returncode == 0, run.stderr
    standard = standard_functions(3)
    assert len(standard) == 75
    ours = re.findall(r"^[A-Za-z_][\w ]*?\**\b(fmi3\w+)\(", HEADER.read_text(), re.M)
    assert len(ours) == len(set(ours))
    assert set(ours) == standard


def test_a_wrong_declaration_in_the_header_does_not_compile(tmp_path):
    text = HEADER.read_text()
    declaration = re.search(r"fmi3Status fmi3DoStep\(.*?\);", text, re.S).group(0)
    assert declaration.count("fmi3Float64 communicationStepSize") == 1
    broken = text.replace(declaration, declaration.replace(
        "fmi3Float64 communicationStepSize", "fmi3Float32 communicationStepSize"))
    folder = tmp_path / "include"
    folder.mkdir()
    (folder / HEADER.name).write_text(broken)
    run = compile_header(folder, tmp_path)
    assert run.returncode != 0
    assert "conflicting types for" in run.stderr and "fmi3DoStep" in run.stderr, run.stderr


# -- 7. directional and adjoint derivatives --------------------------------------------------

UNKNOWNS = ["frame_force_y", "frame_moment_z", "Fy", "Fx", "y"]
KNOWNS = ["frame_y", "frame_yd", "frame_psi", "frame_psid"]
POINTS = {
    # The default experiment's start: frame at rest, y = 5 mm, no stroke rate.
    "default": {},
    # A moving frame, each damper stroking away from centre (stroke and its rate of one
    # sign), where the nonlinear term of eq. (4) acts with its factor 1 + eps.
    "moving frame": {"frame_y": 1e-3, "frame_yd": -0.02, "frame_psi": 5e-4, "frame_psid": 0.01},
}


def slave(folder, name="w", **instantiate):
    description = fmpy.read_model_description(str(folder))
    fmu = FMU3Slave(guid=description.guid, unzipDirectory=str(folder),
                    modelIdentifier=description.coSimulation.modelIdentifier, instanceName=name)
    fmu.instantiate(**instantiate)
    refs = {v.name: v.valueReference for v in description.modelVariables}
    return fmu, refs, description


@pytest.mark.parametrize("point", sorted(POINTS))
def test_directional_and_adjoint_derivatives_agree_with_finite_differences(unpacked3, point):
    fmu, refs, description = slave(unpacked3["WheelsetHunting"])
    fmu.enterInitializationMode(tolerance=1e-8, startTime=0.0)
    fmu.exitInitializationMode()  # with eventModeUsed false, this enters Step Mode
    inputs = {name: POINTS[point].get(name, 0.0) for name in KNOWNS}
    fmu.setFloat64([refs[n] for n in inputs], list(inputs.values()))
    unknowns, knowns = [refs[n] for n in UNKNOWNS], [refs[n] for n in KNOWNS]
    directional = np.column_stack([
        fmu.getDirectionalDerivative(unknowns, knowns, np.eye(len(knowns))[j])
        for j in range(len(knowns))])
    # Column i of the adjoint matrix is J^T e_i (fmpy sizes the sensitivity by the unknowns
    # unless told; the adjoint's is by the knowns).
    adjoint = np.column_stack([
        fmu.getAdjointDerivative(unknowns, knowns, np.eye(len(unknowns))[i],
                                 nSensitivity=len(knowns))
        for i in range(len(unknowns))])
    assert directional.shape == (len(UNKNOWNS), len(KNOWNS)) == adjoint.shape[::-1]
    np.testing.assert_allclose(adjoint, directional.T, rtol=1e-12, atol=0)

    # Central differences: the outputs depend on the inputs directly, with no step between.
    # At the default point the stroke rate of the lateral dampers is 0, where eq. (4) has a
    # kink in its second derivative: the central difference there is c + a*|x|^alpha*h, off
    # by about 3.5e3*h relative, hence the small h.
    h = 1e-9
    differences = np.zeros_like(directional)
    for j, name in enumerate(KNOWNS):
        values = []
        for sign in (1.0, -1.0):
            fmu.setFloat64([refs[name]], [inputs[name] + sign * h])
            values.append(np.array(fmu.getFloat64(unknowns)))
        fmu.setFloat64([refs[name]], [inputs[name]])
        differences[:, j] = (values[0] - values[1]) / (2 * h)
    fmu.terminate()
    fmu.freeInstance()
    error = np.abs(differences - directional) / np.where(directional == 0, 1, abs(directional))
    print(f"{point}: J =", directional, "relative error of the finite differences =", error,
          sep="\n")
    np.testing.assert_allclose(differences, directional, rtol=1e-5, atol=0)

    # Nonzero only where the modelDescription declares a dependency; at the moving point,
    # every declared one is nonzero.
    declared = {output.variable.name: {d.name for d in output.dependencies or []}
                for output in description.outputs}
    pattern = np.array([[known in declared[unknown] for known in KNOWNS]
                        for unknown in UNKNOWNS])
    assert np.all(directional[~pattern] == 0.0)
    assert not pattern[UNKNOWNS.index("y")].any(), "a state: no direct feedthrough"
    if point == "moving frame":
        assert np.all(directional[pattern] != 0.0)
    assert np.count_nonzero(directional) >= 6


# -- 8. an instance of one standard is refused by the other's functions -----------------------

LOG_MESSAGE = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p,
                               ctypes.c_char_p)
VARIADIC_LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int,
                                   ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p)


class Library:
    """The FMI 3.0 edition's shared library through ctypes, with the prototypes of the calls
    these tests make in both standards."""

    def __init__(self, folder, model):
        from fmpy.fmi2 import fmi2CallbackFunctions

        C = ctypes
        self.dll = C.CDLL(str(folder / "binaries" / "x86_64-linux" / f"{model}.so"))
        self.folder = folder
        self.callbacks = []
        self.guid = fmpy.read_model_description(str(EDITIONS[model][0])).guid
        description = fmpy.read_model_description(str(folder))
        self.token = description.guid  # fmpy's name for the instantiationToken
        self.refs = {v.name: v.valueReference for v in description.modelVariables}
        p, b, d, i, u = C.c_void_p, C.c_bool, C.c_double, C.c_int, C.c_uint
        prototypes = {
            "fmi2Instantiate": (p, [C.c_char_p, i, C.c_char_p, C.c_char_p,
                                    C.POINTER(fmi2CallbackFunctions), i, i]),
            "fmi2SetupExperiment": (i, [p, i, d, d, i, d]),
            "fmi2EnterInitializationMode": (i, [p]), "fmi2ExitInitializationMode": (i, [p]),
            "fmi2DoStep": (i, [p, d, d, i]),
            "fmi2GetReal": (i, [p, C.POINTER(u), C.c_size_t, C.POINTER(d)]),
            "fmi2Terminate": (i, [p]), "fmi2Reset": (i, [p]), "fmi2FreeInstance": (None, [p]),
            "fmi3InstantiateCoSimulation": (p, [C.c_char_p, C.c_char_p, C.c_char_p, b, b, b, b,
                                                C.POINTER(u), C.c_size_t, p, LOG_MESSAGE, p]),
            "fmi3EnterInitializationMode": (i, [p, b, d, d, b, d]),
            "fmi3ExitInitializationMode": (i, [p]),
            "fmi3DoStep": (i, [p, d, d, b, C.POINTER(b), C.POINTER(b), C.POINTER(b),
                               C.POINTER(d)]),
            "fmi3GetFloat64": (i, [p, C.POINTER(u), C.c_size_t, C.POINTER(d), C.c_size_t]),
            "fmi3Terminate": (i, [p]), "fmi3Reset": (i, [p]), "fmi3FreeInstance": (None, [p]),
        }
        for name, (restype, argtypes) in prototypes.items():
            function = getattr(self.dll, name)
            function.restype, function.argtypes = restype, argtypes

    def __getattr__(self, name):
        return getattr(self.dll, name)

    # -- FMI 2.0 ---------------------------------------------------------------------------
    def instantiate2(self, messages):
        from fmpy import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)

        # The FMI 2.0 logger is variadic and this FMU calls it with the format "%s" and one
        # string. On x86-64 System V (the only platform these tests load) that string comes
        # in the register of a sixth fixed pointer argument. (fmpy.logging.addLoggerProxy
        # would format it in C, but keeps the Python logger in one global for the whole
        # process, which fmpy's own default callbacks use too.)
        def logger(env, instance, status, category, message, argument):
            messages.append((status, argument.decode() if message == b"%s" else None))

        thunk = VARIADIC_LOGGER(logger)
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = ctypes.cast(thunk, fmi2CallbackLoggerTYPE)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.callbacks.append((callbacks, thunk))  # alive as long as an instance may call them
        return self.fmi2Instantiate(b"fmi2", 1, self.guid.encode(),
                                    (self.folder / "resources").as_uri().encode(),
                                    ctypes.byref(callbacks), 0, 0)

    def get2(self, instance, name):
        value = ctypes.c_double()
        status = self.fmi2GetReal(instance, ctypes.byref(ctypes.c_uint(self.refs[name])), 1,
                                  ctypes.byref(value))
        return status, value.value

    # -- FMI 3.0 ---------------------------------------------------------------------------
    def instantiate3(self, messages, token=None, event_mode_used=False, logging_on=False):
        def log_message(env, status, category, message):
            messages.append((status, message.decode()))

        callback = LOG_MESSAGE(log_message)
        self.callbacks.append(callback)
        return self.fmi3InstantiateCoSimulation(
            b"fmi3", (token or self.token).encode(), str(self.folder / "resources").encode(),
            False, logging_on, event_mode_used, False, None, 0, None, callback, None)

    def do_step3(self, instance, t, h):
        flags = [ctypes.c_bool() for _ in range(3)]
        last = ctypes.c_double()
        return self.fmi3DoStep(instance, t, h, True, *[ctypes.byref(f) for f in flags],
                               ctypes.byref(last))

    def get3(self, instance, name):
        value = ctypes.c_double()
        status = self.fmi3GetFloat64(instance, ctypes.byref(ctypes.c_uint(self.refs[name])), 1,
                                     ctypes.byref(value), 1)
        return status, value.value


@pytest.fixture(scope="module")
def library(unpacked3):
    return Library(unpacked3["WheelsetHunting"], "WheelsetHunting")


def test_the_guid_is_the_instantiation_token(library):
    assert library.guid == library.token and library.token.startswith("{")


FMI3_CALLS = ["fmi3EnterInitializationMode", "fmi3ExitInitializationMode", "fmi3DoStep",
              "fmi3GetFloat64", "fmi3Terminate", "fmi3Reset"]
FMI2_CALLS = ["fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode",
              "fmi2DoStep", "fmi2GetReal", "fmi2Terminate", "fmi2Reset"]


def fmi3_calls(library, instance):
    """Statuses of the FMI3_CALLS on `instance`."""
    return [library.fmi3EnterInitializationMode(instance, False, 0.0, 0.0, False, 0.0),
            library.fmi3ExitInitializationMode(instance),
            library.do_step3(instance, 0.0, 1e-3),
            library.get3(instance, "y")[0],
            library.fmi3Terminate(instance),
            library.fmi3Reset(instance)]


def fmi2_calls(library, instance):
    """Statuses of the FMI2_CALLS on `instance`."""
    return [library.fmi2SetupExperiment(instance, 0, 0.0, 0.0, 0, 0.0),
            library.fmi2EnterInitializationMode(instance),
            library.fmi2ExitInitializationMode(instance),
            library.fmi2DoStep(instance, 0.0, 1e-3, 1),
            library.get2(instance, "y")[0],
            library.fmi2Terminate(instance),
            library.fmi2Reset(instance)]


def test_fmi3_functions_refuse_an_fmi2_instance(library):
    messages = []
    instance = library.instantiate2(messages)
    assert instance
    assert fmi3_calls(library, instance) == [FMI3_ERROR] * len(FMI3_CALLS)
    # FMI 2.0, 2.1.3: on fmi2Error the FMU has called the logger (with the reason).
    assert [status for status, _ in messages] == [FMI2_ERROR] * len(FMI3_CALLS), messages
    assert all(text and text.startswith(f"{name}: ") and "Fmi2 API" in text
               for name, (_, text) in zip(FMI3_CALLS, messages)), messages
    print(messages[0][1])
    # The instance is untouched: it runs through FMI 2.0 as a fresh one, refused FMI 3.0
    # calls in the middle of the run included.
    assert library.fmi2SetupExperiment(instance, 1, 1e-8, 0.0, 0, 0.0) == 0
    assert library.fmi2EnterInitializationMode(instance) == 0
    assert library.fmi2ExitInitializationMode(instance) == 0
    for i in range(10):
        assert library.fmi2DoStep(instance, i * 1e-2, 1e-2, 1) == 0
        if i == 4:  # and once more in the middle of the run
            assert library.do_step3(instance, 0.05, 1e-2) == FMI3_ERROR
    status, y = library.get2(instance, "y")
    assert status == 0 and y == run_through(library, 2), "as a run without the refused calls"
    assert library.fmi2Terminate(instance) == 0
    library.fmi2FreeInstance(instance)


def test_fmi2_functions_refuse_an_fmi3_instance(library):
    messages = []
    instance = library.instantiate3(messages)
    assert instance
    assert fmi2_calls(library, instance) == [FMI2_ERROR] * len(FMI2_CALLS)
    # With loggingOn false FMI 3.0 has the FMU not call logMessage; this one still reports
    # errors (as the Reference FMUs do): only what it reports is checked.
    assert all(status == FMI3_ERROR for status, _ in messages), messages
    assert all(text.split(":")[0] in FMI2_CALLS and "Fmi3 API" in text for _, text in messages)
    print(messages[0][1])
    assert library.fmi3EnterInitializationMode(instance, True, 1e-8, 0.0, False, 0.0) == 0
    assert library.fmi3ExitInitializationMode(instance) == 0
    for i in range(10):
        assert library.do_step3(instance, i * 1e-2, 1e-2) == 0
        if i == 4:
            assert library.fmi2DoStep(instance, 0.05, 1e-2, 1) == FMI2_ERROR
    status, y = library.get3(instance, "y")
    assert status == 0 and y == run_through(library, 3), "as a run without the refused calls"
    assert library.fmi3Terminate(instance) == 0
    library.fmi3FreeInstance(instance)


def run_through(library, standard, steps=10, h=1e-2):
    """y after `steps` steps of the default case through one standard's functions."""
    messages = []
    if standard == 2:
        instance = library.instantiate2(messages)
        assert library.fmi2SetupExperiment(instance, 1, 1e-8, 0.0, 0, 0.0) == 0
        assert library.fmi2EnterInitializationMode(instance) == 0
        assert library.fmi2ExitInitializationMode(instance) == 0
        assert [library.fmi2DoStep(instance, i * h, h, 1) for i in range(steps)] == [0] * steps
        y = library.get2(instance, "y")[1]
        library.fmi2Terminate(instance)
        library.fmi2FreeInstance(instance)
    else:
        instance = library.instantiate3(messages)
        assert library.fmi3EnterInitializationMode(instance, True, 1e-8, 0.0, False, 0.0) == 0
        assert library.fmi3ExitInitializationMode(instance) == 0
        assert [library.do_step3(instance, i * h, h) for i in range(steps)] == [0] * steps
        y = library.get3(instance, "y")[1]
        library.fmi3Terminate(instance)
        library.fmi3FreeInstance(instance)
    assert messages == []
    return y


def test_both_standards_step_alike_through_ctypes(library):
    y = run_through(library, 2)
    assert y == run_through(library, 3) and y != 0.005, "moved from y0, alike"


def test_instantiation_with_event_mode_is_refused(library):
    messages = []
    assert not library.instantiate3(messages, event_mode_used=True, logging_on=True)
    assert messages and "hasEventMode" in " ".join(m for _, m in messages), messages
    print(messages)


def test_instantiation_with_a_wrong_token_is_refused(library):
    messages = []
    wrong = "{00000000-1111-2222-3333-444444444444}"
    assert not library.instantiate3(messages, token=wrong, logging_on=True)
    text = " ".join(m for _, m in messages)
    assert wrong in text, messages
    print(messages)


# -- 9. FMU state ---------------------------------------------------------------------------

def test_fmu_state_round_trip_repeats_the_run(unpacked3):
    fmu, refs, _ = slave(unpacked3["WheelsetHunting"])
    fmu.enterInitializationMode(tolerance=1e-8, startTime=0.0)
    fmu.exitInitializationMode()
    h, n = 1e-2, 100
    observed = [refs["y"], refs["psi"], refs["E_diss"]]

    def one_second(start):
        values = []
        for i in range(n):
            fmu.doStep(currentCommunicationPoint=start + i * h, communicationStepSize=h)
            values.append(fmu.getFloat64(observed))
        return np.array(values)

    for i in range(n):
        fmu.doStep(currentCommunicationPoint=i * h, communicationStepSize=h)
    saved = fmu.getFMUState()
    data = fmu.serializeFMUState(saved)
    fmu.freeFMUState(saved)
    at_save = fmu.getFloat64(observed)
    first = one_second(n * h)
    assert abs(first[-1][0] - at_save[0]) > 1e-4, "the second second moves"
    restored = fmu.deserializeFMUState(data)
    fmu.setFMUState(restored)
    fmu.freeFMUState(restored)
    assert fmu.getFloat64(observed) == at_save
    again = one_second(n * h)
    assert again.tobytes() == first.tobytes()
    fmu.terminate()
    fmu.freeInstance()
