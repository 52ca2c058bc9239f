"""The paper's parametric study through the two FMUs, run in parallel with
Dask's distributed scheduler.

Mud-pumping length 0 to 6.3 m in steps of one fastener span, speeds 200,
250, 300 and 350 km/h, with and without irregularity (`--full`), or only
the reference case (250 km/h, 0 and 6.3 m, with irregularity) by default.
Writes peaks.csv, the figures corresponding to the paper's Figures 5 to 9,
and the limiting mud-pumping lengths of Table 2 (limits.csv), and prints
them. Cases run on a local cluster of this machine's cores, or on an
existing scheduler given by `--scheduler tcp://host:8786`; the FMUs travel
with the tasks, so workers need no shared file system.
"""

import argparse
import csv
import os
import pathlib
import tempfile
import time

import numpy as np

from coupling import F, Case, run, run_contact

ROOT = pathlib.Path(__file__).resolve().parents[1]
SPANS = [round(0.63 * k, 2) for k in range(11)]
SPEEDS = [200.0, 250.0, 300.0, 350.0]

# Peak quantities: name, unit, scale to that unit.
QUANTITIES = [
    ("body_acceleration", "m/s2", 1.0),
    ("reduction_ratio", "-", 1.0),
    ("wheel_force", "kN", 1e-3),
    ("rail_displacement", "mm", 1e3),
    ("slab_displacement", "mm", 1e3),
    ("base_displacement", "mm", 1e3),
    ("slab_acceleration", "m/s2", 1.0),
    ("base_acceleration", "m/s2", 1.0),
    ("subgrade_displacement", "mm", 1e3),
    ("subgrade_velocity", "mm/s", 1e3),
    ("subgrade_acceleration", "m/s2", 1.0),
]
# Table 2 of the paper (TB10761-2013), in the units above.
THRESHOLDS = {
    "reduction_ratio": 0.65,
    "wheel_force": 170.0,
    "rail_displacement": 2.0,
    "slab_displacement": 0.3,
    "slab_acceleration": 300.0,
    "subgrade_displacement": 0.22,
    "subgrade_acceleration": 10.0,
    "subgrade_velocity": 12.0,
}
PAPER_LIMITS = {
    "reduction_ratio": ">6.3", "wheel_force": ">6.3", "rail_displacement": "5.23",
    "slab_displacement": "2", "slab_acceleration": ">6.3", "subgrade_displacement": ">6.3",
    "subgrade_acceleration": ">6.3", "subgrade_velocity": ">6.3",
}


# Run-in excluded from the vehicle peaks, m: the car settles there from the
# static start into rolling on the irregular rail.
RUN_IN = 20.0


def peaks(history, static_load, speed):
    """Peak responses of one run, SI units."""
    rolling = history["time"] * speed >= RUN_IN
    forces = np.array([history[name][rolling] for name in F])
    return {
        "body_acceleration": float(np.max(np.abs(history["body.a"][rolling]))),
        "reduction_ratio": float(np.max((static_load - forces.min(axis=1)) / static_load)),
        "wheel_force": float(forces.max()),
        "rail_displacement": float(np.max(history["monitor.rail.z"])),
        "slab_displacement": float(np.max(history["monitor.slab.z"])),
        "base_displacement": float(np.max(history["monitor.base.z"])),
        "slab_acceleration": float(np.max(np.abs(history["monitor.slab.a"]))),
        "base_acceleration": float(np.max(np.abs(history["monitor.base.a"]))),
        "subgrade_displacement": float(np.max(np.abs(history["monitor.subgrade.z"]))),
        "subgrade_velocity": float(np.max(np.abs(history["monitor.subgrade.v"]))),
        "subgrade_acceleration": float(np.max(np.abs(history["monitor.subgrade.a"]))),
    }


