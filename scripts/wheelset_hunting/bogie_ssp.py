"""The bogie as an SSP 1.0 file (System Structure and Parameterization): two instances of the
wheelset FMU (`front` at +a, `rear` at -a) and the bogie-frame FMU (`frame`), connected as in
`topology`, with the start values bound in the SSD; and two masters that run it.

The archive (default out/bogie/bogie.ssp):

    SystemStructure.ssd            the system: components, connectors, 12 connections,
                                   parameter bindings (inline ssv:ParameterSet, or
                                   resources/<component>.ssv with --ssv files)
    resources/WheelsetHunting.fmu  used by `front` and `rear`
    resources/BogieFrame.fmu       used by `frame`

Connections (frame motion at each wheelset in, reactions out):

    frame.front_y, _yd, _psi, _psid -> front.frame_y, _yd, _psi, _psid   (and rear_* -> rear)
    front.frame_force_y -> frame.front_force_y, front.frame_moment_z -> frame.front_moment_z
    rear.frame_force_y  -> frame.rear_force_y,  rear.frame_moment_z  -> frame.rear_moment_z

Bound values: the wheelsets' speed `v` (an *input*: both libcosim and fmpy set it like a
parameter, before initialisation, and nothing overwrites it since it is not connected),
`y0` of each wheelset (the FMU's default is 5 mm: the rear one is bound to 0 explicitly) and
the frame's parameters (the frame FMU's start values, bogie_cosim.frame_parameters). The names in a parameter set are the FMU's
variable names (no prefix), as libcosim reads them.

Masters (both Jacobi with inputs held over the step, both unlike bogie_cosim's "jacobi" in
one point: they read the outputs right after the steps, before the new inputs are set, so the
reactions that the frame gets (direct feedthrough of frame_y, ...) carry the frame motion of
the start of the step; bogie_cosim's "jacobi-outputs-first" is its master in that order):
- run_libcosim: libcosim (libcosimpy) loads the .ssp itself (fixed-step algorithm).
- run_fmpy_ssp: fmpy.ssp.simulation.simulate_ssp. It ignores the SSD's parameter bindings
  (read here and passed as its `parameter_set`) and starts every connector at 0, so the frame
  gets no reaction over the first step.

"""

from __future__ import annotations

import tempfile
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from wheelset_hunting import bogie_cosim, topology, units as checked
from wheelset_hunting.cli.common import checked_number
from wheelset_hunting.coupling import BOGIE_SPEED, SAME_TIME
from wheelset_hunting.errors import FmuRefused, UsageError
from wheelset_hunting.fmu import INTEGER_TYPES
from wheelset_hunting.laws import PAPER_Y0
from wheelset_hunting.paths import FRAME_FMU as DEFAULT_FRAME
from wheelset_hunting.paths import OUT
from wheelset_hunting.paths import WHEELSET_FMU as DEFAULT_WHEELSET

DEFAULT_SSP = OUT / "bogie" / "bogie.ssp"

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
# libcosim (boost property_tree) matches the literal prefixes ssd:, ssc:, ssv:, osp:, so the
# file must use exactly these.
for _prefix, _uri in NS.items():
    ET.register_namespace(_prefix, _uri)

FMU_TYPE = "application/x-fmu-sharedlibrary"
# Outputs observed by the masters (fmpy's simulate_ssp records connectors only).
WHEELSET_OBSERVED = ["y", "psi"]
FRAME_OUTPUTS = ([n for side in topology.SIDES for n in topology.frame_motion_at(side)]
                 + list(topology.FRAME_STATES) + ["E_diss"])
FRAME_INPUTS = [n for side in topology.SIDES for n in topology.frame_reactions_at(side)]
NANOSECONDS = 1_000_000_000
MASTERS = "libcosim and fmpy's simulate_ssp"
"""The masters of an .ssp: both load FMI 2.0 FMUs only (libcosimpy crashes on FMI 3.0)."""


def _q(prefix, tag):
    return f"{{{NS[prefix]}}}{tag}"


def _sub(parent, prefix, tag, **attrib):
    return ET.SubElement(parent, _q(prefix, tag), {k: str(v) for k, v in attrib.items()})


