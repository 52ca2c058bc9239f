//! The contact pair (TrackSubgradeContact and VehicleCRH2CForceIn, one car
//! or a train) coupled by a compiled master with no thread of its own: the
//! Rust `fmu-runner` importer over the FMUs' C API, a Jacobi exchange at
//! every step of h = `solver.dt` = 1e-4 s, on a 10 km line computed on the
//! window that follows the train. The case is `study/bench_train.py`'s, so
//! the two masters' figures compare: what libcosim's thread pool adds to
//! each step, against what the FMUs cost through their C interface.
//!
//! ```sh
//! cargo run --release -p fmu_build -- --linux-only      # --cars 8 for a train
//! cargo run --release -p rust_importer --example train_bench -- [--cars N] [--seconds S] [--repeats R] [--explicit-soil]
//! ```
//!
//! Prints, per run, the wall time of the steps after the first (which
//! builds both models, as in `bench_train.py`), then their median, the
//! time per step and the real-time factor (simulated over wall seconds).

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use fmu_runner::model_description::ScalarVariable;
use fmu_runner::{fmi2Type, Fmu, FmuInstance, FmuLibrary};

/// Communication step and `solver.dt`, s.
const H: f64 = 1e-4;
/// Length of a car, m: the window grows by it per further car.
const CAR: f64 = 25.0;

struct Options {
    cars: usize,
    seconds: f64,
    repeats: usize,
    explicit_soil: bool,
}

fn options() -> Options {
    let mut o = Options {
        cars: 1,
        seconds: 1.0,
        repeats: 3,
        explicit_soil: false,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = |name: &str| {
            args.next()
                .unwrap_or_else(|| panic!("{name} needs a value"))
        };
        match a.as_str() {
            "--cars" => o.cars = value("--cars").parse().expect("--cars: a whole number"),
            "--seconds" => o.seconds = value("--seconds").parse().expect("--seconds: a number"),
            "--repeats" => o.repeats = value("--repeats").parse().expect("--repeats: a number"),
            "--explicit-soil" => o.explicit_soil = true,
            other => panic!("unknown argument {other}"),
        }
    }
    assert!(o.cars >= 1, "--cars {}: at least 1", o.cars);
    assert!(o.repeats >= 1, "--repeats {}: at least 1", o.repeats);
    assert!(
        o.seconds > 0.0 && o.seconds.is_finite(),
        "--seconds {}: a positive number",
        o.seconds
    );
    o
}

fn fmu_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu")
}

fn load(path: &Path) -> FmuLibrary {
    assert!(
        path.is_file(),
        "{} is missing: run `cargo run --release -p fmu_build -- --linux-only` (with --cars N for a train)",
        path.display()
    );
    Fmu::unpack(path)
        .expect("unpack")
        .load(fmi2Type::fmi2CoSimulation)
        .expect("load the linux64 binary")
}

/// Sets reals and booleans by name.
fn set(
    instance: &FmuInstance<&FmuLibrary>,
    lib: &FmuLibrary,
    reals: &[(&str, f64)],
    booleans: &[(&str, bool)],
) {
    let v = lib.variables();
    let reals: HashMap<_, _> = reals.iter().map(|(n, x)| (&v[*n], *x)).collect();
    instance.set_reals(&reals).expect("set the parameters");
    let booleans: HashMap<_, _> = booleans
        .iter()
        .map(|(n, b)| (&v[*n], i32::from(*b)))
        .collect();
    instance.set_booleans(&booleans).expect("set the switches");
}

/// The exchange of one direction: outputs of one FMU, inputs of the other.
struct Link<'a> {
    from: Vec<&'a ScalarVariable>,
    to: Vec<&'a ScalarVariable>,
}

impl<'a> Link<'a> {
    fn new(from: &'a FmuLibrary, to: &'a FmuLibrary, pairs: &[(String, String)]) -> Self {
        let (f, t) = (from.variables(), to.variables());
        Link {
            from: pairs.iter().map(|(a, _)| &f[a]).collect(),
            to: pairs.iter().map(|(_, b)| &t[b]).collect(),
        }
    }

    fn transfer(&self, from: &FmuInstance<&FmuLibrary>, to: &FmuInstance<&FmuLibrary>) {
        let values = from.get_reals(&self.from).expect("get the outputs");
        let inputs: HashMap<_, _> = self
            .from
            .iter()
            .zip(&self.to)
            .map(|(a, b)| (*b, values[a]))
            .collect();
        to.set_reals(&inputs).expect("set the inputs");
    }
}

