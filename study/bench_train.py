"""The contact pair coupled by a compiled master: libcosim (its C++
fixed-step algorithm, a Jacobi exchange at every step of h = solver.dt =
1e-4 s) running the shipped system files, one car and trains, on a 10 km
line computed on a window that follows the train. Prints, per train, the
wall time of the run (median of the repeats), the time per step and the
real-time factor (simulated over wall seconds). The first step, which
initializes the FMUs, is not timed; the window's moves along the line
are.

    .venv/bin/python study/bench_train.py [--cars 1 8] [--seconds 0.5] [--repeats 3] [--explicit-soil] [--core K]
        [--fmu-dir DIR]

One car runs `VehicleTrackContact.ssp`, a train of N cars
`VehicleTrackContact-<N>cars.ssp`, from `--fmu-dir` (target/fmu), with
their bindings and connections; the script sets only the line, the
window and the car's start. The system files have libcosim step the FMUs
on the calling thread (`numWorkerThreads="0"`). With `--core K` the run
keeps to core K; for system files that leave libcosim its worker
threads, that keeps the track on one core's caches from step to step.

A train of N cars needs `cargo run --release -p fmu_build -- --cars N
--linux-only` first; one car uses the default build. The window is 100.8
m for one car and 25 m longer per further car (the train's length), with
the default margins."""

import argparse
import os
import pathlib
import statistics
import time

from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

from libcosim_run import execution

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU_DIR = ROOT / "target" / "fmu"
H = 1e-4
SPACING = 25.0


def system_file(cars, directory):
    return directory / ("VehicleTrackContact.ssp" if cars == 1 else f"VehicleTrackContact-{cars}cars.ssp")


def run(cars, seconds, directory=FMU_DIR, explicit_soil=False):
    """One run; returns its wall time, s. With `explicit_soil` the track's
    subgrade is integrated explicitly (`solver.explicitSoil`)."""
    ssp = system_file(cars, directory)
    if not ssp.is_file():
        raise SystemExit(f"{ssp} is missing: run `cargo run --release -p fmu_build -- --cars {cars} --linux-only`")
    values = {"track.track.length": 10_000.0, "track.window.length": 100.8 + SPACING * (cars - 1),
              "track.mudPumping.start": 5000.0, "track.monitor.x": 5002.52, "track.window.enabled": True,
              "track.solver.explicitSoil": explicit_soil, "vehicle.vehicle.startX": 300.0}
    cosim, _, _ = execution(ssp, values)
    log_output_level(CosimLogLevel.ERROR)
    steps = int(round(seconds / H))
    # The first step initializes both FMUs (the track's factorization and
    # static state): set-up, not stepping, so it is left out.
    assert cosim.step(step_count=1), f"{cars} cars: the initialization failed"
    start = time.perf_counter()
    assert cosim.step(step_count=steps), f"{cars} cars: the run failed"
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cars", type=int, nargs="+", default=[1, 8])
    parser.add_argument("--seconds", type=float, default=0.5, help="simulated time per run, s")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--fmu-dir", type=pathlib.Path, default=FMU_DIR)
    parser.add_argument("--explicit-soil", action="store_true", help="the subgrade integrated explicitly")
    parser.add_argument("--core", type=int, help="the core to run on (all of them if not given)")
    args = parser.parse_args()
    if args.core is not None:
        # Before libcosim starts any threads, which inherit it.
        os.sched_setaffinity(0, {args.core})
    log_output_level(CosimLogLevel.ERROR)
    print(f"{'cars':>4} {'wheels':>6} {'runs (s)':>24} {'median':>8} {'per step':>10} {'real-time factor':>17}")
    for cars in args.cars:
        walls = [run(cars, args.seconds, args.fmu_dir, args.explicit_soil) for _ in range(args.repeats)]
        median = statistics.median(walls)
        steps = args.seconds / H
        print(f"{cars:>4} {4 * cars:>6} {', '.join(f'{w:.2f}' for w in walls):>24} {median:>7.2f}s "
              f"{1e3 * median / steps:>8.3f}ms {args.seconds / median:>17.3f}", flush=True)


if __name__ == "__main__":
    main()
