//! Trains through their C functions against single cars: car c of a
//! two-car train is `VehicleCRH2CForceIn` started `train.carSpacing`
//! behind, bit for bit, under the same wheel forces, and car c of a
//! two-car rail-in train is `VehicleCRH2C` so started, under the same rail
//! and with the flat of the train's wheel 4 (c - 1) + i on its wheel i; a
//! state of the train restores; a spacing under a car's wheel span, and a
//! flat out of range by the train's name of its wheel, are refused.

use std::ffi::CString;
use std::ptr;

use fmi2::types::fmi2Status::{fmi2Error, fmi2OK};
use fmi2::types::*;
use fmi2::variables::{Causality, VariableTable};

/// One instance of the FMU whose mangled exports are in `$m`.
macro_rules! slave {
    ($name:ident, $m:path, $table:expr) => {
        struct $name {
            c: fmi2Component,
            refs: std::collections::HashMap<String, u32>,
            _callbacks: Box<fmi2CallbackFunctions>,
        }

        impl $name {
            fn new() -> Self {
                use $m as f;
                let table = $table;
                let callbacks = Box::new(fmi2CallbackFunctions::silent());
                let name = CString::new("train").unwrap();
                let guid = CString::new(table.guid()).unwrap();
                // SAFETY: the strings and the callbacks outlive the instance.
                let c = unsafe {
                    f::fmi2Instantiate(
                        name.as_ptr(),
                        fmi2CoSimulation,
                        guid.as_ptr(),
                        ptr::null(),
                        &*callbacks,
                        fmi2False,
                        fmi2False,
                    )
                };
                assert!(!c.is_null());
                // SAFETY: c is a live instance.
                unsafe {
                    assert_eq!(f::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
                    assert_eq!(f::fmi2EnterInitializationMode(c), fmi2OK);
                }
                let refs = table
                    .variables
                    .iter()
                    .map(|v| (v.name.clone(), v.vr))
                    .collect();
                Self {
                    c,
                    refs,
                    _callbacks: callbacks,
                }
            }

            fn set(&self, name: &str, value: f64) -> fmi2Status {
                use $m as f;
                // SAFETY: c is live, the pointers point at locals.
                unsafe { f::fmi2SetReal(self.c, &self.refs[name], 1, &value) }
            }

            fn get(&self, name: &str) -> f64 {
                use $m as f;
                let mut v = f64::NAN;
                // SAFETY: c is live, the pointers point at locals.
                assert_eq!(
                    unsafe { f::fmi2GetReal(self.c, &self.refs[name], 1, &mut v) },
                    fmi2OK
                );
                v
            }

            fn exit(&self) -> fmi2Status {
                use $m as f;
                // SAFETY: c is live.
                unsafe { f::fmi2ExitInitializationMode(self.c) }
            }

            fn step(&self, t: f64, h: f64) {
                use $m as f;
                // SAFETY: c is live.
                assert_eq!(unsafe { f::fmi2DoStep(self.c, t, h, fmi2True) }, fmi2OK);
            }
        }

        impl Drop for $name {
            fn drop(&mut self) {
                use $m as f;
                // SAFETY: c is live and freed once.
                unsafe { f::fmi2FreeInstance(self.c) };
            }
        }
    };
}

slave!(
    Train,
    vehicle_fmu::train_exports,
    vehicle_fmu::train::train_table(vehicle_fmu::variables::Interface::ForceIn, 2)
);
slave!(
    Car,
    vehicle_fmu::force_in_exports,
    vehicle_fmu::variables::table_for(vehicle_fmu::variables::Interface::ForceIn)
);

slave!(
    RailTrain,
    vehicle_fmu::rail_in_train_exports,
    vehicle_fmu::train::train_table(vehicle_fmu::variables::Interface::RailIn, 2)
);
slave!(
    RailCar,
    vehicle_fmu::exports,
    vehicle_fmu::variables::table()
);

const H: f64 = 1e-4;
const LOAD: f64 = 68.67e3;

/// The force on wheel `w` (0..8) of the train at step `n`: static loads
/// with a different ripple per wheel.
fn force(w: usize, n: usize) -> f64 {
    LOAD * (1.0 + 0.05 * ((n as f64 * 0.37 + w as f64) * 0.9).sin())
}

fn outputs<B>(table: &VariableTable<B>) -> Vec<String> {
    table
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.name.clone())
        .collect()
}

