"""study/rolling.py, the study rolled long through a compiled master
(study/ssp_run, or libcosim): a short run against the same run of
study/coupling.py's fmpy master, and its statistics over the seeds
against numpy's.

ssp_run passes the outputs 16 times before the first step, libcosim
twice, stepping with h as a difference of nanosecond time points (1e-4 s
is 100 000 ns, 2e-4 s 200 000 ns, the same doubles), so their runs are
`run_contact(passes=16 or 2, place_wheels=False)` to round-off: 1e-9 of
each peak, as for VehicleTrackContact.ssp in
tests/python/test_contact_pair.py."""

import dataclasses
import pathlib
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "study"))
import compiled_run  # noqa: E402
import rolling  # noqa: E402
from conftest import contact_pair_fmus  # noqa: E402
from coupling import run_contact  # noqa: E402
from study import QUANTITIES, peaks  # noqa: E402

# A quarter of the half car's 28 t (the paper's CRH2C data).
STATIC = 28_000 * 9.81 / 4


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    return contact_pair_fmus(rolling.SSP, tmp_path_factory.mktemp("rolling_ssp"))


def test_the_static_wheel_load_is_a_quarter_of_the_car():
    load = rolling.static_wheel_load(rolling.SSP)
    print(f"static wheel load {load:.1f} N against {STATIC:.1f} N")
    assert abs(load / STATIC - 1) < 1e-12


@pytest.mark.parametrize("master, passes", [("ssp_run", 16), ("libcosim", 2)])
@pytest.mark.parametrize("explicit_soil, dt", [(False, rolling.STEP), (True, rolling.STEP), (True, 2 * rolling.STEP)])
def test_a_compiled_run_is_the_fmpy_run_of_the_same_case(fmus, explicit_soil, dt, master, passes):
    """6.3 m of mud pumping at 250 km/h with irregularity, seed 2, on the
    study's long line and window, the car from 25 m before the section
    over 35 m (the first 20 m the run-in), at the study's step and at a
    step the master is given (`--dt`)."""
    case = dataclasses.replace(rolling.long_case(6.3, 250.0, True, 2, explicit_soil, dt), approach=25.0, travel=35.0)
    if master == "ssp_run":
        compiled_run.build()
    executable = str(compiled_run.MASTER) if master == "ssp_run" else None
    got = rolling.run_case(rolling.SSP.read_bytes(), case, STATIC, executable)
    history = run_contact(fmus["track"], fmus["vehicle"], case, passes=passes, place_wheels=False)
    want = peaks({name: values[1:] for name, values in history.items()}, STATIC, 250.0 / 3.6)
    errors = {q: abs(got[q] - want[q]) / abs(want[q]) for q, _, _ in QUANTITIES}
    worst = max(errors, key=errors.get)
    print(f"{master}, explicit soil {explicit_soil}, h = {dt:g} s: wheel force {got['wheel_force'] / 1e3:.3f} kN, section rail "
          f"{got['rail_displacement'] * 1e3:.4f} mm; worst {worst} {errors[worst]:.2e}")
    assert 60e3 < got["wheel_force"] < 120e3, "a plausible run"
    assert got["rail_displacement"] > 1e-3, "the car passed the section"
    assert errors[worst] < 1e-9


def test_the_summary_is_numpy_statistics_over_the_seeds():
    rng = np.random.default_rng(7)
    results = []
    for seed in range(1, 6):
        case = rolling.long_case(6.3, 250.0, True, seed, False)
        results.append({"case": case, **{q: rng.uniform(1, 2) for q, _, _ in QUANTITIES}})
    smooth = rolling.long_case(6.3, 250.0, False, 1, False)
    results.append({"case": smooth, **{q: 1.5 for q, _, _ in QUANTITIES}})
    summary = {row["case"]: row for row in rolling.summarize(results)}
    for q, _, _ in QUANTITIES:
        values = np.array([r[q] for r in results[:5]])
        row = summary[(6.3, 250.0, True)][q]
        assert row["seed1"] == values[0]
        assert row["mean"] == pytest.approx(values.mean(), rel=1e-15)
        assert row["std"] == pytest.approx(values.std(ddof=1), rel=1e-12)
        assert (row["min"], row["max"]) == (values.min(), values.max())
        assert summary[(6.3, 250.0, False)][q]["std"] == 0.0
    assert summary[(6.3, 250.0, True)]["seeds"] == 5


def test_the_runs_file_reads_back_as_written(tmp_path):
    """`--report` summarizes a runs.csv without running: what it reads
    is what the run wrote, but for the round-off of the units' scales
    (a value times its scale and back: 2 ulp)."""
    rng = np.random.default_rng(11)
    results = [{"case": rolling.long_case(m, kmh, True, seed, False, dt), "wall": rng.uniform(5, 9),
                **{q: rng.uniform(1e-4, 2e5) for q, _, _ in QUANTITIES}}
               for m in (0.0, 3.15, 6.3) for kmh in (200.0, 350.0) for seed, dt in ((1, 1e-4), (2, 5e-5))]
    rolling.write(results, rolling.summarize(results), {q: "n/a" for q in rolling.THRESHOLDS}, tmp_path)
    back = rolling.read_runs(tmp_path / "runs.csv")
    assert len(back) == len(results)
    by_case = {(rolling.key(r["case"]), r["case"].seed): r for r in back}
    for r in results:
        got = by_case[(rolling.key(r["case"]), r["case"].seed)]
        for q, _, _ in QUANTITIES:
            assert got[q] == pytest.approx(r[q], rel=4.5e-16), q
        assert got["wall"] == r["wall"]
        assert got["case"].dt == r["case"].dt


def test_the_largest_departure_names_the_peak_and_the_run():
    """Two studies' runs compared peak by peak: the worst relative
    departure is found, runs the other study lacks and its zero peaks
    are left out."""
    def run(mud, seed, **peaks_si):
        values = {q: 1.0 for q, _, _ in QUANTITIES}
        values.update(peaks_si)
        return {"case": rolling.long_case(mud, 250.0, True, seed, False), **values}

    ours = [run(0.0, 1, wheel_force=1.01), run(6.3, 2, slab_acceleration=1.5, base_acceleration=7.0),
            run(6.3, 3, rail_displacement=9.0)]
    theirs = [run(0.0, 1), run(6.3, 2, slab_acceleration=1.2, base_acceleration=0.0)]
    d, q, case = rolling.largest_departure(ours, theirs)
    assert q == "slab_acceleration" and case == (6.3, 250.0, True, 2)
    assert abs(d - 0.25) < 1e-12
    assert rolling.largest_departure(ours, []) is None
    per_quantity = rolling.largest_departures(ours, theirs)
    assert set(per_quantity) == {q for q, _, _ in QUANTITIES}
    # Seed 2's base acceleration is 0 in theirs: only seed 1's compares.
    assert per_quantity["base_acceleration"] == (0.0, (0.0, 250.0, True, 1))
    assert per_quantity["wheel_force"][1] == (0.0, 250.0, True, 1)
    assert abs(per_quantity["wheel_force"][0] - 0.01) < 1e-12
    assert per_quantity["rail_displacement"][0] == 0.0
