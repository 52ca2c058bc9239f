"""The rail-in train of `fmu_build -- --cars 2`: TrackSubgrade-8wheels
and VehicleCRH2C-2cars, in fmpy. Both FMUs (FMI 2.0 and 3.0) pass FMPy's
validation; exchanged as a plain Jacobi master does at the step of
VehicleTrack.ssp (solver.dt = h = 2.5e-5 s, where that exchange is
stable), the two-car vehicle FMU gives bitwise the run of two one-car
VehicleCRH2C FMUs started 25 m apart on the same track, also with a flat
on a wheel of the second car. Each car of the train is the one-car model
fed its own wheels (vehicle_fmu/tests/train.rs shows that through the C
functions), so a difference would be a fault of the build: a wheel or a
flat bound to the wrong variable, or a car placed wrong."""

import sys

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import ROOT

sys.path.insert(0, str(ROOT / "study"))
from coupling import Slave  # noqa: E402

FMU_DIR = ROOT / "target" / "fmu"
TRACK = FMU_DIR / "TrackSubgrade-8wheels.fmu"
TRAIN = FMU_DIR / "VehicleCRH2C-2cars.fmu"
CAR = FMU_DIR / "VehicleCRH2C.fmu"
SPACING = 25.0
H = 2.5e-5
STEPS = 400
TRACK_PARAMETERS = {"track.length": 100.8, "mudPumping.start": 48.0, "monitor.x": 52.92, "solver.dt": H}
START_X = 60.0
# A flat on the second car's second wheel (the train's wheel 6, 7.5 m
# ahead of its car's centre), met 0.4 m into the run (at 250 km/h the 400
# steps cover 0.69 m).
FLAT = {"wheel.flat.length": 0.1, "wheel.flat.x": START_X - SPACING + 7.5 + 0.4}
DEPTH = 3e-4

pytestmark = pytest.mark.skipif(not (TRACK.is_file() and TRAIN.is_file() and CAR.is_file()),
                                reason=f"{TRAIN} is missing: run `cargo run --release -p fmu_build -- --cars 2 "
                                "--linux-only` after `cargo run --release -p fmu_build -- --linux-only`")


def names(suffix, wheels):
    return [f"wheel[{i}].{suffix}" for i in range(1, wheels + 1)]


@pytest.mark.parametrize("folder", [FMU_DIR, FMU_DIR / "fmi3"])
def test_the_rail_in_train_validates(folder):
    for fmu in (TRACK.name, TRAIN.name):
        assert validate_fmu(str(folder / fmu)) == [], fmu


def run(vehicles):
    """The track of 8 wheels with `vehicles`, (path, parameters, first
    wheel) each, exchanged by a plain Jacobi master after two passes in
    initialization mode; returns every step's track and vehicle outputs,
    wheel by wheel."""
    track = Slave(str(TRACK), "track")
    track.initialize(TRACK_PARAMETERS)
    cars = []
    for k, (path, parameters, first) in enumerate(vehicles):
        slave = Slave(str(path), f"vehicle{k}")
        slave.initialize({"solver.dt": H, **parameters})
        wheels = sum(1 for n in slave.vr if n.endswith(".zRail"))
        cars.append((slave, first, wheels))

    def exchange():
        from_cars = [(first, wheels, slave.get(names("x", wheels)), slave.get(names("F", wheels)))
                     for slave, first, wheels in cars]
        rail, eta = track.get(names("z", 8)), track.get(names("eta", 8))
        for first, wheels, x, force in from_cars:
            span = slice(first, first + wheels)
            track.set(names("x", 8)[span], x)
            track.set(names("F", 8)[span], force)
        for slave, first, wheels in cars:
            span = slice(first, first + wheels)
            slave.set(names("zRail", wheels), rail[span])
            slave.set(names("eta", wheels), eta[span])

    def outputs():
        """The track's z, then the vehicles' x, F and z, by the track's
        wheel numbers."""
        wheel = {s: np.empty(8) for s in ("x", "F", "z")}
        for slave, first, wheels in cars:
            for s in wheel:
                wheel[s][first:first + wheels] = slave.get(names(s, wheels))
        return np.concatenate([track.get(names("z", 8))] + list(wheel.values()))

    try:
        for _ in range(2):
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


@pytest.mark.parametrize("flat", [False, True], ids=["no flat", "flat on wheel 6"])
def test_a_two_car_rail_in_train_is_two_cars(flat):
    flats = {**FLAT, "wheel[6].flat.depth": DEPTH} if flat else {}
    second = {**FLAT, "wheel[2].flat.depth": DEPTH} if flat else {}
    train = run([(TRAIN, {"vehicle.startX": START_X, "train.carSpacing": SPACING, **flats}, 0)])
    single = run([(CAR, {"vehicle.startX": START_X}, 0),
                  (CAR, {"vehicle.startX": START_X - SPACING, **second}, 4)])
    assert np.array_equal(train, single)
    x = train[0, 8:16]
    assert np.allclose(x[4:] - x[:4], -SPACING, rtol=0, atol=1e-12)
    # The wheels' forces: about their static load; the flat lifts wheel 6
    # off the rail, and its impact shakes the second car's bogie (wheel 5
    # falls to about a third of its load), not the first car.
    forces = train[:, 16:24]
    loaded = forces[:, :4] if flat else forces
    assert np.all(loaded > 5e4), loaded.min()
    assert (forces[:, 5].min() == 0.0) == flat, forces[:, 5].min()