# The FMUs each scheme couples: the contact inside the track (plain
# exchange, one track solve per step) or inside the vehicle.
FMUS = {
    "contact": ("TrackSubgradeContact.fmu", "VehicleCRH2CForceIn.fmu"),
    "iterative": ("TrackSubgrade.fmu", "VehicleCRH2C.fmu"),
    "explicit": ("TrackSubgrade.fmu", "VehicleCRH2C.fmu"),
}
SCHEMES = {
    "contact": "TrackSubgradeContact + VehicleCRH2CForceIn, plain Jacobi exchange at h = solver.dt: the fastest "
               "scheme within 1 % of the iterative one (peaks within 0.06 %, tests/python/test_contact_pair.py)",
    "iterative": "TrackSubgrade + VehicleCRH2C, saved states and iterations to 1e-9 of the wheel load per step",
    "explicit": "TrackSubgrade + VehicleCRH2C, plain Gauss-Seidel exchange: not stable at solver.dt = 1e-4 s",
}


def run_case(track_bytes, vehicle_bytes, case, scheme):
    """One case on a worker: the FMUs arrive as bytes."""
    with tempfile.TemporaryDirectory() as tmp:
        track, vehicle = (os.path.join(tmp, name) for name in FMUS[scheme])
        pathlib.Path(track).write_bytes(track_bytes)
        pathlib.Path(vehicle).write_bytes(vehicle_bytes)
        start = time.perf_counter()
        if scheme == "contact":
            history = run_contact(track, vehicle, case)
        else:
            history = run(track, vehicle, case, scheme=scheme)
        wall = time.perf_counter() - start
    static_load = float(np.mean([history[name][0] for name in F]))
    result = {"case": case, "wall": wall, "iterations": float(np.mean(history["iterations"][1:]))}
    result.update(peaks(history, static_load, case.speed_kmh / 3.6))
    # Every tenth step of what a railway engineer looks at first, for the
    # reference case's time histories.
    result["history"] = {name: history[name][::10].copy() for name in HISTORY + ["time"]}
    return result


# Signals kept for the time-history figure.
HISTORY = ["monitor.rail.z", "monitor.slab.z", "monitor.base.z", F[0]]


def plot_reference_histories(results, out, plt):
    """Rail, slab and base displacement at the monitoring section and the
    leading wheel's force along the line, normal state against the 6.3 m
    zone, at 250 km/h with irregularity; False when those runs are
    missing."""
    pair = {r["case"].mud_length: r for r in results
            if r["case"].irregularity and r["case"].speed_kmh == 250.0 and r["case"].mud_length in (0.0, 6.3)}
    if len(pair) < 2:
        return False
    panels = [("monitor.rail.z", "rail displacement at the section, mm", 1e3),
              ("monitor.slab.z", "slab displacement at the section, mm", 1e3),
              ("monitor.base.z", "base displacement at the section, mm", 1e3),
              (F[0], "leading wheel force, kN", 1e-3)]
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 10), sharex=True)
    for mud in (0.0, 6.3):
        r = pair[mud]
        case, history = r["case"], r["history"]
        # Car centre relative to the monitoring section, m.
        x = history["time"] * case.speed_kmh / 3.6 - case.approach
        for ax, (name, label, scale) in zip(axes, panels):
            ax.plot(x, history[name] * scale, lw=0.8,
                    label="normal state" if mud == 0.0 else "6.3 m of mud pumping")
            ax.set_ylabel(label, fontsize=8)
            ax.grid(True)
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("car centre relative to the monitoring section, m (zone centred at 0)")
    fig.suptitle("250 km/h with irregularity", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "reference_time_histories.png", dpi=110)
    plt.close(fig)
    return True


def limiting_length(lengths, values, threshold):
    """Smallest mud-pumping length at which `values` reach `threshold`,
    by linear interpolation; None when they never do."""
    for k in range(len(lengths)):
        if values[k] >= threshold:
            if k == 0:
                return 0.0
            a, b = values[k - 1], values[k]
            return lengths[k - 1] + (threshold - a) / (b - a) * (lengths[k] - lengths[k - 1])
    return None


# Table 2's entry when the run has too few lengths to give a limit.
NO_SWEEP = "n/a"


