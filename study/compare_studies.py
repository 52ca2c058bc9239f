"""Full studies side by side: prints, as markdown, the peaks of the
paper's Figures 5 to 8 (with irregularity) at 0, 2.52, 4.41 and 6.3 m for
each speed, Figure 9's index S at 6.3 m, and Table 2's limits of every
run, and each run's largest departure from the last one's peaks over
every case with irregularity; plots their displacement and subgrade peaks
against the mud-pumping length.

    .venv/bin/python study/compare_studies.py [--run LABEL=PREFIX ...] [--out DIR]

Each run is the prefix of its `_peaks.csv` and `_limits.csv`. The default
runs are the committed bilateral and unilateral studies,
`bilateral=study/results/full_study` and
`unilateral=study/results/full_study_unilateral`; the default output
directory is `out/study_unilateral`.
"""

import argparse
import csv
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[1]
LENGTHS = (0.0, 2.52, 4.41, 6.3)
COLUMNS = [
    ("wheel_force_kN", "wheel–rail force, kN", 1),
    ("reduction_ratio_-", "reduction ratio", 3),
    ("body_acceleration_m/s2", "car body acceleration, m/s2", 3),
    ("rail_displacement_mm", "rail displacement, mm", 3),
    ("slab_displacement_mm", "slab displacement, mm", 3),
    ("base_displacement_mm", "base displacement, mm", 3),
    ("slab_acceleration_m/s2", "slab acceleration, m/s2", 2),
    ("base_acceleration_m/s2", "base acceleration, m/s2", 2),
    ("subgrade_displacement_mm", "subgrade displacement, mm", 4),
    ("subgrade_velocity_mm/s", "subgrade velocity, mm/s", 2),
    ("subgrade_acceleration_m/s2", "subgrade acceleration, m/s2", 2),
]


def read_peaks(prefix):
    with open(f"{prefix}_peaks.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["irregularity"] == "1"]
    return {(float(r["speed_kmh"]), round(float(r["mud_length_m"]), 2)): r for r in rows}


def read_limits(prefix):
    with open(f"{prefix}_limits.csv", newline="") as f:
        return {r["quantity"]: r for r in csv.DictReader(f)}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--run", action="append", metavar="LABEL=PREFIX",
                        help="a study by the prefix of its CSV files; give two or more")
    parser.add_argument("--out", default=str(ROOT / "out" / "study_unilateral"))
    args = parser.parse_args()
    runs = args.run or [f"bilateral={ROOT / 'study' / 'results' / 'full_study'}",
                        f"unilateral={ROOT / 'study' / 'results' / 'full_study_unilateral'}"]
    labels, prefixes = zip(*(r.split("=", 1) for r in runs))
    peaks = [read_peaks(p) for p in prefixes]
    limits = [read_limits(p) for p in prefixes]
    names = " / ".join(labels)
    speeds = sorted({s for s, _ in peaks[0]})

    for column, label, digits in COLUMNS:
        print(f"\n{label} ({names}), with irregularity:\n")
        print("| speed | " + " | ".join(f"{m:g} m" for m in LENGTHS) + " |")
        print("|---|" + "---|" * len(LENGTHS))
        for s in speeds:
            cells = []
            for m in LENGTHS:
                rows = [p.get((s, m)) for p in peaks]
                cells.append("n/a" if None in rows else
                             " / ".join(f"{float(r[column]):.{digits}f}" for r in rows))
            print(f"| {s:g} km/h | " + " | ".join(cells) + " |")

    print(f"\nFigure 9, index S = |P_m - P_n| / P_n at 6.3 m ({names}), with irregularity:\n")
    print("| speed | base displacement | base acceleration | slab displacement |")
    print("|---|---|---|---|")
    index_of = ["base_displacement_mm", "base_acceleration_m/s2", "slab_displacement_mm"]
    for s in speeds:
        cells = []
        for column in index_of:
            values = []
            for p in peaks:
                normal, defect = float(p[(s, 0.0)][column]), float(p[(s, 6.3)][column])
                values.append(f"{abs(defect - normal) / normal:.1f}")
            cells.append(" / ".join(values))
        print(f"| {s:g} km/h | " + " | ".join(cells) + " |")

    print("\nTable 2, limiting length over the four speeds, with irregularity:\n")
    print("| quantity | threshold | paper | " + " | ".join(labels) + " |")
    print("|---|---|---|" + "---|" * len(labels))
    for q, first in limits[0].items():
        cells = " | ".join(f"{lim[q]['model_limit_m']} m" for lim in limits)
        print(f"| {q.replace('_', ' ')} | {first['threshold']} {first['unit']} | {first['paper_limit_m']} m "
              f"| {cells} |")

    if len(peaks) > 1:
        last = peaks[-1]
        print(f"\nLargest departure from {labels[-1]} over the {len(last)} cases with irregularity, "
              "% (and the case: km/h, m):\n")
        print("| quantity | " + " | ".join(labels[:-1]) + " |")
        print("|---|" + "---|" * (len(labels) - 1))
        for column, label, _ in COLUMNS:
            cells = []
            for p in peaks[:-1]:
                case, departure = max(((key, float(p[key][column]) / float(r[column]) - 1.0)
                                       for key, r in last.items() if key in p and float(r[column]) != 0.0),
                                      key=lambda kd: abs(kd[1]))
                cells.append(f"{100 * departure:+.1f} ({case[0]:g}, {case[1]:g})")
            print(f"| {label} | " + " | ".join(cells) + " |")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    shown = ["rail_displacement_mm", "base_displacement_mm", "subgrade_velocity_mm/s", "subgrade_acceleration_m/s2"]
    fig, axes = plt.subplots(1, len(shown), figsize=(5 * len(shown), 4))
    titles = {c: l for c, l, _ in COLUMNS}
    styles = ["o-", "s--", "^:", "d-."]
    for ax, column in zip(axes, shown):
        for s in speeds:
            for k, (p, name) in enumerate(zip(peaks, labels)):
                points = sorted((m, float(r[column])) for (sp, m), r in p.items() if sp == s)
                ax.plot([m for m, _ in points], [v for _, v in points], styles[k % len(styles)],
                        label=f"{s:g} km/h, {name}")
        ax.set_xlabel("mud-pumping length, m")
        ax.set_ylabel(titles[column])
        ax.grid(True)
    axes[0].legend(fontsize=6)
    fig.tight_layout()
    name = "_vs_".join(re.sub(r"[^A-Za-z0-9.-]+", "", label) or "run" for label in labels) + ".png"
    fig.savefig(out / name, dpi=110)
    print(f"\nwrote {out / name}")


if __name__ == "__main__":
    main()
