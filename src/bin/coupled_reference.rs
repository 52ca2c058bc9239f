//! The monolithic vehicle-track reference (vehicle and track in one Newmark
//! scheme, Hertz forces iterated each step) for the paper's reference case:
//! the CRH2C car at a given speed passing a slab centre over a given
//! mud-pumping length. Prints the peak responses.
//!
//! `cargo run --release --bin coupled_reference -- [mud m] [speed km/h]
//! [irregularity 0|1] [track length m] [approach m] [travel m] [unilateral
//! 0|1] [flat depth m] [flat length m] [flat x m]`, defaults 6.3 250 1
//! 100.8 30 60 0 0 0.05 0: the car centre starts `approach` before the
//! section and travels `travel`; the leading wheel has a flat of that
//! depth and length whose centre is on the rail where the wheel stands at
//! `flat x`. The last line, `RESULT {...}`, gives the peaks as JSON for the
//! co-simulation tests. Vehicle peaks (forces, car body) leave out the
//! first `RUN_IN` m, where the car settles from the static start into
//! rolling on the irregular rail; `wheel_force_max_with_run_in` is the
//! force's peak over the whole run.

use std::time::Instant;
use track_subgrade::coupled::Coupled;
use track_subgrade::passage::centred_case;
use track_subgrade::vehicle::{VehicleParams, WHEELS};
use track_subgrade::{TrackModel, TrackParams};

/// Run-in distance excluded from the vehicle peaks, m.
const RUN_IN: f64 = 20.0;

fn arg(n: usize, default: f64) -> f64 {
    match std::env::args().nth(n) {
        Some(s) => s.parse().unwrap_or_else(|_| {
            eprintln!("argument {n} = {s:?} is not a number");
            std::process::exit(2)
        }),
        None => default,
    }
}

fn main() {
    let (mud, speed_kmh, irregularity, length) =
        (arg(1, 6.3), arg(2, 250.0), arg(3, 1.0) > 0.5, arg(4, 100.8));
    let (approach, travel) = (arg(5, 30.0), arg(6, 60.0));
    let unilateral = arg(7, 0.0) > 0.5;
    let mut depths = [0.0; WHEELS];
    depths[0] = arg(8, 0.0);
    let flat = (arg(9, 0.05), arg(10, 0.0), depths);
    let p = TrackParams {
        irregularity_enabled: irregularity,
        contact_unilateral: unilateral,
        ..centred_case(length, mud)
    };
    let speed = speed_kmh / 3.6;
    let run = || -> Result<(), track_subgrade::ModelError> {
        let vehicle = VehicleParams::default();
        let static_load = vehicle.weight() / 4.0;
        let mut system = Coupled::with_flats(
            TrackModel::new(p.clone())?,
            vehicle,
            speed,
            p.monitor_x - approach,
            flat,
        )?;
        let steps = (travel / speed / p.dt).round() as usize;
        let start = Instant::now();
        let (mut f_max, mut f_min, mut body_a) = (0.0f64, f64::INFINITY, 0.0f64);
        let mut f_max_with_run_in = 0.0f64;
        let mut peak = [0.0f64; 8];
        let mut iterations = 0;
        let mut rail_under_wheels = 0.0f64;
        let mut lifted = 0.0f64;
        for _ in 0..steps {
            let s = system.step()?;
            f_max_with_run_in = s.force.iter().fold(f_max_with_run_in, |m, f| m.max(*f));
            if speed * s.time >= RUN_IN {
                for f in s.force {
                    f_max = f_max.max(f);
                    f_min = f_min.min(f);
                }
                body_a = body_a.max(s.body_acceleration.abs());
            }
            rail_under_wheels = s.rail_z.iter().fold(rail_under_wheels, |m, z| m.max(*z));
            let r = s.section;
            lifted = lifted.max(r.lifted_length);
            let values = [
                r.rail_z,
                r.slab_z,
                r.base_z,
                r.slab_a,
                r.base_a,
                r.subgrade_z,
                r.subgrade_v,
                r.subgrade_a,
            ];
            for (k, v) in values.into_iter().enumerate() {
                peak[k] = peak[k].max(v.abs());
            }
            iterations += s.iterations;
        }
        println!("monolithic reference: mud pumping {mud} m, {speed_kmh} km/h, irregularity {irregularity}, track {length} m, unilateral contact {unilateral}");
        println!(
            "  wheel-rail force max {:.1} kN, min {:.1} kN, reduction ratio of wheel load {:.3}",
            f_max / 1e3,
            f_min / 1e3,
            1.0 - f_min / static_load
        );
        println!("  car body acceleration {body_a:.3} m/s2");
        if unilateral {
            println!("  largest lifted length {lifted:.2} m");
        }
        println!(
            "  rail {:.3} mm, slab {:.3} mm, base {:.3} mm",
            1e3 * peak[0],
            1e3 * peak[1],
            1e3 * peak[2]
        );
        println!("  slab {:.2} m/s2, base {:.2} m/s2", peak[3], peak[4]);
        println!(
            "  subgrade {:.4} mm, {:.3} mm/s, {:.3} m/s2",
            1e3 * peak[5],
            1e3 * peak[6],
            peak[7]
        );
        println!(
            "  {:.2} iterations per step, {:.1} s wall",
            iterations as f64 / steps as f64,
            start.elapsed().as_secs_f64()
        );
        println!(
            "RESULT {{\"wheel_force_max\": {f_max:e}, \"rail_under_wheels_max\": {rail_under_wheels:e}, \"monitor_rail_max\": {:e}, \"body_acceleration_max\": {body_a:e}, \"wheel_force_max_with_run_in\": {f_max_with_run_in:e}}}",
            peak[0]
        );
        Ok(())
    };
    if let Err(e) = run() {
        eprintln!("{e}");
        std::process::exit(1);
    }
}
