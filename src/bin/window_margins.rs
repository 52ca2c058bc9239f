//! How long the moving window's margins must be: the car's four static
//! wheel loads cross 6.3 m of mud pumping at 250 km/h on a 201.6 m line,
//! computed once on the whole line as one fixed track and then on windows
//! with several margins. Prints, per window, the largest relative error of
//! the peak displacements (rail, slab, base) and of the peak accelerations
//! (slab, base, subgrade) at the monitoring section against the fixed
//! track, the window models built, and the median time per step. The peaks
//! are those of the passage: while the car centre is within
//! [`PASSAGE`] of the section, so that the waves of the sudden start (which
//! a window absorbs and the fixed track keeps reflecting) stay out.
//!
//! Run with `cargo run --release --bin window_margins`.

use std::time::Instant;
use track_subgrade::line::{LineTrack, WindowSettings};
use track_subgrade::params::MudPumping;
use track_subgrade::passage::static_wheels;
use track_subgrade::vehicle::VehicleParams;
use track_subgrade::{ModelError, SectionResponse, TrackModel, TrackParams, WheelLoad};

const LINE: f64 = 201.6;
const SPEED: f64 = 250.0 / 3.6;
const FIRST_CENTRE: f64 = 40.0;
const LAST_CENTRE: f64 = 160.0;
const MONITOR: f64 = 103.32;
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
        let values = [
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

fn main() -> Result<(), ModelError> {
    let p = line();
    let dt = p.dt;
    let start = static_wheels(&VehicleParams::default(), FIRST_CENTRE);
    let mut fixed = TrackModel::new(p.clone())?;
    fixed.equilibrate(&start)?;
    let (reference, fixed_step) = passage(
        |w| {
            fixed.step(dt, w)?;
            Ok(fixed.section())
        },
        dt,
    )?;
    println!("fixed track {LINE} m: {:.3} ms per step", fixed_step * 1e3);
    println!(
        "{:>8} {:>7} {:>7} {:>10} {:>10} {:>7} {:>6} {:>8}",
        "window", "rear", "front", "disp err", "acc err", "builds", "moves", "ms/step"
    );
    for (length, rear, front) in [
        (50.4, 5.0, 5.0),
        (60.48, 10.0, 10.0),
        (70.56, 15.0, 15.0),
        (80.64, 20.0, 20.0),
        (100.8, 30.0, 30.0),
    ] {
        let settings = WindowSettings {
            length,
            rear_margin: rear,
            front_margin: front,
        };
        let mut moving = LineTrack::new(p.clone(), settings)?;
        moving.equilibrate(&start)?;
        let (peaks, step) = passage(
            |w| {
                moving.step(dt, w)?;
                Ok(moving.section())
            },
            dt,
        )?;
        let error = |range: std::ops::Range<usize>| {
            range
                .map(|k| (peaks[k] / reference[k] - 1.0).abs())
                .fold(0.0, f64::max)
        };
        println!(
            "{length:>8.2} {rear:>7.1} {front:>7.1} {:>9.3}% {:>9.3}% {:>7} {:>6} {:>8.3}",
            100.0 * error(0..3),
            100.0 * error(3..6),
            moving.builds(),
            moving.moves(),
            step * 1e3
        );
    }
    Ok(())
}
