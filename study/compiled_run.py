"""A study/coupling.py Case run by ssp_run (study/ssp_run), the compiled
fixed-step master, in a process of its own: the same exchange as
libcosim's (study/libcosim_run.py) without its thread hand-over and
without Python between the steps."""

import numbers
import pathlib
import subprocess
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
MASTER = ROOT / "target" / "release" / "ssp_run"


def build():
    """Builds the master (cargo, release) where it is missing or older
    than its sources."""
    subprocess.run(["cargo", "build", "--release", "--quiet", "-p", "ssp_run"], cwd=ROOT, check=True)


def text(value):
    """A start value as ssp_run reads it: booleans as true or false,
    whole numbers as such, reals (numpy's too) in their shortest exact
    form."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    raise TypeError(f"{value!r}: not a boolean, whole or real number")


def recorded_run(ssp, values, signals, steps, master=MASTER, step=None):
    """`steps` steps of h = `step` s (None: the SSP's own step) of the SSP
    file `ssp` with `values` ("component.name": value, as from
    libcosim_run.ssp_values), recording `signals`,
    (component, variable) pairs, after every step. Returns the wall time
    of the master's process (unpacking, loading, set-up and steps), s, the
    sample times, s, and each signal's samples by variable name, as numpy
    arrays; raises RuntimeError with the master's message where it fails.
    `master` is the master's executable: on a Dask worker this module runs
    from an uploaded copy, away from the repository."""
    import numpy as np

    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "samples.f64"
        args = [str(master), str(ssp), "--steps", str(steps), "--out", str(out)]
        if step is not None:
            args += ["--step", text(step)]
        for name, value in values.items():
            args += ["--set", f"{name}={text(value)}"]
        for component, name in signals:
            args += ["--record", f"{component}.{name}"]
        start = time.perf_counter()
        done = subprocess.run(args, capture_output=True, text=True)
        wall = time.perf_counter() - start
        if done.returncode != 0:
            raise RuntimeError(done.stderr.strip() or f"ssp_run exited with status {done.returncode}")
        rows = np.fromfile(out, dtype="<f8").reshape(steps, 1 + len(signals))
    history = {name: rows[:, 1 + k] for k, (_, name) in enumerate(signals)}
    return wall, rows[:, 0], history