def write_outputs(results, out):
    out.mkdir(parents=True, exist_ok=True)
    results.sort(key=lambda r: (not r["case"].irregularity, r["case"].speed_kmh, r["case"].mud_length))
    with open(out / "peaks.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["irregularity", "speed_kmh", "mud_length_m"] + [f"{q}_{u}" for q, u, _ in QUANTITIES]
                        + ["iterations_per_step", "wall_s"])
        for r in results:
            c = r["case"]
            writer.writerow([int(c.irregularity), c.speed_kmh, c.mud_length]
                            + [r[q] * s for q, _, s in QUANTITIES] + [r["iterations"], r["wall"]])

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figures = {
        "figure5_vehicle.png": ["body_acceleration", "reduction_ratio", "wheel_force"],
        "figure6_displacement.png": ["rail_displacement", "slab_displacement", "base_displacement"],
        "figure7_acceleration.png": ["slab_acceleration", "base_acceleration"],
        "figure8_subgrade.png": ["subgrade_displacement", "subgrade_acceleration", "subgrade_velocity"],
    }
    units = {q: (u, s) for q, u, s in QUANTITIES}
    groups = {}
    for r in results:
        groups.setdefault((r["case"].irregularity, r["case"].speed_kmh), []).append(r)
    for name, quantities in figures.items():
        fig, axes = plt.subplots(1, len(quantities), figsize=(5 * len(quantities), 4))
        for ax, q in zip(np.atleast_1d(axes), quantities):
            unit, scale = units[q]
            for (irr, speed), rs in sorted(groups.items()):
                rs = sorted(rs, key=lambda r: r["case"].mud_length)
                ax.plot([r["case"].mud_length for r in rs], [r[q] * scale for r in rs],
                        "o-" if irr else "s--", label=f"{speed:g} km/h{'' if irr else ', smooth'}")
            ax.set_xlabel("mud-pumping length, m")
            ax.set_ylabel(f"{q.replace('_', ' ')}, {unit}")
            ax.grid(True)
        np.atleast_1d(axes)[0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(out / name, dpi=110)
        plt.close(fig)

    # Figure 9: assessment index S = |P_m - P_n| / P_n (eq. 13).
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for (irr, speed), rs in sorted(groups.items()):
        rs = sorted(rs, key=lambda r: r["case"].mud_length)
        if not irr or rs[0]["case"].mud_length != 0.0 or len(rs) < 2:
            continue
        for q in ["base_displacement", "base_acceleration", "slab_displacement"]:
            normal = rs[0][q]
            ax.plot([r["case"].mud_length for r in rs], [abs(r[q] - normal) / normal for r in rs],
                    label=f"{q.replace('_', ' ')}, {speed:g} km/h")
    ax.set_xlabel("mud-pumping length, m")
    ax.set_ylabel("assessment index S")
    ax.grid(True)
    ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(out / "figure9_index.png", dpi=110)
    plt.close(fig)
    plot_reference_histories(results, out, plt)

    # Table 2: limiting lengths over all speeds, with irregularity.
    limits = {}
    with_irr = [r for r in results if r["case"].irregularity]
    lengths = sorted({r["case"].mud_length for r in with_irr})
    for q, threshold in THRESHOLDS.items():
        unit, scale = units[q]
        worst = [max(r[q] * scale for r in with_irr if r["case"].mud_length == m) for m in lengths]
        # Interpolating between 0 and 6.3 m alone would mean nothing: the
        # limits need the sweep of --full.
        found = limiting_length(lengths, worst, threshold) if len(lengths) > 2 else None
        limits[q] = NO_SWEEP if len(lengths) < 3 else (f"{found:.2f}" if found is not None else f">{lengths[-1]:g}")
    with open(out / "limits.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["quantity", "threshold", "unit", "model_limit_m", "paper_limit_m"])
        for q, threshold in THRESHOLDS.items():
            writer.writerow([q, threshold, units[q][0], limits[q], PAPER_LIMITS[q]])
    return limits


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--full", action="store_true", help="the whole study (88 cases)")
    parser.add_argument("--scheduler", help="address of an existing Dask scheduler")
    parser.add_argument("--workers", type=int, default=os.cpu_count(), help="local cluster size")
    parser.add_argument("--scheme", choices=list(SCHEMES), default="contact")
    parser.add_argument("--track-length", type=float, default=100.8, help="m")
    parser.add_argument("--unilateral", action="store_true",
                        help="base-subgrade contact in compression only (contact.unilateral)")
    parser.add_argument("--absorbing-bottom", action="store_true",
                        help="the spring-dashpot bottom (boundary.bottomAbsorbing) instead of the fixed one")
    parser.add_argument("--explicit-soil", action="store_true",
                        help="the subgrade integrated explicitly (solver.explicitSoil)")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help="a Real parameter of the track FMU for every case, e.g. damping.ratio=0.03")
    parser.add_argument("--fmu-dir", default=str(ROOT / "target" / "fmu"))
    parser.add_argument("--out", default=str(ROOT / "out" / "study"))
    args = parser.parse_args()

    from dask.distributed import Client, LocalCluster, as_completed

    overrides = {}
    for item in args.set:
        name, _, value = item.partition("=")
        try:
            overrides[name.strip()] = float(value)
        except ValueError:
            parser.error(f"--set {item!r}: give NAME=VALUE with a number, e.g. damping.ratio=0.03")
    common = dict(unilateral=args.unilateral, absorbing_bottom=args.absorbing_bottom,
                  explicit_soil=args.explicit_soil, track_overrides=overrides)
    if args.full:
        cases = [Case(m, s, irr, args.track_length, **common)
                 for irr in (True, False) for s in SPEEDS for m in SPANS]
    else:
        cases = [Case(m, 250.0, True, args.track_length, **common) for m in (0.0, 6.3)]
    fmu_dir = pathlib.Path(args.fmu_dir)
    from fmpy import read_model_description
    reals = {v.name for v in read_model_description(str(fmu_dir / FMUS[args.scheme][0])).modelVariables
             if v.causality == "parameter" and v.type == "Real"}
    for name in overrides:
        if name not in reals:
            parser.error(f"--set {name}: not a Real parameter of {FMUS[args.scheme][0]}")
    track_bytes, vehicle_bytes = ((fmu_dir / name).read_bytes() for name in FMUS[args.scheme])
    print(f"scheme {args.scheme}: {SCHEMES[args.scheme]}", flush=True)

    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        # Ships the coupling module to every worker, local or remote.
        client.upload_file(str(pathlib.Path(__file__).with_name("coupling.py")))
        track_future, vehicle_future = client.scatter([track_bytes, vehicle_bytes], broadcast=True)
        futures = [client.submit(run_case, track_future, vehicle_future, c, args.scheme, pure=False)
                   for c in cases]
        results = []
        start = time.perf_counter()
        for k, future in enumerate(as_completed(futures), 1):
            r = future.result()
            results.append(r)
            c = r["case"]
            print(f"[{k}/{len(cases)}] {c.speed_kmh:g} km/h, mud {c.mud_length:g} m, "
                  f"irregularity {c.irregularity}: {r['wall']:.0f} s "
                  f"({time.perf_counter() - start:.0f} s elapsed)", flush=True)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()

    limits = write_outputs(results, pathlib.Path(args.out))
    print(f"\n{'irr':>3} {'km/h':>5} {'mud m':>6} " + " ".join(f"{q[:14]:>14}" for q, _, _ in QUANTITIES))
    for r in results:
        c = r["case"]
        print(f"{int(c.irregularity):>3} {c.speed_kmh:>5g} {c.mud_length:>6.2f} "
              + " ".join(f"{r[q] * s:>14.4g}" for q, _, s in QUANTITIES))
    print("\nunits: " + ", ".join(f"{q} {u}" for q, u, _ in QUANTITIES))
    print("\nTable 2, limiting mud-pumping length (m): quantity, threshold, model, paper")
    for q, threshold in THRESHOLDS.items():
        print(f"  {q:>22} {threshold:>7g} {limits[q]:>8} {PAPER_LIMITS[q]:>6}")
    if NO_SWEEP in limits.values():
        print(f"  {NO_SWEEP}: this run has only the lengths "
              f"{sorted({r['case'].mud_length for r in results if r['case'].irregularity})} m; a limit needs the "
              "sweep of lengths 0 to 6.3 m of `study/run.sh --full` (88 cases)")
    print(f"\noutputs in {args.out}")


if __name__ == "__main__":
    main()
