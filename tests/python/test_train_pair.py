"""The train pair of `fmu_build -- --cars 2`: TrackSubgradeContact-8wheels
and VehicleCRH2CForceIn-2cars, in fmpy. Both FMUs (FMI 2.0 and 3.0) pass
FMPy's validation; exchanged as a plain Jacobi master does, the two-car
vehicle FMU gives bitwise the run of two one-car VehicleCRH2CForceIn FMUs
started 25 m apart on the same track. The cars share nothing but the
track, and each car of the train is the one-car model fed its own
wheels (vehicle_fmu/tests/train.rs shows that through the C functions),
so a difference would be a fault of the build: a wheel bound to the wrong
variable or a car placed wrong.

VehicleTrackContact-2cars.ssp, the system of the two, is SSP 1.0 and
connects every wheel; libcosim, which applies the system's parameter
bindings, runs it as it runs the two FMUs connected by hand with the case
that docs/fmu-vehicle-force-in.md gives for the system, bitwise."""

import sys

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import ROOT, contact_system_connections, contact_system_ssd, system_connections

sys.path.insert(0, str(ROOT / "study"))
from coupling import Slave  # noqa: E402

FMU_DIR = ROOT / "target" / "fmu"
TRACK = FMU_DIR / "TrackSubgradeContact-8wheels.fmu"
TRAIN = FMU_DIR / "VehicleCRH2CForceIn-2cars.fmu"
CAR = FMU_DIR / "VehicleCRH2CForceIn.fmu"
SSP = FMU_DIR / "VehicleTrackContact-2cars.ssp"
SPACING = 25.0
H = 1e-4
STEPS = 100
TRACK_PARAMETERS = {"track.length": 100.8, "mudPumping.start": 48.0, "monitor.x": 52.92}
START_X = 60.0

pytestmark = pytest.mark.skipif(not (TRACK.is_file() and TRAIN.is_file() and SSP.is_file()), reason=f"{TRAIN} is missing: run "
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


# The case the train's system binds, from the FMUs' defaults (a 500 m
# track, the zone and the section at 249.48 m, the car starting at 219.48
# m, a 100.8 m window of 5.04 m slab periods), moved by the train's length
# (25 m) so that the last car starts where the one car does: written out
# here from docs/fmu-vehicle-force-in.md, not read from the system.
SYSTEM_TRACK = {"solver.dt": H, "track.length": 525.0, "window.enabled": True, "window.length": 126.0,
                "mudPumping.start": 274.48, "monitor.x": 274.48}
SYSTEM_VEHICLE = {"solver.dt": H, "vehicle.startX": 244.48, "train.carSpacing": SPACING}
SYSTEM_STEPS = 1000
# m of travel before the loads are checked, and the check, as for the
# one-car VehicleTrackContact.ssp (test_contact_pair.py): libcosim's first
# pass reads the track's forces for wheels still at x = 0.
RUN_IN = 5.0
STATIC = 28_000 * 9.81 / 4  # N, a quarter of the half car's weight


def test_the_train_system_is_ssp_1_0_and_connects_every_wheel():
    connections = system_connections(contact_system_ssd(SSP))
    assert connections == contact_system_connections(8)


def libcosim_run(execution, track, vehicle, track_refs):
    """SYSTEM_STEPS steps of `execution`; the track's outputs `track_refs`
    after each."""
    from libcosimpy.CosimObserver import CosimObserver

    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    rows = []
    for _ in range(SYSTEM_STEPS):
        assert execution.step(step_count=1)
        rows.append(observer.last_real_values(slave_index=track, variable_references=track_refs))
    return np.array(rows)


def test_libcosim_runs_the_train_system_as_the_pair_connected_by_hand():
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    outputs = names("F", 8) + names("z", 8) + ["window.start", "monitor.rail.z"]

    system = CosimExecution.from_ssp_file(str(SSP))
    index = {s.name.decode(): s.index for s in system.slave_infos()}
    refs = {v.name.decode(): v.reference for v in system.slave_variables(index["track"])}
    from_system = libcosim_run(system, index["track"], index["vehicle"], [refs[n] for n in outputs])

    by_hand = CosimExecution.from_step_size(step_size=int(round(H * 1e9)))
    track = by_hand.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(TRACK), instance_name="track"))
    vehicle = by_hand.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(TRAIN), instance_name="vehicle"))
    t_refs = {v.name.decode(): v.reference for v in by_hand.slave_variables(track)}
    v_refs = {v.name.decode(): v.reference for v in by_hand.slave_variables(vehicle)}
    for slave, refs_of, values in ((track, t_refs, SYSTEM_TRACK), (vehicle, v_refs, SYSTEM_VEHICLE)):
        for name, value in values.items():
            args = {"slave_index": slave, "variable_reference": refs_of[name], "value": value}
            if isinstance(value, bool):
                by_hand.boolean_initial_value(**args)
            else:
                by_hand.real_initial_value(**args)
    for w in range(1, 9):
        for out, into in [("x", "x"), ("z", "zWheel"), ("v", "vWheel"), ("a", "aWheel")]:
            by_hand.connect_real_variables(vehicle, v_refs[f"wheel[{w}].{out}"], track, t_refs[f"wheel[{w}].{into}"])
        for out, into in [("F", "F"), ("z", "zRail"), ("eta", "eta")]:
            by_hand.connect_real_variables(track, t_refs[f"wheel[{w}].{out}"], vehicle, v_refs[f"wheel[{w}].{into}"])
    by_hand.connect_real_variables(track, t_refs["track.time"], vehicle, v_refs["track.time"])
    connected = libcosim_run(by_hand, track, vehicle, [t_refs[n] for n in outputs])

    assert np.array_equal(from_system, connected)
    # The run is the case bound: the line on a window that starts past 0,
    # every wheel of both cars within 15 % of its static load after RUN_IN.
    assert from_system[-1, 16] > 0.0
    rolling = from_system[round(RUN_IN / (250 / 3.6) / H):, :8]
    print(f"wheel loads after {RUN_IN} m: {rolling.min() / 1e3:.1f} to {rolling.max() / 1e3:.1f} kN, "
          f"at most {np.max(np.abs(rolling - STATIC)) / STATIC:.1%} from the static load")
    assert np.all(np.abs(rolling - STATIC) < 0.15 * STATIC), (rolling.min(), rolling.max())
