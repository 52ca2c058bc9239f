"""The train pair of `fmu_build -- --cars 2`: TrackSubgradeContact-8wheels
and VehicleCRH2CForceIn-2cars, in fmpy. Both FMUs (FMI 2.0 and 3.0) pass
FMPy's validation; exchanged as a plain Jacobi master does, the two-car
vehicle FMU gives bitwise the run of two one-car VehicleCRH2CForceIn FMUs
started 25 m apart on the same track. The cars share nothing but the
track, and each car of the train is the one-car model fed its own
wheels (vehicle_fmu/tests/train.rs shows that through the C functions),
so a difference would be a fault of the build: a wheel bound to the wrong
variable or a car placed wrong."""

import pathlib
import sys

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import ROOT

sys.path.insert(0, str(ROOT / "study"))
from coupling import Slave  # noqa: E402

FMU_DIR = ROOT / "target" / "fmu"
TRACK = FMU_DIR / "TrackSubgradeContact-8wheels.fmu"
TRAIN = FMU_DIR / "VehicleCRH2CForceIn-2cars.fmu"
CAR = FMU_DIR / "VehicleCRH2CForceIn.fmu"
SPACING = 25.0
H = 1e-4
STEPS = 100
TRACK_PARAMETERS = {"track.length": 100.8, "mudPumping.start": 48.0, "monitor.x": 52.92}
START_X = 60.0

pytestmark = pytest.mark.skipif(not (TRACK.is_file() and TRAIN.is_file()), reason=f"{TRAIN} is missing: run "
                                "`cargo run --release -p fmu_build -- --cars 2 --linux-only`")


def names(suffix, wheels):
    return [f"wheel[{i}].{suffix}" for i in range(1, wheels + 1)]


@pytest.mark.parametrize("folder", [FMU_DIR, FMU_DIR / "fmi3"])
def test_the_train_pair_validates(folder):
    for fmu in (TRACK.name, TRAIN.name):
        assert validate_fmu(str(folder / fmu)) == [], fmu


def run(vehicles):
    """The track of 8 wheels with `vehicles`, (path, startX, first wheel)
    each, exchanged by a plain Jacobi master; returns every step's track
    and vehicle outputs, wheel by wheel."""
    track = Slave(str(TRACK), "track")
    track.initialize(TRACK_PARAMETERS)
    cars = []
    for k, (path, start, first) in enumerate(vehicles):
        slave = Slave(str(path), f"vehicle{k}")
        slave.initialize({"vehicle.startX": start})
        wheels = sum(1 for n in slave.vr if n.endswith(".zRail"))
        cars.append((slave, first, wheels))

    def exchange():
        from_cars = []
        for slave, first, wheels in cars:
            local = [names(s, wheels) for s in ("x", "z", "v", "a")]
            values = [slave.get(n) for n in local]
            from_cars.append((first, wheels, values))
        from_track = {s: track.get(names(s, 8)) for s in ("F", "z", "eta")}
        time = track.get(["track.time"])
        for first, wheels, (x, z, v, a) in from_cars:
            span = slice(first, first + wheels)
            track.set(names("x", 8)[span], x)
            track.set(names("zWheel", 8)[span], z)
            track.set(names("vWheel", 8)[span], v)
            track.set(names("aWheel", 8)[span], a)
        for (slave, first, wheels) in cars:
            span = slice(first, first + wheels)
            slave.set(names("F", wheels), from_track["F"][span])
            slave.set(names("zRail", wheels), from_track["z"][span])
            slave.set(names("eta", wheels), from_track["eta"][span])
            slave.set(["track.time"], time)

    def outputs():
        """The track's F and z, then the vehicles' x, z and a, by the
        track's wheel numbers."""
        wheel = {s: np.empty(8) for s in ("x", "z", "a")}
        for slave, first, wheels in cars:
            for s in wheel:
                wheel[s][first:first + wheels] = slave.get(names(s, wheels))
        return np.concatenate([track.get(names("F", 8) + names("z", 8))] + list(wheel.values()))

    try:
        for _ in range(6):
            exchange()
        for slave, _, _ in cars:
            slave.fmu.exitInitializationMode()
        track.fmu.exitInitializationMode()
        rows = [outputs()]
        for n in range(STEPS):
            exchange()
            track.fmu.doStep(n * H, H)
            for slave, _, _ in cars:
                slave.fmu.doStep(n * H, H)
            rows.append(outputs())
        return np.array(rows)
    finally:
        track.close()
        for slave, _, _ in cars:
            slave.close()


def test_a_two_car_train_is_two_cars():
    train = run([(TRAIN, START_X, 0)])
    single = run([(CAR, START_X, 0), (CAR, START_X - SPACING, 4)])
    assert np.array_equal(train, single)
    # The track's forces: both cars on the rail with about their static load.
    forces = train[:, :8]
    assert np.all(forces > 5e4), forces.min()
    x = train[0, 16:24]
    assert np.allclose(x[4:] - x[:4], -SPACING, rtol=0, atol=1e-12)
