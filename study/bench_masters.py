"""The study's two compiled masters timed against each other under the
study's load: two runs of one rolled case at once (two processes, one per
core, as the study's two Dask workers), by libcosim and by ssp_run in
turn, the master that goes first alternating from round to round, so
that the machine's drift falls on both alike. Prints each round's wall
times (each run's set-up, steps and reading back), each master's median
and the ratio of the medians (ssp_run over libcosim).

    .venv/bin/python study/bench_masters.py [--rounds 4] [--speed 300] [--mud 0] [--explicit-soil]

Needs `cargo run --release -p fmu_build` first; builds ssp_run.
"""

import argparse
import statistics
import time
from concurrent.futures import ProcessPoolExecutor

import compiled_run
from libcosim_run import recorded_run as libcosim_run, ssp_values
from rolling import SSP, TRACK_OUT, long_case

MASTERS = {"libcosim": libcosim_run, "ssp_run": compiled_run.recorded_run}


def timed_run(master, mud, kmh, seed, explicit_soil):
    """One run of the rolled case by `master`: its wall time, s."""
    case = long_case(mud, kmh, True, seed, explicit_soil)
    signals = [("track", n) for n in TRACK_OUT] + [("vehicle", "body.a")]
    steps = int(round(case.travel / (case.speed_kmh / 3.6) / case.dt))
    start = time.perf_counter()
    MASTERS[master](SSP, ssp_values(case), signals, steps, step=case.dt)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=4)
    parser.add_argument("--speed", type=float, default=300.0, help="km/h")
    parser.add_argument("--mud", type=float, default=0.0, help="mud-pumping length, m")
    parser.add_argument("--explicit-soil", action="store_true")
    args = parser.parse_args()
    if not SSP.is_file():
        raise SystemExit(f"{SSP} is missing: run `cargo run --release -p fmu_build` first")
    compiled_run.build()
    walls = {name: [] for name in MASTERS}
    with ProcessPoolExecutor(2) as pool:
        for k in range(args.rounds):
            order = list(MASTERS) if k % 2 == 0 else list(MASTERS)[::-1]
            for name in order:
                # Seeds 1 and 2: the two runs at once differ as the
                # study's do.
                pair = list(pool.map(timed_run, [name] * 2, [args.mud] * 2, [args.speed] * 2, [1, 2],
                                     [args.explicit_soil] * 2))
                walls[name] += pair
                print(f"round {k + 1}, {name}: {pair[0]:.2f} and {pair[1]:.2f} s", flush=True)
    medians = {name: statistics.median(w) for name, w in walls.items()}
    for name, m in medians.items():
        print(f"{name}: median {m:.2f} s over {len(walls[name])} runs")
    print(f"ratio of the medians, ssp_run over libcosim: {medians['ssp_run'] / medians['libcosim']:.3f}")


if __name__ == "__main__":
    main()
