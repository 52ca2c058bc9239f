"""simulate_fmu against the library's own run of the same case.

fmpy's simulate_fmu holds inputs over each communication step; the Rust
binary `track_run` drives TrackModel the same way. Both must give the same
rail displacement under the wheel to 1e-9 relative: the FMU adds nothing to
the numbers but the order of floating-point operations in time keeping."""

import os
import pathlib
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import QUICK, ROOT, SPEED, WHEEL_LOAD, X0

TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
H = 1e-3
STOP = 0.05


def library_run(explicit_soil):
    binary = TARGET / "release" / "track_run"
    assert binary.is_file(), f"{binary} is missing: `cargo build --release --bin track_run`"
    args = [QUICK["track.length"], QUICK["monitor.x"], QUICK["mudPumping.start"], X0, SPEED, WHEEL_LOAD, STOP, H,
            float(explicit_soil)]
    out = subprocess.run([str(binary)] + [repr(float(a)) for a in args], check=True, capture_output=True, text=True)
    return np.loadtxt(out.stdout.splitlines())


@pytest.mark.parametrize("explicit_soil", [False, True])
def test_simulate_fmu_matches_the_library_run(fmu_path, explicit_soil):
    signals = np.array(
        [(0.0, X0, WHEEL_LOAD), (STOP, X0 + SPEED * STOP, WHEEL_LOAD)],
        dtype=[("time", np.float64), ("wheel[1].x", np.float64), ("wheel[1].F", np.float64)],
    )
    result = simulate_fmu(fmu_path, stop_time=STOP, output_interval=H,
                          start_values={**QUICK, "solver.explicitSoil": explicit_soil},
                          input=signals, output=["wheel[1].z"])
    reference = library_run(explicit_soil)
    assert len(result) == len(reference)
    np.testing.assert_allclose(result["time"], reference[:, 0], rtol=0, atol=1e-12)
    z = result["wheel[1].z"]
    # The rail goes down under the moving wheel, 0.7 to 0.8 mm on the intact track.
    assert np.all((z > 0.7e-3) & (z < 0.8e-3))
    np.testing.assert_allclose(z, reference[:, 1], rtol=1e-9, atol=0)


def test_the_explicit_soil_reaches_the_fmu():
    """The two integrations of the soil give different rail motion, by more
    than the 1e-9 the agreement above is held to, so that test tells them
    apart."""
    implicit, explicit = library_run(False), library_run(True)
    departure = np.max(np.abs(explicit[:, 1] - implicit[:, 1])) / np.max(np.abs(implicit[:, 1]))
    print(f"explicit against implicit soil: {departure:.2e} of the peak rail displacement")
    assert departure > 1e-6, departure
