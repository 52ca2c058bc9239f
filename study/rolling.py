"""The paper's study rolled long, through a compiled master: ssp_run
(study/ssp_run, built here; `--master libcosim` for libcosim) runs
VehicleTrackContact.ssp (TrackSubgradeContact + VehicleCRH2CForceIn, a
plain Jacobi exchange at h = solver.dt = 1e-4 s (`--dt`), started in the joint
static equilibrium, which libcosim's start is not) for every case, on the
long roll of study/vehicle_figures.py: a 504 m line computed on the
moving window, the car rolling 340 m, 320 m of them after the 20 m run-in
the peaks leave out, with the monitoring section and the mud-pumping zone
200 m after the car centre's start; `--seeds` irregularity seeds (5) per
irregular case, one run per smooth case.

Writes, in `--out` (out/rolling), every run's peaks (runs.csv), per case
each quantity's peak for seed 1 beside the mean, standard deviation, least
and largest over the seeds (summary.csv), and Table 2's limiting lengths
from the seeds' means (limits.csv); prints them, Table 2's least and
largest limits over the seeds, and the study's wall time. `--report
RUNS_CSV` prints and writes the same from a runs.csv, without running;
`--against RUNS_CSV` also prints the largest relative departure of a
peak from the same run in another runs.csv (two builds' studies).

    .venv/bin/python study/rolling.py [--seeds 5] [--speeds 200 250 300 350]
        [--lengths 0 ... 6.3] [--smooth] [--workers N] [--explicit-soil] [--dt S] [--master ssp_run|libcosim]
    .venv/bin/python study/rolling.py --report study/results/rolling_runs.csv [--against OTHER_RUNS_CSV]

The default is the 44 irregular cases of the paper's sweep (4 speeds, 11
lengths); `--smooth` adds the 44 on smooth rail. Needs `cargo run --release
-p fmu_build` first (target/fmu/VehicleTrackContact.ssp).
"""

import argparse
import csv
import os
import pathlib
import statistics
import tempfile
import time
import zipfile

from coupling import Case
from study import PAPER_LIMITS, QUANTITIES, SPANS, SPEEDS, THRESHOLDS, limiting_length, peaks
from vehicle_figures import LONG

ROOT = pathlib.Path(__file__).resolve().parents[1]
SSP = ROOT / "target" / "fmu" / "VehicleTrackContact.ssp"
# s: the study's solver.dt and communication step, the FMUs' default.
# Twice it halves the steps but leaves the slab's acceleration under a
# passing wheel up to 18 % low (docs/paper-comparison.md, "The study's
# time step").
STEP = 1e-4
TRACK_OUT = ["wheel[1].F", "wheel[2].F", "wheel[3].F", "wheel[4].F",
             "monitor.rail.z", "monitor.slab.z", "monitor.slab.a", "monitor.base.z", "monitor.base.a",
             "monitor.subgrade.z", "monitor.subgrade.v", "monitor.subgrade.a"]


def long_case(mud, kmh, irregular, seed, explicit_soil, dt=STEP):
    """One run of the sweep on the long roll, at solver.dt = h = `dt` s."""
    return Case(mud_length=mud, speed_kmh=kmh, irregularity=irregular, seed=seed, explicit_soil=explicit_soil,
                dt=dt, **LONG)


def static_wheel_load(ssp):
    """A quarter of the car's weight, N, from the vehicle's default masses
    in the SSP's vehicle FMU: a symmetric car stands on its four wheels
    alike."""
    from fmpy import read_model_description

    with tempfile.TemporaryDirectory() as tmp, zipfile.ZipFile(ssp) as archive:
        name = next(n for n in archive.namelist() if n.endswith("VehicleCRH2CForceIn.fmu"))
        md = read_model_description(archive.extract(name, tmp))
    start = {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type == "Real"}
    return (start["vehicle.bodyMass"] + 2 * start["vehicle.bogieMass"] + 4 * start["vehicle.wheelMass"]) * 9.81 / 4


