"""Co-simulation of VehicleCRH2C.fmu on TrackSubgrade.fmu with fmpy.

The track is force-in, displacement-out; the vehicle is rail-in, force-out.
Three schemes:

- iterative (default, the paper's cross-iterative scheme): per
  communication step both FMU states are saved, the track steps with the
  guessed end-of-step forces, the vehicle steps on the resulting rail
  displacement, and the guess is corrected (Aitken relaxation) and the step
  repeated from the saved states until the forces agree;
- explicit: each FMU steps once on the other's last outputs (forces one
  step late);
- jacobi: both FMUs step at once on each other's outputs at the start of
  the step, inputs held, as fixed-step SSP players do.

Inputs vary linearly over a step through first-order input derivatives, so
with h equal to the internal step both FMUs compute the fixed point of the
monolithic reference in src/coupled.rs.

Both FMUs start in a joint static equilibrium, unless `run(start=...)` asks
for the start of an SSP player (target/fmu/VehicleTrack.ssp), so that its
run can be reproduced step for step: "separate" as libcosim starts,
"separate_zero" as fmpy's SSP player does (see `run`).
"""

import dataclasses

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

WHEELS = 4
MONITOR = [
    "monitor.rail.z", "monitor.slab.z", "monitor.slab.a", "monitor.base.z", "monitor.base.a",
    "monitor.subgrade.z", "monitor.subgrade.v", "monitor.subgrade.a", "monitor.contact.p",
]


class Slave:
    """An FMU2Slave with its value references by name."""

    def __init__(self, path, name):
        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()

    def refs(self, names):
        return [self.vr[n] for n in names]

    def get(self, names):
        return np.array(self.fmu.getReal(self.refs(names)))

    def set(self, names, values):
        self.fmu.setReal(self.refs(names), [float(v) for v in values])

    def set_linear(self, names, start, end, h):
        """Inputs that go from `start` to `end` over a step of `h` s."""
        self.set(names, start)
        slope = (np.asarray(end) - np.asarray(start)) / h
        self.fmu.setRealInputDerivatives(self.refs(names), [1] * len(names), [float(s) for s in slope])

    def initialize(self, parameters):
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.set(list(parameters), list(parameters.values()))

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


@dataclasses.dataclass
class Case:
    """One run of the car over the track."""

    mud_length: float = 0.0
    speed_kmh: float = 250.0
    irregularity: bool = True
    track_length: float = 100.8
    seed: int = 1
    # irregularity.spectrum and irregularity.roughness (0: the Chinese
    # spectrum, no roughness).
    spectrum: int = 0
    roughness: int = 0
    dt: float = 1e-4
    # The base-subgrade contact in compression only (contact.unilateral).
    unilateral: bool = False
    # The spring-dashpot bottom (boundary.bottomAbsorbing) instead of the
    # fixed one.
    absorbing_bottom: bool = False
    # The track computed on a window that follows the car (window.enabled).
    window: bool = False
    # The subgrade integrated explicitly (solver.explicitSoil).
    explicit_soil: bool = False
    # Other Real parameters of the track, by name, over the defaults.
    track_overrides: dict = dataclasses.field(default_factory=dict)
    # Other Integer parameters of the track, by name, over the defaults.
    track_integers: dict = dataclasses.field(default_factory=dict)
    # Other Real parameters of the vehicle, by name, over the defaults.
    vehicle_overrides: dict = dataclasses.field(default_factory=dict)
    # Car-centre start 30 m before the section and 60 m of travel, as in
    # the monolithic reference.
    approach: float = 30.0
    travel: float = 60.0

    @property
    def monitor_x(self):
        return 5.04 * np.floor(self.track_length / 10.08) + 2.52

    def track_parameters(self):
        return {
            "track.length": self.track_length,
            "monitor.x": self.monitor_x,
            "mudPumping.start": self.monitor_x - 0.5 * self.mud_length,
            "mudPumping.length": self.mud_length,
            "solver.dt": self.dt,
            **self.track_overrides,
        }

    def vehicle_parameters(self):
        return {
            "vehicle.speed": self.speed_kmh / 3.6,
            "vehicle.startX": self.monitor_x - self.approach,
            "solver.dt": self.dt,
            **self.vehicle_overrides,
        }


def track_switches(case):
    """The track's Boolean parameters of `case`: irregularity, base-subgrade
    contact, bottom, window and soil scheme."""
    return {"irregularity.enabled": case.irregularity, "contact.unilateral": case.unilateral,
            "boundary.bottomAbsorbing": case.absorbing_bottom, "window.enabled": case.window,
            "solver.explicitSoil": case.explicit_soil}


