"""TrackSubgrade.fmu and VehicleCRH2C.fmu ($VEHICLE_FMU or
target/fmu/VehicleCRH2C.fmu) in a second importer: libcosim
(open-simulation-platform), through its Python binding libcosimpy, which
brings its own FMI Library. The same case as in fmpy must give the same
outputs."""

import os

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import QUICK, ROOT, WHEEL_LOAD, X0

H = 1e-4
STEPS = 50
OUTPUTS = ["wheel[1].z", "wheel[1].v", "monitor.rail.z", "monitor.slab.z", "monitor.base.a", "monitor.contact.p"]
INITIAL = {**QUICK, "wheel[1].x": X0, "wheel[1].F": WHEEL_LOAD}


def run_libcosim(fmu_path):
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=int(round(H * 1e9)))
    index = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu_path, instance_name="track"))
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    for name, value in INITIAL.items():
        execution.real_initial_value(slave_index=index, variable_reference=refs[name], value=value)
    assert execution.step(step_count=STEPS)
    return np.array(observer.last_real_values(slave_index=index, variable_references=[refs[n] for n in OUTPUTS]))


def run_fmpy(model, unzipped):
    vr = {v.name: v.valueReference for v in model.modelVariables}
    fmu = FMU2Slave(guid=model.guid, unzipDirectory=unzipped, modelIdentifier="TrackSubgrade", instanceName="fmpy")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr[n] for n in INITIAL], list(INITIAL.values()))
    fmu.exitInitializationMode()
    for n in range(STEPS):
        fmu.doStep(n * H, H)
    values = np.array(fmu.getReal([vr[n] for n in OUTPUTS]))
    fmu.terminate()
    fmu.freeInstance()
    return values


def test_libcosim_runs_the_track_like_fmpy(fmu_path, model, unzipped):
    cosim = run_libcosim(fmu_path)
    reference = run_fmpy(model, unzipped)
    assert cosim[0] > 0.7e-3, "the rail under a 68.7 kN wheel goes down by more than 0.7 mm"
    # libcosim keeps time in integer nanoseconds; the step sizes agree to
    # the last bit, so the outputs agree to round-off.
    np.testing.assert_allclose(cosim, reference, rtol=1e-12, atol=1e-15)


VEHICLE_FMU = os.environ.get("VEHICLE_FMU", str(ROOT / "target" / "fmu" / "VehicleCRH2C.fmu"))
VEHICLE_STEPS = 2000
VEHICLE_OUTPUTS = ["wheel[1].F", "wheel[2].F", "wheel[3].F", "wheel[4].F", "wheel[1].z", "wheel[1].x",
                   "body.z", "body.a", "body.pitch"]
# From the second step on, the rail under the leading wheel stands 0.1 mm
# higher (z is downward): the wheel hits it, the car bounces and pitches.
BUMP = {"wheel[1].zRail": -1e-4}


@pytest.fixture(scope="module")
def vehicle(tmp_path_factory):
    assert os.path.isfile(VEHICLE_FMU), f"{VEHICLE_FMU} is missing: run `cargo run --release -p fmu_build` first"
    unzipped = extract(VEHICLE_FMU, unzipdir=str(tmp_path_factory.mktemp("vehicle_fmu")))
    return read_model_description(VEHICLE_FMU), unzipped


def run_libcosim_vehicle():
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=int(round(H * 1e9)))
    index = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=VEHICLE_FMU, instance_name="vehicle"))
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    override = CosimManipulator.create_override()
    execution.add_manipulator(manipulator=override)
    history = []
    for n in range(VEHICLE_STEPS):
        if n == 1:
            # Not earlier: an override also acts in initialization mode,
            # and the car would settle on the bump.
            assert override.slave_real_values(slave_index=index, variable_references=[refs[k] for k in BUMP],
                                              values=list(BUMP.values()))
        assert execution.step(step_count=1)
        history.append(observer.last_real_values(slave_index=index,
                                                 variable_references=[refs[k] for k in VEHICLE_OUTPUTS]))
    return np.array(history)


def run_fmpy_vehicle(vehicle, steps):
    """The same case in fmpy, with communication steps `steps` (t, h)."""
    model, unzipped = vehicle
    vr = {v.name: v.valueReference for v in model.modelVariables}
    fmu = FMU2Slave(guid=model.guid, unzipDirectory=unzipped, modelIdentifier="VehicleCRH2C", instanceName="fmpy")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    history = []
    for n, (t, h) in enumerate(steps):
        if n == 1:
            fmu.setReal([vr[k] for k in BUMP], list(BUMP.values()))
        fmu.doStep(t, h)
        history.append(fmu.getReal([vr[k] for k in VEHICLE_OUTPUTS]))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(history)


def test_libcosim_runs_the_vehicle_like_fmpy(vehicle):
    """libcosim keeps time in integer nanoseconds and passes as h the
    difference of two of its time points converted to double, which is
    1e-4 s only to the last bits. Given those steps, fmpy's run is bitwise
    libcosim's. With the plain h = 1e-4 s the Newmark coefficients differ
    in the last bit, and the runs part by round-off: measured 1.2e-12 of
    an output's peak over 2000 steps for body.a (a small difference of
    large suspension forces), 1e-14 for the others; asserted to 1e-10."""
    cosim = run_libcosim_vehicle()
    peak = np.abs(cosim).max(axis=0)
    forces = cosim[:, :4]
    assert forces[:, 0].max() > 2 * 68_670.0, "the leading wheel hits the 0.1 mm step"
    assert np.abs(cosim[:, VEHICLE_OUTPUTS.index("body.a")]).max() > 1e-3, "the car body responds"

    ns = int(round(H * 1e9))
    points = [n * ns / 1e9 for n in range(VEHICLE_STEPS + 1)]
    libcosim_steps = [(t, t_next - t) for t, t_next in zip(points, points[1:])]
    np.testing.assert_array_equal(cosim, run_fmpy_vehicle(vehicle, libcosim_steps))

    plain = run_fmpy_vehicle(vehicle, [(n * H, H) for n in range(VEHICLE_STEPS)])
    relative = np.abs(cosim - plain).max(axis=0) / peak
    print("libcosim vs fmpy (plain h), vehicle: " + ", ".join(
        f"{n} {r:.1e}" for n, r in zip(VEHICLE_OUTPUTS, relative)))
    assert np.all(relative < 1e-10), dict(zip(VEHICLE_OUTPUTS, relative))