def run_case(ssp_bytes, case, load, master=None):
    """One run of `case` on a worker (the SSP arrives as bytes) for a car of
    static wheel load `load` N, by `master` (the path of ssp_run, or None
    for libcosim): its peaks, SI units, and wall time, s."""
    from libcosim_run import ssp_values

    if master is None:
        from libcosim_run import recorded_run
    else:
        import functools

        import compiled_run

        recorded_run = functools.partial(compiled_run.recorded_run, master=master)

    speed = case.speed_kmh / 3.6
    steps = int(round(case.travel / speed / case.dt))
    signals = [("track", n) for n in TRACK_OUT] + [("vehicle", "body.a")]
    with tempfile.TemporaryDirectory() as tmp:
        path = pathlib.Path(tmp) / "VehicleTrackContact.ssp"
        path.write_bytes(ssp_bytes)
        try:
            wall, times, history = recorded_run(path, ssp_values(case), signals, steps, step=case.dt)
        except RuntimeError as e:
            raise RuntimeError(f"{case}: {e}") from e
    history["time"] = times
    if len(times) < steps - 1:
        raise RuntimeError(f"{case}: {len(times)} samples of {steps} steps")
    return {"case": case, "wall": wall, **peaks(history, load, speed)}


def key(case):
    """(mud m, km/h, irregular), the case a run is a seed of."""
    return case.mud_length, case.speed_kmh, case.irregularity


def summarize(results):
    """Per case (mud, km/h, irregular): per quantity, seed 1's peak and the
    mean, standard deviation, least and largest over the seeds."""
    groups = {}
    for r in results:
        groups.setdefault(key(r["case"]), {})[r["case"].seed] = r
    summary = []
    for case in sorted(groups, key=lambda k: (not k[2], k[1], k[0])):
        runs = groups[case]
        row = {"case": case, "seeds": len(runs)}
        for q, _, _ in QUANTITIES:
            values = [runs[s][q] for s in sorted(runs)]
            row[q] = {"seed1": runs[min(runs)][q], "mean": statistics.fmean(values),
                      "std": statistics.stdev(values) if len(values) > 1 else 0.0,
                      "min": min(values), "max": max(values)}
        summary.append(row)
    return summary


def table2(points):
    """Table 2 from `points`, (mud m, peaks in SI units) of irregular runs
    over all speeds: per quantity the limiting length, m, at which the
    largest peak per length reaches the threshold; None where it never
    does, NaN with fewer than three lengths."""
    units = {q: s for q, _, s in QUANTITIES}
    lengths = sorted({m for m, _ in points})
    limits = {}
    for q, threshold in THRESHOLDS.items():
        worst = [max(p[q] * units[q] for m, p in points if m == length) for length in lengths]
        limits[q] = limiting_length(lengths, worst, threshold) if len(lengths) > 2 else float("nan")
    return limits


def limit_text(limit, lengths):
    if limit is None:
        return f">{max(lengths):g}"
    return "n/a" if limit != limit else f"{limit:.2f}"


def read_runs(path):
    """The runs of a runs.csv, as `run_case` returns them."""
    scales = {f"{q}_{u}": (q, s) for q, u, s in QUANTITIES}
    results = []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            # Files written before the step was a column ran at 1e-4 s.
            case = long_case(float(row["mud_length_m"]), float(row["speed_kmh"]), row["irregularity"] == "1",
                             int(row["seed"]), False, float(row.get("dt_s", 1e-4)))
            peaks_si = {scales[k][0]: float(v) / scales[k][1] for k, v in row.items() if k in scales}
            results.append({"case": case, "wall": float(row["wall_s"]), **peaks_si})
    return results


