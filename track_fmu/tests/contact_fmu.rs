//! TrackSubgradeContact through its C functions: the contact forces it
//! returns are the Hertz forces of the wheel displacements it was given on
//! the rail it returns (to the Newton tolerance, 1e-10 of the force,
//! asserted to 1e-8), in initialization mode, after the build and after
//! steps; a lifted wheel carries nothing; a non-finite wheel displacement
//! is refused by name; a saved state round-trips through bytes.

use std::ffi::CString;
use std::ptr;

use fmi2::types::fmi2Status::{fmi2Error, fmi2OK};
use fmi2::types::*;
use track_fmu::contact_exports::*;
use track_fmu::contact_table;
use track_subgrade::vehicle::{hertz_coefficient, hertz_force};

const WHEELS: usize = 4;

fn vr(name: &str) -> u32 {
    contact_table(WHEELS)
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

struct Slave {
    c: fmi2Component,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Slave {
    fn new() -> Self {
        let callbacks = Box::new(fmi2CallbackFunctions::silent());
        let name = CString::new("contact").unwrap();
        let guid = CString::new(contact_table(WHEELS).guid()).unwrap();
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
        assert_eq!(
            unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut v) },
            fmi2OK,
            "{name}"
        );
        v
    }

    /// In initialization mode on a short track, wheels pressed ~0.8 mm
    /// down, wheel 4 lifted.
    fn configured() -> Self {
        let s = Slave::new();
        unsafe {
            assert_eq!(fmi2SetupExperiment(s.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(s.c), fmi2OK);
        }
        for (name, value) in [
            ("track.length", 60.48),
            ("mudPumping.start", 29.61),
            ("mudPumping.length", 6.3),
            ("monitor.x", 32.76),
        ] {
            assert_eq!(s.set(name, value), fmi2OK);
        }
        for (w, (x, z)) in [
            (28.0, 8.0e-4),
            (30.5, 8.2e-4),
            (36.0, 7.9e-4),
            (38.5, -1e-3),
        ]
        .iter()
        .enumerate()
        {
            assert_eq!(s.set(&format!("wheel[{}].x", w + 1), *x), fmi2OK);
            assert_eq!(s.set(&format!("wheel[{}].zWheel", w + 1), *z), fmi2OK);
        }
        s
    }

    /// The forces are Hertz of the wheels on the rail, wheel 1 moved on by
    /// `moved` m from its zWheel input (by its velocity over the step).
    fn assert_hertz(&self, moved: f64) {
        let g = hertz_coefficient(self.get("wheel.radius"));
        let forces: Vec<f64> = (1..=WHEELS)
            .map(|w| self.get(&format!("wheel[{w}].F")))
            .collect();
        let largest = forces.iter().fold(0.0f64, |a, &b| a.max(b));
        assert!(largest > 10e3, "{forces:?}");
        for w in 1..=WHEELS {
            let moved = if w == 1 { moved } else { 0.0 };
            let dz = self.get(&format!("wheel[{w}].zWheel")) + moved
                - self.get(&format!("wheel[{w}].z"))
                - self.get(&format!("wheel[{w}].eta"));
            let f = forces[w - 1];
            assert!(
                (f - hertz_force(dz, g)).abs() <= 1e-8 * largest,
                "wheel {w}: F = {f} N, dz = {dz:e} m"
            );
        }
        assert_eq!(forces[3], 0.0, "the lifted wheel");
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

#[test]
fn forces_are_hertz_of_the_rail_in_initialization_and_after_steps() {
    let s = Slave::configured();
    s.assert_hertz(0.0);
    assert_eq!(unsafe { fmi2ExitInitializationMode(s.c) }, fmi2OK);
    s.assert_hertz(0.0);
    let (h, velocity, acceleration, jerk) = (1e-4, 2e-3, 50.0, 1e4);
    assert_eq!(s.set("wheel[1].vWheel", velocity), fmi2OK);
    assert_eq!(s.set("wheel[1].aWheel", acceleration), fmi2OK);
    for k in 0..10 {
        let refs = [vr("wheel[1].aWheel"), vr("wheel[1].x")];
        assert_eq!(
            unsafe {
                fmi2SetRealInputDerivatives(
                    s.c,
                    refs.as_ptr(),
                    2,
                    [1, 1].as_ptr(),
                    [jerk, 69.4].as_ptr(),
                )
            },
            fmi2OK
        );
        let (v, a) = (s.get("wheel[1].vWheel"), s.get("wheel[1].aWheel"));
        assert_eq!(
            unsafe { fmi2DoStep(s.c, k as f64 * h, h, fmi2False) },
            fmi2OK
        );
        let moved = v * h + 0.5 * a * h * h + jerk * h * h * h / 6.0;
        s.assert_hertz(moved);
        // The master passes the wheel's new displacement and velocity, as
        // a vehicle would; the acceleration input moved on with its
        // derivative.
        let z = s.get("wheel[1].zWheel");
        assert_eq!(s.set("wheel[1].zWheel", z + moved), fmi2OK);
        assert_eq!(
            s.set("wheel[1].vWheel", v + a * h + 0.5 * jerk * h * h),
            fmi2OK
        );
        assert_eq!(s.get("wheel[1].aWheel"), a + jerk * h);
    }
}

#[test]
fn a_derivative_of_the_wheel_displacement_or_velocity_is_refused() {
    let s = Slave::configured();
    for name in ["wheel[3].zWheel", "wheel[3].vWheel"] {
        let reference = vr(name);
        // SAFETY: c is live, the pointers point at one-element locals.
        let status = unsafe {
            fmi2SetRealInputDerivatives(s.c, &reference, 1, [1].as_ptr(), [2e-3].as_ptr())
        };
        assert_eq!(status, fmi2Error, "{name}");
    }
}

#[test]
fn a_non_finite_wheel_displacement_is_refused() {
    let s = Slave::configured();
    assert_eq!(s.set("wheel[2].zWheel", f64::NAN), fmi2Error);
    assert_eq!(unsafe { fmi2ExitInitializationMode(s.c) }, fmi2OK);
}

#[test]
fn a_saved_state_round_trips_through_bytes() {
    let s = Slave::configured();
    assert_eq!(unsafe { fmi2ExitInitializationMode(s.c) }, fmi2OK);
    assert_eq!(unsafe { fmi2DoStep(s.c, 0.0, 1e-4, fmi2False) }, fmi2OK);
    let mut state = ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(s.c, &mut state) }, fmi2OK);
    let mut size = 0;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(s.c, state, &mut size) },
        fmi2OK
    );
    let mut bytes = vec![0 as fmi2Byte; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(s.c, state, bytes.as_mut_ptr(), size) },
        fmi2OK
    );
    let f1 = s.get("wheel[1].F");
    assert_eq!(unsafe { fmi2DoStep(s.c, 1e-4, 1e-4, fmi2False) }, fmi2OK);
    let other = Slave::configured();
    let mut copy = ptr::null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(other.c, bytes.as_ptr(), size, &mut copy) },
        fmi2OK
    );
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, copy) }, fmi2OK);
    assert_eq!(other.get("wheel[1].F"), f1);
    unsafe {
        fmi2FreeFMUstate(other.c, &mut copy);
        fmi2FreeFMUstate(s.c, &mut state);
    }
}

