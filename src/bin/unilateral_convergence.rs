//! The unilateral base–subgrade contact (`contact.unilateral`) under the
//! time step and on the moving window. The car's four static wheel loads
//! cross 6.3 m of mud pumping at 250 km/h on a 201.6 m line. Prints the
//! peaks at the monitoring section while the car centre is within 30 m of
//! it: first on the line as one fixed track at steps of 1e-4 s down to
//! 1.25e-5 s, then on windows (100.8 m with 30 m margins, the defaults,
//! and 151.2 m with 50 m margins) against the fixed track at the same
//! step, at 1e-4 s and 2.5e-5 s.
//!
//! Run with `cargo run --release --bin unilateral_convergence` (about 4
//! minutes).

use track_subgrade::line::{LineTrack, WindowSettings};
use track_subgrade::params::MudPumping;
use track_subgrade::passage::{raise_peaks, static_wheels, PASSAGE_PEAKS};
use track_subgrade::vehicle::VehicleParams;
use track_subgrade::{ModelError, SectionResponse, TrackModel, TrackParams, WheelLoad};

const MONITOR: f64 = 103.32;
const SPEED: f64 = 250.0 / 3.6;
const FIRST_CENTRE: f64 = 50.0;
const LAST_CENTRE: f64 = 140.0;

fn line(dt: f64) -> TrackParams {
    TrackParams {
        track_length: 201.6,
        monitor_x: MONITOR,
        mud_pumping: MudPumping {
            start: MONITOR - 3.15,
            length: 6.3,
            ..TrackParams::default().mud_pumping
        },
        contact_unilateral: true,
        dt,
        ..TrackParams::default()
    }
}

/// Peaks of |rail, slab, base displacement| and |slab, base, subgrade
/// acceleration| at the section over the passage.
fn passage(
    dt: f64,
    mut step: impl FnMut(&[WheelLoad]) -> Result<SectionResponse, ModelError>,
) -> Result<[f64; 6], ModelError> {
    let vehicle = VehicleParams::default();
    let steps = ((LAST_CENTRE - FIRST_CENTRE) / SPEED / dt).round() as usize;
    let mut peaks = [0.0f64; 6];
    for k in 1..=steps {
        let centre = FIRST_CENTRE + SPEED * dt * k as f64;
        let s = step(&static_wheels(&vehicle, centre))?;
        if (centre - MONITOR).abs() > 30.0 {
            continue;
        }
        raise_peaks(&mut peaks, &s);
    }
    Ok(peaks)
}

fn fixed(dt: f64) -> Result<[f64; 6], ModelError> {
    let mut model = TrackModel::new(line(dt))?;
    model.equilibrate(&static_wheels(&VehicleParams::default(), FIRST_CENTRE))?;
    passage(dt, |w| {
        model.step(dt, w)?;
        Ok(model.section())
    })
}

fn windowed(dt: f64, window: WindowSettings) -> Result<[f64; 6], ModelError> {
    let mut model = LineTrack::new(TrackParams {
        window,
        window_enabled: true,
        ..line(dt)
    })?;
    model.equilibrate(&static_wheels(&VehicleParams::default(), FIRST_CENTRE))?;
    passage(dt, |w| {
        model.step(dt, w)?;
        Ok(model.section())
    })
}

fn main() -> Result<(), ModelError> {
    println!("fixed 201.6 m track, peaks at the section:");
    println!(
        "{:>10} {}",
        "dt s",
        PASSAGE_PEAKS.map(|n| format!("{n:>12}")).join("")
    );
    let steps = [1e-4, 5e-5, 2.5e-5, 1.25e-5];
    let mut references = Vec::new();
    for dt in steps {
        let peaks = fixed(dt)?;
        println!(
            "{dt:>10.3e} {}",
            peaks.map(|p| format!("{p:>12.5e}")).join("")
        );
        references.push(peaks);
    }
    let windows = [
        WindowSettings {
            length: 100.8,
            rear_margin: 30.0,
            front_margin: 30.0,
            ..WindowSettings::default()
        },
        WindowSettings {
            length: 151.2,
            rear_margin: 50.0,
            front_margin: 50.0,
            ..WindowSettings::default()
        },
    ];
    println!("\nwindows against the fixed track at the same step, error of each peak:");
    println!(
        "{:>10} {:>8} {:>7} {}",
        "dt s",
        "window m",
        "margin",
        PASSAGE_PEAKS.map(|n| format!("{n:>12}")).join("")
    );
    for (dt, reference) in [(steps[0], references[0]), (steps[2], references[2])] {
        for w in windows {
            let peaks = windowed(dt, w)?;
            let errors: Vec<String> = peaks
                .iter()
                .zip(reference)
                .map(|(m, f)| format!("{:>11.3}%", 100.0 * (m / f - 1.0)))
                .collect();
            println!(
                "{dt:>10.3e} {:>8.1} {:>7.0} {}",
                w.length,
                w.rear_margin,
                errors.join(" ")
            );
        }
    }
    Ok(())
}
