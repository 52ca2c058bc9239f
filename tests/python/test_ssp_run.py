"""study/ssp_run, the compiled fixed-step master the rolled study runs on,
with VehicleTrackContact.ssp ($VEHICLE_TRACK_CONTACT_SSP or
target/fmu/VehicleTrackContact.ssp).

Its exchange is coupling.run_contact's Jacobi exchange with 16 passes in
initialization mode: the same FMU calls with the same doubles, so the
runs agree to round-off (1e-9 of a signal's peak, the bound the libcosim
test of the same system holds). With those passes the car starts in the
joint static equilibrium, where libcosim's two do not reach it: the
wheel loads stay within 15 % of the static load from the first step,
where libcosim's test must leave out the first 5 m."""

import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, contact_pair_fmus, ssp_values

sys.path.insert(0, str(ROOT / "study"))
import compiled_run  # noqa: E402
from coupling import F, MONITOR, Z, Case, run_contact  # noqa: E402

SSP = pathlib.Path(os.environ.get("VEHICLE_TRACK_CONTACT_SSP", ROOT / "target" / "fmu" / "VehicleTrackContact.ssp"))
STEP = 1e-4  # s: the system's base step and solver.dt
CASE = Case(mud_length=0.0, irregularity=True, track_length=60.48, dt=STEP, approach=10.0, travel=10.0)
STEPS = round(CASE.travel / (CASE.speed_kmh / 3.6) / STEP)
SIGNALS = F + Z + MONITOR
STATIC = 28_000 * 9.81 / 4  # N, a quarter of the half car's weight


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    """The FMUs inside the SSP, so that coupling.py runs exactly those;
    and the master built."""
    fmus = contact_pair_fmus(SSP, tmp_path_factory.mktemp("ssp_run"))
    compiled_run.build()
    return fmus


def test_ssp_run_is_the_jacobi_exchange_started_in_the_joint_equilibrium(fmus):
    _, times, history = compiled_run.recorded_run(SSP, ssp_values(CASE), [("track", n) for n in SIGNALS], STEPS)
    reference = run_contact(fmus["track"], fmus["vehicle"], CASE, passes=16, place_wheels=False)
    np.testing.assert_array_equal(times, reference["time"][1:])
    worst = max(np.max(np.abs(history[n] - reference[n][1:])) / np.max(np.abs(reference[n][1:])) for n in SIGNALS)
    force = np.array([history[n] for n in F])
    print(f"ssp_run vs run_contact: {worst:.3e} of a signal's peak; wheel loads {force.min() / 1e3:.2f} to "
          f"{force.max() / 1e3:.2f} kN from the first step")
    assert worst < 1e-9
    assert np.all(np.abs(force - STATIC) < 0.15 * STATIC), (force.min(), force.max())
    assert abs(force.mean() - STATIC) < 0.02 * STATIC


def failure(*args):
    """ssp_run's exit status and message for `args` after the SSP."""
    done = subprocess.run([str(compiled_run.MASTER), str(SSP), *args], capture_output=True, text=True)
    return done.returncode, done.stderr


@pytest.mark.parametrize("args, named", [
    (["--set", "track.noSuchVariable=1"], "track.noSuchVariable: the FMU has no variable noSuchVariable"),
    (["--set", "rail.solver.dt=1e-4"], "rail.solver.dt: no component rail"),
    (["--set", "track.solver.dt=fast"], "track.solver.dt = fast: not a number"),
    (["--set", "track.window.enabled=maybe"], "track.window.enabled = maybe: not true, false, 1 or 0"),
    (["--record", "track.noSuchOutput"], "track.noSuchOutput: the FMU has no variable"),
    (["--step", "-1e-4"], "--step -1e-4: the step must be finite and above 0 s"),
    (["--set", "track.solver.dt=-1"], "parameter solver.dt = -1e0 is outside its valid range [0.0000001, 0.001] s"),
])
def test_bad_input_is_refused_with_its_name_and_value(fmus, tmp_path, args, named):
    status, message = failure("--steps", "1", "--out", str(tmp_path / "out.f64"), *args)
    assert status == 1, message
    assert named in message, message
    assert not (tmp_path / "out.f64").exists()
