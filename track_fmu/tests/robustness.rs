//! Defects found by an adversarial pass over the C interface, each a test
//! that failed before its fix: stale outputs after a restore in
//! initialization mode, a time check that grew with |t|, crafted states
//! carrying NaN or inf, impossible array counts, messages that printed
//! hundreds of digits, a debug-logging call that applied half its
//! arguments, and a near-zero residual support at a track end.

mod support;

use std::ptr;

use fmi2::hash::fnv1a;
use fmi2::types::fmi2Status::{fmi2Error, fmi2OK};
use fmi2::types::*;
use support::{vr, Host};
use track_fmu::exports::*;

/// A short track in initialization mode, wheel 1 loaded at `x` m.
fn short_track(x: f64) -> Host {
    let h = Host::new();
    h.enter_init();
    for (name, value) in [
        ("track.length", 60.48),
        ("mudPumping.start", 27.72),
        ("monitor.x", 32.76),
    ] {
        assert_eq!(h.set_real(name, value), fmi2OK, "{name}");
    }
    assert_eq!(h.set_real("wheel[1].x", x), fmi2OK);
    assert_eq!(h.set_real("wheel[1].F", 68.7e3), fmi2OK);
    h
}

fn serialize(h: &Host, state: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(h.c, state, &mut size) },
        fmi2OK
    );
    let mut bytes = vec![0 as fmi2Byte; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(h.c, state, bytes.as_mut_ptr(), size) },
        fmi2OK
    );
    bytes.into_iter().map(|b| b as u8).collect()
}

fn deserialize(h: &Host, bytes: &[u8]) -> fmi2Status {
    let mut slot = ptr::null_mut();
    let raw: Vec<fmi2Byte> = bytes.iter().map(|&b| b as fmi2Byte).collect();
    let status = unsafe { fmi2DeSerializeFMUstate(h.c, raw.as_ptr(), raw.len(), &mut slot) };
    if !slot.is_null() {
        unsafe { fmi2FreeFMUstate(h.c, &mut slot) };
    }
    status
}

/// `bytes` with each occurrence of the f64 `value` in turn replaced by `by`
/// and the checksum recomputed, as crafted states would be.
fn crafted(bytes: &[u8], value: f64, by: f64) -> Vec<Vec<u8>> {
    let needle = value.to_le_bytes();
    let at: Vec<usize> = (0..bytes.len() - 8)
        .filter(|&k| bytes[k..k + 8] == needle)
        .collect();
    assert!(!at.is_empty(), "{value} should occur in the state");
    at.iter()
        .map(|&k| {
            let mut out = bytes.to_vec();
            out[k..k + 8].copy_from_slice(&by.to_le_bytes());
            let n = out.len() - 8;
            let sum = fnv1a(&out[..n]);
            out[n..].copy_from_slice(&sum.to_le_bytes());
            out
        })
        .collect()
}

#[test]
fn outputs_are_right_after_a_restore_in_initialization_mode() {
    let h = short_track(20.0);
    let mut state = ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut state) }, fmi2OK);
    let z = h.get_real("wheel[1].z");
    assert!(z > 0.5e-3, "{z}");
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, state) }, fmi2OK);
    assert_eq!(h.get_real("wheel[1].z"), z, "after the restore");
    assert_eq!(h.set_real("wheel[1].F", 68.7e3), fmi2OK);
    assert_eq!(
        h.get_real("wheel[1].z"),
        z,
        "after setting the same force again"
    );
    unsafe { fmi2FreeFMUstate(h.c, &mut state) };
}

