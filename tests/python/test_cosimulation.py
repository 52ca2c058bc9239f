"""VehicleCRH2C.fmu on TrackSubgrade.fmu, coupled by study/coupling.py with
the iterative scheme, against the monolithic Rust reference
(`coupled_reference`, vehicle and track in one Newmark scheme) on the same
case: 6.3 m of mud pumping, 250 km/h, with irregularity, 100.8 m of track.
The issue asks for 1 %; both solve the same fixed point to 1e-9 of the
wheel load per step, so the agreement is far closer."""

import os
import sys

import numpy as np

from conftest import ROOT, monolithic_reference

sys.path.insert(0, str(ROOT / "study"))
from coupling import F, Z, Case, run  # noqa: E402

VEHICLE_FMU = os.environ.get("VEHICLE_FMU", str(ROOT / "target" / "fmu" / "VehicleCRH2C.fmu"))
CASE = Case(mud_length=6.3, speed_kmh=250.0, irregularity=True, track_length=100.8, approach=10.0, travel=25.0)
RUN_IN = 20.0


def test_iterative_cosimulation_matches_the_monolithic_reference(fmu_path):
    history = run(fmu_path, VEHICLE_FMU, CASE, scheme="iterative")
    rolling = history["time"] * CASE.speed_kmh / 3.6 >= RUN_IN
    force = max(history[name][rolling].max() for name in F)
    rail = max(history[name].max() for name in Z)
    reference = monolithic_reference(CASE)
    print(f"force {force:.6e} vs {reference['wheel_force_max']:.6e} N; "
          f"rail {rail:.6e} vs {reference['rail_under_wheels_max']:.6e} m; "
          f"{history['iterations'][1:].mean():.2f} iterations per step")
    assert 60e3 < force < 120e3 and 2e-3 < rail < 5e-3, "a plausible run over the void"
    assert abs(force - reference["wheel_force_max"]) < 0.01 * reference["wheel_force_max"]
    assert abs(rail - reference["rail_under_wheels_max"]) < 0.01 * reference["rail_under_wheels_max"]
    # What the two actually share: the same fixed point to the iteration tolerance.
    np.testing.assert_allclose([force, rail], [reference["wheel_force_max"], reference["rail_under_wheels_max"]],
                               rtol=1e-6)
