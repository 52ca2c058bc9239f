"""Wall time of the paper's reference case (6.3 m of mud pumping, 250 km/h,
irregularity, 100.8 m track, 60 m of travel) through fmpy with each
coupling scheme, in one process. The schemes run in turn, `--repeats`
times each; prints every time, the medians and their ratio to the
iterative scheme, and the real-time factor (simulated over wall seconds).

Run with `.venv/bin/python study/bench_schemes.py [--repeats 3]` after
`cargo run --release -p fmu_build`.
"""

import argparse
import pathlib
import statistics
import time

from coupling import Case, run, run_contact

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--fmu-dir", default=str(ROOT / "target" / "fmu"))
    args = parser.parse_args()
    fmu = pathlib.Path(args.fmu_dir)
    case = Case(mud_length=6.3)
    schemes = {
        "iterative": lambda: run(str(fmu / "TrackSubgrade.fmu"), str(fmu / "VehicleCRH2C.fmu"), case),
        "contact": lambda: run_contact(str(fmu / "TrackSubgradeContact.fmu"), str(fmu / "VehicleCRH2CForceIn.fmu"),
                                       case),
    }
    times = {name: [] for name in schemes}
    for _ in range(args.repeats):
        for name, scheme in schemes.items():
            start = time.perf_counter()
            history = scheme()
            times[name].append(time.perf_counter() - start)
    simulated = history["time"][-1]
    base = statistics.median(times["iterative"])
    for name, t in times.items():
        median = statistics.median(t)
        print(f"{name:>9}: {', '.join(f'{x:.1f}' for x in t)} s; median {median:.1f} s, "
              f"{base / median:.2f} times the iterative scheme's speed, real-time factor {simulated / median:.4f}")


if __name__ == "__main__":
    main()
