"""Wheel flats (`wheel[i].flat.depth`, `wheel.flat.length`,
`wheel.flat.x`) of TrackSubgradeContact.fmu and VehicleCRH2C.fmu, the two
FMUs that solve the wheel-rail contact, through fmpy.

The rounded flat lowers the wheel's contact point by 0.5 d (1 - cos(2 pi s
/ L)) at s m past its leading edge, its centre on the rail where the wheel
stands at `wheel.flat.x` and every circumference 2 pi R after; evaluated
here, the contact forces the FMU returns are the Hertz forces of the
compression zWheel - z - eta less that drop, to 1e-8 of the force (Newton's
tolerance is 1e-10), while wheel 2 rolls over its flat. Out-of-range values
fail initialization by name, value and range; a saved state carries the
flats. The same flat struck through either FMU gives the same impact, and
the contact pair strikes it as the monolithic reference does.
"""

import math
import sys
import os
import pathlib

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Error

from conftest import Slave, monolithic_reference

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "study"))
from coupling import F, Case, run, run_contact  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = pathlib.Path(os.environ.get("CONTACT_FMU", ROOT / "target" / "fmu" / "TrackSubgradeContact.fmu"))
WHEELS = 4
SPEED = 69.4
H = 1e-4
# Wheel 2 crosses its flat (0.1 m, centre at 30.55 m) in 20 steps; its
# Hertz compression is about 0.09 mm, so a flat of 0.05 mm keeps it on the
# rail and one of 0.3 mm lifts it.
START = [(28.0, 8.0e-4), (30.5, 8.2e-4), (36.0, 7.9e-4), (38.5, 8.1e-4)]
FLAT = {"wheel.flat.length": 0.1, "wheel.flat.x": 30.55, "wheel[2].flat.depth": 3e-4}
SHALLOW = {**FLAT, "wheel[2].flat.depth": 5e-5}
TRACK = {"track.length": 60.48, "monitor.x": 32.76, "mudPumping.start": 27.72}


@pytest.fixture(scope="module")
def contact(tmp_path_factory):
    assert FMU.is_file(), f"{FMU} is missing: run `cargo run --release -p fmu_build` first"
    model = read_model_description(str(FMU))
    unzipped = extract(str(FMU), unzipdir=str(tmp_path_factory.mktemp("flat_fmu")))
    return model, unzipped


def hertz(dz, radius):
    g = 4.57e-8 * radius ** -0.149
    return (dz / g) ** 1.5 if dz > 0 else 0.0


def drop(x, depth, length, x_flat, radius):
    s = (x - x_flat + 0.5 * length) % (2 * math.pi * radius)
    return 0.5 * depth * (1 - math.cos(2 * math.pi * s / length)) if s <= length else 0.0


def start(slave, flat):
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    slave.set_named({**TRACK, **flat})
    for w, (x, z) in enumerate(START, start=1):
        slave.set_named({f"wheel[{w}].x": x, f"wheel[{w}].zWheel": z})
    slave.fmu.exitInitializationMode()


def forces_after(slave, steps, first=0):
    xs = [f"wheel[{w}].x" for w in range(1, WHEELS + 1)]
    for k in range(first, first + steps):
        slave.fmu.setRealInputDerivatives([slave.vr[x] for x in xs], [1] * WHEELS, [SPEED] * WHEELS)
        slave.fmu.doStep(k * H, H)
    return [slave.get(f"wheel[{w}].F") for w in range(1, WHEELS + 1)]


def test_forces_are_hertz_of_the_rail_less_the_flat(contact):
    slave = Slave(*contact, name="flat")
    try:
        start(slave, SHALLOW)
        radius = slave.get("wheel.radius")
        worst, deepest = 0.0, 0.0
        for k in range(21):
            if k:
                forces_after(slave, 1, k - 1)
            for w in range(1, WHEELS + 1):
                x = START[w - 1][0] + SPEED * H * k
                flat = drop(x, SHALLOW["wheel[2].flat.depth"], SHALLOW["wheel.flat.length"],
                            SHALLOW["wheel.flat.x"], radius) if w == 2 else 0.0
                deepest = max(deepest, flat)
                f, z_wheel, z, eta = (slave.get(f"wheel[{w}].{q}") for q in ("F", "zWheel", "z", "eta"))
                expected = hertz(z_wheel - z - eta - flat, radius)
                worst = max(worst, abs(f - expected) / expected)
        print(f"deepest drop {deepest:.3e} m, largest relative departure {worst:.1e}")
        assert deepest > 0.99 * SHALLOW["wheel[2].flat.depth"], "wheel 2 crosses the flat's centre"
        assert worst <= 1e-8
    finally:
        slave.close()


