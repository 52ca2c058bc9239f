"""The paper's reference case through TrackSubgrade.fmu with fmpy.

The CRH2C car (four wheels, bogie centres 17.5 m apart, wheelbase 2.5 m)
passes the monitoring section at 250 km/h, once on the intact track and once
over 6.3 m of mud pumping centred on the section. Until the vehicle model is
coupled, each wheel carries its static load of 68.7 kN, so the results are
the track's response to the moving car without wheel-rail dynamics or
irregularity. Prints a summary table beside the paper's values and writes
time-history plots and a CSV of peaks.
"""

import argparse
import csv
import pathlib
import time

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[1]
WHEEL_LOAD = 68_700.0
# Wheel offsets from the car centre, m, front first.
WHEEL_OFFSETS = np.array([10.0, 7.5, -7.5, -10.0])
MONITOR_X = 249.48
OUTPUTS = [
    "monitor.rail.z", "monitor.slab.z", "monitor.slab.a", "monitor.base.z", "monitor.base.a",
    "monitor.subgrade.z", "monitor.subgrade.v", "monitor.subgrade.a", "monitor.contact.p",
]
# Paper, section 4.1.2 (Figure 6), 250 km/h: rail, slab, base displacement, mm.
PAPER = {0.0: (0.75, 0.2, 0.12), 6.3: (3.5, 3.0, 2.75)}


def run_case(fmu_path, mud_length, speed_kmh, track_length, dt):
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(fmu_path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="track")
    speed = speed_kmh / 3.6
    car_start = MONITOR_X - 30.0
    duration = 60.0 / speed
    xs = [vr[f"wheel[{i + 1}].x"] for i in range(4)]
    fs = [vr[f"wheel[{i + 1}].F"] for i in range(4)]
    out_vr = [vr[name] for name in OUTPUTS]
    try:
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.setReal([vr["track.length"], vr["monitor.x"], vr["mudPumping.start"],
                     vr["mudPumping.length"], vr["solver.dt"]],
                    [track_length, MONITOR_X, MONITOR_X - 0.5 * mud_length, mud_length, dt])
        fmu.setReal(xs + fs, list(car_start + WHEEL_OFFSETS) + [WHEEL_LOAD] * 4)
        fmu.exitInitializationMode()
        steps = int(round(duration / dt))
        history = np.empty((steps + 1, len(OUTPUTS) + 1))
        history[0] = [0.0] + fmu.getReal(out_vr)
        t = 0.0
        for n in range(1, steps + 1):
            # Positions move linearly within the step (input derivatives).
            fmu.setReal(xs, list(car_start + speed * t + WHEEL_OFFSETS))
            fmu.setRealInputDerivatives(xs, [1] * 4, [speed] * 4)
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
            t = n * dt
            history[n] = [t] + fmu.getReal(out_vr)
        fmu.terminate()
    finally:
        fmu.freeInstance()
    return history


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "TrackSubgrade.fmu"))
    parser.add_argument("--out", default=str(ROOT / "out" / "reference"))
    parser.add_argument("--speed", type=float, default=250.0, help="train speed, km/h")
    parser.add_argument("--track-length", type=float, default=500.0, help="m")
    parser.add_argument("--dt", type=float, default=1e-4, help="communication and internal step, s")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = []
    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for mud in (0.0, 6.3):
        start = time.perf_counter()
        h = run_case(args.fmu, mud, args.speed, args.track_length, args.dt)
        wall = time.perf_counter() - start
        peak = {name: float(np.max(np.abs(h[:, k + 1]))) for k, name in enumerate(OUTPUTS)}
        rows.append((mud, peak, wall, h[-1, 0]))
        for ax, name in zip(axes, ["monitor.rail.z", "monitor.slab.z", "monitor.base.z"]):
            ax.plot(h[:, 0], 1e3 * h[:, OUTPUTS.index(name) + 1], label=f"mud pumping {mud} m")
            ax.set_ylabel(f"{name.split('.')[1]} displacement, mm")
    for ax in axes:
        ax.invert_yaxis()
        ax.grid(True)
        ax.legend()
    axes[-1].set_xlabel("time, s")
    fig.suptitle(f"Car at {args.speed:g} km/h passing x = {MONITOR_X} m (static wheel loads)")
    fig.tight_layout()
    fig.savefig(out / "displacements.png", dpi=120)

    with open(out / "peaks.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["mud_pumping_m"] + OUTPUTS)
        for mud, peak, _, _ in rows:
            writer.writerow([mud] + [peak[name] for name in OUTPUTS])

    print(f"Reference case: car at {args.speed:g} km/h, track {args.track_length:g} m, dt {args.dt:g} s, "
          "static wheel loads of 68.7 kN (no vehicle dynamics, no irregularity)")
    print(f"{'mud m':>6} {'quantity':>10} {'model':>9} {'paper':>7}")
    for mud, peak, wall, sim in rows:
        paper = PAPER.get(mud)
        for k, name in enumerate(["monitor.rail.z", "monitor.slab.z", "monitor.base.z"]):
            label = name.split(".")[1] + " mm"
            print(f"{mud:>6.2f} {label:>10} {1e3 * peak[name]:>9.3f} {paper[k]:>7.2f}")
        print(f"{mud:>6.2f} {'slab m/s2':>10} {peak['monitor.slab.a']:>9.3f}")
        print(f"{mud:>6.2f} {'base m/s2':>10} {peak['monitor.base.a']:>9.3f}")
        print(f"{mud:>6.2f} {'soil mm':>10} {1e3 * peak['monitor.subgrade.z']:>9.4f}")
        print(f"{mud:>6.2f} {'soil mm/s':>10} {1e3 * peak['monitor.subgrade.v']:>9.3f}")
        print(f"{mud:>6.2f} {'soil m/s2':>10} {peak['monitor.subgrade.a']:>9.3f}")
        print(f"       ({sim:.2f} s simulated in {wall:.1f} s wall)")
    print(f"plots and peaks.csv in {out}")


if __name__ == "__main__":
    main()