def track_integers(case):
    """The track's Integer parameters of `case`: the irregularity's seed,
    spectrum and roughness, and any others."""
    return {"irregularity.seed": case.seed, "irregularity.spectrum": case.spectrum,
            "irregularity.roughness": case.roughness, **case.track_integers}


def initialize_track(track, case):
    """The track in initialization mode with the case's parameters."""
    track.initialize(case.track_parameters())
    switches = track_switches(case)
    track.fmu.setBoolean(track.refs(list(switches)), list(switches.values()))
    integers = track_integers(case)
    track.fmu.setInteger(track.refs(list(integers)), list(integers.values()))


X = [f"wheel[{i + 1}].x" for i in range(WHEELS)]
F = [f"wheel[{i + 1}].F" for i in range(WHEELS)]
Z = [f"wheel[{i + 1}].z" for i in range(WHEELS)]
ETA = [f"wheel[{i + 1}].eta" for i in range(WHEELS)]
Z_RAIL = [f"wheel[{i + 1}].zRail" for i in range(WHEELS)]


def start_in_equilibrium(track_fmu, vehicle_fmu, case, tolerance):
    """Both FMUs initialized in a joint static equilibrium: the track is
    re-initialized under the vehicle's static forces until they agree."""
    track = Slave(track_fmu, "track")
    vehicle = Slave(vehicle_fmu, "vehicle")
    vehicle.initialize(case.vehicle_parameters())
    vehicle.fmu.exitInitializationMode()
    x = vehicle.get(X)
    force = vehicle.get(F)
    vehicle.fmu.reset()
    weight = force.sum()
    for _ in range(20):
        initialize_track(track, case)
        track.set(X + F, list(x) + list(force))
        track.fmu.exitInitializationMode()
        rail, eta = track.get(Z), track.get(ETA)
        vehicle.initialize(case.vehicle_parameters())
        vehicle.set(Z_RAIL + ETA, list(rail) + list(eta))
        vehicle.fmu.exitInitializationMode()
        new_force = vehicle.get(F)
        if np.max(np.abs(new_force - force)) < tolerance * weight / WHEELS:
            return track, vehicle, new_force
        force = new_force
        track.fmu.reset()
        vehicle.fmu.reset()
    raise RuntimeError("the joint static equilibrium did not converge")


def start_separately(track_fmu, vehicle_fmu, case, passes):
    """Each FMU initialized on its own inputs, as an SSP player does: both
    in initialization mode, the outputs passed between them `passes` times
    (each pass reads all outputs, then sets all inputs; in initialization
    mode the FMUs give their static state), then both leave it. With no
    pass the vehicle settles on a rigid, smooth rail and the track stays
    unloaded, with its wheels put where the vehicle's are."""
    vehicle = Slave(vehicle_fmu, "vehicle")
    vehicle.initialize(case.vehicle_parameters())
    track = Slave(track_fmu, "track")
    initialize_track(track, case)
    track.set(X, vehicle.get(X))
    for _ in range(passes):
        x, force, rail, eta = vehicle.get(X), vehicle.get(F), track.get(Z), track.get(ETA)
        track.set(X + F, list(x) + list(force))
        vehicle.set(Z_RAIL + ETA, list(rail) + list(eta))
    vehicle.fmu.exitInitializationMode()
    track.fmu.exitInitializationMode()
    return track, vehicle, vehicle.get(F)


STARTS = ("equilibrium", "separate", "separate_zero")
# Passes of the outputs between the FMUs in initialization mode: libcosim
# makes two, fmpy's SSP player none.
INIT_PASSES = {"separate": 2, "separate_zero": 0}