#[test]
fn a_step_ahead_of_the_clock_is_refused_at_any_start_time() {
    for start in [1e6, 1e9] {
        let h = short_track(20.0);
        unsafe {
            assert_eq!(fmi2Reset(h.c), fmi2OK);
            assert_eq!(fmi2SetupExperiment(h.c, 0, 0.0, start, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
        }
        for (name, value) in [
            ("track.length", 60.48),
            ("mudPumping.start", 27.72),
            ("monitor.x", 32.76),
        ] {
            assert_eq!(h.set_real(name, value), fmi2OK);
        }
        assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2OK);
        let step = 1e-4;
        for skipped in [step, 0.5] {
            assert_eq!(
                unsafe { fmi2DoStep(h.c, start + skipped, step, fmi2False) },
                fmi2Error,
                "t = {start} + {skipped}"
            );
        }
        assert!(h.logged_error(&["currentCommunicationPoint"]));
        // The round-off of t + h itself is accepted.
        assert_eq!(unsafe { fmi2DoStep(h.c, start, step, fmi2False) }, fmi2OK);
        assert_eq!(
            unsafe { fmi2DoStep(h.c, (start + step) + 0.0, step, fmi2False) },
            fmi2OK
        );
    }
}

#[test]
fn crafted_states_with_nan_or_inf_are_rejected() {
    let h = short_track(20.123_456_789);
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2OK);
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 1e-4, fmi2False) }, fmi2OK);
    let mut state = ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut state) }, fmi2OK);
    let bytes = serialize(&h, state);
    assert_eq!(deserialize(&h, &bytes), fmi2OK, "the state as saved");
    let pressure = h.get_real("monitor.contact.p");
    for (value, by) in [(20.123_456_789, f64::NAN), (pressure, f64::INFINITY)] {
        for edited in crafted(&bytes, value, by) {
            h.clear();
            assert_eq!(deserialize(&h, &edited), fmi2Error, "{value} -> {by}");
            assert!(
                h.logged_error(&["rejected serialized state", "not finite"]),
                "{:?}",
                h.messages()
            );
        }
    }
    unsafe { fmi2FreeFMUstate(h.c, &mut state) };
    // A state without a model, with rail.E = NaN.
    let fresh = Host::new();
    let mut state = ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fresh.c, &mut state) }, fmi2OK);
    let bytes = serialize(&fresh, state);
    for edited in crafted(&bytes, 2.059e11, f64::NAN) {
        assert_eq!(deserialize(&fresh, &edited), fmi2Error);
        assert!(
            fresh.logged_error(&["rail.E", "not finite"]),
            "{:?}",
            fresh.messages()
        );
    }
    unsafe { fmi2FreeFMUstate(fresh.c, &mut state) };
}

#[test]
fn impossible_counts_are_refused_before_anything_is_read() {
    let h = short_track(20.0);
    let (r, v, order, b) = ([vr("wheel[1].F")], [1.0], [1], [fmi2True]);
    for n in [1usize << 36, 1 << 40, isize::MAX as usize / 8] {
        h.clear();
        assert_eq!(
            unsafe { fmi2SetReal(h.c, r.as_ptr(), n, v.as_ptr()) },
            fmi2Error
        );
        assert_eq!(
            unsafe { fmi2SetBoolean(h.c, r.as_ptr(), n, b.as_ptr()) },
            fmi2Error
        );
        assert_eq!(
            unsafe { fmi2SetRealInputDerivatives(h.c, r.as_ptr(), n, order.as_ptr(), v.as_ptr()) },
            fmi2Error
        );
        assert!(
            h.logged_error(&[&format!("{n} values announced")]),
            "{:?}",
            h.messages()
        );
    }
    assert_eq!(h.get_real("wheel[1].F"), 68.7e3, "nothing was set");
}

#[test]
fn huge_step_sizes_are_reported_in_few_digits() {
    let h = short_track(20.0);
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2OK);
    for step in [1e300, f64::MAX] {
        h.clear();
        assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, step, fmi2False) }, fmi2Error);
        let text: String = h.messages().iter().map(|m| m.text.clone()).collect();
        assert!(text.len() < 400, "{text}");
        assert!(!text.contains("inf substeps"), "{text}");
        assert!(text.contains("solver.maxSubsteps"), "{text}");
    }
}

