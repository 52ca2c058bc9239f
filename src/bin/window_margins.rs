//! How long the moving window's margins must be. The car's four static
//! wheel loads cross 6.3 m of mud pumping at 250 km/h on a 302.4 m line,
//! computed on the whole line as one fixed track and then on windows
//! with several margins, and section margins (0 m: the window's ends
//! follow the wheels alone). Prints, per run, the largest relative error of
//! the peak displacements (rail, slab, base) and the errors of the peak
//! accelerations (slab, base, subgrade) at the monitoring section
//! against the fixed track, the window models built and moves made, and
//! the median time per step. The first row is the fixed track itself,
//! lengthened by 100.8 m beyond the line's far end: how much the
//! reference depends on its own ends. Then the paper's reference case:
//! the car coupled with the track over irregular rail, on the fixed track
//! and on windows of 100.8 m with 30 m margins and section margins of 0,
//! 60 (the default) and 90 m.
//!
//! The peaks are those of the passage, while the car centre is within
//! [`PASSAGE`] of the section; the car starts 164 m before it, so that
//! the waves of the sudden start have passed.
//!
//! Run with `cargo run --release --bin window_margins` (about 5 minutes).

use std::time::Instant;
use track_subgrade::coupled::Coupled;
use track_subgrade::line::{LineTrack, WindowSettings};
use track_subgrade::params::MudPumping;
use track_subgrade::passage::{raise_peaks, static_wheels};
use track_subgrade::track::Track;
use track_subgrade::vehicle::VehicleParams;
use track_subgrade::{ModelError, SectionResponse, TrackModel, TrackParams, WheelLoad};

const LINE: f64 = 302.4;
const SPEED: f64 = 250.0 / 3.6;
const FIRST_CENTRE: f64 = 40.0;
const LAST_CENTRE: f64 = 260.0;
const MONITOR: f64 = 204.12;
/// Half-length of the passage over which peaks are taken, m: the car's
/// length (25 m) plus 5 m.
const PASSAGE: f64 = 30.0;

fn line() -> TrackParams {
    let centre = MONITOR;
    TrackParams {
        track_length: LINE,
        monitor_x: centre,
        mud_pumping: MudPumping {
            start: centre - 3.15,
            length: 6.3,
            ..TrackParams::default().mud_pumping
        },
        ..TrackParams::default()
    }
}

/// Peaks of |rail, slab, base displacement| and |slab, base, subgrade
/// acceleration| at the section, and the median seconds per step.
fn passage(
    mut step: impl FnMut(&[WheelLoad]) -> Result<SectionResponse, ModelError>,
    dt: f64,
) -> Result<([f64; 6], f64), ModelError> {
    let vehicle = VehicleParams::default();
    let steps = ((LAST_CENTRE - FIRST_CENTRE) / SPEED / dt).round() as usize;
    let mut peaks = [0.0f64; 6];
    let mut times = Vec::with_capacity(steps);
    for k in 1..=steps {
        let centre = FIRST_CENTRE + SPEED * dt * k as f64;
        let wheels = static_wheels(&vehicle, centre);
        let t = Instant::now();
        let s = step(&wheels)?;
        times.push(t.elapsed().as_secs_f64());
        if (centre - MONITOR).abs() > PASSAGE {
            continue;
        }
        raise_peaks(&mut peaks, &s);
    }
    times.sort_by(f64::total_cmp);
    Ok((peaks, times[times.len() / 2]))
}

/// The largest relative error of `peaks` against `reference` over
/// displacements, then of each acceleration, %.
fn errors(peaks: &[f64; 6], reference: &[f64; 6]) -> [f64; 4] {
    let error = |k: usize| 100.0 * (peaks[k] / reference[k] - 1.0).abs();
    [
        (0..3).map(error).fold(0.0, f64::max),
        error(3),
        error(4),
        error(5),
    ]
}

fn fixed_track_passage(p: TrackParams) -> Result<([f64; 6], f64), ModelError> {
    let dt = p.dt;
    let mut fixed = TrackModel::new(p)?;
    fixed.equilibrate(&static_wheels(&VehicleParams::default(), FIRST_CENTRE))?;
    passage(
        |w| {
            fixed.step(dt, w)?;
            Ok(fixed.section())
        },
        dt,
    )
}

