//! The library's own run of one wheel moving at constant speed, with the
//! input semantics of a fixed-step FMI master that holds inputs over each
//! communication step (as fmpy's simulate_fmu does): per step of `h` s the
//! wheel stays at x(t) and the step is split into ceil(h / dt) equal
//! substeps. Prints "t z" per communication point, z being the rail
//! displacement under the wheel, for comparison with the FMU.
//!
//! `track_run <track length> <monitor x> <mud start> <x0> <speed m/s>
//! <force N> <stop s> <h s> [explicit soil 0 or 1]`

use track_subgrade::params::MudPumping;
use track_subgrade::{TrackModel, TrackParams, WheelLoad};

fn main() {
    let args: Vec<f64> = match std::env::args()
        .skip(1)
        .map(|s| s.parse::<f64>())
        .collect::<Result<Vec<f64>, _>>()
    {
        Ok(v) if v.len() == 8 || (v.len() == 9 && (v[8] == 0.0 || v[8] == 1.0)) => v,
        _ => {
            eprintln!("usage: track_run <track length> <monitor x> <mud start> <x0> <speed> <force> <stop> <h> [explicit soil 0 or 1]");
            std::process::exit(2);
        }
    };
    let [length, monitor, mud_start, x0, speed, force, stop, h] = [
        args[0], args[1], args[2], args[3], args[4], args[5], args[6], args[7],
    ];
    let p = TrackParams {
        track_length: length,
        monitor_x: monitor,
        mud_pumping: MudPumping {
            start: mud_start,
            ..TrackParams::default().mud_pumping
        },
        explicit_soil: args.get(8) == Some(&1.0),
        ..TrackParams::default()
    };
    let substeps = (h / p.dt - 1e-9).ceil().max(1.0);
    let substep = h / substeps;
    let run = || -> Result<(), track_subgrade::ModelError> {
        let mut model = TrackModel::new(p)?;
        model.equilibrate(&[WheelLoad { x: x0, force }])?;
        println!("{:.17e} {:.17e}", 0.0, model.rail_displacement(x0));
        let steps = (stop / h).round() as usize;
        for n in 0..steps {
            let t = n as f64 * h;
            let x = x0 + speed * t;
            for _ in 0..substeps as usize {
                model.step(substep, &[WheelLoad { x, force }])?;
            }
            println!("{:.17e} {:.17e}", t + h, model.rail_displacement(x));
        }
        Ok(())
    };
    if let Err(e) = run() {
        eprintln!("{e}");
        std::process::exit(1);
    }
}
