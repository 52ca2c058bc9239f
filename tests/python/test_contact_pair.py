"""The contact inside the track: VehicleCRH2CForceIn.fmu on
TrackSubgradeContact.fmu, exchanged as a plain fixed-step master does
(Jacobi or Gauss–Seidel, values only, no rollback) at solver.dt = h =
1e-4 s, and their system VehicleTrackContact.ssp
($VEHICLE_TRACK_CONTACT_SSP or target/fmu/VehicleTrackContact.ssp) in
fmpy's SSP player and in libcosim.

Accuracy against the iterative scheme of the force-in pair (TrackSubgrade +
VehicleCRH2C, study/coupling.py, which reproduces the monolithic reference
to 1e-6): the issue asks for 1 % in the peak wheel force and the peak rail
displacement, over the car on intact track and on 6.3 m of mud pumping, at
250 and 350 km/h, with irregularity. 1 % is the tolerance here. The
emulated exchange (src/exchange.rs, `cargo test --test contact_exchange`)
errs by under 1 % of the static load in the force at any step; the FMU
pair differs from it only in its first step, where a plain master's wheel
positions are held.
"""

import os
import pathlib
import sys

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet
from libcosimpy.CosimObserver import CosimObserver

from conftest import (ROOT, SSP_NS as NS, contact_pair_fmus, contact_system_connections, contact_system_ssd, libcosim_execution,
                      ssp_values, system_connections)

sys.path.insert(0, str(ROOT / "study"))
from coupling import F, MONITOR, Z, Case, run, run_contact  # noqa: E402

FMU_DIR = ROOT / "target" / "fmu"
TRACK = os.environ.get("TRACK_FMU", str(FMU_DIR / "TrackSubgrade.fmu"))
VEHICLE = os.environ.get("VEHICLE_FMU", str(FMU_DIR / "VehicleCRH2C.fmu"))
SSP = pathlib.Path(os.environ.get("VEHICLE_TRACK_CONTACT_SSP", FMU_DIR / "VehicleTrackContact.ssp"))
STEP = 1e-4  # s: the default solver.dt, and the communication step
STATIC = 28_000 * 9.81 / 4  # N, a quarter of the half car's weight


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    """The FMUs inside the SSP, so that coupling.py runs exactly those."""
    return contact_pair_fmus(SSP, tmp_path_factory.mktemp("contact_ssp"))


def peaks(history):
    return (max(history[n].max() for n in F), max(history[n].max() for n in Z), history["monitor.rail.z"].max())


REFERENCES = {}


def reference_peaks(case):
    """The iterative run's peaks, once per case for both orders."""
    key = (case.mud_length, case.speed_kmh)
    if key not in REFERENCES:
        REFERENCES[key] = peaks(run(TRACK, VEHICLE, case, scheme="iterative"))
    return REFERENCES[key]


@pytest.mark.parametrize("order", ["jacobi", "gauss-seidel"])
@pytest.mark.parametrize("mud, kmh", [(0.0, 250.0), (6.3, 250.0), (0.0, 350.0), (6.3, 350.0)])
def test_plain_exchange_matches_the_iterative_reference(fmus, mud, kmh, order):
    """The car from 10 m before the zone over 15 m, on the 100.8 m track,
    in either order of a plain master."""
    case = Case(mud_length=mud, speed_kmh=kmh, approach=0.5 * mud + 10.0, travel=15.0)
    contact = run_contact(fmus["track"], fmus["vehicle"], case, order=order)
    got, want = peaks(contact), reference_peaks(case)
    errors = [abs(g / w - 1) for g, w in zip(got, want)]
    print(f"{order}, {mud} m, {kmh:.0f} km/h: peak force {got[0] / 1e3:.3f} vs {want[0] / 1e3:.3f} kN, rail under the "
          f"wheels {got[1] * 1e3:.4f} vs {want[1] * 1e3:.4f} mm, at the section {got[2] * 1e3:.4f} vs "
          f"{want[2] * 1e3:.4f} mm; errors {', '.join(f'{100 * e:.3f} %' for e in errors)}")
    assert 60e3 < got[0] < 120e3, "a plausible run"
    assert max(errors) < 0.01


def test_initialization_passes_reach_the_joint_static_state(fmus):
    """Before the first step the force-in vehicle takes one Newton step on
    the track's static solve per pass. Expected from its contraction (the
    rail's coupling between wheels, which the step leaves out): under 15 %
    of the static load after libcosim's two passes, under 1 % after four
    and 0.1 % after six."""
    case = Case(mud_length=6.3, approach=13.15, travel=0.0)
    for passes, tolerance in ((2, 0.15), (4, 0.01), (6, 0.001)):
        history = run_contact(fmus["track"], fmus["vehicle"], case, passes=passes)
        start = np.array([history[n][0] for n in F])
        worst = np.max(np.abs(start - STATIC)) / STATIC
        print(f"{passes} passes: wheel loads {np.round(start / 1e3, 3)} kN, {100 * worst:.3f} % off")
        assert worst < tolerance, passes


# The SSP, on the short intact track of conftest.QUICK with irregularity
# (monitor at 32.76 m): the car centre starts at 22.76 m and runs 10 m.
SSP_CASE = Case(mud_length=0.0, irregularity=True, track_length=60.48, dt=STEP, approach=10.0, travel=10.0)
SSP_STEPS = round(SSP_CASE.travel / (SSP_CASE.speed_kmh / 3.6) / STEP)
TRACK_SIGNALS = F + Z + MONITOR