#[test]
fn debug_logging_with_an_unknown_category_changes_nothing() {
    let h = Host::new();
    let names = [c"logStatusWarning".as_ptr(), c"logNonsense".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(h.c, fmi2False, 2, names.as_ptr()) },
        fmi2Error
    );
    // Warnings are still on: a NaN-free warning path, fmi2GetReal of an
    // output in initialization mode with invalid parameters, logs one.
    h.enter_init();
    assert_eq!(h.set_real("fastener.k", -1.0), fmi2OK);
    h.clear();
    let mut value = 0.0;
    let status = unsafe { fmi2GetReal(h.c, &vr("wheel[1].z"), 1, &mut value) };
    assert_eq!(status, fmi2Status::fmi2Warning);
    assert!(
        h.messages()
            .iter()
            .any(|m| m.category == "logStatusWarning"),
        "{:?}",
        h.messages()
    );
}

#[test]
fn a_near_zero_residual_at_a_track_end_is_refused() {
    for residual in [1e-300, 1e-9, 1e-6] {
        let h = Host::new();
        h.enter_init();
        for (name, value) in [
            ("track.length", 60.48),
            ("monitor.x", 32.76),
            ("mudPumping.start", 0.0),
            ("mudPumping.length", 20.0),
            ("mudPumping.residual", residual),
            ("wheel[1].x", 10.0),
            ("wheel[1].F", 68.7e3),
        ] {
            assert_eq!(h.set_real(name, value), fmi2OK, "{name}");
        }
        assert_eq!(
            unsafe { fmi2ExitInitializationMode(h.c) },
            fmi2Error,
            "residual {residual}"
        );
        assert!(
            h.logged_error(&["mudPumping.start", "bending length"]),
            "{:?}",
            h.messages()
        );
    }
    // Support that holds the base is a defect like any other.
    let h = Host::new();
    h.enter_init();
    for (name, value) in [
        ("track.length", 60.48),
        ("monitor.x", 32.76),
        ("mudPumping.start", 0.0),
        ("mudPumping.length", 20.0),
        ("mudPumping.residual", 0.05),
    ] {
        assert_eq!(h.set_real(name, value), fmi2OK, "{name}");
    }
    assert_eq!(
        unsafe { fmi2ExitInitializationMode(h.c) },
        fmi2OK,
        "{:?}",
        h.messages()
    );
}

#[test]
fn solver_dt_has_a_physical_range() {
    for dt in [5e-324, 1e-12, 1e-2] {
        let h = short_track(20.0);
        assert_eq!(h.set_real("solver.dt", dt), fmi2OK);
        assert_eq!(
            unsafe { fmi2ExitInitializationMode(h.c) },
            fmi2Error,
            "solver.dt = {dt}"
        );
        assert!(
            h.logged_error(&["solver.dt", "[0.0000001, 0.001] s"]),
            "{:?}",
            h.messages()
        );
    }
}

#[test]
fn a_wheel_skipping_elements_is_warned_about_once() {
    let h = short_track(20.0);
    assert_eq!(h.set_real("solver.dt", 1e-3), fmi2OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2OK);
    let x = [vr("wheel[1].x")];
    let mut statuses = Vec::new();
    for k in 0..3 {
        // 1000 m/s: 1 m per substep of 1e-3 s, more than an element (0.63 m).
        assert_eq!(
            unsafe {
                fmi2SetRealInputDerivatives(h.c, x.as_ptr(), 1, [1].as_ptr(), [1000.0].as_ptr())
            },
            fmi2OK
        );
        statuses.push(unsafe { fmi2DoStep(h.c, k as f64 * 1e-3, 1e-3, fmi2False) });
    }
    assert_eq!(statuses, [fmi2Status::fmi2Warning, fmi2OK, fmi2OK]);
    let warnings: Vec<_> = h
        .messages()
        .into_iter()
        .filter(|m| m.category == "logStatusWarning")
        .collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].text.contains("wheel[1].x") && warnings[0].text.contains("mesh.elementLength")
    );
}