def test_a_deep_flat_lifts_its_wheel(contact):
    flat, plain = Slave(*contact, name="flat"), Slave(*contact, name="plain")
    try:
        start(flat, FLAT)
        start(plain, {})
        # At the end of initialization wheel 2 stands on its flat's leading
        # edge, where the drop is 0; seven steps later near its centre,
        # 0.3 mm down, three times its Hertz compression: it lifts.
        before = [flat.get(f"wheel[{w}].F") for w in range(1, WHEELS + 1)]
        assert before == pytest.approx([plain.get(f"wheel[{w}].F") for w in range(1, WHEELS + 1)], rel=1e-12)
        with_flat, without = forces_after(flat, 7), forces_after(plain, 7)
        assert with_flat[1] == 0.0 < without[1], (with_flat, without)
    finally:
        flat.close()
        plain.close()


@pytest.mark.parametrize("name, value, valid", [("wheel[3].flat.depth", 0.01, "[0, 0.005] m"),
                                                ("wheel.flat.length", 0.0, "(0, 0.5] m")])
def test_an_out_of_range_flat_is_refused_by_name(contact, name, value, valid):
    slave = Slave(*contact, name="bad")
    try:
        with pytest.raises(FMICallException) as failure:
            start(slave, {name: value})
        assert failure.value.status == fmi2Error
        assert any(name in m and valid in m for m in slave.errors()), slave.messages
    finally:
        slave.close()


def test_a_saved_state_carries_the_flats(contact):
    first = Slave(*contact, name="first")
    try:
        start(first, FLAT)
        saved = first.fmu.serializeFMUstate(first.fmu.getFMUstate())
        expected = forces_after(first, 10)
    finally:
        first.close()
    second = Slave(*contact, name="second")
    try:
        start(second, {})
        second.fmu.setFMUstate(second.fmu.deSerializeFMUstate(saved))
        assert second.get("wheel[2].flat.depth") == FLAT["wheel[2].flat.depth"]
        assert forces_after(second, 10) == expected
    finally:
        second.close()


def test_the_flat_strikes_alike_in_either_fmu_and_in_the_monolithic_reference():
    """A 0.05 m, 0.36 mm flat on the leading wheel, its centre on the rail
    at the monitoring section, at 250 km/h with irregularity: once in the
    contact track (the contact pair, plain Jacobi exchange), once in
    VehicleCRH2C (the iterative scheme of the force pair), and once in the
    monolithic reference (`coupled_reference`, vehicle and track in one
    scheme, the forces iterated to 1e-9 of the wheel load each step):
    three implementations of the flat and three couplings. Against the
    contact pair, the other two's peak wheel force and peak rail
    displacement at the section agree within 1 %, the accuracy asked of
    the pair (tests/python/test_contact_pair.py, 0.07 % measured without a
    flat): at the impact a force lagging one step of h moves the 1000 kg
    wheel by dF h^2 / (2 m), about 3e-10 m for 60 kN, against a Hertz
    compression of 1e-4 m."""
    fmus = ROOT / "target" / "fmu"
    base = dict(mud_length=0.0, speed_kmh=250.0, approach=12.0, travel=5.0)
    length, depth, x = 0.05, 0.05 ** 2 / (16 * 0.43), Case().monitor_x
    flat = {"wheel.flat.length": length, "wheel.flat.x": x, "wheel[1].flat.depth": depth}
    in_track = run_contact(str(fmus / "TrackSubgradeContact.fmu"), str(fmus / "VehicleCRH2CForceIn.fmu"),
                           Case(**base, track_overrides=flat))
    in_vehicle = run(str(fmus / "TrackSubgrade.fmu"), str(fmus / "VehicleCRH2C.fmu"),
                     Case(**base, vehicle_overrides=flat), scheme="iterative")
    reference = monolithic_reference(Case(**base), (depth, length, x))
    pair = (max(in_track[n].max() for n in F), in_track["monitor.rail.z"].max())
    others = {"VehicleCRH2C": (max(in_vehicle[n].max() for n in F), in_vehicle["monitor.rail.z"].max()),
              "monolithic": (reference["wheel_force_max_with_run_in"], reference["monitor_rail_max"])}
    assert pair[0] > 200e3 and others["monolithic"][0] > 200e3, "the flat strikes"
    for name, peaks in others.items():
        errors = [abs(a / b - 1) for a, b in zip(pair, peaks)]
        print(f"contact pair against {name}: peak force {pair[0] / 1e3:.2f} vs {peaks[0] / 1e3:.2f} kN, rail at "
              f"the section {pair[1] * 1e3:.4f} vs {peaks[1] * 1e3:.4f} mm: "
              f"{', '.join(f'{100 * e:.3f} %' for e in errors)}")
        assert max(errors) < 0.01, name
