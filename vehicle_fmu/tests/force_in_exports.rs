//! VehicleCRH2CForceIn through its exported C functions: the static state
//! it starts from, the forces over a step (derivative, else the line
//! through the last two values, else held), checked against the physics'
//! integrator; forces the track's time marks as of the step's end go along
//! the line from the last ones; a saved state carries that line; a
//! non-finite force and a track time of neither end of the step are
//! refused.

use std::ffi::CString;
use std::ptr;

use fmi2::types::fmi2Status::{fmi2Error, fmi2OK};
use fmi2::types::*;
use track_subgrade::vehicle::{hertz_compression, VehicleParams};
use track_subgrade::vehicle_dynamics::VehicleIntegrator;
use vehicle_fmu::force_in_exports::*;
use vehicle_fmu::variables::{table_for, Interface};

const WHEELS: usize = 4;

fn vr(name: &str) -> u32 {
    table_for(Interface::ForceIn)
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

fn names(suffix: &str) -> [String; WHEELS] {
    std::array::from_fn(|w| format!("wheel[{}].{suffix}", w + 1))
}

struct Slave {
    c: fmi2Component,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Slave {
    /// An instance in initialization mode.
    fn new() -> Self {
        let callbacks = Box::new(fmi2CallbackFunctions::silent());
        let name = CString::new("vehicle").unwrap();
        let guid = CString::new(table_for(Interface::ForceIn).guid()).unwrap();
        // SAFETY: the strings and the callbacks outlive the instance.
        let c = unsafe {
            fmi2Instantiate(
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
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        }
        Slave {
            c,
            _callbacks: callbacks,
        }
    }

    fn set_all(&self, suffix: &str, values: [f64; WHEELS]) {
        for (name, value) in names(suffix).iter().zip(values) {
            // SAFETY: c is live, the pointers point at locals.
            assert_eq!(unsafe { fmi2SetReal(self.c, &vr(name), 1, &value) }, fmi2OK);
        }
    }

    fn get(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        // SAFETY: c is live, the pointers point at locals.
        assert_eq!(unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut v) }, fmi2OK);
        v
    }

    fn get_all(&self, suffix: &str) -> [f64; WHEELS] {
        names(suffix).map(|n| self.get(&n))
    }

    fn set(&self, name: &str, value: f64) -> fmi2Status {
        // SAFETY: c is live, the pointers point at locals.
        unsafe { fmi2SetReal(self.c, &vr(name), 1, &value) }
    }

    fn try_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: c is live.
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }

    fn step(&self, t: f64, h: f64) {
        assert_eq!(self.try_step(t, h), fmi2OK);
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        // SAFETY: c is live and freed once.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

fn integrator() -> VehicleIntegrator {
    VehicleIntegrator::new(VehicleParams::default()).unwrap()
}

#[test]
fn the_static_state_stands_on_the_rail_it_is_given() {
    let s = Slave::new();
    let rail = [7.0e-4, 7.2e-4, 7.1e-4, 6.9e-4];
    let eta = [1e-4, -2e-4, 0.0, 5e-5];
    s.set_all("zRail", rail);
    s.set_all("eta", eta);
    // No force carried yet: each wheel on the given rail top, pressed in
    // by the Hertz compression of its static load.
    let expected = integrator()
        .equilibrium(&std::array::from_fn(|w| rail[w] + eta[w]))
        .unwrap();
    let g = VehicleParams::default().hertz_coefficient();
    for w in 0..WHEELS {
        let z = s.get(&format!("wheel[{}].z", w + 1));
        assert_eq!(z, expected.q[6 + w]);
        let pressed = rail[w] + eta[w] + hertz_compression(expected.forces[w], g);
        assert!((z - pressed).abs() < 1e-12, "wheel {w}: {z} vs {pressed}");
    }
    // A track solve that carried half the load on this rail: the rail
    // under the full load is the given one plus c (P - F), with c the
    // rail's deflection per newton in that solve.
    let forces = expected.forces.map(|p| 0.5 * p);
    s.set_all("F", forces);
    let c = rail.iter().sum::<f64>() / forces.iter().sum::<f64>();
    let corrected = integrator()
        .equilibrium(&std::array::from_fn(|w| {
            rail[w] + eta[w] + c * (expected.forces[w] - forces[w])
        }))
        .unwrap();
    assert_eq!(s.get_all("z"), std::array::from_fn(|w| corrected.q[6 + w]));
    // SAFETY: c is live.
    assert_eq!(unsafe { fmi2ExitInitializationMode(s.c) }, fmi2OK);
    assert_eq!(s.get_all("z"), std::array::from_fn(|w| corrected.q[6 + w]));
    assert_eq!(s.get_all("v"), [0.0; WHEELS]);
}

#[test]
fn forces_are_held_then_follow_the_line_through_the_last_two_values() {
    let s = Slave::new();
    s.set_all("F", [0.0; WHEELS]);
    // SAFETY: c is live.
    assert_eq!(unsafe { fmi2ExitInitializationMode(s.c) }, fmi2OK);
    let mut i = integrator();
    let mut m = i.equilibrium(&[0.0; WHEELS]).unwrap();
    let h = 1e-4;
    let values = [
        [68e3, 69e3, 70e3, 71e3],
        [68.5e3, 68e3, 70e3, 72e3],
        [69e3; 4],
    ];
    let mut last = values[0];
    for (k, f) in values.iter().enumerate() {
        s.set_all("F", *f);
        s.step(k as f64 * h, h);
        // First step: no history, the forces held; then the line.
        let load: [f64; WHEELS] = match k {
            0 => *f,
            _ => std::array::from_fn(|w| f[w] + (f[w] - last[w])),
        };
        m = i.step_with_forces(&m, h, &load).unwrap();
        assert_eq!(
            s.get_all("z"),
            std::array::from_fn(|w| m.q[6 + w]),
            "step {k}"
        );
        assert_eq!(
            s.get_all("v"),
            std::array::from_fn(|w| m.v[6 + w]),
            "step {k}"
        );
        last = *f;
    }
    // A derivative, where the master sets one, takes over.
    let refs = names("F").map(|n| vr(&n));
    let slope = [1e6, -1e6, 0.5e6, 2e6];
    // SAFETY: c is live, the arrays are WHEELS long.
    let status = unsafe {
        fmi2SetRealInputDerivatives(
            s.c,
            refs.as_ptr(),
            WHEELS,
            [1; WHEELS].as_ptr(),
            slope.as_ptr(),
        )
    };
    assert_eq!(status, fmi2OK);
    s.step(3.0 * h, h);
    let load: [f64; WHEELS] = std::array::from_fn(|w| last[w] + slope[w] * h);
    m = i.step_with_forces(&m, h, &load).unwrap();
    assert_eq!(s.get_all("z"), std::array::from_fn(|w| m.q[6 + w]));
}

#[test]
fn forces_of_the_step_end_go_along_the_line_from_the_last_ones() {
    let s = Slave::new();
    // SAFETY: c is live.
    assert_eq!(unsafe { fmi2ExitInitializationMode(s.c) }, fmi2OK);
    let mut i = integrator();
    let mut m = i.equilibrium(&[0.0; WHEELS]).unwrap();
    // Three substeps per step, so that the line shows between its ends.
    let h = 3e-4;
    let mut last = m.forces;
    for (k, f) in [[68e3, 69e3, 70e3, 71e3], [69e3, 68e3, 72e3, 70e3]]
        .iter()
        .enumerate()
    {
        let t = k as f64 * h;
        s.set_all("F", *f);
        assert_eq!(s.set("track.time", t + h), fmi2OK);
        s.step(t, h);
        for k in 1..=3 {
            let tau = k as f64 * h / 3.0;
            let load: [f64; WHEELS] = std::array::from_fn(|w| last[w] + (f[w] - last[w]) * tau / h);
            m = i.step_with_forces(&m, h / 3.0, &load).unwrap();
        }
        assert_eq!(
            s.get_all("z"),
            std::array::from_fn(|w| m.q[6 + w]),
            "step {k}"
        );
        last = *f;
    }
}

#[test]
fn a_track_time_of_neither_end_of_the_step_is_refused() {
    let s = Slave::new();
    // SAFETY: c is live.
    assert_eq!(unsafe { fmi2ExitInitializationMode(s.c) }, fmi2OK);
    let h = 1e-4;
    s.set_all("F", [68e3; WHEELS]);
    s.step(0.0, h);
    let z = s.get_all("z");
    // The time of two steps back: a master that lost a step.
    assert_eq!(s.set("track.time", 0.0), fmi2OK);
    assert_eq!(s.try_step(h, h), fmi2Error);
    assert_eq!(s.get_all("z"), z, "the state stays at t = h");
    // With the time right, the same step is done.
    assert_eq!(s.set("track.time", h), fmi2OK);
    s.step(h, h);
    // End-of-step forces have no derivative.
    assert_eq!(s.set("track.time", 3.0 * h), fmi2OK);
    let slope = 1e6;
    // SAFETY: c is live, the pointers point at locals.
    let status = unsafe { fmi2SetRealInputDerivatives(s.c, &vr("wheel[1].F"), 1, &1, &slope) };
    assert_eq!(status, fmi2OK);
    assert_eq!(s.try_step(2.0 * h, h), fmi2Error);
}

#[test]
fn a_restored_state_extrapolates_as_the_original() {
    let s = Slave::new();
    // SAFETY: c is live.
    assert_eq!(unsafe { fmi2ExitInitializationMode(s.c) }, fmi2OK);
    let h = 1e-4;
    s.set_all("F", [60e3; WHEELS]);
    s.step(0.0, h);
    s.set_all("F", [70e3; WHEELS]);
    s.step(h, h);
    let mut state: fmi2FMUstate = ptr::null_mut();
    let mut size = 0usize;
    // SAFETY: c is live, state and size are locals.
    unsafe {
        assert_eq!(fmi2GetFMUstate(s.c, &mut state), fmi2OK);
        assert_eq!(fmi2SerializedFMUstateSize(s.c, state, &mut size), fmi2OK);
    }
    let mut bytes = vec![0 as fmi2Byte; size];
    // SAFETY: bytes is size long; the state is freed once.
    unsafe {
        assert_eq!(
            fmi2SerializeFMUstate(s.c, state, bytes.as_mut_ptr(), size),
            fmi2OK
        );
        assert_eq!(fmi2FreeFMUstate(s.c, &mut state), fmi2OK);
    }
    s.set_all("F", [72e3; WHEELS]);
    s.step(2.0 * h, h);
    let original = s.get_all("z");
    let t = Slave::new();
    let mut restored: fmi2FMUstate = ptr::null_mut();
    // SAFETY: t.c is live, bytes is size long, the state is freed once.
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(t.c, bytes.as_ptr(), size, &mut restored),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(t.c, restored), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(t.c, &mut restored), fmi2OK);
    }
    t.set_all("F", [72e3; WHEELS]);
    t.step(2.0 * h, h);
    assert_eq!(t.get_all("z"), original);
}

#[test]
fn a_non_finite_force_is_refused() {
    let s = Slave::new();
    let value = f64::NAN;
    // SAFETY: c is live, the pointers point at locals.
    let status = unsafe { fmi2SetReal(s.c, &vr("wheel[2].F"), 1, &value) };
    assert_eq!(status, fmi2Error);
    assert_eq!(s.get("wheel[2].F"), 0.0);
}
