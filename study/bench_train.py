"""The contact pair coupled by a compiled master: libcosim (its C++
fixed-step algorithm, a Jacobi exchange at every step of h = solver.dt =
1e-4 s), one car and trains, on a 10 km line computed on a window that
follows the train. Prints, per train, the wall time of the run (median of
the repeats), the time per step and the real-time factor (simulated over
wall seconds). The first step, which initializes the FMUs, is not
timed; the window's moves along the line are.

    .venv/bin/python study/bench_train.py [--cars 1 8] [--seconds 0.5] [--repeats 3] [--explicit-soil] [--core K]

With `--core K` the run keeps to core K: libcosim steps the FMUs on a
pool of threads it starts with each execution, so that otherwise the
track may step on either core from one step to the next, and what its
step reads moves between the cores' own caches with it.

A train of N cars needs `cargo run --release -p fmu_build -- --cars N
--linux-only` first (TrackSubgradeContact-<4N>wheels.fmu and
VehicleCRH2CForceIn-<N>cars.fmu); one car uses the default FMUs. The
window is 100.8 m for one car and 25 m longer per further car (the
train's length), with the default margins."""

import argparse
import os
import pathlib
import statistics
import time

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimSlave import CosimLocalSlave

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU_DIR = ROOT / "target" / "fmu"
H = 1e-4
SPACING = 25.0


def fmus(cars, directory):
    if cars == 1:
        return directory / "TrackSubgradeContact.fmu", directory / "VehicleCRH2CForceIn.fmu"
    return directory / f"TrackSubgradeContact-{4 * cars}wheels.fmu", directory / f"VehicleCRH2CForceIn-{cars}cars.fmu"


def run(cars, seconds, directory=FMU_DIR, explicit_soil=False):
    """One run; returns its wall time, s. With `explicit_soil` the track's
    subgrade is integrated explicitly (`solver.explicitSoil`)."""
    track_path, vehicle_path = fmus(cars, directory)
    for path in (track_path, vehicle_path):
        if not path.is_file():
            raise SystemExit(f"{path} is missing: run `cargo run --release -p fmu_build -- --cars {cars} --linux-only`")
    execution = CosimExecution.from_step_size(step_size=int(round(H * 1e9)))
    track = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(track_path), instance_name="track"))
    vehicle = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(vehicle_path), instance_name="vehicle"))
    t_refs = {v.name.decode(): v.reference for v in execution.slave_variables(track)}
    v_refs = {v.name.decode(): v.reference for v in execution.slave_variables(vehicle)}
    for name, value in {"track.length": 10_000.0, "window.length": 100.8 + SPACING * (cars - 1),
                        "mudPumping.start": 5000.0, "monitor.x": 5002.52}.items():
        execution.real_initial_value(slave_index=track, variable_reference=t_refs[name], value=value)
    for name, value in {"window.enabled": True, "solver.explicitSoil": explicit_soil}.items():
        execution.boolean_initial_value(slave_index=track, variable_reference=t_refs[name], value=value)
    execution.real_initial_value(slave_index=vehicle, variable_reference=v_refs["vehicle.startX"], value=300.0)
    for w in range(1, 4 * cars + 1):
        for out, into in [("x", "x"), ("z", "zWheel"), ("v", "vWheel"), ("a", "aWheel")]:
            execution.connect_real_variables(vehicle, v_refs[f"wheel[{w}].{out}"], track, t_refs[f"wheel[{w}].{into}"])
        for out, into in [("F", "F"), ("z", "zRail"), ("eta", "eta")]:
            execution.connect_real_variables(track, t_refs[f"wheel[{w}].{out}"], vehicle, v_refs[f"wheel[{w}].{into}"])
    execution.connect_real_variables(track, t_refs["track.time"], vehicle, v_refs["track.time"])
    steps = int(round(seconds / H))
    # The first step initializes both FMUs (the track's factorization and
    # static state): set-up, not stepping, so it is left out.
    assert execution.step(step_count=1), f"{cars} cars: the initialization failed"
    start = time.perf_counter()
    assert execution.step(step_count=steps), f"{cars} cars: the run failed"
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
        # Before libcosim starts its threads, which inherit it.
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