#[test]
fn each_car_of_a_train_is_the_single_car_placed_behind() {
    let train = Train::new();
    let cars = [Car::new(), Car::new()];
    let spacing = 26.5;
    assert_eq!(train.set("train.carSpacing", spacing), fmi2OK);
    assert_eq!(train.set("vehicle.startX", 100.0), fmi2OK);
    for (c, car) in cars.iter().enumerate() {
        assert_eq!(
            car.set("vehicle.startX", 100.0 - spacing * c as f64),
            fmi2OK
        );
    }
    let set_forces = |n: usize| {
        for w in 0..8 {
            let (c, i) = (w / 4, w % 4 + 1);
            assert_eq!(
                train.set(&format!("wheel[{}].F", w + 1), force(w, n)),
                fmi2OK
            );
            assert_eq!(cars[c].set(&format!("wheel[{i}].F"), force(w, n)), fmi2OK);
        }
    };
    set_forces(0);
    assert_eq!(train.exit(), fmi2OK);
    cars.iter().for_each(|car| assert_eq!(car.exit(), fmi2OK));
    let single = outputs(&vehicle_fmu::variables::table_for(
        vehicle_fmu::variables::Interface::ForceIn,
    ));
    let compare = |n: usize| {
        for (c, car) in cars.iter().enumerate() {
            for name in &single {
                let in_train = match name.strip_prefix("wheel[") {
                    Some(rest) => {
                        let (i, field) = rest.split_once(']').unwrap();
                        format!("wheel[{}]{field}", 4 * c + i.parse::<usize>().unwrap())
                    }
                    None => name.replacen("body", &format!("car[{}].body", c + 1), 1),
                };
                assert_eq!(
                    train.get(&in_train).to_bits(),
                    car.get(name).to_bits(),
                    "step {n}: {in_train}"
                );
            }
        }
    };
    compare(0);
    for n in 1..=200 {
        set_forces(n);
        train.step((n - 1) as f64 * H, H);
        cars.iter().for_each(|car| car.step((n - 1) as f64 * H, H));
        compare(n);
    }
    assert!((train.get("wheel[5].x") - (train.get("wheel[1].x") - spacing)).abs() < 1e-12);
    assert!(train.get("car[2].body.a").abs() > 0.0);
}

/// The rail under wheel `w` (0..8) of the train at step `n`, m: about the
/// static deflection, with a different ripple per wheel.
fn rail(w: usize, n: usize) -> f64 {
    0.8e-3 * (1.0 + 0.01 * ((n as f64 * 0.29 + w as f64) * 1.1).sin())
}

/// The name in a two-car train of car `c`'s (0-based) variable `name`.
fn in_train(c: usize, name: &str) -> String {
    match name.strip_prefix("wheel[") {
        Some(rest) => {
            let (i, field) = rest.split_once(']').unwrap();
            format!("wheel[{}]{field}", 4 * c + i.parse::<usize>().unwrap())
        }
        None => name.replacen("body", &format!("car[{}].body", c + 1), 1),
    }
}

#[test]
fn each_car_of_a_rail_in_train_is_the_single_car_placed_behind() {
    let train = RailTrain::new();
    let cars = [RailCar::new(), RailCar::new()];
    let spacing = 26.5;
    assert_eq!(train.set("train.carSpacing", spacing), fmi2OK);
    assert_eq!(train.set("vehicle.startX", 100.0), fmi2OK);
    // A flat on the second car's second wheel, met 0.3 m into the run.
    let flat_x = train.get("wheel[6].x") + 0.3;
    for (name, value) in [
        ("wheel.flat.length", 0.1),
        ("wheel.flat.x", flat_x),
        ("wheel[6].flat.depth", 3e-4),
    ] {
        assert_eq!(train.set(name, value), fmi2OK, "{name}");
    }
    for (c, car) in cars.iter().enumerate() {
        assert_eq!(
            car.set("vehicle.startX", 100.0 - spacing * c as f64),
            fmi2OK
        );
        assert_eq!(car.set("wheel.flat.length", 0.1), fmi2OK);
        assert_eq!(car.set("wheel.flat.x", flat_x), fmi2OK);
    }
    assert_eq!(cars[1].set("wheel[2].flat.depth", 3e-4), fmi2OK);
    let set_rail = |n: usize| {
        for w in 0..8 {
            let name = format!("wheel[{}].zRail", w + 1);
            assert_eq!(train.set(&name, rail(w, n)), fmi2OK);
            let single = format!("wheel[{}].zRail", w % 4 + 1);
            assert_eq!(cars[w / 4].set(&single, rail(w, n)), fmi2OK);
        }
    };
    set_rail(0);
    assert_eq!(train.exit(), fmi2OK);
    cars.iter().for_each(|car| assert_eq!(car.exit(), fmi2OK));
    let single = outputs(&vehicle_fmu::variables::table());
    let compare = |n: usize| {
        for (c, car) in cars.iter().enumerate() {
            for name in &single {
                assert_eq!(
                    train.get(&in_train(c, name)).to_bits(),
                    car.get(name).to_bits(),
                    "step {n}: {}",
                    in_train(c, name)
                );
            }
        }
    };
    compare(0);
    let (mut least_on_flat, mut least_beside) = (f64::INFINITY, f64::INFINITY);
    for n in 1..=200 {
        set_rail(n);
        train.step((n - 1) as f64 * H, H);
        cars.iter().for_each(|car| car.step((n - 1) as f64 * H, H));
        compare(n);
        least_on_flat = least_on_flat.min(train.get("wheel[6].F"));
        least_beside = least_beside.min(train.get("wheel[2].F"));
    }
    // The flat (0.3 mm deep, three times the wheel's Hertz compression)
    // lifts wheel 6 off the rail; car 1's wheel stays on it.
    println!(
        "least force: {least_on_flat:.0} N on the flat's wheel, {least_beside:.0} N on car 1's"
    );
    assert_eq!(least_on_flat, 0.0);
    assert!(least_beside > 0.0);
}

