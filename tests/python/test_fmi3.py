"""The FMI 3.0 FMUs (target/fmu/fmi3/): generated from the same variable
tables as the FMI 2.0 ones and carrying the same binaries, they pass FMPy's
validation (the FMI 3.0 schema and its rules), declare the same variables
under the same names and value references (plus the independent variable
`time` that FMI 3.0 requires, and arrays over the indexed scalars, such as
`wheels.x` over `wheel[1].x` to `wheel[4].x`), and give the same results
as the FMI 2.0 FMUs when FMPy runs both on each FMU's compatibility case;
an array reads what its scalars read.

Tolerance for the results: none. The two FMUs run one binary, one model
and one substep sequence on the same inputs; only the C functions the
importer calls differ, and they hand the same values through, so any
difference at all is a fault of the FMI 3.0 layer."""

import shutil

import numpy as np
import pytest
from fmpy import read_csv, read_model_description, simulate_fmu
from fmpy.util import read_ref_opt_file
from fmpy.validation import validate_fmu

from conftest import ROOT

FMI2 = ROOT / "target" / "fmu"
FMI3 = FMI2 / "fmi3"
CASES = FMI2 / "compatibility" / "fmus" / "2.0" / "cs" / "linux64" / "track_subgrade" / "0.1.0"
MODELS = ["TrackSubgrade", "TrackSubgradeContact", "VehicleCRH2C", "VehicleCRH2CForceIn"]
FMI3_TYPE = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String"}


def fmu(directory, model):
    path = directory / f"{model}.fmu"
    assert path.is_file(), f"{path} is missing: run `cargo run --release -p fmu_build` first"
    return str(path)


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_fmu_passes_fmpy_validation(model):
    assert validate_fmu(fmu(FMI3, model)) == []


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_declares_the_fmi2_variables(model):
    two = read_model_description(fmu(FMI2, model))
    three = read_model_description(fmu(FMI3, model))
    assert three.fmiVersion == "3.0"
    assert three.guid == two.guid, "the instantiation token is the FMI 2.0 GUID"
    time = [v for v in three.modelVariables if v.causality == "independent"]
    assert [(v.name, v.valueReference, v.type) for v in time] == [("time", 0, "Float64")]

    def signature(v, type_name):
        return (v.name, v.valueReference, type_name, v.causality, v.variability, v.initial, v.start, v.unit)

    expected = [signature(v, FMI3_TYPE[v.type]) for v in two.modelVariables]
    scalars = [v for v in three.modelVariables if v.causality != "independent" and not v.dimensions]
    assert [signature(v, v.type) for v in scalars] == expected
    by_name = {v.name: v for v in two.modelVariables}
    arrays = [v for v in three.modelVariables if v.dimensions]
    assert arrays, "every FMU has per-wheel variables"
    for a in arrays:
        prefix, rest = a.name.split("s.", 1)
        n = int(a.dimensions[0].start)
        elements = [by_name[f"{prefix}[{i}].{rest}"] for i in range(1, n + 1)]
        assert f"{prefix}[{n + 1}].{rest}" not in by_name, a.name
        assert {(e.type, e.causality, e.variability, e.unit) for e in elements} == {
            ({v: k for k, v in FMI3_TYPE.items()}[a.type], a.causality, a.variability, a.unit)}, a.name


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_gives_the_fmi2_results(model):
    folder = CASES / model
    options = read_ref_opt_file(str(folder / f"{model}_ref.opt"))
    inputs = read_csv(str(folder / f"{model}_in.csv"))
    outputs = list(read_csv(str(folder / f"{model}_ref.csv")).dtype.names[1:])

    def run(path):
        return simulate_fmu(path, fmi_type="CoSimulation", start_time=options["StartTime"],
                            stop_time=options["StopTime"], step_size=options["StepSize"],
                            output_interval=options["StepSize"], input=inputs, output=outputs)

    two, three = run(fmu(FMI2, model)), run(fmu(FMI3, model))
    assert len(two) == len(three) == len(inputs)
    for name in ["time"] + outputs:
        assert np.array_equal(two[name], three[name]), name


def test_an_array_reads_its_scalars_in_fmpy():
    """The compatibility case of TrackSubgrade through FMPy's FMU3Slave:
    after each step every array reads, element by element, what its
    scalars read (bitwise: the same values handed through)."""
    from fmpy import extract
    from fmpy.fmi3 import FMU3Slave

    model = "TrackSubgrade"
    path = fmu(FMI3, model)
    description = read_model_description(path)
    folder = CASES / model
    inputs = read_csv(str(folder / f"{model}_in.csv"))
    options = read_ref_opt_file(str(folder / f"{model}_ref.opt"))
    vr = {v.name: v.valueReference for v in description.modelVariables}
    arrays = [v for v in description.modelVariables if v.dimensions and v.causality == "output"]
    elements = {a.name: [vr[a.name.replace("s.", f"[{i}].", 1)] for i in range(1, int(a.dimensions[0].start) + 1)]
                for a in arrays}
    unzipped = extract(path)
    slave = FMU3Slave(guid=description.guid, unzipDirectory=unzipped,
                      modelIdentifier=description.coSimulation.modelIdentifier, instanceName="arrays")
    slave.instantiate()
    slave.enterInitializationMode(startTime=0.0)
    names = inputs.dtype.names[1:]
    slave.setFloat64([vr[k] for k in names], [float(inputs[k][0]) for k in names])
    slave.exitInitializationMode()
    h = options["StepSize"]
    for n in range(20):
        slave.setFloat64([vr[k] for k in names], [float(inputs[k][n]) for k in names])
        slave.doStep(n * h, h)
        for a in arrays:
            scalars = elements[a.name]
            assert slave.getFloat64([a.valueReference], nValues=len(scalars)) == slave.getFloat64(scalars), a.name
    loaded = slave.getFloat64([vr["wheels.z"]], nValues=4)
    assert all(z > 5e-4 for z in loaded), loaded
    slave.terminate()
    slave.freeInstance()
    slave.freeLibrary()
    shutil.rmtree(unzipped, ignore_errors=True)
