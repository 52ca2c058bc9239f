"""The compatibility information fmu_build writes (target/fmu/compatibility,
the FMI cross-check layout): each FMU's folder, FMI 2.0 and FMI 3.0, passes
FMPy's own check of an exported FMU, and each importer the ReadMe names
(FMPy for both versions, libcosim for FMI 2.0), run on the folder's
inputs and options, reproduces the reference. The runs are written where
the cross-check layout puts importers' results (results/<fmi>/cs/
<platform>/<importer>/<version>/<exporter>/<version>/<Model>/: the output
CSV, a ReadMe and `passed`), and pass FMPy's check of a result (its tube rule) and
ours: every output within 1e-9 of its peak of the reference. The reference
is the FMU's model run in the exporting process, the runs are the shipped
binary in each importer; what may separate them is the importers' step
sizes, computed as differences of time points (1e-12 measured between
libcosim and fmpy in test_libcosim.py), so 1e-9 leaves a thousandfold
margin."""

import importlib.metadata

import fmpy
import numpy as np
import pytest
from fmpy import read_csv, simulate_fmu
from fmpy.cross_check.validate_vendor_repo import validate_cross_check_result, validate_test_fmu
from fmpy.util import read_ref_opt_file, write_csv
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import ROOT

COMPATIBILITY = ROOT / "target" / "fmu" / "compatibility"
# FMI version: the platform folder of its layout.
PLATFORMS = {"2.0": "linux64", "3.0": "x86_64-linux"}
MODELS = ["TrackSubgrade", "TrackSubgradeContact", "VehicleCRH2C", "VehicleCRH2CForceIn"]


def exporter(fmi):
    return COMPATIBILITY / "fmus" / fmi / "cs" / PLATFORMS[fmi] / "track_subgrade" / "0.1.0"


def case(model, fmi="2.0"):
    folder = exporter(fmi) / model
    assert folder.is_dir(), f"{folder} is missing: run `cargo run --release -p fmu_build` first"
    options = read_ref_opt_file(str(folder / f"{model}_ref.opt"))
    return folder, options, read_csv(str(folder / f"{model}_in.csv")), read_csv(str(folder / f"{model}_ref.csv"))


def run_fmpy(model, fmi):
    folder, options, inputs, reference = case(model, fmi)
    return simulate_fmu(str(folder / f"{model}.fmu"), start_time=options["StartTime"],
                        stop_time=options["StopTime"], step_size=options["StepSize"],
                        output_interval=options["StepSize"], input=inputs,
                        output=list(reference.dtype.names[1:]))


def run_libcosim(model, fmi):
    assert fmi == "2.0", "libcosim imports FMI 2.0"
    folder, options, inputs, reference = case(model, fmi)
    log_output_level(CosimLogLevel.WARNING)
    h = options["StepSize"]
    execution = CosimExecution.from_step_size(step_size=int(round(h * 1e9)))
    index = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(folder / f"{model}.fmu"),
                                                                  instance_name=model))
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    # The initial outputs are step 0 of a time series; the last-value
    # observer holds those after each step.
    initial = CosimObserver.create_time_series()
    execution.add_observer(observer=initial)
    override = CosimManipulator.create_override()
    execution.add_manipulator(manipulator=override)
    in_names, out_names = inputs.dtype.names[1:], reference.dtype.names[1:]
    for k in out_names:
        initial.start_time_series(index, refs[k], CosimVariableType.REAL)
    for k in in_names:
        execution.real_initial_value(slave_index=index, variable_reference=refs[k], value=float(inputs[k][0]))
    rows = []
    for n in range(len(inputs) - 1):
        assert override.slave_real_values(slave_index=index, variable_references=[refs[k] for k in in_names],
                                          values=[float(inputs[k][n]) for k in in_names])
        assert execution.step(step_count=1)
        if n == 0:
            # Before the time series' buffer moves past step 0 (libcosimpy
            # returns one sample fewer than it is asked for).
            first = [initial.time_series_real_samples(index, refs[k], from_step=0, sample_count=2)
                     for k in out_names]
        rows.append([(n + 1) * h] + observer.last_real_values(slave_index=index,
                                                               variable_references=[refs[k] for k in out_names]))
    assert all(times[0] == 0 for times, _, _ in first), first
    rows.insert(0, [0.0] + [values[0] for _, _, values in first])
    return np.array([tuple(r) for r in rows], dtype=[("time", float)] + [(k, float) for k in out_names])


# FMPy's cross-check rule imports scipy.ndimage.filters, which scipy
# deprecates.
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning:fmpy.cross_check")

IMPORTERS = {"FMPy": (fmpy.__version__, run_fmpy),
             "libcosim": (importlib.metadata.version("libcosimpy"), run_libcosim)}
# How a ReadMe names each importer.
NAMED = {"FMPy": f"FMPy {fmpy.__version__}", "libcosim": f"libcosimpy {IMPORTERS['libcosim'][0]}"}
# (FMI version, importer) pairs the ReadMes name.
RUNS = [("2.0", "FMPy"), ("2.0", "libcosim"), ("3.0", "FMPy")]


@pytest.mark.parametrize("fmi", sorted(PLATFORMS))
@pytest.mark.parametrize("model", MODELS)
def test_the_exported_folder_passes_fmpys_check(model, fmi):
    assert validate_test_fmu(str(exporter(fmi) / model)) == []


@pytest.mark.parametrize("fmi,importer", RUNS)
@pytest.mark.parametrize("model", MODELS)
def test_each_importer_reproduces_the_reference(importer, model, fmi):
    version, run = IMPORTERS[importer]
    folder, options, inputs, reference = case(model, fmi)
    readme = (folder / "ReadMe.md").read_text()
    for other, name in NAMED.items():
        assert (name in readme) == ((fmi, other) in RUNS), f"the FMI {fmi} ReadMe and the runs disagree on {other}"
    result = run(model, fmi)
    out_dir = COMPATIBILITY / "results" / fmi / "cs" / PLATFORMS[fmi] / importer / version / "track_subgrade" / \
        "0.1.0" / model
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "passed").unlink(missing_ok=True)
    write_csv(str(out_dir / f"{model}_out.csv"), result)
    (out_dir / "README.md").write_text(f"# {model} in {importer} {version}\n\nRun by "
                                       "`tests/python/test_compatibility.py`: the inputs of "
                                       f"`{model}_in.csv` set at every communication point, steps of "
                                       f"{options['StepSize']} s from {options['StartTime']} to "
                                       f"{options['StopTime']} s, default parameters.\n")
    worst = 0.0
    for name in reference.dtype.names[1:]:
        expected = np.interp(result["time"], reference["time"], reference[name])
        peak = np.max(np.abs(reference[name]))
        worst = max(worst, np.max(np.abs(result[name] - expected)) / peak)
    print(f"{model} in {importer} {version}: largest difference {worst:.1e} of an output's peak")
    assert worst <= 1e-9
    (out_dir / "passed").write_text("")
    assert validate_cross_check_result(str(out_dir)) == []
