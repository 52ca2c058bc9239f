"""VehicleCRH2C.fmu seen by fmpy: validation, equilibrium on a rigid rail,
and the car-body bounce and pitch frequencies of the suspension.

The FMU is taken from $VEHICLE_FMU or target/fmu/VehicleCRH2C.fmu."""

import math
import os
import pathlib

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = pathlib.Path(os.environ.get("VEHICLE_FMU", ROOT / "target" / "fmu" / "VehicleCRH2C.fmu"))
WHEEL_LOAD = 28_000 * 9.81 / 4  # N, a quarter of the half car's weight
DT = 1e-4


@pytest.fixture(scope="module")
def vehicle(tmp_path_factory):
    assert FMU.is_file(), f"{FMU} is missing: run `cargo run --release -p fmu_build` first"
    model = read_model_description(str(FMU))
    unzipped = extract(str(FMU), unzipdir=str(tmp_path_factory.mktemp("vehicle_fmu")))
    return model, unzipped


def start(vehicle):
    model, unzipped = vehicle
    vr = {v.name: v.valueReference for v in model.modelVariables}
    fmu = FMU2Slave(
        guid=model.guid,
        unzipDirectory=unzipped,
        modelIdentifier=model.coSimulation.modelIdentifier,
        instanceName="vehicle",
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu, vr


def test_validate_fmu_reports_no_problems():
    assert validate_fmu(str(FMU)) == []


def test_equilibrium_on_a_rigid_smooth_rail(vehicle):
    fmu, vr = start(vehicle)
    forces = [vr[f"wheel[{i}].F"] for i in range(1, 5)]
    for k in range(500):
        fmu.doStep(k * 1e-3, 1e-3)
    f = fmu.getReal(forces)
    assert np.allclose(f, WHEEL_LOAD, rtol=1e-6)
    assert abs(fmu.getReal([vr["body.a"]])[0]) < 1e-6
    fmu.terminate()
    fmu.freeInstance()


def ringing_frequency(t, y):
    """Mean frequency, Hz, from the upward zero crossings of y - mean(y)."""
    y = y - y.mean()
    up = np.where((y[:-1] < 0) & (y[1:] >= 0))[0]
    # Interpolate each crossing between its two samples.
    times = t[up] - y[up] * (t[up + 1] - t[up]) / (y[up + 1] - y[up])
    assert len(times) >= 3, "too few oscillations to measure"
    return (len(times) - 1) / (times[-1] - times[0])


def free_ringing(vehicle, signs):
    """Lifts the rail under the wheels by 1 mm times `signs` for 20 ms,
    then returns (t, body.z, body.pitch) over the next 4 s of free
    ringing."""
    fmu, vr = start(vehicle)
    rails = [vr[f"wheel[{i}].zRail"] for i in range(1, 5)]
    h = 1e-3
    t, z, pitch = [], [], []
    for k in range(4500):
        bump = -1e-3 if k < 20 else 0.0
        fmu.setReal(rails, [bump * s for s in signs])
        fmu.doStep(k * h, h)
        if k >= 500:
            t.append((k + 1) * h)
            z.append(fmu.getReal([vr["body.z"]])[0])
            pitch.append(fmu.getReal([vr["body.pitch"]])[0])
    fmu.terminate()
    fmu.freeInstance()
    return np.array(t), np.array(z), np.array(pitch)


# Analytic car-body frequencies of the half car with rigid bogies: the
# secondary spring of a bogie side in series with its two primaries,
# k_eq = k_s 2 k_p / (k_s + 2 k_p); bounce sqrt(2 k_eq / M_c) / (2 pi),
# pitch sqrt(2 k_eq l_c^2 / J_c) / (2 pi). These neglect the bogie mass
# (1600 kg against 20800 kg of body, and the bogie modes near 10 Hz lie far
# above the body's ~1 Hz), which shifts the body modes by a few tenths of a
# percent to about one percent, well inside 5 %; the contact springs
# (about 1.2e9 N/m) are rigid by comparison.
K_P, K_S = 1.176e6, 6.0e5
K_EQ = K_S * 2 * K_P / (K_S + 2 * K_P)
M_C, J_C, L_C = 20_800.0, 1.04e6, 8.75
BOUNCE = math.sqrt(2 * K_EQ / M_C) / (2 * math.pi)
PITCH = math.sqrt(2 * K_EQ * L_C**2 / J_C) / (2 * math.pi)


def test_body_bounce_frequency(vehicle):
    t, z, _ = free_ringing(vehicle, [1, 1, 1, 1])
    f = ringing_frequency(t, z)
    assert f == pytest.approx(BOUNCE, rel=0.05), (f, BOUNCE)


def test_body_pitch_frequency(vehicle):
    t, _, pitch = free_ringing(vehicle, [1, 1, -1, -1])
    f = ringing_frequency(t, pitch)
    assert f == pytest.approx(PITCH, rel=0.05), (f, PITCH)
