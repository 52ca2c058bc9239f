"""Runs of the rolled study (study/rolling.py) on the moving window against
the same line computed whole as one fixed track: for each case given, the
504 m line with the window at each section margin asked
(`window.sectionMargin`) and without the window, through libcosim and the
shipped system file. Prints every peak rolling.py reports, on the fixed
track and as each window's relative departure from it.

    .venv/bin/python study/window_against_fixed.py [--case MUD KMH SEED ...] [--margins 0 60]
        [--explicit-soil] [--dt S]

SEED 0 is smooth rail. The default cases are the two runs of the study
(soil implicit) whose peaks depart most between section margins of 0 and
60 m: the subgrade acceleration on intact track at 250 km/h, the
subgrade velocity over 4.41 m at 300 km/h. A fixed-track run takes about
40 s with the soil implicit, a window's about 8 s. Needs `cargo run
--release -p fmu_build` first.
"""

import argparse
import dataclasses

from rolling import SSP, STEP, long_case, run_case, static_wheel_load
from study import QUANTITIES

DEFAULT_CASES = [(0.0, 250.0, 5), (4.41, 300.0, 4)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", type=float, nargs=3, action="append", metavar=("MUD", "KMH", "SEED"),
                        help="mud-pumping length m, speed km/h, irregularity seed (0: smooth rail)")
    parser.add_argument("--margins", type=float, nargs="+", default=[0.0, 60.0], help="section margins, m")
    parser.add_argument("--explicit-soil", action="store_true", help="the subgrade integrated explicitly")
    parser.add_argument("--dt", type=float, default=STEP,
                        help=f"solver.dt and communication step, s (default the study's, {STEP:g})")
    args = parser.parse_args()
    if not args.dt > 0:
        parser.error(f"--dt {args.dt}: give a step above 0 s (the FMUs take 1e-7 to 1e-3 s)")
    if not SSP.is_file():
        raise SystemExit(f"{SSP} is missing: run `cargo run --release -p fmu_build` first")
    ssp = SSP.read_bytes()
    load = static_wheel_load(SSP)
    for mud, kmh, seed in args.case or DEFAULT_CASES:
        case = long_case(mud, kmh, seed > 0, max(int(seed), 1), args.explicit_soil, args.dt)
        fixed = run_case(ssp, dataclasses.replace(case, window=False), load)
        windows = [run_case(ssp, dataclasses.replace(case, track_overrides={"window.sectionMargin": m}), load)
                   for m in args.margins]
        rail = f"seed {int(seed)}" if seed > 0 else "smooth"
        print(f"\n{kmh:g} km/h, mud {mud:g} m, {rail}, soil {'explicit' if args.explicit_soil else 'implicit'}, "
              f"h = {args.dt:g} s: "
              f"fixed track, then the window's departure per section margin")
        print(f"  {'':24s} {'fixed':>11s}" + "".join(f" {f'{m:g} m':>9s}" for m in args.margins))
        print(f"  {'wall time, s':24s} {fixed['wall']:11.1f}" + "".join(f" {w['wall']:9.1f}" for w in windows))
        for q, unit, scale in QUANTITIES:
            departures = "".join(f" {100 * (w[q] / fixed[q] - 1):+8.2f}%" for w in windows)
            print(f"  {q:24s} {fixed[q] * scale:11.4g}{departures}  ({unit})")


if __name__ == "__main__":
    main()
