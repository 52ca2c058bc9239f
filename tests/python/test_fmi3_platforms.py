"""Each platform's binary through its FMI 3.0 functions gives bitwise what
it gives through its FMI 2.0 functions: tests/host/fmu3_host.c (FMI 3.0)
and fmu_host.c (FMI 2.0) run the same case on the binaries of
target/fmu/fmi3/TrackSubgrade.fmu and TrackSubgrade.fmu, on Linux x86-64,
on Windows x86-64 under wine and on Linux aarch64 under qemu-user. The
two FMUs carry the same binary, and both interfaces hand the same values
to the same model, so the tolerance is none. Where a platform's tools are
missing its test is skipped with the reason, as in test_windows.py and
test_aarch64.py."""

import os
import shutil
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from conftest import ROOT
from test_aarch64 import SYSROOT
from test_windows import HOST, MINGW, WINE, host_arguments

FMI3_FMU = ROOT / "target" / "fmu" / "fmi3" / "TrackSubgrade.fmu"
# (FMI 2.0 folder, FMI 3.0 folder, library file) per platform.
FOLDERS = {
    "x86_64-linux": ("linux64", "x86_64-linux", "TrackSubgrade.so"),
    "x86_64-windows": ("win64", "x86_64-windows", "TrackSubgrade.dll"),
    "aarch64-linux": ("aarch64-linux", "aarch64-linux", "TrackSubgrade.so"),
}


def extract(fmu_path, platform, tmp_path):
    two, three, library = FOLDERS[platform]
    paths = []
    for fmu, folder, target in [(fmu_path, two, "fmi2"), (FMI3_FMU, three, "fmi3")]:
        with zipfile.ZipFile(fmu) as z:
            name = f"binaries/{folder}/{library}"
            if name not in z.namelist():
                pytest.skip(f"{fmu} carries no {platform} binary (fmu_build says why)")
            directory = tmp_path / target
            directory.mkdir(exist_ok=True)
            (directory / library).write_bytes(z.read(name))
            paths.append(directory / library)
    assert paths[0].read_bytes() == paths[1].read_bytes(), "the two FMUs carry one binary"
    return paths


def compare(run, model, paths, hosts):
    args = host_arguments(model)
    two = np.loadtxt(run(hosts[0], paths[0], args).splitlines())
    three = np.loadtxt(run(hosts[1], paths[1], args).splitlines())
    assert len(two) == len(three) and np.all(two > 0.7e-3)
    assert np.array_equal(two, three)


def test_fmi3_equals_fmi2_on_x86_64_linux(fmu_path, model, tmp_path):
    paths = extract(fmu_path, "x86_64-linux", tmp_path)
    hosts = [tmp_path / "fmu_host", tmp_path / "fmu3_host"]
    for host, source in zip(hosts, ["fmu_host.c", "fmu3_host.c"]):
        subprocess.run(["gcc", "-O2", "-o", str(host), str(HOST / source), "-ldl"], check=True)

    def run(host, library, args):
        return subprocess.run([str(host), str(library)] + args, check=True, capture_output=True, text=True).stdout

    compare(run, model, paths, hosts)


@pytest.mark.skipif(not (WINE and MINGW), reason="mingw-w64 or wine64 not installed")
def test_fmi3_equals_fmi2_on_windows_under_wine(fmu_path, model, tmp_path):
    paths = extract(fmu_path, "x86_64-windows", tmp_path)
    hosts = [tmp_path / "fmu_host.exe", tmp_path / "fmu3_host.exe"]
    for host, source in zip(hosts, ["fmu_host.c", "fmu3_host.c"]):
        subprocess.run([MINGW, "-O2", "-o", str(host), str(HOST / source)], check=True)
    for library in paths:
        # Wine 8 lacks bcryptprimitives.dll (Windows 10 has it): a test-only shim.
        subprocess.run([MINGW, "-O2", "-shared", "-o", str(library.parent / "bcryptprimitives.dll"),
                        str(HOST / "bcryptprimitives.c"), "-ladvapi32"], check=True)
    env = {**os.environ, "WINEDEBUG": "-all", "WINEPREFIX": str(tmp_path / "wineprefix")}

    def run(host, library, args):
        return subprocess.run([WINE, str(host), library.name] + args, cwd=library.parent, env=env, check=True,
                              capture_output=True, text=True, timeout=300).stdout

    compare(run, model, paths, hosts)


def test_fmi3_equals_fmi2_on_aarch64_under_qemu(fmu_path, model, tmp_path):
    paths = extract(fmu_path, "aarch64-linux", tmp_path)
    if shutil.which("qemu-aarch64") is None or not os.path.isdir(SYSROOT):
        pytest.skip("qemu-aarch64 or the aarch64 glibc is not installed (Debian: qemu-user, libc6-arm64-cross)")
    hosts = [tmp_path / "fmu_host_aarch64", tmp_path / "fmu3_host_aarch64"]
    for host, source in zip(hosts, ["fmu_host.c", "fmu3_host.c"]):
        subprocess.run([sys.executable, "-m", "ziglang", "cc", "-target", "aarch64-linux-gnu.2.17", "-O2", "-o",
                        str(host), str(HOST / source), "-ldl"], check=True)

    def run(host, library, args):
        return subprocess.run(["qemu-aarch64", "-L", SYSROOT, str(host), str(library)] + args, check=True,
                              capture_output=True, text=True, timeout=600).stdout

    compare(run, model, paths, hosts)
