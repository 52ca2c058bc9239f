//! Time per communication step of the track FMU as masters pass the step
//! size: a constant h; h as the difference of two time points `t[k+1] - t[k]`
//! (as libcosim does with its nanosecond clock, here in f64 seconds) from
//! t = 1 s and from t = 1000 s, where h wobbles in its last bits; and h
//! alternating between 1e-4 and 1.5e-4 s; and a constant h with the 16
//! outputs `wheel[i].compliance[j]` read after every step. Four wheels of
//! 68.7 kN move at 250 km/h over the default 500 m track (or the length in
//! m given as the argument; with `window` as the second argument, a line
//! of that length on the default moving window). Prints the median
//! time per internal step (a step's time over its ceil(h / solver.dt)
//! substeps, the read included) and its ratio to the constant-h median.
//!
//! Run with `cargo run --release -p track_fmu --bin fmu_step_bench [-- 100.8]`
//! or `[-- 10080 window]`.

use std::time::Instant;

use fmi2::instance::Instance;
use fmi2::logger::Logger;
use fmi2::state_machine::State;
use fmi2::types::fmi2CallbackFunctions;
use track_fmu::variables::{table, WHEELS};
use track_fmu::TrackFmu;

const STEPS: usize = 200;
const ROUNDS: usize = 7;
const SPEED: f64 = 250.0 / 3.6;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn vr(name: &str) -> u32 {
    table(WHEELS).by_name(name).expect("variable").vr
}

/// Track length, m: the first argument, else the default 500 m.
fn length() -> f64 {
    std::env::args()
        .nth(1)
        .map_or(500.0, |a| a.parse().expect("track length in m"))
}

/// Whether the second argument asks for the moving window.
fn window() -> bool {
    std::env::args().nth(2).is_some_and(|a| a == "window")
}

/// An initialized track at `start` s with the wheels at rest near 40 % of
/// its length.
fn instance(start: f64) -> Instance<TrackFmu> {
    let callbacks = fmi2CallbackFunctions::silent();
    let mut inst = Instance::new(Logger::new(callbacks, "bench", false), None);
    inst.setup_experiment(start).expect("start time");
    inst.state = State::InitializationMode;
    let length = length();
    let monitor = 5.04 * (length / 10.08).floor() + 2.52;
    let refs = [vr("track.length"), vr("monitor.x"), vr("mudPumping.start")];
    inst.set_reals(&refs, &[length, monitor, monitor])
        .expect("track");
    inst.set_booleans(&[vr("window.enabled")], std::iter::once(window()))
        .expect("window");
    for w in 1..=WHEELS {
        let x = 0.4 * length + 2.5 * w as f64;
        let refs = [vr(&format!("wheel[{w}].x")), vr(&format!("wheel[{w}].F"))];
        inst.set_reals(&refs, &[x, 68.7e3]).expect("inputs");
    }
    inst.exit_initialization().expect("initialization");
    inst
}

/// Median wall time per substep, s, over `STEPS` steps of sizes `h(k)` from
/// `start`; the wheels move at SPEED through input derivatives. With
/// `read`, the step includes reading these outputs after it.
fn run_reading(start: f64, h: impl Fn(usize) -> f64, read: &[u32]) -> f64 {
    let mut inst = instance(start);
    let xs: Vec<u32> = (1..=WHEELS).map(|w| vr(&format!("wheel[{w}].x"))).collect();
    let (orders, speeds) = (vec![1; WHEELS], vec![SPEED; WHEELS]);
    let mut time = start;
    let mut samples = Vec::with_capacity(STEPS);
    for k in 0..STEPS {
        let step = h(k);
        inst.set_input_derivatives(&xs, &orders, &speeds)
            .expect("derivatives");
        let clock = Instant::now();
        inst.do_step(time, step).expect("step");
        for &r in read {
            std::hint::black_box(inst.get_real(r).expect("output"));
        }
        let substeps = (step / 1e-4 - 1e-9).ceil();
        samples.push(clock.elapsed().as_secs_f64() / substeps);
        time += step;
    }
    median(samples)
}

fn run(start: f64, h: impl Fn(usize) -> f64) -> f64 {
    run_reading(start, h, &[])
}

/// h as `t[k+1] - t[k]` on the grid `t[k] = start + k 1e-4` s.
fn grid(start: f64) -> impl Fn(usize) -> f64 {
    move |k| (start + (k + 1) as f64 * 1e-4) - (start + k as f64 * 1e-4)
}

fn main() {
    let alternating = |k: usize| if k.is_multiple_of(2) { 1e-4 } else { 1.5e-4 };
    let compliance: Vec<u32> = (1..=WHEELS)
        .flat_map(|i| (1..=WHEELS).map(move |j| vr(&format!("wheel[{i}].compliance[{j}]"))))
        .collect();
    type Case<'a> = (&'a str, Box<dyn Fn() -> f64 + 'a>);
    let cases: Vec<Case> = vec![
        ("constant 1e-4 s", Box::new(|| run(1.0, |_| 1e-4))),
        (
            "`t[k+1] - t[k]` from t = 1 s",
            Box::new(|| run(1.0, grid(1.0))),
        ),
        (
            "`t[k+1] - t[k]` from t = 1000 s",
            Box::new(|| run(1000.0, grid(1000.0))),
        ),
        (
            "alternating 1e-4 and 1.5e-4 s",
            Box::new(|| run(1.0, alternating)),
        ),
        (
            "constant 1e-4 s, compliance read",
            Box::new(|| run_reading(1.0, |_| 1e-4, &compliance)),
        ),
    ];
    // The machine is shared: the cases take turns, ROUNDS times, and each
    // case's figure is the median of its per-round medians.
    let mut medians = vec![Vec::new(); cases.len()];
    for _ in 0..ROUNDS {
        for (k, (_, case)) in cases.iter().enumerate() {
            medians[k].push(case());
        }
    }
    let figures: Vec<f64> = medians.into_iter().map(median).collect();
    println!(
        "track {} m{}, 4 wheels at 250 km/h, solver.dt = 1e-4 s; {STEPS} steps per case and round, {ROUNDS} rounds",
        length(),
        if window() { " on the default moving window" } else { "" }
    );
    println!(
        "{:<34} {:>12} {:>8}",
        "h passed by the master", "ms/substep", "ratio"
    );
    for ((name, _), figure) in cases.iter().zip(&figures) {
        println!(
            "{name:<34} {:>12.3} {:>8.2}",
            1e3 * figure,
            figure / figures[0]
        );
    }
}