def run(track_fmu, vehicle_fmu, case, scheme="iterative", tolerance=1e-9, h=None, on_step=None,
        start="equilibrium"):
    """Runs `case`; returns a dict of time histories (numpy arrays).

    `start` (the last two with scheme "jacobi" only, the exchange of the
    players they reproduce):
    - "equilibrium": the joint static equilibrium;
    - "separate": as libcosim starts (`start_separately` with two passes
      in initialization mode, which reach the joint static equilibrium);
      the first step exchanges the outputs after initialization;
    - "separate_zero": as fmpy's SSP player starts: nothing passed in
      initialization mode, and every input 0 in the first step, since its
      connector values start at 0 and are updated only after each step
      (its track runs its first step unloaded at x = 0, its vehicle on a
      rigid rail).
    """
    if start not in STARTS:
        raise ValueError(f"start = {start!r}: one of {STARTS}")
    if start != "equilibrium" and scheme != "jacobi":
        raise ValueError(f"start = {start!r} reproduces an SSP player, whose exchange is scheme 'jacobi'")
    h = h or case.dt
    if start == "equilibrium":
        track, vehicle, force = start_in_equilibrium(track_fmu, vehicle_fmu, case, tolerance)
    else:
        track, vehicle, force = start_separately(track_fmu, vehicle_fmu, case, INIT_PASSES[start])
    try:
        steps = int(round(case.travel / (case.speed_kmh / 3.6) / h))
        x = vehicle.get(X)
        rail, eta = track.get(Z), track.get(ETA)
        history = {name: np.empty(steps + 1) for name in MONITOR + ["body.a", "time", "iterations"]}
        for i in range(WHEELS):
            history[F[i]] = np.empty(steps + 1)
            history[Z[i]] = np.empty(steps + 1)
        scale = force.sum() / WHEELS

        def record(n, t, iterations):
            history["time"][n] = t
            history["iterations"][n] = iterations
            for name, value in zip(MONITOR, track.get(MONITOR)):
                history[name][n] = value
            history["body.a"][n] = vehicle.get(["body.a"])[0]
            for i, (fi, zi) in enumerate(zip(force, track.get(Z))):
                history[F[i]][n] = fi
                history[Z[i]][n] = zi

        record(0, 0.0, 0)
        if start == "separate_zero":
            x, force, rail, eta = (np.zeros(WHEELS) for _ in range(4))
        t = 0.0
        for n in range(1, steps + 1):
            speed = case.speed_kmh / 3.6
            x_end = x + speed * h
            if scheme == "jacobi":
                # Both FMUs step at once on each other's outputs at t, as a
                # plain fixed-step master (fmpy's SSP player, libcosim) does.
                track.set(X, x)
                track.set(F, force)
                vehicle.set(Z_RAIL + ETA, list(rail) + list(eta))
                track.fmu.doStep(t, h)
                vehicle.fmu.doStep(t, h)
                new_force = vehicle.get(F)
                x_end = vehicle.get(X)
                iterations = 1
            elif scheme == "explicit":
                # Gauss-Seidel: the track steps under the vehicle's last
                # forces, then the vehicle follows the rail to its new
                # position.
                track.set_linear(X, x, x_end, h)
                track.set(F, force)
                track.fmu.doStep(t, h)
                rail_end, eta_end = track.get(Z), track.get(ETA)
                vehicle.set_linear(Z_RAIL + ETA, list(rail) + list(eta), list(rail_end) + list(eta_end), h)
                vehicle.fmu.doStep(t, h)
                new_force = vehicle.get(F)
                iterations = 1
            else:
                saved_track, saved_vehicle = track.fmu.getFMUstate(), vehicle.fmu.getFMUstate()
                guess, previous, relaxation = force.copy(), None, 0.5
                for iterations in range(1, 101):
                    track.set_linear(X, x, x_end, h)
                    track.set_linear(F, force, guess, h)
                    track.fmu.doStep(t, h)
                    rail_end, eta_end = track.get(Z), track.get(ETA)
                    vehicle.set_linear(Z_RAIL + ETA, list(rail) + list(eta), list(rail_end) + list(eta_end), h)
                    vehicle.fmu.doStep(t, h)
                    residual = vehicle.get(F) - guess
                    if np.max(np.abs(residual)) < tolerance * scale:
                        break
                    if previous is not None:
                        diff = residual - previous
                        den = float(diff @ diff)
                        if den > 0.0:
                            relaxation = float(np.clip(-relaxation * (previous @ diff) / den, 0.05, 1.0))
                    guess = guess + relaxation * residual
                    previous = residual
                    track.fmu.setFMUstate(saved_track)
                    vehicle.fmu.setFMUstate(saved_vehicle)
                else:
                    raise RuntimeError(f"forces did not converge at t = {t + h} s")
                track.fmu.freeFMUstate(saved_track)
                vehicle.fmu.freeFMUstate(saved_vehicle)
                new_force = guess
            t = n * h
            x = x_end
            rail, eta = track.get(Z), track.get(ETA)
            force = new_force
            record(n, t, iterations)
            if on_step:
                on_step(n, steps)
        return history
    finally:
        track.close()
        vehicle.close()


