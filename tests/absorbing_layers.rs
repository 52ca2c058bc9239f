//! The soil's absorbing layers at a track's ends, by the model's own
//! refinement of its length. The car's four static wheel loads start
//! 40 m from the near end of a 302.4 m track and cross 6.3 m of mud
//! pumping at 250 km/h, the section 98 m from the far end; the same
//! track lengthened by 100.8 m beyond that end must give the same peaks
//! at the section, where the waves of the car's sudden start, sent back
//! by the far end, reach it. Tolerance, fixed before the run: a tenth of
//! the accuracy asked of a moving window against the fixed track (1 % for
//! displacements, 3 % for accelerations), since the fixed track is the
//! reference a window is judged by: 0.1 % and 0.3 %. Without the layers
//! the lengthened track's subgrade acceleration departs by 3.1 %
//! (`cargo run --release --bin window_margins`, its first row, on the
//! build before them), so this fails where the layers do nothing.

use track_subgrade::params::MudPumping;
use track_subgrade::passage::{raise_peaks, static_wheels, PASSAGE_PEAKS};
use track_subgrade::vehicle::VehicleParams;
use track_subgrade::{TrackModel, TrackParams};

const SPEED: f64 = 250.0 / 3.6;
const MONITOR: f64 = 204.12;
/// The car centre's start and end, m from the section: the peaks are
/// taken within 30 m of it.
const FROM: f64 = 40.0 - MONITOR;
const TO: f64 = 260.0 - MONITOR;

fn track(length: f64, absorbing_length: f64) -> TrackParams {
    TrackParams {
        track_length: length,
        monitor_x: MONITOR,
        mud_pumping: MudPumping {
            start: MONITOR - 3.15,
            length: 6.3,
            ..TrackParams::default().mud_pumping
        },
        absorbing_length,
        ..TrackParams::default()
    }
}

/// Peaks of |rail, slab, base displacement| and |slab, base, subgrade
/// acceleration| at the section while the car centre is within 30 m of
/// it.
fn passage(p: TrackParams) -> [f64; 6] {
    let vehicle = VehicleParams::default();
    let dt = p.dt;
    let mut model = TrackModel::new(p).expect("track");
    model
        .equilibrate(&static_wheels(&vehicle, MONITOR + FROM))
        .expect("static state");
    let steps = ((TO - FROM) / SPEED / dt).round() as usize;
    let mut peaks = [0.0; 6];
    for k in 1..=steps {
        let offset = FROM + SPEED * dt * k as f64;
        model
            .step(dt, &static_wheels(&vehicle, MONITOR + offset))
            .expect("step");
        if offset.abs() <= 30.0 {
            raise_peaks(&mut peaks, &model.section());
        }
    }
    peaks
}

#[test]
fn the_section_does_not_see_where_the_track_ends() {
    let length = TrackParams::default().absorbing_length;
    let short = passage(track(302.4, length));
    let long = passage(track(403.2, length));
    for (k, name) in PASSAGE_PEAKS.iter().enumerate() {
        let departure = (long[k] / short[k] - 1.0).abs();
        println!(
            "{name}: {:.6e} lengthened by 100.8 m, {:.3} %",
            long[k],
            100.0 * departure
        );
        let tolerance = if k < 3 { 0.001 } else { 0.003 };
        assert!(departure < tolerance, "{name}: {:.3} %", 100.0 * departure);
    }
}
