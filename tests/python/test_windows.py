"""The FMU's Windows binary (binaries/win64, cross-built with mingw-w64)
loaded by a small C host under wine gives the same rail displacement as the
Linux binary loaded by the same host source, to 1e-12 relative.

Needs x86_64-w64-mingw32-gcc and wine64 (tests/run_all.sh installs them
from Debian where it can); without them the test is skipped with the
reason shown in pytest's summary."""

import os
import pathlib
import shutil
import subprocess
import zipfile

import numpy as np
import pytest

from conftest import QUICK, WHEEL_LOAD, X0

HOST = pathlib.Path(__file__).resolve().parents[1] / "host"
WINE = shutil.which("wine64") or ("/usr/lib/wine/wine64" if os.path.exists("/usr/lib/wine/wine64") else None)
MINGW = shutil.which("x86_64-w64-mingw32-gcc")
STEPS, H = 30, 1e-3


def host_arguments(model):
    vr = {v.name: v.valueReference for v in model.modelVariables}
    values = {**QUICK, "wheel[1].x": X0, "wheel[1].F": WHEEL_LOAD}
    return [model.guid, str(STEPS), repr(H), str(vr["wheel[1].z"])] + [f"{vr[k]}={v!r}" for k, v in values.items()]


@pytest.mark.skipif(not (WINE and MINGW), reason="mingw-w64 or wine64 not installed")
def test_windows_binary_under_wine_matches_linux(fmu_path, model, tmp_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = z.namelist()
        assert "binaries/win64/TrackSubgrade.dll" in names, "the FMU carries no Windows binary"
        z.extract("binaries/win64/TrackSubgrade.dll", tmp_path)
        z.extract("binaries/linux64/TrackSubgrade.so", tmp_path)
    exe, linux_host = tmp_path / "fmu_host.exe", tmp_path / "fmu_host"
    subprocess.run([MINGW, "-O2", "-o", str(exe), str(HOST / "fmu_host.c")], check=True)
    subprocess.run(["gcc", "-O2", "-o", str(linux_host), str(HOST / "fmu_host.c"), "-ldl"], check=True)
    win_dir = tmp_path / "binaries" / "win64"
    # Wine 8 lacks bcryptprimitives.dll (Windows 10 has it): a test-only shim.
    subprocess.run([MINGW, "-O2", "-shared", "-o", str(win_dir / "bcryptprimitives.dll"),
                    str(HOST / "bcryptprimitives.c"), "-ladvapi32"], check=True)
    args = host_arguments(model)
    linux = subprocess.run([str(linux_host), str(tmp_path / "binaries/linux64/TrackSubgrade.so")] + args,
                           check=True, capture_output=True, text=True).stdout
    env = {**os.environ, "WINEDEBUG": "-all", "WINEPREFIX": str(tmp_path / "wineprefix")}
    windows = subprocess.run([WINE, str(exe), "TrackSubgrade.dll"] + args, cwd=win_dir, env=env,
                             check=True, capture_output=True, text=True, timeout=300).stdout
    z_linux, z_windows = np.loadtxt(linux.splitlines()), np.loadtxt(windows.splitlines())
    assert len(z_linux) == STEPS and np.all(z_linux > 0.7e-3)
    np.testing.assert_allclose(z_windows, z_linux, rtol=1e-12, atol=0)