def _fmt(value):
    return repr(float(value))


def connections(with_frame=True) -> list[topology.Connection]:
    """The connections of the bogie (`topology`): 12, none without the frame."""
    return topology.connections() if with_frame else []


def parameter_sets(v=BOGIE_SPEED, front_y0=PAPER_Y0, rear_y0=0.0, wheelset=None, frame=None,
                   frame_fmu=DEFAULT_FRAME):
    """{component: {name: value}} of the values bound in the SSD."""
    common = dict(wheelset or {}, v=v)
    return {
        "front": dict(common, y0=front_y0),
        "rear": dict(common, y0=rear_y0),
        topology.FRAME: bogie_cosim.frame_parameters(frame, frame_fmu),
    }


def _parameter_set_element(parent, name, values, integers=frozenset()):
    """<ssv:ParameterSet> under parent (an inline ssd:ParameterValues, or None for a .ssv);
    the names in `integers` as ssv:Integer (a master sets an Integer variable only from an
    Integer value), the others as ssv:Real."""
    attrib = {"version": "1.0", "name": name}
    pset = (ET.Element(_q("ssv", "ParameterSet"), attrib) if parent is None
            else _sub(parent, "ssv", "ParameterSet", **attrib))
    params = _sub(pset, "ssv", "Parameters")
    for pname, value in values.items():
        p = _sub(params, "ssv", "Parameter", name=pname)
        if pname in integers:
            if float(value) != int(value):
                raise ValueError(f"{name}.{pname} is an Integer variable, got {value!r}")
            _sub(p, "ssv", "Integer", value=int(value))
        else:
            _sub(p, "ssv", "Real", value=_fmt(value))
    return pset


def _xml_bytes(root):
    ET.indent(root)
    return ET.tostring(root, encoding="UTF-8", xml_declaration=True)


@dataclass
class SspSystem:
    """What an SSD states: its components (the FMU in the archive and the connectors, each
    (name, kind)), their connections and the values bound to each component."""

    name: str
    description: str
    components: dict[str, tuple[str, list[tuple[str, str]]]]
    connections: list[topology.Connection]
    sets: dict[str, dict]
    integers: dict[str, set[str]] = field(default_factory=dict)
    """{component: names of its Integer variables} (`integer_variables`)."""


OMS_NS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
"""OMSimulator's annotation namespace: its command line picks the system's type from the
annotation of the SSD's system (a fixed-step master: a weakly coupled, co-simulation system)
and refuses an .ssp without one. SSP does not require it; other tools skip it."""
ET.register_namespace("oms", OMS_NS)


def ssd_bytes(system: SspSystem, step: float, t_end: float, ssv: str = "inline"):
    """The SystemStructure.ssd (bytes) of `system` and the .ssv files {archive path: bytes}
    it refers to (ssv="files"; "inline": the values inside the SSD)."""
    root = ET.Element(_q("ssd", "SystemStructureDescription"),
                      {"version": "1.0", "name": system.name,
                       "generationTool": "wheelset_hunting"})
    element = _sub(root, "ssd", "System", name=system.name.lower(),
                   description=system.description)
    elements = _sub(element, "ssd", "Elements")
    ssv_files = {}
    for name, (source, connectors) in system.components.items():
        comp = _sub(elements, "ssd", "Component", name=name, type=FMU_TYPE, source=source)
        conns = _sub(comp, "ssd", "Connectors")
        for cname, kind in connectors:
            c = _sub(conns, "ssd", "Connector", name=cname, kind=kind)
            _sub(c, "ssc", "Real")
        bindings = _sub(comp, "ssd", "ParameterBindings")
        integers = system.integers.get(name, frozenset())
        if ssv == "inline":
            binding = _sub(bindings, "ssd", "ParameterBinding")
            _parameter_set_element(_sub(binding, "ssd", "ParameterValues"), name,
                                   system.sets[name], integers)
        elif ssv == "files":
            path = f"resources/{name}.ssv"
            _sub(bindings, "ssd", "ParameterBinding", type="application/x-ssp-parameter-set",
                 source=path)
            ssv_files[path] = _xml_bytes(_parameter_set_element(None, name, system.sets[name],
                                                                integers))
        else:
            raise ValueError(f"ssv must be 'inline' or 'files', not {ssv!r}")
    if system.connections:
        links = _sub(element, "ssd", "Connections")
        for c in system.connections:
            _sub(links, "ssd", "Connection", startElement=c.source, startConnector=c.output,
                 endElement=c.target, endConnector=c.input)
    oms = _sub(_sub(element, "ssd", "Annotations"), "ssc", "Annotation", type="org.openmodelica")
    info = ET.SubElement(ET.SubElement(oms, f"{{{OMS_NS}}}Annotations"),
                         f"{{{OMS_NS}}}SimulationInformation")
    ET.SubElement(info, f"{{{OMS_NS}}}FixedStepMaster",
                  {"description": "oms-ma", "stepSize": _fmt(step)})
    experiment = _sub(root, "ssd", "DefaultExperiment", startTime="0.0", stopTime=_fmt(t_end))
    # libcosim's fixed-step algorithm and its step; other tools skip the annotation.
    annotation = _sub(_sub(experiment, "ssd", "Annotations"), "ssc", "Annotation",
                      type="com.opensimulationplatform")
    _sub(_sub(annotation, "osp", "Algorithm"), "osp", "FixedStepAlgorithm",
         baseStepSize=_fmt(step))
    return _xml_bytes(root), ssv_files


