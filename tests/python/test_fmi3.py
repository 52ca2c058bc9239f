"""The FMI 3.0 FMUs (target/fmu/fmi3/): generated from the same variable
tables as the FMI 2.0 ones and carrying the same binaries, they pass FMPy's
validation (the FMI 3.0 schema and its rules), declare the same variables
under the same names and value references (plus the independent variable
`time` that FMI 3.0 requires), and give the same results as the FMI 2.0
FMUs when FMPy runs both on each FMU's compatibility case.

Tolerance for the results: none. The two FMUs run one binary, one model
and one substep sequence on the same inputs; only the C functions the
importer calls differ, and they hand the same values through, so any
difference at all is a fault of the FMI 3.0 layer."""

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
    actual = [signature(v, v.type) for v in three.modelVariables if v.causality != "independent"]
    assert actual == expected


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