/// A master that passes values only: a wheel position is taken along the
/// line through its last two values (the irregularity under the wheels
/// shows where the contact was solved), a jump is held, not extrapolated.
#[test]
fn positions_follow_the_line_of_the_last_two_values_and_a_jump_is_held() {
    use track_subgrade::params::MudPumping;
    use track_subgrade::{TrackModel, TrackParams};
    let s = Slave::configured();
    let irregularity = vr("irregularity.enabled");
    // SAFETY: c is live, the pointers point at locals.
    assert_eq!(
        unsafe { fmi2SetBoolean(s.c, &irregularity, 1, &fmi2True) },
        fmi2OK
    );
    let oracle = TrackModel::new(TrackParams {
        track_length: 60.48,
        monitor_x: 32.76,
        mud_pumping: MudPumping {
            start: 29.61,
            length: 6.3,
            ..TrackParams::default().mud_pumping
        },
        irregularity_enabled: true,
        ..TrackParams::default()
    })
    .unwrap();
    let start: Vec<f64> = (1..=WHEELS)
        .map(|w| s.get(&format!("wheel[{w}].x")))
        .collect();
    assert_eq!(unsafe { fmi2ExitInitializationMode(s.c) }, fmi2OK);
    let (h, d) = (1e-4, 69.4e-4);
    let eta_at = |offset: f64| -> Vec<f64> {
        start
            .iter()
            .map(|x| oracle.irregularity(x + offset))
            .collect()
    };
    let eta = |s: &Slave| -> Vec<f64> {
        (1..=WHEELS)
            .map(|w| s.get(&format!("wheel[{w}].eta")))
            .collect()
    };
    let move_to = |s: &Slave, offset: f64| {
        for (w, x) in start.iter().enumerate() {
            assert_eq!(s.set(&format!("wheel[{}].x", w + 1), x + offset), fmi2OK);
        }
    };
    // SAFETY: c is live.
    let step = |s: &Slave, k: usize| unsafe { fmi2DoStep(s.c, k as f64 * h, h, fmi2False) };
    // First step: nothing to extrapolate from, the positions are held.
    assert_eq!(step(&s, 0), fmi2OK);
    assert_eq!(eta(&s), eta_at(0.0));
    // Then the line: the wheels end the step one more move ahead.
    move_to(&s, d);
    assert_eq!(step(&s, 1), fmi2OK);
    let ahead = eta_at(2.0 * d);
    for (got, want) in eta(&s).iter().zip(&ahead) {
        assert!((got - want).abs() <= 1e-15, "{got} vs {want}");
    }
    s.assert_hertz(0.0);
    // A jump of 10 m in one step is no motion: held for that step, with
    // the warning of a wheel that skipped elements.
    move_to(&s, 10.0);
    assert_eq!(step(&s, 2), fmi2::types::fmi2Status::fmi2Warning);
    assert_eq!(eta(&s), eta_at(10.0));
}

#[test]
fn track_time_is_the_start_time_then_the_end_of_the_last_step() {
    let s = Slave::configured();
    assert_eq!(s.get("track.time"), 0.0);
    // SAFETY: c is live.
    assert_eq!(unsafe { fmi2ExitInitializationMode(s.c) }, fmi2OK);
    let h = 1e-4;
    for k in 0..3 {
        let t = k as f64 * h;
        // SAFETY: c is live.
        assert_eq!(unsafe { fmi2DoStep(s.c, t, h, fmi2False) }, fmi2OK);
        assert_eq!(s.get("track.time"), t + h);
    }
    // A step from the wrong time is refused and leaves the time as it was.
    // SAFETY: c is live.
    assert_ne!(unsafe { fmi2DoStep(s.c, 0.0, h, fmi2False) }, fmi2OK);
    assert_eq!(s.get("track.time"), 3.0 * h);
}
