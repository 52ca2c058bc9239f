"""The monitoring section's accelerations on the moving window against the
whole line as one fixed track: the car at 250 km/h on smooth rail over
intact track (the rolled study's case, 504 m line, 200 m approach, 340 m
of travel, soil explicit), through libcosim and the shipped system file.
Prints, for the fixed track and for the window with each of several
section margins (`window.sectionMargin`; 0 m lets the window's ends
follow the wheels alone), the peaks of the slab, base and subgrade
accelerations at the section over the roll after the run-in; and for
each window where the base acceleration's peak falls (the car centre's
distance from the section), the window moves, and the largest value
within 20 ms after each move that holds the section.

    .venv/bin/python study/window_section.py

Needs `cargo run --release -p fmu_build` first. About a minute and a half.
"""

import numpy as np

from coupling import Case
from libcosim_run import recorded_run, ssp_values
from rolling import SSP
from study import RUN_IN
from vehicle_figures import LONG

SIGNALS = ["monitor.slab.a", "monitor.base.a", "monitor.subgrade.a", "window.start"]
# After a move, the stretch in which its effect is looked for, steps (20 ms).
AFTER = 200


# Section margins tried, m: 60 m is the default.
SECTION_MARGINS = [0.0, 30.0, 45.0, 60.0, 90.0]


def history(window, section_margin=None):
    """The signals of one run, the distance the car centre has travelled,
    and its distance from the section, at each sample, m."""
    case = Case(mud_length=0.0, speed_kmh=250.0, irregularity=False, seed=0, explicit_soil=True,
                **{**LONG, "window": window})
    speed = case.speed_kmh / 3.6
    steps = int(round(case.travel / speed / case.dt))
    values = ssp_values(case)
    if section_margin is not None:
        values["track.window.sectionMargin"] = section_margin
    wall, times, signals = recorded_run(SSP, values, [("track", name) for name in SIGNALS], steps, case.dt)
    travelled = times * speed
    return signals, travelled, travelled - case.approach, wall


def peaks(label, signals, travelled, wall):
    rolling = travelled >= RUN_IN
    values = ", ".join(f"{name.split('.')[1]} {np.abs(signals[name][rolling]).max():.4f}" for name in SIGNALS[:3])
    print(f"  {label:22s} {values}; the run {wall:.1f} s")


def moves(signals, travelled, centre):
    base = np.abs(signals["monitor.base.a"])
    base[travelled < RUN_IN] = 0.0
    k = int(np.argmax(base))
    print(f"    base acceleration's peak {base[k]:.4f} m/s2 with the car centre {centre[k]:+.1f} m from the "
          f"section; within 10 m of it at most {base[np.abs(centre) < 10].max():.4f}")
    for m in np.nonzero(np.diff(signals["window.start"]))[0] + 1:
        after = base[m:m + AFTER].max()
        if after > 0.0:
            print(f"    move at {centre[m]:+6.1f} m: largest base acceleration in the 20 ms after it {after:.4f}")


def main():
    print("smooth rail, intact track, 250 km/h, soil explicit: peaks at the section after the run-in, m/s2")
    signals, travelled, _, wall = history(False)
    peaks("fixed track", signals, travelled, wall)
    for margin in SECTION_MARGINS:
        signals, travelled, centre, wall = history(True, margin)
        peaks(f"window, section {margin:g} m", signals, travelled, wall)
        moves(signals, travelled, centre)


if __name__ == "__main__":
    main()