V = [f"wheel[{i + 1}].v" for i in range(WHEELS)]
A = [f"wheel[{i + 1}].a" for i in range(WHEELS)]
Z_WHEEL = [f"wheel[{i + 1}].zWheel" for i in range(WHEELS)]
V_WHEEL = [f"wheel[{i + 1}].vWheel" for i in range(WHEELS)]
A_WHEEL = [f"wheel[{i + 1}].aWheel" for i in range(WHEELS)]


def run_contact(track_fmu, vehicle_fmu, case, h=None, passes=6, place_wheels=True, zero_first_step=False,
                order="jacobi"):
    """Runs `case` with TrackSubgradeContact.fmu (the contact in the track)
    and VehicleCRH2CForceIn.fmu (forces in, wheel motion out), exchanged as
    a plain fixed-step master does: values only, no rollback. With `order`
    "jacobi" both FMUs step from the other's outputs at the start of the
    step; with "gauss-seidel" the track steps first and the vehicle then
    gets its outputs of the step's end (and `track.time`, which tells the
    vehicle so).

    Both start in initialization mode: with `place_wheels` the track's
    wheel positions are set from the vehicle first, then the outputs are
    passed between them `passes` times (six reach the joint static state
    to 1e-4 of the wheel load). An SSP player does neither: libcosim makes
    two passes, fmpy's player none, and it feeds 0 to every input in the
    first step (`zero_first_step`). Returns the time histories of `run`.
    """
    if order not in ("jacobi", "gauss-seidel"):
        raise ValueError(f"order = {order!r} is neither 'jacobi' nor 'gauss-seidel'")
    h = h or case.dt
    vehicle = Slave(vehicle_fmu, "vehicle")
    vehicle.initialize(case.vehicle_parameters())
    track = Slave(track_fmu, "track")
    initialize_track(track, case)
    # One getReal and one setReal per FMU and exchange: the vehicle's x, z,
    # v, a feed the track's x, zWheel, vWheel, aWheel; the track's F, z,
    # eta and time feed the vehicle's F, zRail, eta and track.time.
    vehicle_out = vehicle.refs(X + Z + V + A + ["body.a"])
    track_in = track.refs(X + Z_WHEEL + V_WHEEL + A_WHEEL)
    track_out = track.refs(F + Z + ETA + ["track.time"] + MONITOR)
    vehicle_in = vehicle.refs(F + Z_RAIL + ETA + ["track.time"])

    def to_track(zero=False):
        values = vehicle.fmu.getReal(vehicle_out)[:4 * WHEELS]
        track.fmu.setReal(track_in, [0.0] * len(values) if zero else values)

    def to_vehicle(zero=False):
        values = track.fmu.getReal(track_out)[:len(vehicle_in)]
        vehicle.fmu.setReal(vehicle_in, [0.0] * len(values) if zero else values)

    def exchange(zero=False):
        """Both ways at once: each FMU gets the other's outputs from before
        the exchange, as a Jacobi master (and libcosim's passes) do."""
        from_vehicle = vehicle.fmu.getReal(vehicle_out)[:4 * WHEELS]
        from_track = track.fmu.getReal(track_out)[:len(vehicle_in)]
        track.fmu.setReal(track_in, [0.0] * len(from_vehicle) if zero else from_vehicle)
        vehicle.fmu.setReal(vehicle_in, [0.0] * len(from_track) if zero else from_track)

    if place_wheels:
        track.set(X, vehicle.get(X))
    for _ in range(passes):
        exchange()
    vehicle.fmu.exitInitializationMode()
    track.fmu.exitInitializationMode()
    try:
        steps = int(round(case.travel / (case.speed_kmh / 3.6) / h))
        history = {name: np.empty(steps + 1) for name in F + Z + MONITOR + ["body.a", "time", "iterations"]}
        history["iterations"][:] = 1
        recorded = F + Z + MONITOR

        def record(n, t):
            history["time"][n] = t
            values = track.fmu.getReal(track_out)
            for name, value in zip(recorded, values[:2 * WHEELS] + values[len(vehicle_in):]):
                history[name][n] = value
            history["body.a"][n] = vehicle.fmu.getReal(vehicle_out)[-1]

        record(0, 0.0)
        for n in range(1, steps + 1):
            t = (n - 1) * h
            zero = zero_first_step and n == 1
            if order == "jacobi":
                exchange(zero)
                track.fmu.doStep(t, h)
                vehicle.fmu.doStep(t, h)
            else:
                to_track(zero)
                track.fmu.doStep(t, h)
                to_vehicle()
                vehicle.fmu.doStep(t, h)
            record(n, n * h)
        return history
    finally:
        track.close()
        vehicle.close()
