"""Shared fixtures for the fmpy tests of TrackSubgrade.fmu.

The FMU is taken from $TRACK_FMU or target/fmu/TrackSubgrade.fmu (what
`cargo run --release -p fmu_build` writes)."""

import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
from ctypes import byref

import numpy as np
import pytest
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "study"))
# An SSP's component values of a case, and libcosim's execution of an SSP
# file with them, for the SSP tests: study/libcosim_run.py's.
from libcosim_run import execution as libcosim_execution, ssp_values  # noqa: E402,F401
FMU = pathlib.Path(os.environ.get("TRACK_FMU", ROOT / "target" / "fmu" / "TrackSubgrade.fmu"))
CARGO_TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))

# 250 km/h in m/s and the static wheel load of the paper's car, N.
SPEED = 250 / 3.6
WHEEL_LOAD = 68_700.0
# A short track keeps the tests quick; the wheel starts well inside it.
QUICK = {"track.length": 60.48, "mudPumping.start": 27.72, "monitor.x": 32.76}
X0 = 20.0


@pytest.fixture(scope="session")
def fmu_path():
    assert FMU.is_file(), f"{FMU} is missing: run `cargo run --release -p fmu_build` first"
    return str(FMU)


@pytest.fixture(scope="session")
def model(fmu_path):
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def unzipped(fmu_path):
    directory = extract(fmu_path, unzipdir=tempfile.mkdtemp(prefix="track_fmu_"))
    yield directory
    shutil.rmtree(directory, ignore_errors=True)


# Every logger handed to fmpy's logger proxy, kept alive (see Slave).
_LOGGERS = []


class Slave:
    """An FMU2Slave with a logger that records (status, category, message)."""

    def __init__(self, model, unzipped, name="slave"):
        self.messages = []
        self.vr = {v.name: v.valueReference for v in model.modelVariables}
        self.outputs = [v.valueReference for v in model.modelVariables if v.causality == "output"]
        self.fmu = FMU2Slave(
            guid=model.guid,
            unzipDirectory=unzipped,
            modelIdentifier=model.coSimulation.modelIdentifier,
            instanceName=name,
        )

        def log(env, instance, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        # The proxy formats the printf-style message before Python sees it.
        # fmpy's proxy keeps one logger for the whole process, the last one
        # registered, and every FMU instantiated with fmpy's default
        # callbacks logs through it too: the logger must outlive this Slave.
        self._logger = fmi2CallbackLoggerTYPE(log)
        _LOGGERS.append(self._logger)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=True)

    def set(self, **values):
        for name, value in values.items():
            self.fmu.setReal([self.vr[name]], [value])

    def set_named(self, values):
        for name, value in values.items():
            self.fmu.setReal([self.vr[name]], [value])

    def get(self, name):
        return self.fmu.getReal([self.vr[name]])[0]

    def initialize(self, params=QUICK, x=X0, force=WHEEL_LOAD):
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.set_named(params)
        self.set_named({"wheel[1].x": x, "wheel[1].F": force})
        self.fmu.exitInitializationMode()

    def step(self, t, h):
        """One step with wheel 1 moving at SPEED via its input derivative."""
        self.fmu.setRealInputDerivatives([self.vr["wheel[1].x"]], [1], [SPEED])
        self.fmu.doStep(t, h)
        return self.fmu.getReal(self.outputs)

    def errors(self):
        return [m for s, c, m in self.messages if c == "logStatusError"]

    def close(self):
        self.fmu.freeInstance()


def eta_along(model, unzipped, length, points, integers):
    """wheel[1..4].eta (m) at `points` (m) of a `length` m track with the
    irregularity on and the Integer parameters `integers`, read through the
    FMU: four unloaded wheels moved to new points every step."""
    s = Slave(model, unzipped)
    try:
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        s.set_named({"track.length": length, "monitor.x": length / 2, "mudPumping.start": 0.0,
                     "mudPumping.length": 0.0})
        s.fmu.setBoolean([s.vr["irregularity.enabled"]], [True])
        for name, value in integers.items():
            s.fmu.setInteger([s.vr[name]], [value])
        s.fmu.exitInitializationMode()
        x_refs = [s.vr[f"wheel[{w}].x"] for w in range(1, 5)]
        eta_refs = [s.vr[f"wheel[{w}].eta"] for w in range(1, 5)]
        eta = np.empty_like(points)
        h = 1e-4
        for k, chunk in enumerate(range(0, len(points), 4)):
            x = points[chunk:chunk + 4]
            s.fmu.setReal(x_refs[:len(x)], list(x))
            s.fmu.doStep(k * h, h)
            eta[chunk:chunk + len(x)] = s.fmu.getReal(eta_refs[:len(x)])
        return eta
    finally:
        s.close()


