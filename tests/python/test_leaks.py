"""No leak over many instance lifetimes: the C host (tests/host/fmu_host.c)
instantiates, initializes, steps, terminates and frees each FMU's Linux
binary $FMU_LEAK_CYCLES times (200 unless set; the README's long variant
makes 1000) in one process.

- Built with -fsanitize=address, the host interposes malloc and free for
  the whole process, so LeakSanitizer sees every heap block of the Rust
  library and ASan every invalid or double free. The library's own code is
  not instrumented: its out-of-bounds accesses are for valgrind, below,
  and for the Rust tests.
- Under valgrind (where installed) with the plain host: definite or
  indirect leaks and invalid reads or writes, in the library's code too,
  fail the run (about 40 s for the track at 200 lifetimes).

The host built with -DFMU_HOST_LEAK_INSTANCES skips fmi2FreeInstance, and
LeakSanitizer must then report the instances: the check can fail."""

import os
import pathlib
import shutil
import subprocess
import zipfile

import pytest
from fmpy import read_model_description

from conftest import ROOT

HOST = pathlib.Path(__file__).resolve().parents[1] / "host"
VEHICLE_FMU = os.environ.get("VEHICLE_FMU", str(ROOT / "target" / "fmu" / "VehicleCRH2C.fmu"))
CYCLES = int(os.environ.get("FMU_LEAK_CYCLES", "200"))
STEPS, H = 5, 1e-4
# The shortest valid track (two slab periods) keeps a lifetime at about a
# millisecond; the wheel stands on the first slab. Its absorbing layers
# are the longest it takes, a quarter of it.
TINY_TRACK = {"track.length": 10.08, "boundary.absorbingLength": 2.52, "mudPumping.start": 5.0, "monitor.x": 2.52,
              "wheel[1].x": 3.0, "wheel[1].F": 68_700.0}


def cases(track_fmu):
    """(fmu, library name in binaries/linux64, start values, output) per FMU."""
    return [
        (track_fmu, "TrackSubgrade", TINY_TRACK, "wheel[1].z"),
        (VEHICLE_FMU, "VehicleCRH2C", {"wheel[1].zRail": 1e-3}, "wheel[1].F"),
    ]


def host_arguments(fmu, values, output):
    model = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in model.modelVariables}
    return [model.guid, str(STEPS), repr(H), str(vr[output])] + [f"{vr[k]}={v!r}" for k, v in values.items()]


def extract_library(fmu, name, directory):
    member = f"binaries/linux64/{name}.so"
    with zipfile.ZipFile(fmu) as z:
        z.extract(member, directory)
    return str(directory / member)


def run_host(command, library, arguments, cycles, env=None):
    out = subprocess.run(command + [library] + arguments, capture_output=True, text=True, timeout=1200,
                         env={**os.environ, **(env or {}), "FMU_HOST_CYCLES": str(cycles)})
    assert out.returncode == 0, out.stderr[-4000:]
    assert len(out.stdout.splitlines()) == STEPS, "the last lifetime printed every step"
    return out


@pytest.mark.parametrize("which", [0, 1], ids=["track", "vehicle"])
def test_no_leak_under_address_sanitizer(fmu_path, tmp_path, which):
    fmu, name, values, output = cases(fmu_path)[which]
    host = build_asan_host(tmp_path)
    out = run_host([str(host)], extract_library(fmu, name, tmp_path), host_arguments(fmu, values, output), CYCLES,
                   env={"ASAN_OPTIONS": "detect_leaks=1:halt_on_error=1"})
    assert "Sanitizer" not in out.stderr, out.stderr[-4000:]


def build_asan_host(directory, *defines):
    host = directory / "fmu_host_asan"
    subprocess.run(["gcc", "-g", "-O1", "-fsanitize=address", "-fno-omit-frame-pointer", *defines, "-o", str(host),
                    str(HOST / "fmu_host.c"), "-ldl"], check=True)
    return host


def test_address_sanitizer_reports_instances_that_are_not_freed(fmu_path, tmp_path):
    fmu, name, values, output = cases(fmu_path)[0]
    host = build_asan_host(tmp_path, "-DFMU_HOST_LEAK_INSTANCES")
    out = subprocess.run([str(host), extract_library(fmu, name, tmp_path)] + host_arguments(fmu, values, output),
                         capture_output=True, text=True, timeout=600,
                         env={**os.environ, "FMU_HOST_CYCLES": "3", "ASAN_OPTIONS": "detect_leaks=1"})
    assert out.returncode != 0
    assert "LeakSanitizer: detected memory leaks" in out.stderr, out.stderr[-2000:]


@pytest.mark.skipif(shutil.which("valgrind") is None, reason="valgrind not installed")
@pytest.mark.parametrize("which", [0, 1], ids=["track", "vehicle"])
def test_no_leak_under_valgrind(fmu_path, tmp_path, which):
    fmu, name, values, output = cases(fmu_path)[which]
    host = tmp_path / "fmu_host"
    subprocess.run(["gcc", "-g", "-O1", "-o", str(host), str(HOST / "fmu_host.c"), "-ldl"], check=True)
    valgrind = ["valgrind", "-q", "--error-exitcode=9", "--leak-check=full",
                "--errors-for-leak-kinds=definite,indirect"]
    run_host(valgrind + [str(host)], extract_library(fmu, name, tmp_path), host_arguments(fmu, values, output),
             CYCLES)
