"""Where the time of one run of study/rolling.py goes: the case's run
through libcosim (VehicleTrackContact.ssp, h = solver.dt, the study's step) on the
long roll, timed in its phases. Prints the set-up (the execution built
from the system file, its initial values set), the first step (the FMUs'
initialization: the window's model, its factorization and the static
state), the time per step over each stretch of `--chunk` steps with the
car centre's position relative to the monitoring section (the zone
centred there), and the reading back of the observed signals rolling.py
takes its peaks from.

    .venv/bin/python study/bench_phases.py [--mud 6.3] [--speed 250] [--smooth] [--explicit-soil]
        [--chunk 2000] [--no-observer] [--ssp FILE]

Needs `cargo run --release -p fmu_build` first (target/fmu/VehicleTrackContact.ssp).
"""

import argparse
import pathlib
import statistics
import time

from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

from libcosim_run import execution, ssp_values
from rolling import SSP, TRACK_OUT, long_case

# Car-centre distance from the section within which a stretch counts as
# near it, m: about where the window holds the section (and the zone
# centred there), the car's half length (12.5 m) with the 30 m margin
# and the window's rounding to slab periods.
NEAR = 50.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mud", type=float, default=6.3, help="mud-pumping length, m")
    parser.add_argument("--speed", type=float, default=250.0, help="km/h")
    parser.add_argument("--smooth", action="store_true", help="no irregularity")
    parser.add_argument("--explicit-soil", action="store_true", help="the subgrade integrated explicitly")
    parser.add_argument("--chunk", type=int, default=2000, help="steps per timed stretch")
    parser.add_argument("--no-observer", action="store_true", help="record no signal")
    parser.add_argument("--ssp", type=pathlib.Path, default=SSP, help="the system file (another build's)")
    args = parser.parse_args()
    if args.chunk < 1:
        parser.error(f"--chunk {args.chunk}: give at least 1 step per stretch")
    if not args.ssp.is_file():
        raise SystemExit(f"{args.ssp} is missing: run `cargo run --release -p fmu_build` first")

    case = long_case(args.mud, args.speed, not args.smooth, 1, args.explicit_soil)
    speed = case.speed_kmh / 3.6
    steps = int(round(case.travel / speed / case.dt))
    start = time.perf_counter()
    run, index, refs = execution(args.ssp, ssp_values(case), case.dt)
    log_output_level(CosimLogLevel.ERROR)
    signals = [("track", n) for n in TRACK_OUT] + [("vehicle", "body.a")]
    if not args.no_observer:
        series = CosimObserver.create_time_series(buffer_size=steps + 1)
        run.add_observer(observer=series)
        for component, name in signals:
            series.start_time_series(index[component], refs[component][name], CosimVariableType.REAL)
    set_up = time.perf_counter() - start
    start = time.perf_counter()
    assert run.step(step_count=1), "the initialization failed"
    first = time.perf_counter() - start
    per_step = []
    stepping = 0.0
    done = 1
    while done < steps:
        n = min(args.chunk, steps - done)
        start = time.perf_counter()
        assert run.step(step_count=n), f"the run failed after {done} steps"
        elapsed = time.perf_counter() - start
        stepping += elapsed
        per_step.append(((done + 0.5 * n) * case.dt * speed - case.approach, elapsed / n))
        done += n
    start = time.perf_counter()
    if not args.no_observer:
        for component, name in signals:
            series.time_series_real_samples(index[component], refs[component][name], from_step=1, sample_count=steps)
    read_back = time.perf_counter() - start

    print(f"{case.speed_kmh:g} km/h, mud {case.mud_length:g} m, {'smooth' if args.smooth else 'irregular'}, "
          f"{'explicit' if args.explicit_soil else 'implicit'} soil: {steps} steps")
    print(f"  set-up {set_up:.3f} s, first step {first:.3f} s, the other steps {stepping:.3f} s, "
          f"read back {read_back:.3f} s")
    near = [t for x, t in per_step if abs(x) <= NEAR]
    far = [t for x, t in per_step if abs(x) > NEAR]
    print(f"  median step {statistics.median(t for _, t in per_step) * 1e3:.4f} ms", end="")
    if near and far:
        print(f"; medians of the stretches within {NEAR:g} m of the section "
              f"{statistics.median(near) * 1e3:.4f} ms, beyond {statistics.median(far) * 1e3:.4f} ms "
              f"(ratio {statistics.median(near) / statistics.median(far):.2f})", end="")
    print()
    print(f"  per stretch of {args.chunk} steps, car centre from the section (m): ms per step")
    for x, t in per_step:
        print(f"  {x:>8.1f} {t * 1e3:>9.4f}")


if __name__ == "__main__":
    main()