@pytest.fixture
def slave(model, unzipped):
    s = Slave(model, unzipped)
    yield s
    s.close()


# The SSP 1.0 namespaces, and libcosim's for its step annotation.
SSP_NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}


def contact_system_ssd(ssp):
    """The SystemStructure.ssd of a system file of the contact track and the
    force-in vehicle (one car or a train), as an lxml root, once checked:
    the archive holds it and the two FMUs under resources/, nothing else,
    and it is valid against the normative SSP 1.0 schema fmpy ships."""
    import zipfile

    import fmpy.ssp
    from lxml import etree

    with zipfile.ZipFile(ssp) as archive:
        names = set(archive.namelist())
        root = etree.fromstring(archive.read("SystemStructure.ssd"))
    assert names == {"SystemStructure.ssd", "resources/", "resources/TrackSubgradeContact.fmu",
                     "resources/VehicleCRH2CForceIn.fmu"}
    schema = etree.XMLSchema(file=str(pathlib.Path(fmpy.ssp.__file__).parent / "schema"
                                      / "SystemStructureDescription.xsd"))
    assert schema.validate(root), schema.error_log
    return root


def contact_pair_fmus(ssp, directory):
    """The two FMUs inside the contact pair's system file `ssp`, extracted
    into `directory`, so that coupling.py runs exactly those: their paths
    by component name."""
    import zipfile

    assert pathlib.Path(ssp).is_file(), f"{ssp} is missing: run `cargo run --release -p fmu_build` first"
    with zipfile.ZipFile(ssp) as archive:
        archive.extractall(directory)
    return {"track": str(directory / "resources" / "TrackSubgradeContact.fmu"),
            "vehicle": str(directory / "resources" / "VehicleCRH2CForceIn.fmu")}


def system_connections(root):
    """The connections of an SSD root, as (startElement, startConnector,
    endElement, endConnector)."""
    return {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
            for c in root.iterfind("ssd:System/ssd:Connections/ssd:Connection", SSP_NS)}


def contact_system_connections(wheels):
    """The connections a system of the contact track and the force-in
    vehicle (one car or a train) must make, as (startElement,
    startConnector, endElement, endConnector): every wheel's position and
    motion to the track, its force, rail displacement and irregularity
    back, and the track's time."""
    expected = {("track", "track.time", "vehicle", "track.time")}
    for i in range(1, wheels + 1):
        w = f"wheel[{i}]"
        expected |= {("vehicle", f"{w}.x", "track", f"{w}.x"), ("vehicle", f"{w}.z", "track", f"{w}.zWheel"),
                     ("vehicle", f"{w}.v", "track", f"{w}.vWheel"), ("vehicle", f"{w}.a", "track", f"{w}.aWheel"),
                     ("track", f"{w}.F", "vehicle", f"{w}.F"),
                     ("track", f"{w}.z", "vehicle", f"{w}.zRail"), ("track", f"{w}.eta", "vehicle", f"{w}.eta")}
    return expected


def monolithic_reference(case, flat=(0.0, 0.05, 0.0)):
    """The peaks of `coupled_reference` (vehicle and track in one Newmark
    scheme) for `case` (study/coupling.py's Case: mud, speed, irregularity,
    track length, approach, travel), with a flat of `flat` = (depth m,
    length m, x m) on the leading wheel: its RESULT line as a dict."""
    binary = CARGO_TARGET / "release" / "coupled_reference"
    assert binary.is_file(), f"{binary} is missing: `cargo build --release --bin coupled_reference`"
    args = [case.mud_length, case.speed_kmh, int(case.irregularity), case.track_length, case.approach, case.travel,
            0, *flat]
    out = subprocess.run([str(binary)] + [repr(float(a)) for a in args], check=True, capture_output=True, text=True)
    line = next(l for l in out.stdout.splitlines() if l.startswith("RESULT "))
    return json.loads(line[len("RESULT "):])