def test_the_system_file_is_ssp_1_0_and_binds_the_default_step():
    root = contact_system_ssd(SSP)
    for component in root.iterfind("ssd:System/ssd:Elements/ssd:Component", NS):
        value = component.find("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet/"
                               "ssv:Parameters/ssv:Parameter/ssv:Real", NS).get("value")
        assert float(value) == STEP
    connections = system_connections(root)
    assert connections == contact_system_connections(4)
    algorithm = root.find("ssd:DefaultExperiment/ssd:Annotations/ssc:Annotation/osp:Algorithm/"
                          "osp:FixedStepAlgorithm", NS)
    assert float(algorithm.get("baseStepSize")) == STEP
    assert algorithm.get("numWorkerThreads") == "0"


@pytest.mark.skipif(not os.path.isdir("/proc/self/task"), reason="counts the process's threads in /proc")
def test_libcosim_steps_the_system_on_the_calling_thread():
    """The system file gives libcosim no worker threads: the track takes
    nearly all of a step, and a hand-over to a worker per step cost about
    14 % of a one-car step (docs/performance.md, "libcosim on the calling
    thread"). libcosim's default starts a pool with each execution."""
    threads = len(os.listdir("/proc/self/task"))
    execution, _, _ = libcosim_execution(str(SSP), ssp_values(SSP_CASE))
    assert execution.step(step_count=3)
    assert len(os.listdir("/proc/self/task")) == threads


# m of travel before the players' runs are checked, as for VehicleTrack.ssp:
# neither player starts in the joint static state. fmpy's first step puts
# the track's wheels at x = 0 (up to 5.1 MN there, against the
# irregularity at the track end); libcosim's first pass reads the track's
# forces for wheels still at x = 0 (up to 1.5 MN in the first metre).
RUN_IN = 5.0


def assert_stable(force, rail):
    """The wheels carry the car's weight to 2 %, every load within 15 % of
    the static one, the rail under them 0.5 to 1 mm down."""
    assert abs(force.mean() - STATIC) < 0.02 * STATIC
    assert np.all(np.abs(force - STATIC) < 0.15 * STATIC), (force.min(), force.max())
    assert 0.5e-3 < rail.max() < 1.0e-3


def test_fmpy_ssp_player_runs_the_pair_stably_at_the_default_step(fmus):
    """fmpy passes nothing before the first step and feeds 0 to every input
    in it; coupling.run_contact(passes=0, zero_first_step=True) makes the
    same calls, so the runs are bitwise equal."""
    values = {"track.solver.dt": STEP, "vehicle.solver.dt": STEP}
    values.update(ssp_values(SSP_CASE))
    parameters = ParameterSet(name="case", parameters=[Parameter(name=k, value=v) for k, v in values.items()])
    result = simulate_ssp(str(SSP), stop_time=(SSP_STEPS - 0.5) * STEP, step_size=STEP, parameter_set=parameters)
    reference = run_contact(fmus["track"], fmus["vehicle"], SSP_CASE, passes=0, place_wheels=False,
                            zero_first_step=True)
    assert len(result) == SSP_STEPS
    for name in TRACK_SIGNALS:
        np.testing.assert_array_equal(result[f"track.{name}"], reference[name][1:], err_msg=name)
    rolling = reference["time"][1:] * SSP_CASE.speed_kmh / 3.6 >= RUN_IN
    force = np.array([result[f"track.{n}"][rolling] for n in F])
    rail = np.array([result[f"track.{n}"][rolling] for n in Z])
    print(f"fmpy: wheel loads {force.min() / 1e3:.1f} to {force.max() / 1e3:.1f} kN after {RUN_IN} m; "
          f"before, up to {max(result[f'track.{n}'].max() for n in F) / 1e3:.1f} kN")
    assert_stable(force, rail)


def test_libcosim_runs_the_pair_stably_at_the_default_step(fmus):
    """libcosim passes the outputs twice before the first step; it hands the
    FMUs h as the difference of nanosecond time points (1e-4 s is 100 000
    ns, exactly the same double), so its run is coupling.run_contact with
    two passes, to round-off (1e-9 of a signal's peak, as for
    VehicleTrack.ssp)."""
    execution, index, refs = libcosim_execution(str(SSP), ssp_values(SSP_CASE))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    signals = {n: np.empty(SSP_STEPS) for n in TRACK_SIGNALS}
    track_refs = [refs["track"][n] for n in TRACK_SIGNALS]
    for k in range(SSP_STEPS):
        assert execution.step(step_count=1)
        for n, value in zip(TRACK_SIGNALS, observer.last_real_values(slave_index=index["track"],
                                                                     variable_references=track_refs)):
            signals[n][k] = value
    reference = run_contact(fmus["track"], fmus["vehicle"], SSP_CASE, passes=2, place_wheels=False)
    worst = max(np.max(np.abs(signals[n] - reference[n][1:])) / np.max(np.abs(reference[n][1:]))
                for n in TRACK_SIGNALS)
    force = np.array([signals[n] for n in F])
    rolling = reference["time"][1:] * SSP_CASE.speed_kmh / 3.6 >= RUN_IN
    print(f"libcosim vs run_contact: {worst:.3e} of a signal's peak; wheel loads {force[:, rolling].min() / 1e3:.1f} "
          f"to {force[:, rolling].max() / 1e3:.1f} kN after {RUN_IN} m, up to {force.max() / 1e3:.1f} kN before")
    assert worst < 1e-9
    assert_stable(force[:, rolling], np.array([signals[n][rolling] for n in Z]))
