"""TrackSubgrade.fmu in a second importer: libcosim (open-simulation-platform),
through its Python binding libcosimpy, which brings its own FMI Library.
The same case as in fmpy must give the same outputs."""

import numpy as np
from fmpy.fmi2 import FMU2Slave
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import QUICK, WHEEL_LOAD, X0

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
