"""Whether two builds of the FMUs give bitwise the same outputs: the check
of a change that must not change results (a restructuring, a speed-up).

    .venv/bin/python tests/compare_builds.py OLD_FMU_DIR NEW_FMU_DIR

Each directory holds TrackSubgrade.fmu, VehicleCRH2C.fmu and
VehicleTrack.ssp (what `cargo run --release -p fmu_build` writes to
target/fmu). Runs, with each build: the car over 6.3 m of mud pumping on a
60.48 m track with irregularity, coupled iteratively and by Jacobi exchange
(study/coupling.py), and the SSP in fmpy for 0.01 s. Prints the number of
signals and values compared and every signal that differs in any bit;
signals only one build has (new outputs) are listed, not compared. Exits 1
when a shared signal differs."""

import pathlib
import sys

import numpy as np
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "study"))
import coupling  # noqa: E402


def signals(directory):
    d = pathlib.Path(directory)
    out = {}
    case = coupling.Case(mud_length=6.3, track_length=60.48, travel=3.0, approach=10.0)
    for scheme in ("iterative", "jacobi"):
        run = coupling.run(str(d / "TrackSubgrade.fmu"), str(d / "VehicleCRH2C.fmu"), case, scheme=scheme)
        out.update({f"{scheme}/{k}": np.asarray(v) for k, v in run.items()})
    dt = ParameterSet(name="dt", parameters=[Parameter(name=f"{c}.solver.dt", value=2.5e-5)
                                             for c in ("track", "vehicle")])
    ssp = simulate_ssp(str(d / "VehicleTrack.ssp"), stop_time=0.01, step_size=2.5e-5, parameter_set=dt)
    out.update({f"ssp/{n}": np.asarray(ssp[n]) for n in ssp.dtype.names})
    return out


def main(old, new):
    a, b = signals(old), signals(new)
    shared = sorted(set(a) & set(b))
    differ = [k for k in shared
              if a[k].shape != b[k].shape or a[k].tobytes() != b[k].tobytes()]
    print(f"{len(shared)} signals, {sum(a[k].size for k in shared)} values compared")
    for k in sorted(set(a) ^ set(b)):
        print(f"only in {'the old' if k in a else 'the new'} build: {k}")
    for k in differ:
        print(f"differs: {k}")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
