//! Stepping through the C functions with the real model: these tests need
//! the physics (TrackModel) and pass only where it is implemented.

mod support;

use std::ptr;

use fmi2::state_machine::State;
use fmi2::types::fmi2Status::{fmi2Error, fmi2OK};
use fmi2::types::*;
use support::{check_illegal_calls, vr, Host};
use track_fmu::exports::*;

/// Communication step, s (ten internal steps of the default solver.dt).
const H: f64 = 1e-3;
/// 250 km/h in m/s.
const SPEED: f64 = 250.0 / 3.6;

/// A short track so that debug builds stay quick, wheel 1 at 20 m.
const SHORT_TRACK: [(&str, f64); 4] = [
    ("track.length", 60.48),
    ("mudPumping.start", 27.72),
    ("monitor.x", 32.76),
    ("wheel[1].x", 20.0),
];

/// The short track with wheel 1 loaded.
fn initialized() -> Host {
    let h = Host::new();
    h.enter_init();
    for (name, value) in SHORT_TRACK.into_iter().chain([("wheel[1].F", 68_700.0)]) {
        assert_eq!(h.set_real(name, value), fmi2OK, "{name}");
    }
    let status = unsafe { fmi2ExitInitializationMode(h.c) };
    assert_eq!(status, fmi2OK, "{:?}", h.messages());
    h
}

impl Host {
    fn step(&self, t: f64, h: f64) -> Vec<f64> {
        let d = unsafe {
            fmi2SetRealInputDerivatives(
                self.c,
                [vr("wheel[1].x")].as_ptr(),
                1,
                [1].as_ptr(),
                [SPEED].as_ptr(),
            )
        };
        assert_eq!(d, fmi2OK);
        let s = unsafe { fmi2DoStep(self.c, t, h, fmi2False) };
        assert_eq!(s, fmi2OK, "{:?}", self.messages());
        self.outputs()
    }

    fn last_successful_time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) },
            fmi2OK
        );
        t
    }
}

fn run(steps: usize) -> Vec<Vec<f64>> {
    let h = initialized();
    (0..steps).map(|k| h.step(k as f64 * H, H)).collect()
}

#[test]
fn equilibrium_deflects_the_rail_downward_under_the_wheel() {
    let h = initialized();
    let z = h.get_real("wheel[1].z");
    assert!(z > 0.0 && z < 0.01, "z = {z} m");
    assert!(
        h.get_real("wheel[2].z").abs() < z,
        "an unloaded wheel far away sees less"
    );
}

#[test]
fn illegal_calls_when_stepping_and_terminated() {
    let h = initialized();
    assert!(check_illegal_calls(&h, State::StepComplete) > 3);
    assert_eq!(unsafe { fmi2Terminate(h.c) }, fmi2OK);
    assert!(check_illegal_calls(&h, State::Terminated) > 5);
}

#[test]
fn step_arguments_are_checked_without_breaking_the_instance() {
    let h = initialized();
    unsafe {
        assert_eq!(fmi2DoStep(h.c, 0.5, H, fmi2False), fmi2Error);
        assert!(h.logged_error(&["currentCommunicationPoint = 0.5"]));
        assert_eq!(fmi2DoStep(h.c, 0.0, 0.0, fmi2False), fmi2Error);
        assert_eq!(fmi2DoStep(h.c, 0.0, f64::NAN, fmi2False), fmi2Error);
        assert!(h.logged_error(&["communicationStepSize = NaN"]));
    }
    // 2.5 internal steps become 3 equal substeps; the clock is the master's.
    h.step(0.0, 2.5e-4);
    assert_eq!(h.last_successful_time(), 2.5e-4);
    assert!((h.get_real("wheel[1].x") - (20.0 + SPEED * 2.5e-4)).abs() < 1e-12);
}

#[test]
fn parameters_are_fixed_after_initialization() {
    let h = initialized();
    assert_eq!(h.set_real("rail.E", 2e11), fmi2Error);
    assert!(h.logged_error(&["rail.E", "variability fixed"]));
    assert_eq!(
        h.set_real("wheel[1].F", 70_000.0),
        fmi2OK,
        "inputs stay settable"
    );
}

#[test]
fn get_step_set_step_is_bitwise_identical() {
    let h = initialized();
    h.step(0.0, H);
    let mut state = ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut state) }, fmi2OK);
    let first = h.step(H, H);
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, state) }, fmi2OK);
    let again = h.step(H, H);
    assert_eq!(first, again);
    unsafe { fmi2FreeFMUstate(h.c, &mut state) };
}