def write(results, summary, limits, out):
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "runs.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["irregularity", "speed_kmh", "mud_length_m", "seed", "dt_s"]
                        + [f"{q}_{u}" for q, u, _ in QUANTITIES] + ["wall_s"])
        for r in sorted(results, key=lambda r: (not r["case"].irregularity, *key(r["case"])[1::-1], r["case"].seed)):
            c = r["case"]
            writer.writerow([int(c.irregularity), c.speed_kmh, c.mud_length, c.seed, c.dt]
                            + [r[q] * s for q, _, s in QUANTITIES] + [r["wall"]])
    with open(out / "summary.csv", "w", newline="") as f:
        writer = csv.writer(f)
        stats = ["seed1", "mean", "std", "min", "max"]
        writer.writerow(["irregularity", "speed_kmh", "mud_length_m", "seeds"]
                        + [f"{q}_{u}_{s}" for q, u, _ in QUANTITIES for s in stats])
        for row in summary:
            mud, kmh, irregular = row["case"]
            writer.writerow([int(irregular), kmh, mud, row["seeds"]]
                            + [row[q][s] * scale for q, _, scale in QUANTITIES for s in stats])
    with open(out / "limits.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["quantity", "threshold", "model_limit_m_seed_means", "paper_limit_m"])
        for q, threshold in THRESHOLDS.items():
            writer.writerow([q, threshold, limits[q], PAPER_LIMITS[q]])


def report(results, out):
    """Writes the runs, their summary and Table 2 into `out` and prints the
    summary, Table 2 from the seeds' means and its range over the seeds."""
    summary = summarize(results)
    irregular = [r for r in results if r["case"].irregularity]
    lengths = sorted({r["case"].mud_length for r in irregular})
    means = table2([(row["case"][0], {q: row[q]["mean"] for q, _, _ in QUANTITIES})
                    for row in summary if row["case"][2]])
    per_seed = [table2([(r["case"].mud_length, r) for r in irregular if r["case"].seed == seed])
                for seed in sorted({r["case"].seed for r in irregular})]
    write(results, summary, {q: limit_text(v, lengths) for q, v in means.items()}, out)
    units = {q: (u, s) for q, u, s in QUANTITIES}
    print("\nper case: seed 1's peak, and mean +- standard deviation [least, largest] over the seeds")
    for row in summary:
        mud, kmh, irregular_case = row["case"]
        print(f"{kmh:g} km/h, mud {mud:g} m, {'irregular' if irregular_case else 'smooth'}, {row['seeds']} seeds:")
        for q, (unit, scale) in units.items():
            s = {k: v * scale for k, v in row[q].items()}
            print(f"  {q:>22} {s['seed1']:>9.4g}   {s['mean']:>9.4g} +- {s['std']:<8.3g} "
                  f"[{s['min']:.4g}, {s['max']:.4g}] {unit}")
    print("\nTable 2, limiting mud-pumping length (m): quantity, threshold, from the seeds' means, "
          "least and largest over the seeds, paper")
    for q, threshold in THRESHOLDS.items():
        seeds = [limit_text(limits[q], lengths) for limits in per_seed]
        known = [limits[q] for limits in per_seed if limits[q] is not None and limits[q] == limits[q]]
        if seeds and len(known) == len(seeds):
            spread = f"{min(known):.2f} to {max(known):.2f}"
        else:
            spread = ", ".join(sorted(set(seeds))) or "n/a"
        print(f"  {q:>22} {threshold:>7g} {limit_text(means[q], lengths):>8} {spread:>14} {PAPER_LIMITS[q]:>6}")
    print("\nthe runs' own wall time per speed: runs, median, total")
    for kmh in sorted({r["case"].speed_kmh for r in results}):
        walls = [r["wall"] for r in results if r["case"].speed_kmh == kmh]
        print(f"  {kmh:>5g} km/h {len(walls):>4} {statistics.median(walls):>7.1f} s {sum(walls):>8.0f} s")


def largest_departures(results, other):
    """Per quantity, the largest relative departure of a peak of `results`
    from the same run's in `other` (both as `run_case` returns them), as
    {quantity: (departure, run key)}; runs missing from `other` and zero
    peaks there are left out, and so are quantities no peak compares in."""
    def run_key(case):
        return (*key(case), case.seed)

    theirs = {run_key(r["case"]): r for r in other}
    worst = {}
    for r in results:
        o = theirs.get(run_key(r["case"]))
        if o is None:
            continue
        for q, _, _ in QUANTITIES:
            if o[q] != 0.0:
                d = abs(r[q] - o[q]) / abs(o[q])
                if q not in worst or d > worst[q][0]:
                    worst[q] = (d, run_key(r["case"]))
    return worst


def largest_departure(results, other):
    """The largest of [`largest_departures`], as (departure, quantity, run
    key); None when no peak compares."""
    worst = largest_departures(results, other)
    if not worst:
        return None
    q = max(worst, key=lambda q: worst[q][0])
    return worst[q][0], q, worst[q][1]


def print_departure(results, against):
    def run(run_key):
        mud, kmh, irregular, seed = run_key
        return f"{kmh:g} km/h, mud {mud:g} m, {f'seed {seed}' if irregular else 'smooth'}"

    other = read_runs(against)
    worst = largest_departure(results, other)
    if worst is None:
        print(f"\nno run of {against} compares with these")
        return
    d, q, run_key = worst
    print(f"\nlargest departure of a peak from {against}: {d:.2e} (relative), {q} at {run(run_key)}")
    print("per quantity, the largest departure on intact track and with mud pumping:")
    for label, chosen in [("intact", lambda c: c.mud_length == 0.0), ("mud", lambda c: c.mud_length > 0.0)]:
        some = largest_departures([r for r in results if chosen(r["case"])], other)
        for q, _, _ in QUANTITIES:
            if q in some:
                print(f"  {label:6s} {q:24s} {some[q][0]:.2e} at {run(some[q][1])}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5,
                        help="irregularity seeds per irregular case (0 with --smooth: no irregular case)")
    parser.add_argument("--speeds", type=float, nargs="+", default=SPEEDS, help="km/h")
    parser.add_argument("--lengths", type=float, nargs="+", default=SPANS, help="mud-pumping lengths, m")
    parser.add_argument("--smooth", action="store_true", help="also every case on smooth rail (one run each)")
    parser.add_argument("--workers", type=int, default=os.cpu_count(), help="local cluster size")
    parser.add_argument("--explicit-soil", action="store_true",
                        help="the subgrade integrated explicitly (solver.explicitSoil)")
    parser.add_argument("--dt", type=float, default=STEP,
                        help=f"solver.dt and communication step, s (default {STEP:g})")
    parser.add_argument("--ssp", type=pathlib.Path, default=SSP)
    parser.add_argument("--master", choices=["ssp_run", "libcosim"], default="ssp_run",
                        help="the compiled master that runs the SSP (default ssp_run, built here)")
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "out" / "rolling")
    parser.add_argument("--report", type=pathlib.Path, metavar="RUNS_CSV",
                        help="no run: the summary and Table 2 of the runs in a runs.csv this script wrote")
    parser.add_argument("--against", type=pathlib.Path, metavar="RUNS_CSV",
                        help="also print the largest relative departure of a peak from the same run in a runs.csv")
    args = parser.parse_args()
    if args.report:
        results = read_runs(args.report)
        report(results, args.out)
        if args.against:
            print_departure(results, args.against)
        return
    if args.seeds < 0 or (args.seeds == 0 and not args.smooth):
        parser.error(f"--seeds {args.seeds}: give at least one seed, or 0 with --smooth for the smooth cases alone")
    if not args.dt > 0:
        parser.error(f"--dt {args.dt}: give a step above 0 s (the FMUs take 1e-7 to 1e-3 s)")
    if not args.ssp.is_file():
        raise SystemExit(f"{args.ssp} is missing: run `cargo run --release -p fmu_build` first")

    from dask.distributed import Client, LocalCluster, as_completed

    master = None
    if args.master == "ssp_run":
        import compiled_run

        compiled_run.build()
        master = str(compiled_run.MASTER)

    runs = [(m, s, True, seed) for s in args.speeds for m in args.lengths for seed in range(1, args.seeds + 1)]
    if args.smooth:
        runs += [(m, s, False, 1) for s in args.speeds for m in args.lengths]
    # The slowest first, so that no worker is left with a long run at the end.
    cases = sorted((long_case(*run, args.explicit_soil, args.dt) for run in runs), key=lambda c: c.speed_kmh)
    print(f"{len(cases)} runs of {LONG['travel']:g} m, {'explicit' if args.explicit_soil else 'implicit'} soil, "
          f"h = {args.dt:g} s, {args.workers} workers, {args.master}", flush=True)
    cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None)
    client = Client(cluster)
    start = time.perf_counter()
    try:
        # The modules a case's run needs, on every worker, local or remote.
        for module in ["coupling.py", "study.py", "vehicle_figures.py", "libcosim_run.py", "compiled_run.py"]:
            client.upload_file(str(pathlib.Path(__file__).with_name(module)))
        ssp = client.scatter(args.ssp.read_bytes(), broadcast=True)
        load = static_wheel_load(args.ssp)
        futures = [client.submit(run_case, ssp, c, load, master, pure=False) for c in cases]
        results = []
        for k, future in enumerate(as_completed(futures), 1):
            r = future.result()
            results.append(r)
            c = r["case"]
            print(f"[{k}/{len(cases)}] {c.speed_kmh:g} km/h, mud {c.mud_length:g} m, "
                  f"{f'seed {c.seed}' if c.irregularity else 'smooth'}: {r['wall']:.1f} s "
                  f"({time.perf_counter() - start:.0f} s elapsed)", flush=True)
    finally:
        client.close()
        cluster.close()
    elapsed = time.perf_counter() - start
    report(results, args.out)
    if args.against:
        print_departure(results, args.against)
    walls = [r["wall"] for r in results]
    print(f"\n{len(results)} runs in {elapsed:.0f} s on {args.workers} workers "
          f"(runs: median {statistics.median(walls):.1f} s, total {sum(walls):.0f} s); outputs in {args.out}")


if __name__ == "__main__":
    main()