/// The paper's reference case on the line: the car, coupled with the
/// track, over the irregular rail. Peaks over the passage of the wheel
/// force, the car body acceleration, the section's displacements (rail,
/// slab, base) and accelerations (slab, base, subgrade).
fn coupled_passage<T: Track>(track: T) -> Result<([f64; 8], f64), ModelError> {
    let mut coupled = Coupled::new(track, VehicleParams::default(), SPEED, FIRST_CENTRE)?;
    let dt = coupled.track().dt();
    let steps = ((LAST_CENTRE - FIRST_CENTRE) / SPEED / dt).round() as usize;
    let mut peaks = [0.0f64; 8];
    let mut times = Vec::with_capacity(steps);
    for _ in 0..steps {
        let t = Instant::now();
        let c = coupled.step()?;
        times.push(t.elapsed().as_secs_f64());
        let centre = FIRST_CENTRE + SPEED * c.time;
        if (centre - MONITOR).abs() > PASSAGE {
            continue;
        }
        let s = c.section;
        let force = c.force.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        let values = [
            force,
            c.body_acceleration,
            s.rail_z,
            s.slab_z,
            s.base_z,
            s.slab_a,
            s.base_a,
            s.subgrade_a,
        ];
        for (p, v) in peaks.iter_mut().zip(values) {
            *p = p.max(v.abs());
        }
    }
    times.sort_by(f64::total_cmp);
    Ok((peaks, times[times.len() / 2]))
}

fn coupled_comparison(p: &TrackParams, settings: WindowSettings) -> Result<(), ModelError> {
    let p = TrackParams {
        irregularity_enabled: true,
        ..p.clone()
    };
    let (fixed, fixed_step) = coupled_passage(TrackModel::new(p.clone())?)?;
    let (moving, moving_step) = coupled_passage(LineTrack::new(TrackParams {
        window: settings,
        ..p.clone()
    })?)?;
    println!(
        "\nthe car coupled with the track, irregularity seed 1: fixed track {LINE} m \
         ({:.3} ms per step) against the window {} m, margins {} m and {} m, section margin {} m ({:.3} ms per step)",
        fixed_step * 1e3,
        settings.length,
        settings.rear_margin,
        settings.front_margin,
        settings.section_margin,
        moving_step * 1e3
    );
    let names = [
        "wheel force, N",
        "car body acceleration, m/s2",
        "rail displacement, m",
        "slab displacement, m",
        "base displacement, m",
        "slab acceleration, m/s2",
        "base acceleration, m/s2",
        "subgrade acceleration, m/s2",
    ];
    for (k, name) in names.iter().enumerate() {
        println!(
            "{name:>30} {:>12.5e} {:>12.5e} {:>8.3}%",
            fixed[k],
            moving[k],
            100.0 * (moving[k] / fixed[k] - 1.0)
        );
    }
    Ok(())
}

fn main() -> Result<(), ModelError> {
    let p = line();
    let dt = p.dt;
    let start = static_wheels(&VehicleParams::default(), FIRST_CENTRE);
    let (reference, fixed_step) = fixed_track_passage(p.clone())?;
    println!(
        "fixed track {LINE} m: {:.3} ms per step; peaks: slab {:.3}, base {:.3}, subgrade {:.3} m/s2",
        fixed_step * 1e3,
        reference[3],
        reference[4],
        reference[5]
    );
    println!(
        "{:>29} {:>9} {:>9} {:>9} {:>9} {:>7} {:>6} {:>8}",
        "window, rear, front, sect (m)",
        "disp err",
        "slab a",
        "base a",
        "subgr a",
        "builds",
        "moves",
        "ms/step"
    );
    let row = |label: String, e: [f64; 4], builds: String, moves: String, step: f64| {
        println!(
            "{label:>29} {:>8.3}% {:>8.3}% {:>8.3}% {:>8.3}% {builds:>7} {moves:>6} {:>8.3}",
            e[0],
            e[1],
            e[2],
            e[3],
            step * 1e3
        );
    };
    // The reference's own error: the same line with one more window's
    // length of track beyond its far end.
    let longer = TrackParams {
        track_length: LINE + 100.8,
        ..p.clone()
    };
    let (peaks, step) = fixed_track_passage(longer)?;
    row(
        format!("fixed {} m", LINE + 100.8),
        errors(&peaks, &reference),
        "-".into(),
        "-".into(),
        step,
    );
    for (length, rear, front, section) in [
        (80.64, 20.0, 20.0, 0.0),
        (100.8, 30.0, 30.0, 0.0),
        (120.96, 40.0, 40.0, 0.0),
        (100.8, 30.0, 30.0, 30.0),
        (100.8, 30.0, 30.0, 60.0),
    ] {
        let settings = WindowSettings {
            length,
            rear_margin: rear,
            front_margin: front,
            section_margin: section,
        };
        let mut moving = LineTrack::new(TrackParams {
            window: settings,
            ..p.clone()
        })?;
        moving.equilibrate(&start)?;
        let (peaks, step) = passage(
            |w| {
                moving.step(dt, w)?;
                Ok(moving.section())
            },
            dt,
        )?;
        row(
            format!("{length:.2} {rear:.1} {front:.1} {section:.1}"),
            errors(&peaks, &reference),
            moving.builds().to_string(),
            moving.moves().to_string(),
            step,
        );
    }
    for section_margin in [0.0, 60.0, 90.0] {
        coupled_comparison(
            &p,
            WindowSettings {
                section_margin,
                ..WindowSettings::default()
            },
        )?;
    }
    Ok(())
}
