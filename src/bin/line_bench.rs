//! Cost of a line on a moving window against the line's length: for lines
//! of 1, 10 and 100 km with 6.3 m of mud pumping at their middle, the
//! car's four wheel loads run at 250 km/h from 200 m before the zone to
//! 200 m past it on a window of 100.8 m with 30 m margins, dt = 1e-4 s.
//! Prints per line the set-up time, the median time per step over the
//! run, the real-time factor, the window's DOFs, the models built, the
//! mean time of a step that builds one (a move near the zone and the
//! monitoring section, whose mesh differs from the intact track's), the
//! moves made, and the peak resident memory. Each line runs in a process
//! of its own, so that the memory is its own, in [`ROUNDS`] interleaved
//! rounds, each round starting one line further on; the last table gives
//! per line the median over the rounds of the median time per step, and
//! the median over the rounds of its ratio to the 1 km line's in the same
//! round, which the machine's drift from round to round does not move.
//!
//! Run with `cargo run --release --bin line_bench [-- --explicit-soil]
//! [length m]`: with `--explicit-soil` the subgrade is integrated
//! explicitly; with a length, only that line, once.

use std::process::Command;
use std::time::Instant;
use track_subgrade::line::{LineTrack, WindowSettings};
use track_subgrade::params::MudPumping;
use track_subgrade::passage::static_wheels;
use track_subgrade::vehicle::VehicleParams;
use track_subgrade::{ModelError, TrackParams};

const LENGTHS: [f64; 3] = [1_000.0, 10_000.0, 100_000.0];
const SPEED: f64 = 250.0 / 3.6;
const RUN: f64 = 200.0;
const ROUNDS: usize = 9;

/// Peak resident set size of this process, bytes (Linux), if known.
fn peak_memory() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

fn one_line(length: f64, explicit_soil: bool) -> Result<(), ModelError> {
    let period = TrackParams::default().slab_period();
    let centre = period * (length / (2.0 * period)).floor() + 0.5 * period;
    let line = TrackParams {
        track_length: length,
        monitor_x: centre,
        mud_pumping: MudPumping {
            start: centre - 3.15,
            length: 6.3,
            ..TrackParams::default().mud_pumping
        },
        explicit_soil,
        ..TrackParams::default()
    };
    let dt = line.dt;
    let settings = WindowSettings {
        length: 100.8,
        rear_margin: 30.0,
        front_margin: 30.0,
        ..WindowSettings::default()
    };
    let vehicle = VehicleParams::default();
    let first = centre - RUN;
    let set_up = Instant::now();
    let mut track = LineTrack::new(TrackParams {
        window: settings,
        ..line
    })?;
    track.equilibrate(&static_wheels(&vehicle, first))?;
    let set_up = set_up.elapsed().as_secs_f64();
    let steps = (2.0 * RUN / SPEED / dt).round() as usize;
    let mut times = Vec::with_capacity(steps);
    let mut build_times = Vec::new();
    for k in 1..=steps {
        let wheels = static_wheels(&vehicle, first + SPEED * dt * k as f64);
        let builds = track.builds();
        let t = Instant::now();
        track.step(dt, &wheels)?;
        let time = t.elapsed().as_secs_f64();
        times.push(time);
        if track.builds() > builds {
            build_times.push(time);
        }
    }
    let build = match build_times.len() {
        0 => "n/a".to_string(),
        n => format!("{:.1}", build_times.iter().sum::<f64>() / n as f64 * 1e3),
    };
    let mean = times.iter().sum::<f64>() / times.len() as f64;
    times.sort_by(f64::total_cmp);
    let median = times[times.len() / 2];
    println!(
        "{:>9.0} {:>9.3} {:>10.4} {:>10.4} {:>9.3} {:>7} {:>7} {:>9} {:>6} {:>9}",
        length,
        set_up,
        median * 1e3,
        mean * 1e3,
        dt / median,
        track.model().dof_count(),
        track.builds(),
        build,
        track.moves(),
        peak_memory().map_or("n/a".into(), |b| format!("{:.0} MB", b as f64 / 1e6))
    );
    Ok(())
}

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let explicit_flag = args.iter().position(|a| a == "--explicit-soil");
    let explicit_soil = explicit_flag.map(|i| args.remove(i)).is_some();
    if let Some(arg) = args.first() {
        let length: f64 = arg.parse().unwrap_or_else(|_| {
            eprintln!("line length {arg:?} is not a number");
            std::process::exit(2)
        });
        if let Err(e) = one_line(length, explicit_soil) {
            eprintln!("{e}");
            std::process::exit(1);
        }
        return;
    }
    println!(
        "{:>9} {:>9} {:>10} {:>10} {:>9} {:>7} {:>7} {:>9} {:>6} {:>9}",
        "line m",
        "set-up s",
        "median ms",
        "mean ms",
        "RT factor",
        "DOFs",
        "builds",
        "build ms",
        "moves",
        "memory"
    );
    let me = std::env::current_exe().expect("the benchmark's own path");
    let mut medians = vec![Vec::new(); LENGTHS.len()];
    for round in 0..ROUNDS {
        for i in (0..LENGTHS.len()).map(|k| (k + round) % LENGTHS.len()) {
            let length = LENGTHS[i];
            let mut command = Command::new(&me);
            if explicit_soil {
                command.arg("--explicit-soil");
            }
            let output = command.arg(length.to_string()).output();
            let row = match output {
                Ok(o) if o.status.success() => String::from_utf8_lossy(&o.stdout).into_owned(),
                other => {
                    eprintln!("the {length} m line failed: {other:?}");
                    std::process::exit(1);
                }
            };
            print!("{row}");
            let median: f64 = row
                .split_whitespace()
                .nth(2)
                .and_then(|v| v.parse().ok())
                .expect("a median in the row");
            medians[i].push(median);
        }
    }
    println!(
        "\n{:>9} {:>16} {:>14} {:>18}",
        "line m", "median ms/step", "ratio to 1 km", "ratios' range"
    );
    let middle = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    for (length, m) in LENGTHS.iter().zip(&medians) {
        let ratios: Vec<f64> = m
            .iter()
            .zip(&medians[0])
            .map(|(m, first)| m / first)
            .collect();
        let (least, most) = ratios
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(l, h), &r| (l.min(r), h.max(r)));
        println!(
            "{length:>9.0} {:>16.4} {:>14.3} {:>8.3} to {:<6.3}",
            middle(m.clone()),
            middle(ratios),
            least,
            most
        );
    }
}
