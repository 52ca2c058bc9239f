"""Stable communication step of the explicit exchange.

Runs the car over the intact track (irregularity on) with plain explicit
exchange (each FMU steps once on the other's last outputs) for a range of
communication steps h, the FMUs' internal step staying `--dt`, and compares
the wheel-rail forces with the iterative scheme at h = dt. A run counts as
stable when no FMU fails a step and the forces stay within 10 % of the
static wheel load of the iterative ones. Prints one line per h.
"""

import argparse
import pathlib

import numpy as np

from coupling import F, Case, run

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--fmu-dir", default=str(ROOT / "target" / "fmu"))
    parser.add_argument("--steps", default="1e-4,2e-4,3e-4,5e-4,1e-3,2e-3")
    parser.add_argument("--travel", type=float, default=10.0, help="m")
    parser.add_argument("--dt", type=float, default=1e-4, help="internal step of both FMUs, s")
    parser.add_argument("--scheme", choices=["explicit", "jacobi"], default="explicit",
                        help="Gauss-Seidel (track, then vehicle on the new rail) or Jacobi (both at once)")
    args = parser.parse_args()
    track, vehicle = (str(pathlib.Path(args.fmu_dir) / n) for n in ("TrackSubgrade.fmu", "VehicleCRH2C.fmu"))
    case = Case(mud_length=0.0, track_length=100.8, approach=10.0, travel=args.travel, dt=args.dt)
    reference = run(track, vehicle, case, scheme="iterative")
    static = reference[F[0]][0]
    print(f"{'h s':>8} {'stable':>7} {'max |F - F_iter| kN':>20} {'max F kN':>9}")
    for h in (float(s) for s in args.steps.split(",")):
        try:
            history = run(track, vehicle, case, scheme=args.scheme, h=h)
            forces = np.array([history[name] for name in F])
            finite = bool(np.all(np.isfinite(forces)))
        except Exception as error:  # an FMU refusing a diverging step
            print(f"{h:>8.1e} {'no':>7}   ({str(error)[:60]})")
            continue
        times = reference["time"]
        error = max(np.max(np.abs(np.interp(history["time"], times, reference[name]) - history[name])) for name in F)
        stable = finite and error < 0.1 * static
        print(f"{h:>8.1e} {'yes' if stable else 'no':>7} {error / 1e3:>20.3f} {forces.max() / 1e3:>9.2f}")


if __name__ == "__main__":
    main()
