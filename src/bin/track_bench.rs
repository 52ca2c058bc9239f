//! Benchmark of the track model: for 60, 100 and 500 m of track at the
//! default mesh, prints DOFs, stored values of the Cholesky factor and its
//! layout, the values its solve reads (the envelope's 4 x 4 tiles), set-up and factorization time, median time per step with four
//! moving wheels, the
//! real-time factor (simulated seconds per wall second), peak resident
//! memory, the machine's measured memory bandwidth and the ratio of the time
//! per step to the time to read the solve's values twice (forward and
//! backward pass) at that bandwidth. Then the same with the subgrade integrated
//! explicitly (`explicit_soil`), without the memory column (the process's
//! peak is the implicit models' by then). Then, for the unilateral base-subgrade
//! contact, the median time per step of the car passing 6.3 m of mud
//! pumping at 250 km/h, with the bilateral and the unilateral contact, and
//! their ratio. Last, the median time of a step with the wheel–rail
//! contact solved inside the track (`step_with_contact`), the car's four
//! wheels held at their static height and moving at 250 km/h over 100.8 m
//! of track, soil implicit and explicit, with the values of each column
//! the contact keeps to add a wheel's response and of a solve.
//!
//! Run with `cargo run --release --bin track_bench`; with `-- --contact`
//! only the last table, each step time the middle of three runs.

use std::time::Instant;
use track_subgrade::model::ContactWheel;
use track_subgrade::params::MudPumping;
use track_subgrade::passage::static_wheels;
use track_subgrade::vehicle::{hertz_compression, VehicleParams};
use track_subgrade::{TrackModel, TrackParams};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Peak resident set size of this process, bytes (Linux), if known.
fn peak_memory() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// Read bandwidth, bytes/s: median of summing a 256 MB buffer.
fn bandwidth() -> f64 {
    let data = vec![1.0f64; 32 << 20];
    let samples: Vec<f64> = (0..7)
        .map(|_| {
            let t = Instant::now();
            let s: f64 = data.iter().sum();
            std::hint::black_box(s);
            (data.len() * 8) as f64 / t.elapsed().as_secs_f64()
        })
        .collect();
    median(samples)
}

fn main() {
    println!(
        "date: {}",
        std::env::var("BENCH_DATE").unwrap_or_else(|_| "(set BENCH_DATE)".into())
    );
    if std::env::args().any(|a| a == "--contact") {
        print_contact_steps(3);
        return;
    }
    const LENGTHS: [f64; 3] = [60.48, 100.8, 500.0];
    let rows: Vec<Row> = LENGTHS.iter().map(|&l| bench(l, false)).collect();
    let explicit_rows: Vec<Row> = LENGTHS.iter().map(|&l| bench(l, true)).collect();
    // Measured after the models so that its buffer does not count in their peak memory.
    let bw = bandwidth();
    println!("memory read bandwidth: {:.2} GB/s (median of 7)", bw / 1e9);
    print_rows("soil integrated implicitly (the default)", &rows, bw);
    print_rows(
        "soil integrated explicitly (explicit_soil)",
        &explicit_rows,
        bw,
    );
    println!();
    println!("car passing 6.3 m of mud pumping at 250 km/h, median ms per step over the passage:");
    println!(
        "{:>7} {:>10} {:>11} {:>6} {:>12}",
        "length", "bilateral", "unilateral", "ratio", "max lifted m"
    );
    for length in [100.8f64, 500.0] {
        let (bilateral, _) = void_passage(length, false);
        let (unilateral, lifted) = void_passage(length, true);
        println!(
            "{:>7.1} {:>10.3} {:>11.3} {:>6.2} {:>12.2}",
            length,
            1e3 * bilateral,
            1e3 * unilateral,
            unilateral / bilateral,
            lifted
        );
    }
    println!();
    print_contact_steps(1);
}

/// The table of [`contact_step`], soil implicit and explicit, each step
/// time the middle of `runs` runs.
fn print_contact_steps(runs: usize) {
    println!("car's four wheels with the contact inside the track, 100.8 m, median ms per step:");
    println!(
        "{:>9} {:>6} {:>13} {:>12} {:>8}",
        "soil", "DOFs", "column values", "solve values", "step"
    );
    for explicit_soil in [false, true] {
        let mut runs: Vec<_> = (0..runs).map(|_| contact_step(explicit_soil)).collect();
        runs.sort_by(|a, b| a.1.total_cmp(&b.1));
        let (model, step) = runs.swap_remove(runs.len() / 2);
        println!(
            "{:>9} {:>6} {:>13} {:>12} {:>8.3}",
            if explicit_soil {
                "explicit"
            } else {
                "implicit"
            },
            model.mesh().dof_count,
            model.kept_column_length(),
            model.solve_values(),
            1e3 * step
        );
    }
}

