"""VehicleTrack.ssp (the SSP 1.0 system of the vehicle FMU on the track FMU,
$VEHICLE_TRACK_SSP or target/fmu/VehicleTrack.ssp) in two importers,
fmpy's SSP player and libcosim. Each must give the run of study/coupling.py
with Jacobi exchange from the start the importer makes.

What the importers do (fmpy 0.3.32 fmpy/ssp/simulation.py; libcosim's
ssp_loader and fixed_step_algorithm), confirmed by the runs here:

- fmpy validates the SSD against the SSP 1.0 schema, but applies no
  ParameterBinding and reads no DefaultExperiment: parameters come from its
  `parameter_set` (set after fmi2SetupExperiment, before
  fmi2EnterInitializationMode), the step from `step_size`. It exchanges
  nothing during initialization, so each FMU starts alone with its inputs
  at 0. Its connector values start at 0 and are updated only after each
  step, so in the first step every input is 0: the track runs it unloaded
  with its wheels at x = 0. Then each FMU steps on the others' outputs of
  the previous communication point. A row is stamped with the time at the
  start of its step and holds the outputs at its end.
  coupling.run(start="separate_zero") does the same.
- libcosim applies the first parameter set of each component's
  ParameterBindings as initial values and takes its step from the
  osp:FixedStepAlgorithm annotation. In initialization mode it passes
  outputs between the FMUs twice, and after the exit once more, so the first
  step sees the outputs of the initialization. In initialization mode the
  FMUs give their static state (the vehicle its wheel loads on the rail it
  is given, the track its displacement under the forces it is given), so the
  two passes reach the joint static equilibrium.
  coupling.run(start="separate") does the same.

fmpy's start puts the car at full load on an unloaded track, so the wheels
first drop onto the rail: up to 5.5 MN, as its vehicle meets in its second
step the irregularity at x = 0 under all four wheels. Its physical checks
skip the first RUN_IN metres. libcosim's run is in equilibrium from the
first step.
"""

import os
import pathlib
import sys
import zipfile

import fmpy.ssp
import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd
from libcosimpy.CosimObserver import CosimObserver
from lxml import etree

from conftest import ROOT, libcosim_execution, ssp_values

sys.path.insert(0, str(ROOT / "study"))
from coupling import F, MONITOR, Z, Case, run  # noqa: E402

SSP = pathlib.Path(os.environ.get("VEHICLE_TRACK_SSP", ROOT / "target" / "fmu" / "VehicleTrack.ssp"))
# The normative SSP 1.0 schema (Modelica Association), as fmpy ships it.
SCHEMA = pathlib.Path(fmpy.ssp.__file__).parent / "schema" / "SystemStructureDescription.xsd"
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
STEP = 2.5e-5  # s, solver.dt and communication step: the stable Jacobi setting
# The short intact track of conftest.QUICK (monitor at 32.76 m), with
# irregularity so that the eta connections carry a signal. The car centre
# starts at 22.76 m (wheels from 12.76 to 32.76 m) and runs 10 m.
CASE = Case(mud_length=0.0, irregularity=True, track_length=60.48, dt=STEP, approach=10.0, travel=10.0)
STEPS = round(CASE.travel / (CASE.speed_kmh / 3.6) / STEP)
STATIC = 28_000 * 9.81 / 4  # N, a quarter of the half car's weight
# m of travel: by then the drop of fmpy's start has decayed to the wheel-load
# variation of the irregularity (61.7 to 76 kN here, as libcosim's run from
# the joint equilibrium shows from the first step).
RUN_IN = 5.0
TRACK_SIGNALS = Z + MONITOR
VEHICLE_SIGNALS = F + ["body.a"]


@pytest.fixture(scope="module")
def ssp():
    assert SSP.is_file(), f"{SSP} is missing: run `cargo run --release -p fmu_build` first"
    return str(SSP)


@pytest.fixture(scope="module")
def fmus(ssp, tmp_path_factory):
    """The FMUs inside the SSP, so that coupling.py runs exactly those."""
    directory = tmp_path_factory.mktemp("ssp")
    with zipfile.ZipFile(ssp) as archive:
        archive.extractall(directory)
    return {"track": str(directory / "resources" / "TrackSubgrade.fmu"),
            "vehicle": str(directory / "resources" / "VehicleCRH2C.fmu")}


@pytest.fixture(scope="module")
def references(fmus):
    """study/coupling.py's Jacobi runs from both importers' starts."""
    return {start: run(fmus["track"], fmus["vehicle"], CASE, scheme="jacobi", start=start)
            for start in ("separate", "separate_zero")}