#[test]
fn serialized_state_continues_identically_in_a_fresh_instance() {
    let a = initialized();
    a.step(0.0, H);
    let mut state = ptr::null_mut();
    let mut size = 0;
    let bytes = unsafe {
        assert_eq!(fmi2GetFMUstate(a.c, &mut state), fmi2OK);
        assert_eq!(fmi2SerializedFMUstateSize(a.c, state, &mut size), fmi2OK);
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(
            fmi2SerializeFMUstate(a.c, state, bytes.as_mut_ptr(), size),
            fmi2OK
        );
        fmi2FreeFMUstate(a.c, &mut state);
        bytes
    };
    let reference: Vec<_> = (1..4).map(|k| a.step(k as f64 * H, H)).collect();

    // A fresh instance never initialized: the state carries the parameters.
    let b = Host::new();
    let mut copy = ptr::null_mut();
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(b.c, bytes.as_ptr(), size, &mut copy),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(b.c, copy), fmi2OK, "{:?}", b.messages());
        fmi2FreeFMUstate(b.c, &mut copy);
    }
    let continued: Vec<_> = (1..4).map(|k| b.step(k as f64 * H, H)).collect();
    assert_eq!(continued, reference);
}

#[test]
fn reset_then_rerun_is_identical() {
    let h = initialized();
    let first: Vec<_> = (0..3).map(|k| h.step(k as f64 * H, H)).collect();
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    h.enter_init();
    for (name, value) in [
        ("track.length", 60.48),
        ("mudPumping.start", 27.72),
        ("monitor.x", 32.76),
        ("wheel[1].x", 20.0),
        ("wheel[1].F", 68_700.0),
    ] {
        assert_eq!(h.set_real(name, value), fmi2OK);
    }
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2OK);
    let again: Vec<_> = (0..3).map(|k| h.step(k as f64 * H, H)).collect();
    assert_eq!(first, again);
}

#[test]
fn instances_in_parallel_threads_match_one_alone() {
    // 2 and then 16 threads, each with its own instance stepping at once:
    // no shared state, so every thread's outputs are bitwise the lone run's.
    let alone = run(4);
    for count in [2, 16] {
        let threads: Vec<_> = (0..count).map(|_| std::thread::spawn(|| run(4))).collect();
        for t in threads {
            assert_eq!(t.join().expect("thread"), alone, "{count} threads");
        }
    }
}

#[test]
fn input_derivatives_match_explicit_inputs() {
    // One step of 4 internal steps with dx/dt = v against four steps of one
    // internal step each, with no derivative and the position held at its
    // end-of-step value (where the Newmark step takes its load).
    let a = initialized();
    let dt = 1e-4;
    a.step(0.0, 4.0 * dt);
    let b = initialized();
    for k in 0..4 {
        assert_eq!(
            b.set_real("wheel[1].x", 20.0 + SPEED * (k + 1) as f64 * dt),
            fmi2OK
        );
        let s = unsafe { fmi2DoStep(b.c, k as f64 * dt, dt, fmi2False) };
        assert_eq!(s, fmi2OK, "{:?}", b.messages());
    }
    for (x, y) in a.outputs().iter().zip(b.outputs()) {
        assert!((x - y).abs() <= 1e-9 * x.abs().max(1e-12), "{x} vs {y}");
    }
}

#[test]
fn a_failed_step_keeps_the_last_good_outputs_and_can_be_rolled_back() {
    let h = initialized();
    let before = h.step(0.0, H);
    let mut state = ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut state) }, fmi2OK);
    assert_eq!(h.set_real("wheel[1].x", -5.0), fmi2OK);
    assert_eq!(unsafe { fmi2DoStep(h.c, H, H, fmi2False) }, fmi2Error);
    assert!(
        h.logged_error(&["fmi2DoStep", "wheel"]),
        "{:?}",
        h.messages()
    );
    assert_eq!(h.outputs(), before);
    assert_eq!(h.last_successful_time(), H);
    assert_eq!(support::invoke("fmi2DoStep", h.c), fmi2Error, "error state");
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, state) }, fmi2OK);
    h.step(H, H);
    unsafe { fmi2FreeFMUstate(h.c, &mut state) };
}

#[test]
fn outputs_are_the_static_state_already_in_initialization_mode() {
    let h = Host::new();
    h.enter_init();
    for (name, value) in SHORT_TRACK {
        assert_eq!(h.set_real(name, value), fmi2OK, "{name}");
    }
    assert_eq!(h.get_real("wheel[1].z"), 0.0, "unloaded");
    assert_eq!(h.set_real("wheel[1].F", 68_700.0), fmi2OK);
    let during = h.outputs();
    assert!(
        h.get_real("wheel[1].z") > 0.5e-3,
        "the load is seen before the exit"
    );
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2OK);
    assert_eq!(
        h.outputs(),
        during,
        "the exit gives what initialization mode showed"
    );
}

#[test]
fn outputs_in_initialization_mode_warn_while_the_parameters_are_invalid() {
    let h = Host::new();
    h.enter_init();
    assert_eq!(h.set_real("fastener.k", -1.0), fmi2OK);
    let r = [vr("wheel[1].z")];
    let mut z = f64::NAN;
    let status = unsafe { fmi2GetReal(h.c, r.as_ptr(), 1, &mut z) };
    assert_eq!(status, fmi2::types::fmi2Status::fmi2Warning);
    assert_eq!(z, 0.0, "the last value is kept");
    assert!(
        h.messages().iter().any(|m| m.text.contains("fastener.k")),
        "{:?}",
        h.messages()
    );
}