/// One run; the wall time of its steps after the first, s.
fn run(o: &Options, track_lib: &FmuLibrary, vehicle_lib: &FmuLibrary) -> f64 {
    let track = FmuInstance::instantiate(track_lib, false).expect("instantiate the track");
    let vehicle = FmuInstance::instantiate(vehicle_lib, false).expect("instantiate the vehicle");
    let window = 100.8 + CAR * (o.cars - 1) as f64;
    set(
        &track,
        track_lib,
        &[
            ("track.length", 10_000.0),
            ("window.length", window),
            ("mudPumping.start", 5000.0),
            ("monitor.x", 5002.52),
        ],
        &[
            ("window.enabled", true),
            ("solver.explicitSoil", o.explicit_soil),
        ],
    );
    set(&vehicle, vehicle_lib, &[("vehicle.startX", 300.0)], &[]);
    let wheels = 4 * o.cars;
    let pair = |a: String, b: String| (a, b);
    let mut to_track = Vec::new();
    let mut to_vehicle = vec![pair("track.time".into(), "track.time".into())];
    for w in 1..=wheels {
        for (out, into) in [
            ("x", "x"),
            ("z", "zWheel"),
            ("v", "vWheel"),
            ("a", "aWheel"),
        ] {
            to_track.push(pair(
                format!("wheel[{w}].{out}"),
                format!("wheel[{w}].{into}"),
            ));
        }
        for (out, into) in [("F", "F"), ("z", "zRail"), ("eta", "eta")] {
            to_vehicle.push(pair(
                format!("wheel[{w}].{out}"),
                format!("wheel[{w}].{into}"),
            ));
        }
    }
    let to_track = Link::new(vehicle_lib, track_lib, &to_track);
    let to_vehicle = Link::new(track_lib, vehicle_lib, &to_vehicle);
    for instance in [&track, &vehicle] {
        instance
            .setup_experiment(0.0, None, None)
            .expect("setupExperiment");
        instance
            .enter_initialization_mode()
            .expect("enterInitializationMode");
    }
    // The track's static contact needs the wheels, the vehicle's rest
    // the rail under them: a few passes settle what each reads.
    for _ in 0..3 {
        to_track.transfer(&vehicle, &track);
        to_vehicle.transfer(&track, &vehicle);
    }
    for instance in [&track, &vehicle] {
        instance
            .exit_initialization_mode()
            .expect("exitInitializationMode");
    }
    let steps = (o.seconds / H).round() as usize;
    let mut start = Instant::now();
    for k in 0..=steps {
        if k == 1 {
            start = Instant::now();
        }
        let t = k as f64 * H;
        track.do_step(t, H, true).expect("the track's step");
        vehicle.do_step(t, H, true).expect("the vehicle's step");
        to_track.transfer(&vehicle, &track);
        to_vehicle.transfer(&track, &vehicle);
    }
    start.elapsed().as_secs_f64()
}

fn main() {
    let o = options();
    let dir = fmu_dir();
    let (track, vehicle) = match o.cars {
        1 => (
            "TrackSubgradeContact.fmu".to_owned(),
            "VehicleCRH2CForceIn.fmu".to_owned(),
        ),
        n => (
            format!("TrackSubgradeContact-{}wheels.fmu", 4 * n),
            format!("VehicleCRH2CForceIn-{n}cars.fmu"),
        ),
    };
    let (track_lib, vehicle_lib) = (load(&dir.join(track)), load(&dir.join(vehicle)));
    let mut walls: Vec<f64> = (0..o.repeats)
        .map(|_| run(&o, &track_lib, &vehicle_lib))
        .collect();
    let runs: Vec<String> = walls.iter().map(|w| format!("{w:.2}")).collect();
    walls.sort_by(f64::total_cmp);
    let median = walls[walls.len() / 2];
    let steps = o.seconds / H;
    println!(
        "{} cars, {} wheels, soil {}: runs {} s, median {median:.2} s, {:.3} ms per step, real-time factor {:.3}",
        o.cars,
        4 * o.cars,
        if o.explicit_soil { "explicit" } else { "implicit" },
        runs.join(", "),
        1e3 * median / steps,
        o.seconds / median
    );
}
