//! The vehicle FMU through its exported C functions: call sequence, NaN
//! input, FMU state round trip and static equilibrium.

use std::ffi::CString;
use std::ptr;

use fmi2::types::fmi2Status::{fmi2Error, fmi2OK};
use fmi2::types::*;
use vehicle_fmu::exports::*;
use vehicle_fmu::variables::table;

/// Static wheel load of the default half car, N: (20800 + 2 1600 + 4 1000) kg g / 4.
const WHEEL_LOAD: f64 = 68_670.0;

fn vr(name: &str) -> u32 {
    table()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// An instance without a logger (messages are the track tests' subject).
struct Slave {
    c: fmi2Component,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Slave {
    fn new() -> Self {
        let callbacks = Box::new(fmi2CallbackFunctions::silent());
        let name = CString::new("vehicle").unwrap();
        let guid = CString::new(table().guid()).unwrap();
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
        Slave {
            c,
            _callbacks: callbacks,
        }
    }

    fn set(&self, name: &str, value: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr(name), 1, &value) }
    }

    fn get(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut v) }, fmi2OK);
        v
    }

    fn init(&self) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(self.c), fmi2OK);
        }
    }

    fn forces(&self) -> [f64; 4] {
        std::array::from_fn(|w| self.get(&format!("wheel[{}].F", w + 1)))
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

#[test]
fn state_machine_refuses_stepping_before_initialization() {
    let s = Slave::new();
    assert_eq!(unsafe { fmi2DoStep(s.c, 0.0, 1e-4, fmi2True) }, fmi2Error);
    s.init();
    assert_eq!(unsafe { fmi2DoStep(s.c, 0.0, 1e-4, fmi2True) }, fmi2OK);
    // Parameters are fixed after initialization.
    assert_eq!(s.set("vehicle.speed", 10.0), fmi2Error);
    assert_eq!(unsafe { fmi2Terminate(s.c) }, fmi2OK);
    assert_eq!(unsafe { fmi2DoStep(s.c, 1e-4, 1e-4, fmi2True) }, fmi2Error);
}

#[test]
fn invalid_parameter_fails_initialization() {
    let s = Slave::new();
    assert_eq!(s.set("vehicle.primary.k", -1.0), fmi2OK);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(s.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(s.c), fmi2Error);
    }
}

#[test]
fn nan_input_is_rejected_and_leaves_the_input_unchanged() {
    let s = Slave::new();
    s.init();
    assert_eq!(s.set("wheel[2].zRail", 1e-4), fmi2OK);
    assert_eq!(s.set("wheel[2].zRail", f64::NAN), fmi2Error);
    assert_eq!(s.get("wheel[2].zRail"), 1e-4);
    assert_eq!(s.set("wheel[3].eta", f64::INFINITY), fmi2Error);
}

#[test]
fn static_equilibrium_holds_on_a_rigid_smooth_rail() {
    let s = Slave::new();
    s.init();
    for f in s.forces() {
        assert!((f - WHEEL_LOAD).abs() < 1e-6 * WHEEL_LOAD, "{f}");
    }
    let h = 1e-4;
    for k in 0..1000 {
        assert_eq!(
            unsafe { fmi2DoStep(s.c, k as f64 * h, h, fmi2True) },
            fmi2OK
        );
    }
    for f in s.forces() {
        assert!((f - WHEEL_LOAD).abs() < 1e-6 * WHEEL_LOAD, "{f}");
    }
    assert!(s.get("body.a").abs() < 1e-6);
    let x1 = s.get("wheel[1].x");
    let expected = 219.48 + 250.0 / 3.6 * 0.1 + 8.75 + 1.25;
    assert!((x1 - expected).abs() < 1e-9, "{x1}");
}

#[test]
fn serialized_state_round_trip_gives_identical_steps() {
    let s = Slave::new();
    s.init();
    assert_eq!(s.set("wheel[1].zRail", 2e-4), fmi2OK);
    let h = 1e-3;
    assert_eq!(unsafe { fmi2DoStep(s.c, 0.0, h, fmi2True) }, fmi2OK);
    let mut state: fmi2FMUstate = ptr::null_mut();
    let mut size = 0usize;
    unsafe {
        assert_eq!(fmi2GetFMUstate(s.c, &mut state), fmi2OK);
        assert_eq!(fmi2SerializedFMUstateSize(s.c, state, &mut size), fmi2OK);
    }
    let mut bytes = vec![0 as fmi2Byte; size];
    unsafe {
        assert_eq!(
            fmi2SerializeFMUstate(s.c, state, bytes.as_mut_ptr(), size),
            fmi2OK
        );
        assert_eq!(fmi2FreeFMUstate(s.c, &mut state), fmi2OK);
        assert_eq!(fmi2DoStep(s.c, h, h, fmi2True), fmi2OK);
    }
    let first = (s.forces(), s.get("body.a"));
    // A fresh instance takes the bytes and continues identically.
    let t = Slave::new();
    let mut restored: fmi2FMUstate = ptr::null_mut();
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(t.c, bytes.as_ptr(), size, &mut restored),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(t.c, restored), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(t.c, &mut restored), fmi2OK);
        assert_eq!(fmi2DoStep(t.c, h, h, fmi2True), fmi2OK);
    }
    assert_eq!((t.forces(), t.get("body.a")), first);
    // Damaged bytes are rejected.
    bytes[40] ^= 1;
    let mut none: fmi2FMUstate = ptr::null_mut();
    let status = unsafe { fmi2DeSerializeFMUstate(t.c, bytes.as_ptr(), size, &mut none) };
    assert_eq!(status, fmi2Error);
    assert!(none.is_null());
}

#[test]
fn one_substep_matches_the_integrator() {
    use track_subgrade::vehicle::VehicleParams;
    use track_subgrade::vehicle_dynamics::VehicleIntegrator;
    let s = Slave::new();
    s.init();
    let rail = [1e-4, -2e-5, 3e-5, 0.0];
    for (w, z) in rail.iter().enumerate() {
        assert_eq!(s.set(&format!("wheel[{}].zRail", w + 1), *z), fmi2OK);
    }
    assert_eq!(unsafe { fmi2DoStep(s.c, 0.0, 1e-4, fmi2True) }, fmi2OK);
    let mut i = VehicleIntegrator::new(VehicleParams::default()).unwrap();
    let m0 = i.equilibrium(&[0.0; 4]).unwrap();
    let m1 = i.step(&m0, 1e-4, &rail).unwrap();
    assert_eq!(s.forces(), m1.forces);
}

#[test]
fn forces_are_the_static_ones_already_in_initialization_mode() {
    let s = Slave::new();
    unsafe {
        assert_eq!(fmi2SetupExperiment(s.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(s.c), fmi2OK);
    }
    // A master passes these to the track before either leaves
    // initialization mode; they must be what the exit gives.
    let during = s.forces();
    assert!(
        during
            .iter()
            .all(|f| (f - WHEEL_LOAD).abs() < 1e-6 * WHEEL_LOAD),
        "{during:?}"
    );
    assert_eq!(s.set("wheel[1].zRail", 1e-3), fmi2OK);
    let sunk = s.forces();
    assert!(
        sunk[0] < during[0],
        "a wheel over a lower rail carries less: {sunk:?}"
    );
    assert_eq!(unsafe { fmi2ExitInitializationMode(s.c) }, fmi2OK);
    assert_eq!(s.forces(), sunk);
}