def differences(signals, reference):
    """Max abs difference per signal, and relative to the signal's peak."""
    out = {}
    for name, values in signals.items():
        diff = np.max(np.abs(values - reference[name][1:]))
        out[name] = (diff, diff / np.max(np.abs(reference[name][1:])))
    return out


def report(importer, diffs):
    worst = max(diffs, key=lambda n: diffs[n][1])
    force = max(diffs[n][0] for n in F)
    print(f"{importer} vs coupling.py: wheel force max |diff| {force:.3e} N; worst signal {worst}: "
          f"{diffs[worst][0]:.3e} abs, {diffs[worst][1]:.3e} of its peak")


def assert_physical(signals, time, run_in):
    rolling = time * CASE.speed_kmh / 3.6 >= run_in
    force = np.array([signals[n][rolling] for n in F])
    rail = np.array([signals[n][rolling] for n in Z])
    assert abs(force.mean() - STATIC) < 0.02 * STATIC, "the four wheels carry the car's weight"
    assert np.all(np.abs(force - STATIC) < 0.15 * STATIC), "irregularity varies the wheel load by under 15 %"
    assert 0.5e-3 < rail.max() < 1.0e-3, "the rail under the wheels sinks by 0.5 to 1 mm (0.73 mm quasi-static)"


def test_the_system_file_is_ssp_1_0_and_connects_every_wheel(ssp, fmus):
    with zipfile.ZipFile(ssp) as archive:
        names = set(archive.namelist())
        text = archive.read("SystemStructure.ssd")
    assert names == {"SystemStructure.ssd", "resources/", "resources/TrackSubgrade.fmu",
                     "resources/VehicleCRH2C.fmu"}
    schema = etree.XMLSchema(file=str(SCHEMA))
    root = etree.fromstring(text)
    assert schema.validate(root), schema.error_log
    # The schema does bite: a connector kind outside SSP 1.0 is refused.
    assert not schema.validate(etree.fromstring(text.replace(b'kind="input"', b'kind="in"', 1)))

    models = {name: read_model_description(path) for name, path in fmus.items()}
    for component in root.iterfind("ssd:System/ssd:Elements/ssd:Component", NS):
        name = component.get("name")
        assert component.get("source") == f"resources/{models[name].coSimulation.modelIdentifier}.fmu"
        variables = {v.name: v for v in models[name].modelVariables}
        signals = {n for n, v in variables.items() if v.causality in ("input", "output")}
        connectors = component.findall("ssd:Connectors/ssd:Connector", NS)
        assert {c.get("name") for c in connectors} == signals
        for c in connectors:
            v = variables[c.get("name")]
            assert (c.get("kind"), c.find("ssc:Real", NS).get("unit")) == (v.causality, v.unit), v.name
        bound = {p.get("name"): float(p.find("ssv:Real", NS).get("value")) for p in component.iterfind(
            "ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet/ssv:Parameters/"
            "ssv:Parameter", NS)}
        assert bound == {"solver.dt": STEP}
        assert variables["solver.dt"].causality == "parameter"

    connections = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
                   for c in root.iterfind("ssd:System/ssd:Connections/ssd:Connection", NS)}
    expected = set()
    for i in range(1, 5):
        w = f"wheel[{i}]"
        expected |= {("vehicle", f"{w}.x", "track", f"{w}.x"), ("vehicle", f"{w}.F", "track", f"{w}.F"),
                     ("track", f"{w}.z", "vehicle", f"{w}.zRail"), ("track", f"{w}.eta", "vehicle", f"{w}.eta")}
    assert connections == expected
    algorithm = root.find("ssd:DefaultExperiment/ssd:Annotations/ssc:Annotation/osp:Algorithm/"
                          "osp:FixedStepAlgorithm", NS)
    assert float(algorithm.get("baseStepSize")) == STEP
    assert algorithm.get("numWorkerThreads") == "0"


def fmpy_parameter_set(ssp):
    """The SSP's own bindings plus the case. fmpy reads the bindings but does
    not apply them, so a user passes them, as here. Values arrive as text;
    fmpy's setter would take the text "false" for true, so they are typed."""
    typed = {"Real": float, "Integer": int, "Boolean": lambda text: text == "true"}
    values = {}
    for component in read_ssd(ssp).system.elements:
        for binding in component.parameterBindings:
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    values[f"{component.name}.{p.name}"] = typed[p.type](p.value)
    assert values == {"track.solver.dt": STEP, "vehicle.solver.dt": STEP}
    values.update(ssp_values(CASE))
    return ParameterSet(name="case", parameters=[Parameter(name=k, value=v) for k, v in values.items()])