def write_archive(path, ssd: bytes, ssv_files: dict, fmus: dict[str, Path]):
    """The .ssp at `path`: the SSD, its .ssv files and the FMUs {archive path: file}."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        for source, fmu in fmus.items():
            z.write(fmu, source)
        for name, data in ssv_files.items():
            z.writestr(name, data)
    return path


def system_structure(step=1e-3, t_end=2.0, with_frame=True, ssv="inline", integers=None,
                     **values):
    """The bogie's SystemStructure.ssd (bytes) and the .ssv files {archive path: bytes} it
    refers to. `integers`: {component: names of its Integer variables} (`integer_variables`)."""
    # fmpy's simulate_ssp fails on an input connector left unconnected: none without a frame.
    wheelset_connectors = ([(n, "input") for n in topology.wheelset_inputs() if with_frame]
                           + [(n, "output")
                              for n in topology.wheelset_reactions() + WHEELSET_OBSERVED])
    components = {side: ("resources/WheelsetHunting.fmu", wheelset_connectors)
                  for side in topology.SIDES}
    if with_frame:
        components[topology.FRAME] = ("resources/BogieFrame.fmu",
                                      [(n, "input") for n in FRAME_INPUTS]
                                      + [(n, "output") for n in FRAME_OUTPUTS])
    system = SspSystem("Bogie", "Two wheelsets (front at +a, rear at -a) on a bogie frame",
                       components, connections(with_frame), parameter_sets(**values),
                       integers or {})
    return ssd_bytes(system, step, t_end, ssv)


def fmu_variables(wheelset_fmu, frame_fmu) -> dict[str, dict]:
    """{component: {name: variable}} of the FMUs the bogie is built from (no frame if
    `frame_fmu` is None), each modelDescription read once."""
    from fmpy import read_model_description

    fmus = topology.fmu_files(wheelset_fmu, frame_fmu)
    if frame_fmu is None:
        del fmus[topology.FRAME]
    described = {comp: read_model_description(str(fmu), validate=False)
                 for comp, fmu in fmus.items()}
    return {comp: {v.name: v for v in md.modelVariables} for comp, md in described.items()}


def integer_variables(variables) -> dict[str, set[str]]:
    """{component: names of its Integer (and Enumeration) variables}, of `fmu_variables`."""
    return {comp: {name for name, v in vs.items() if v.type in INTEGER_TYPES}
            for comp, vs in variables.items()}


def check_against_fmus(variables, sets):
    """Raises UsageError unless every connector and every bound name is a variable of its FMU
    (`variables`: `fmu_variables`) with a fitting causality: libcosim only logs a warning for
    a binding it cannot apply ("SSP parameter set front: ... No such variable") and runs on."""
    causality = {comp: {name: v.causality for name, v in vs.items()}
                 for comp, vs in variables.items()}
    problems = []
    for comp, values in sets.items():
        for name in values if comp in causality else ():
            if causality[comp].get(name) not in ("parameter", "input"):
                problems.append(f"{comp}.{name} bound but is {causality[comp].get(name)}")
    for c in connections(topology.FRAME in causality):
        if causality[c.source].get(c.output) != "output":
            problems.append(f"{c.source}.{c.output} starts a connection but is "
                            f"{causality[c.source].get(c.output)}")
        if causality[c.target].get(c.input) != "input":
            problems.append(f"{c.target}.{c.input} ends a connection but is "
                            f"{causality[c.target].get(c.input)}")
    for comp in causality:
        for name in WHEELSET_OBSERVED if comp != topology.FRAME else FRAME_OUTPUTS:
            if causality[comp].get(name) != "output":
                problems.append(f"{comp}.{name} observed but is {causality[comp].get(name)}")
    if problems:
        raise UsageError("the SSD does not fit the FMUs: " + "; ".join(problems))


def write_ssp(path=DEFAULT_SSP, wheelset_fmu=DEFAULT_WHEELSET, frame_fmu=DEFAULT_FRAME,
              v=BOGIE_SPEED, front_y0=PAPER_Y0, step=1e-3, t_end=2.0, rear_y0=0.0,
              wheelset=None, frame=None, ssv="inline"):
    """Writes the bogie .ssp; returns its path. frame_fmu=None: the two wheelsets alone, no
    connections (their frame inputs keep their start values 0)."""
    path = Path(path)
    checked_number(step, "the step", positive=True)
    checked_number(t_end, "the end time", positive=True)
    fmus = topology.fmu_files(wheelset_fmu, frame_fmu or DEFAULT_FRAME)
    for name, fmu in fmus.items():
        checked.description(fmu, name, master=MASTERS)
    values = dict(v=v, front_y0=front_y0, rear_y0=rear_y0, wheelset=wheelset, frame=frame,
                  frame_fmu=frame_fmu or DEFAULT_FRAME)
    variables = fmu_variables(wheelset_fmu, frame_fmu)
    sets = parameter_sets(**values)
    check_against_fmus(variables, sets)
    # libcosim aborts the whole process when an FMU refuses a bound value: the FMUs say
    # first, each on an instance of its own.
    checked.probe({name: checked.Unit(fmu, sets[name]) for name, fmu in fmus.items()
                   if name in variables}, connections(frame_fmu is not None))
    ssd, ssv_files = system_structure(step=step, t_end=t_end, with_frame=frame_fmu is not None,
                                      ssv=ssv, integers=integer_variables(variables), **values)
    archived = {"resources/WheelsetHunting.fmu": wheelset_fmu}
    if frame_fmu is not None:
        archived["resources/BogieFrame.fmu"] = frame_fmu
    return write_archive(path, ssd, ssv_files, archived)


# ---------------------------------------------------------------------------------------------
# What the schema cannot check: the .ssp against its FMUs, before a master gets it


def _ssp_error(ssp_path, text):
    return UsageError(f"{ssp_path}: {text}")


def _open_ssd(ssp_path):
    """The parsed SystemStructure.ssd and the archive's file names, or a UsageError saying
    why the file is not an .ssp."""
    ssp_path = Path(ssp_path)
    if not ssp_path.is_file():
        raise _ssp_error(ssp_path, "does not exist")
    if not zipfile.is_zipfile(ssp_path):
        raise _ssp_error(ssp_path, "is not an .ssp (not a zip archive)")
    with zipfile.ZipFile(ssp_path) as z:
        names = set(z.namelist())
        if "SystemStructure.ssd" not in names:
            raise _ssp_error(ssp_path, "is not an .ssp (no SystemStructure.ssd in it)")
        text = z.read("SystemStructure.ssd")
    try:
        return ET.fromstring(text), names
    except ET.ParseError as error:
        raise _ssp_error(ssp_path,
                         f"SystemStructure.ssd is not well-formed XML ({error})") from None


def _bound_values(ssp_path, comp, names) -> dict:
    """{name: value} of a component's parameter bindings, inline or from an .ssv in the
    archive."""
    values = {}
    for binding in comp.iter(_q("ssd", "ParameterBinding")):
        source = binding.get("source")
        if source is None:
            sets = binding.iter(_q("ssv", "ParameterSet"))
        else:
            if source not in names:
                raise _ssp_error(ssp_path, f"{comp.get('name')}'s parameter binding {source} is "
                                 "not in the archive")
            with zipfile.ZipFile(ssp_path) as z:
                try:
                    sets = [ET.fromstring(z.read(source))]
                except ET.ParseError as error:
                    raise _ssp_error(ssp_path, f"{source} is not well-formed XML ({error})") \
                        from None
        for pset in sets:
            for p in pset.iter(_q("ssv", "Parameter")):
                typed = [(child.tag, child.get("value")) for child in p]
                if len(typed) != 1 or typed[0][0] not in (_q("ssv", "Real"), _q("ssv", "Integer")):
                    raise _ssp_error(ssp_path, f"{comp.get('name')}.{p.get('name')} is bound "
                                     "to neither one Real nor one Integer value")
                tag, value = typed[0]
                number = int if tag == _q("ssv", "Integer") else float
                try:
                    values[p.get("name")] = number(value)
                except (TypeError, ValueError):
                    raise _ssp_error(ssp_path, f"{comp.get('name')}.{p.get('name')} is bound to "
                                     f"{value!r}, not a number") from None
    return values


def check_ssp(ssp_path, t_end=None, step=None):
    """Raises UsageError (or FmuRefused, the FMU's own reason) unless the .ssp can run: a zip
    with a well-formed SSD whose every component's FMU is in the archive and an FMI 2.0 FMU
    for this machine, every connector a variable of its FMU of the connector's kind and unit,
    every connection between declared connectors of components (output to input, same
    unit), every bound value inside its FMU's declared range and accepted by an instance of
    the FMU, and the end time and step (the SSD's default experiment, or those given)
    finite and > 0. The masters abort or fail obscurely on any of these."""
    root, names = _open_ssd(ssp_path)
    units, connectors = {}, {}
    with tempfile.TemporaryDirectory() as tmp:
        for comp in root.iter(_q("ssd", "Component")):
            name, source = comp.get("name"), comp.get("source")
            if source not in names:
                raise _ssp_error(ssp_path, f"component {name}'s FMU {source} is not in the archive")
            with zipfile.ZipFile(ssp_path) as z:
                fmu = Path(z.extract(source, tmp))
            md = checked.description(fmu, f"{Path(ssp_path).name}: {name} ({source})",
                                     master=MASTERS)
            variables = {v.name: v for v in md.modelVariables}
            connectors[name] = {}
            for c in comp.iter(_q("ssd", "Connector")):
                cname, kind = c.get("name"), c.get("kind")
                variable = variables.get(cname)
                if variable is None:
                    raise _ssp_error(ssp_path, f"connector {name}.{cname}: {md.modelName} has "
                                     "no such variable")
                if variable.causality != kind:
                    raise _ssp_error(ssp_path, f"connector {name}.{cname} is of kind {kind}, "
                                     f"the variable is {checked.article(variable.causality)}")
                declared = [t.get("unit") for t in c if t.get("unit")]
                if declared and variable.unit and declared[0] != variable.unit:
                    raise _ssp_error(ssp_path, f"connector {name}.{cname} is in {declared[0]}, "
                                     f"the variable in {variable.unit}")
                connectors[name][cname] = kind
            units[name] = checked.Unit(fmu, _bound_values(ssp_path, comp, names))
        links = []
        for c in root.iter(_q("ssd", "Connection")):
            ends = ((c.get("startElement"), c.get("startConnector")),
                    (c.get("endElement"), c.get("endConnector")))
            for element, connector in ends:
                if connector not in connectors.get(element, {}):
                    raise _ssp_error(ssp_path, f"a connection names {element}.{connector}, "
                                     "which is no connector of a component")
            links.append(topology.Connection(*ends[0], *ends[1]))
        try:
            checked.probe(units, links)
        except (UsageError, FmuRefused) as error:
            raise type(error)(f"{ssp_path}: {error}") from None
    experiment = root.find(_q("ssd", "DefaultExperiment"))
    fixed = root.find(f".//{_q('osp', 'FixedStepAlgorithm')}")
    if t_end is None and experiment is not None and experiment.get("stopTime"):
        t_end = experiment.get("stopTime")
    if step is None and fixed is not None:
        step = fixed.get("baseStepSize")
    for value, what in ((t_end, "the end time"), (step, "the step")):
        if value is not None:
            try:
                value = float(value)
            except ValueError:
                raise _ssp_error(ssp_path, f"{what} {value!r} is not a number") from None
            checked_number(value, what, positive=True)


def whole_steps(t_end, step, master=MASTERS) -> int:
    """The number of steps of the .ssp's masters, which run only whole steps (libcosim's
    fixed-step algorithm has one step size); a UsageError where `step` does not divide
    `t_end`."""
    t_end = checked_number(t_end, "the end time", positive=True)
    step = checked_number(step, "the step", positive=True)
    steps = round(t_end / step)
    if steps < 1 or abs(steps * step - t_end) > SAME_TIME * step:
        raise UsageError(f"the step {step:g} s does not divide the end time {t_end:g} s: "
                         f"{master} run whole steps only")
    return steps


# ---------------------------------------------------------------------------------------------
# Validation against the SSP 1.0 schema


def validate(ssp_path):
    """Validates the SystemStructure.ssd of an .ssp (and any .ssv in it) against the SSP 1.0
    XSDs, twice: pyssp-standard (xmlschema, the XSD 1.1 variant of the SSD schema that the
    standard also publishes) and fmpy's read_ssd (lxml, the XSD 1.0 schema). Raises on the
    first violation; returns the list of files checked. `check_ssp` first: what the schema
    cannot see (a value the FMU refuses, a connector it does not have) fails it too."""
    from fmpy.ssp.ssd import read_ssd, read_ssv
    from pyssp_standard.ssd import SSD
    from pyssp_standard.ssv import SSV

    check_ssp(ssp_path)
    checked = []
    read_ssd(str(ssp_path), validate=True)  # lxml + fmpy/ssp/schema/SystemStructureDescription.xsd
    with tempfile.TemporaryDirectory() as tmp, zipfile.ZipFile(ssp_path) as z:
        z.extractall(tmp)
        with SSD(Path(tmp) / "SystemStructure.ssd") as ssd:
            ssd.__check_compliance__()
        checked.append("SystemStructure.ssd")
        for name in z.namelist():
            if name.endswith(".ssv"):
                read_ssv(str(ssp_path), resource=name, validate=True)
                with SSV(Path(tmp) / name) as f:
                    f.__check_compliance__()
                checked.append(name)
    return checked


# ---------------------------------------------------------------------------------------------
# Masters


def _value_references(ssp_path):
    """{component: {variable name: value reference}} from the FMUs inside the .ssp."""
    from fmpy import read_model_description

    refs = {}
    with tempfile.TemporaryDirectory() as tmp, zipfile.ZipFile(ssp_path) as z:
        z.extractall(tmp)
        root = ET.fromstring(z.read("SystemStructure.ssd"))
        for comp in root.iter(_q("ssd", "Component")):
            md = read_model_description(str(Path(tmp) / comp.get("source")), validate=False)
            refs[comp.get("name")] = {v.name: v.valueReference for v in md.modelVariables}
    return refs


SIGNALS = {"front.y": ("front", "y"), "rear.y": ("rear", "y"),
           "frame.y": ("frame", "y"), "frame.psi": ("frame", "psi")}


def run_libcosim(ssp_path, t_end=2.0, step=1e-3, signals=SIGNALS, log_level="WARNING"):
    """Runs the .ssp with libcosim's fixed-step (Jacobi) algorithm at `step` (overriding the
    SSD's annotation); returns {"time": ..., "front.y": ..., ...} at every communication
    point from 0 to t_end, like bogie_cosim.cosimulate. libcosim logs a parameter binding it
    cannot apply as a warning ("SSP parameter set ...") and goes on: keep WARNING or lower."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel[log_level])

    steps = whole_steps(t_end, step)
    check_ssp(ssp_path, t_end, step)  # libcosim aborts the process on a refused value
    refs = _value_references(ssp_path)
    h = int(round(step * NANOSECONDS))
    execution = CosimExecution.from_ssp_file(str(ssp_path), step_size=h)
    index = {info.name.decode(): info.index for info in execution.slave_infos()}
    observer = CosimObserver.create_time_series(buffer_size=steps + 2)
    execution.add_observer(observer=observer)
    wanted = {key: (index[comp], refs[comp][var]) for key, (comp, var) in signals.items()
              if comp in index}
    for slave, vr in wanted.values():
        assert observer.start_time_series(slave, vr, CosimVariableType.REAL)
    assert execution.step(step_count=steps), "libcosim failed to step (see its log)"
    assert execution.status().current_time == steps * h
    out = {}
    for key, (slave, vr) in wanted.items():
        out["time"], out[key] = libcosim_samples(observer, slave, vr, steps)
    return out


def libcosim_samples(observer, slave, vr, steps):
    """(time [s], values) of a time-series observer's samples of `vr` at steps 0 .. steps."""
    # libcosimpy trims the sample arrays by counting zero step numbers, which also drops
    # the sample of step 0: read step 0 (with step 1 as a sacrificial neighbour) apart.
    t0, n0, x0 = observer.time_series_real_samples(slave, vr, from_step=0, sample_count=2)
    t1, n1, x1 = observer.time_series_real_samples(slave, vr, from_step=1, sample_count=steps)
    numbers = np.array(n0[:1] + n1)
    assert np.array_equal(numbers, np.arange(steps + 1)), "libcosim missed samples"
    return np.array(t0[:1] + t1, dtype=float) / NANOSECONDS, np.array(x0[:1] + x1)


def _bound_parameter_set(ssp_path):
    """The SSD's parameter bindings as one fmpy ParameterSet with 'component.name' names."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

    ssd = read_ssd(str(ssp_path))
    merged = ParameterSet(name="bindings")
    for comp in ssd.system.elements:
        for binding in comp.parameterBindings:
            for pset in binding.parameterValues:
                for p in pset.parameters:
                    merged.parameters.append(Parameter(name=f"{comp.name}.{p.name}",
                                                       type=p.type, value=p.value))
    return merged


def run_fmpy_ssp(ssp_path, t_end=2.0, step=1e-3, signals=SIGNALS):
    """Runs the .ssp with fmpy's simulate_ssp (fmpy 0.3.32): Jacobi, inputs held, every
    connector starting at 0. It applies no parameter binding of the SSD itself (they are
    passed as its parameter_set here) and labels each row with the time at the *start* of the
    step that produced it: relabelled here with the end of the step, and the start values
    (t = 0) are not in its result. Returns {"time", "front.y", ...} at h, 2h, ..., t_end."""
    from fmpy.ssp.simulation import simulate_ssp

    steps = whole_steps(t_end, step)
    check_ssp(ssp_path, t_end, step)
    # Its loop runs while time < stop_time with time += step: stop half a step early so that
    # rounding cannot add a step.
    result = simulate_ssp(str(ssp_path), stop_time=(steps - 0.5) * step, step_size=step,
                          parameter_set=_bound_parameter_set(ssp_path))
    assert len(result) == steps, (len(result), steps)
    out = {"time": np.arange(1, steps + 1) * step}
    for key, (comp, var) in signals.items():
        out[key] = np.asarray(result[f"{comp}.{var}"], dtype=float)
    return out


def relative_difference(a, b, names=tuple(SIGNALS)):
    """Largest |a - b| over the peak of |b|, over the signals (each its own scale), at the
    common time points."""
    n = min(len(a["time"]), len(b["time"]))
    assert np.allclose(a["time"][-n:], b["time"][-n:], atol=1e-12)
    return max(np.abs(a[k][-n:] - b[k][-n:]).max() / np.abs(b[k]).max() for k in names)