#[test]
fn a_spacing_under_the_wheel_span_is_refused_by_name() {
    let train = Train::new();
    assert_eq!(train.set("train.carSpacing", 19.0), fmi2OK);
    assert_eq!(train.exit(), fmi2Error);
    use fmi2::model::Fmu2Model;
    use vehicle_fmu::train::{train_table, TrainBinding};
    let mut model = vehicle_fmu::ForceInTrain::<2>::new(&train_table(
        vehicle_fmu::variables::Interface::ForceIn,
        2,
    ));
    model.set_real(TrainBinding::CarSpacing, 19.0);
    let message = model
        .build(0.0, &[0.0; 25])
        .unwrap_err()
        .message()
        .to_owned();
    assert!(
        message.contains("train.carSpacing = 19 m: valid range (20, inf) m"),
        "{message}"
    );
}

#[test]
fn a_flat_out_of_range_is_refused_by_its_name_in_the_train() {
    let train = RailTrain::new();
    assert_eq!(train.set("wheel[6].flat.depth", 0.01), fmi2OK);
    assert_eq!(train.exit(), fmi2Error);
    use fmi2::model::Fmu2Model;
    use track_subgrade::wheel_flat::FlatField;
    use vehicle_fmu::train::{train_table, TrainBinding};
    use vehicle_fmu::variables::{Binding, Interface};
    let mut model = vehicle_fmu::RailInTrain::<2>::new(&train_table(Interface::RailIn, 2));
    let depth = Binding::Flat(FlatField::Depth(1));
    model.set_real(TrainBinding::Car(1, depth), 0.01);
    let message = model
        .build(0.0, &[0.0; 16])
        .unwrap_err()
        .message()
        .to_owned();
    assert!(
        message.starts_with("car 2: ")
            && message
                .contains("wheel[6].flat.depth = 1e-2 is outside its valid range [0, 0.005] m"),
        "{message}"
    );
}

#[test]
fn a_saved_train_continues_identically_in_a_new_instance() {
    use vehicle_fmu::train_exports as f;
    let (train, copy) = (Train::new(), Train::new());
    for t in [&train, &copy] {
        (0..8).for_each(|w| assert_eq!(t.set(&format!("wheel[{}].F", w + 1), force(w, 0)), fmi2OK));
        assert_eq!(t.exit(), fmi2OK);
    }
    let set = |t: &Train, n: usize| {
        (0..8).for_each(|w| assert_eq!(t.set(&format!("wheel[{}].F", w + 1), force(w, n)), fmi2OK))
    };
    for n in 1..=20 {
        set(&train, n);
        train.step((n - 1) as f64 * H, H);
    }
    let (mut state, mut size) = (ptr::null_mut(), 0);
    // SAFETY: live instances, writable slots and a buffer of `size` bytes.
    unsafe {
        assert_eq!(f::fmi2GetFMUstate(train.c, &mut state), fmi2OK);
        assert_eq!(
            f::fmi2SerializedFMUstateSize(train.c, state, &mut size),
            fmi2OK
        );
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(
            f::fmi2SerializeFMUstate(train.c, state, bytes.as_mut_ptr(), size),
            fmi2OK
        );
        let mut restored = ptr::null_mut();
        assert_eq!(
            f::fmi2DeSerializeFMUstate(copy.c, bytes.as_ptr(), size, &mut restored),
            fmi2OK
        );
        assert_eq!(f::fmi2SetFMUstate(copy.c, restored), fmi2OK);
        assert_eq!(f::fmi2FreeFMUstate(copy.c, &mut restored), fmi2OK);
        assert_eq!(f::fmi2FreeFMUstate(train.c, &mut state), fmi2OK);
    }
    let names = outputs(&vehicle_fmu::train::train_table(
        vehicle_fmu::variables::Interface::ForceIn,
        2,
    ));
    for n in 21..=40 {
        for t in [&train, &copy] {
            set(t, n);
            t.step((n - 1) as f64 * H, H);
        }
        for name in &names {
            assert_eq!(
                train.get(name).to_bits(),
                copy.get(name).to_bits(),
                "{name}"
            );
        }
    }
}