def test_fmpy_ssp_player_repeats_the_jacobi_coupling(ssp, references):
    """Same FMUs, same calls with the same values in the same order and the
    same h: the run must be bitwise that of coupling.py."""
    # Half a step short of the end: fmpy steps while its accumulated time
    # is below the stop time.
    result = simulate_ssp(ssp, stop_time=(STEPS - 0.5) * STEP, step_size=STEP, parameter_set=fmpy_parameter_set(ssp))
    reference = references["separate_zero"]
    assert len(result) == STEPS
    np.testing.assert_allclose(result["time"], reference["time"][:-1], rtol=0, atol=1e-12)
    signals = {n: result[f"track.{n}"] for n in TRACK_SIGNALS}
    signals.update({n: result[f"vehicle.{n}"] for n in VEHICLE_SIGNALS})
    diffs = differences(signals, reference)
    report("fmpy", diffs)
    for name, values in signals.items():
        np.testing.assert_array_equal(values, reference[name][1:], err_msg=name)
    # The start matters: libcosim's start gives another run.
    assert differences(signals, references["separate"])["wheel[1].F"][1] > 1e-2
    print(f"fmpy's start: wheel loads up to {max(signals[n].max() for n in F) / 1e6:.1f} MN")
    assert_physical(signals, reference["time"][1:], RUN_IN)


def run_libcosim(ssp):
    """The SSP as it stands: the step from the file, the case (its
    solver.dt the file's) as initial values; every signal recorded after
    each step."""
    execution, index, refs = libcosim_execution(ssp, ssp_values(CASE))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    groups = [("track", TRACK_SIGNALS), ("vehicle", VEHICLE_SIGNALS)]
    signals = {n: np.empty(STEPS) for _, names in groups for n in names}
    for k in range(STEPS):
        assert execution.step(step_count=1)
        for component, names in groups:
            values = observer.last_real_values(slave_index=index[component],
                                               variable_references=[refs[component][n] for n in names])
            for n, value in zip(names, values):
                signals[n][k] = value
    dt = {c: observer.last_real_values(slave_index=index[c], variable_references=[refs[c]["solver.dt"]])[0]
          for c in index}
    return signals, dt, execution.status().current_time


def test_libcosim_runs_the_ssp_like_the_jacobi_coupling(ssp, references):
    """libcosim keeps time in integer nanoseconds and hands the FMUs
    h = t(n+1) - t(n) of the two time points converted to double, which is
    2.5e-5 s only to the last bits (test_libcosim shows the vehicle alone
    bitwise equal once fmpy is given those steps). The Newmark
    coefficients follow h, so the runs part by round-off that grows over
    the steps and is largest, relative to the peak, in the accelerations
    (second differences): measured at most 1.6e-10 of a signal's peak
    (monitor.base.a; wheel forces 1.2e-12) over the 5760 steps. 1e-9 of
    the peak covers that with room for another libm; a different exchange
    or start differs by far more (1e-2 of the peak and above, asserted)."""
    signals, dt, end = run_libcosim(ssp)
    assert dt == {"track": STEP, "vehicle": STEP}, "the ParameterBindings are applied"
    assert end == STEPS * 25_000, "the step is the annotation's 2.5e-5 s (25000 ns)"
    reference = references["separate"]
    diffs = differences(signals, reference)
    report("libcosim", diffs)
    for name, (_, relative) in diffs.items():
        assert relative < 1e-9, f"{name}: {relative:.3e} of its peak"
    assert differences(signals, references["separate_zero"])["wheel[1].F"][1] > 1e-2
    # Started in equilibrium: physical from the first step on.
    force = np.array([signals[n] for n in F])
    print(f"libcosim wheel loads from the first step: {force.min() / 1e3:.1f} to {force.max() / 1e3:.1f} kN")
    assert_physical(signals, reference["time"][1:], 0.0)


def test_libcosim_starts_the_ssp_as_shipped_in_equilibrium(ssp):
    """The SSP with nothing changed (500 m intact track, no irregularity,
    250 km/h): libcosim's two passes in initialization mode give the joint
    static equilibrium, so the wheel loads stay near the static load from
    the first step. Measured 66.7 to 70.2 kN over the first 3 m (the load
    moving over discrete fasteners at speed); 5 % asserted."""
    execution, index, all_refs = libcosim_execution(ssp, {})
    vehicle, refs = index["vehicle"], all_refs["vehicle"]
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    steps = round(3.0 / (250 / 3.6) / STEP)
    force = np.empty((steps, len(F)))
    for k in range(steps):
        assert execution.step(step_count=1)
        force[k] = observer.last_real_values(slave_index=vehicle, variable_references=[refs[n] for n in F])
    print(f"SSP as shipped, libcosim: wheel loads {force.min() / 1e3:.1f} to {force.max() / 1e3:.1f} kN "
          f"over the first 3 m")
    assert np.all(np.abs(force - STATIC) < 0.05 * STATIC)