/// The model and its median time per step, s, of 4 000 steps with the
/// contact inside the track: the car's wheels at 250 km/h, each held at
/// the height that gives its static load on the equilibrated rail.
fn contact_step(explicit_soil: bool) -> (TrackModel, f64) {
    let p = TrackParams {
        explicit_soil,
        ..track_subgrade::passage::centred_case(100.8, 6.3)
    };
    let (dt, centre) = (p.dt, p.monitor_x);
    let mut model = TrackModel::new(p).expect("valid parameters");
    let vehicle = VehicleParams::default();
    let start = static_wheels(&vehicle, centre - 15.0);
    model.equilibrate(&start).expect("static solve");
    let g = vehicle.hertz_coefficient();
    let heights: Vec<f64> = start
        .iter()
        .map(|w| model.rail_displacement(w.x) + hertz_compression(w.force, g))
        .collect();
    let mut forces: Vec<f64> = start.iter().map(|w| w.force).collect();
    let speed = 250.0 / 3.6;
    let mut times = Vec::with_capacity(4000);
    for n in 1..=4000 {
        let wheels: Vec<ContactWheel> = start
            .iter()
            .zip(&heights)
            .map(|(w, &z)| ContactWheel {
                x: w.x + speed * dt * n as f64,
                wheel_z: z,
            })
            .collect();
        let t = Instant::now();
        model
            .step_with_contact(dt, &wheels, g, &mut forces)
            .expect("step");
        times.push(t.elapsed().as_secs_f64());
    }
    (model, median(times))
}

/// What one track's benchmark measured.
struct Row {
    length: f64,
    dofs: usize,
    nnz: usize,
    solve_values: usize,
    layout: &'static str,
    setup: f64,
    factor_time: f64,
    step: f64,
    dt: f64,
    peak: Option<u64>,
}

/// The car's four static wheel loads at 250 km/h for 300 steps on `length`
/// m of default track, the soil explicit if `explicit_soil`.
fn bench(length: f64, explicit_soil: bool) -> Row {
    let speed = 250.0 / 3.6;
    let centre = 5.04 * (length / 10.08).floor() + 2.52;
    let p = TrackParams {
        track_length: length,
        monitor_x: centre,
        mud_pumping: MudPumping {
            start: centre,
            ..TrackParams::default().mud_pumping
        },
        explicit_soil,
        ..TrackParams::default()
    };
    let dt = p.dt;
    let t = Instant::now();
    let mut model = TrackModel::new(p).expect("default parameters are valid");
    let setup = t.elapsed().as_secs_f64();
    // The model factorized for dt when it was built: time a new
    // factorization, for half the step, then go back to the kept one.
    let t = Instant::now();
    model.prepare_step(0.5 * dt).expect("factorization");
    let factor_time = t.elapsed().as_secs_f64();
    model.prepare_step(dt).expect("the kept factor");
    let vehicle = VehicleParams::default();
    let car = |time: f64| static_wheels(&vehicle, centre - 15.0 + speed * time);
    model.equilibrate(&car(0.0)).expect("static solve");
    let steps = 300;
    let mut times = Vec::with_capacity(steps);
    for n in 1..=steps {
        let wheels = car(dt * n as f64);
        let t = Instant::now();
        model.step(dt, &wheels).expect("step");
        times.push(t.elapsed().as_secs_f64());
    }
    Row {
        length,
        dofs: model.dof_count(),
        nnz: model.factor_nnz(),
        solve_values: model.solve_values(),
        layout: model.factor_layout(),
        setup,
        factor_time,
        step: median(times),
        dt,
        peak: (!explicit_soil).then(peak_memory).flatten(),
    }
}

/// One table of [`Row`]s, `bw` the memory bandwidth, bytes/s.
fn print_rows(title: &str, rows: &[Row], bw: f64) {
    println!("{title}");
    println!(
        "{:>7} {:>8} {:>10} {:>10} {:>10} {:>9} {:>9} {:>10} {:>8} {:>9} {:>11}",
        "length",
        "DOFs",
        "factor nz",
        "solve nz",
        "layout",
        "setup s",
        "factor s",
        "step ms",
        "RTF",
        "peak MB",
        "step/read"
    );
    for r in rows {
        let read_time = 2.0 * (r.solve_values * 8) as f64 / bw;
        let peak = r
            .peak
            .map_or("-".to_owned(), |b| format!("{:.0}", b as f64 / 1e6));
        println!(
            "{:>7.1} {:>8} {:>10} {:>10} {:>10} {:>9.3} {:>9.3} {:>10.3} {:>8.4} {:>9} {:>11.2}",
            r.length,
            r.dofs,
            r.nnz,
            r.solve_values,
            r.layout,
            r.setup,
            r.factor_time,
            1e3 * r.step,
            r.dt / r.step,
            peak,
            r.step / read_time
        );
    }
}

/// Median time per step, s, and the largest lifted length, m, of the car
/// passing a 6.3 m zone at a slab centre from 15 m before to 15 m past it.
fn void_passage(length: f64, unilateral: bool) -> (f64, f64) {
    let centre = 5.04 * (length / 10.08).floor() + 2.52;
    let p = TrackParams {
        track_length: length,
        monitor_x: centre,
        contact_unilateral: unilateral,
        mud_pumping: MudPumping {
            start: centre - 3.15,
            length: 6.3,
            ..TrackParams::default().mud_pumping
        },
        ..TrackParams::default()
    };
    let dt = p.dt;
    let mut model = TrackModel::new(p).expect("valid parameters");
    let speed = 250.0 / 3.6;
    let vehicle = VehicleParams::default();
    let car = |time: f64| static_wheels(&vehicle, centre - 15.0 + speed * time);
    model.equilibrate(&car(0.0)).expect("static solve");
    let steps = (30.0 / speed / dt) as usize;
    let mut times = Vec::with_capacity(steps);
    let mut lifted = 0.0f64;
    for n in 1..=steps {
        let wheels = car(dt * n as f64);
        let t = Instant::now();
        model.step(dt, &wheels).expect("step");
        times.push(t.elapsed().as_secs_f64());
        lifted = lifted.max(model.section().lifted_length);
    }
    (median(times), lifted)
}
