//! Numerical faults through the C functions: a huge force, a huge
//! communication step, a near-zero stiffness and a defect that leaves the
//! track floating. Each must end in fmi2Error (fmi2Discard for a step that
//! diverged) with a message that says
//! what went wrong, outputs that stay finite, and an instance that a reset
//! makes usable again.

mod support;

use fmi2::types::fmi2Status::{fmi2Discard, fmi2Error, fmi2OK};
use fmi2::types::*;
use support::Host;
use track_fmu::exports::*;

/// A short track keeps the debug build quick; wheel 1 stands at 20 m.
const QUICK: [(&str, f64); 3] = [
    ("track.length", 60.48),
    ("mudPumping.start", 27.72),
    ("monitor.x", 32.76),
];
const WHEEL_LOAD: f64 = 68_700.0;

fn configured(extra: &[(&str, f64)], force: f64) -> Host {
    let h = Host::new();
    h.enter_init();
    for (name, value) in QUICK.iter().chain(extra) {
        assert_eq!(h.set_real(name, *value), fmi2OK, "{name}");
    }
    assert_eq!(h.set_real("wheel[1].x", 20.0), fmi2OK);
    assert_eq!(h.set_real("wheel[1].F", force), fmi2OK);
    h
}

fn exit_init(h: &Host) -> fmi2Status {
    unsafe { fmi2ExitInitializationMode(h.c) }
}

fn do_step(h: &Host, t: f64, step: f64) -> fmi2Status {
    unsafe { fmi2DoStep(h.c, t, step, fmi2False) }
}

fn error_text(h: &Host) -> String {
    h.messages()
        .iter()
        .filter(|m| m.category == "logStatusError")
        .map(|m| m.text.clone())
        .collect::<Vec<_>>()
        .join("\n")
}

/// After the fault the instance is in the error state; reset returns it to
/// a usable one, where the reference case initializes again.
fn assert_recovers(h: &Host) {
    assert_eq!(
        do_step(h, 0.0, 1e-4),
        fmi2Error,
        "stepping is refused in the error state"
    );
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    h.enter_init();
    for (name, value) in QUICK {
        assert_eq!(h.set_real(name, value), fmi2OK);
    }
    assert_eq!(h.set_real("wheel[1].x", 20.0), fmi2OK);
    assert_eq!(h.set_real("wheel[1].F", WHEEL_LOAD), fmi2OK);
    assert_eq!(exit_init(h), fmi2OK, "{}", error_text(h));
    assert!(h.get_real("wheel[1].z") > 0.5e-3);
}

#[test]
fn huge_initial_force_fails_initialization() {
    let h = configured(&[], 1e12);
    assert_eq!(exit_init(&h), fmi2Error);
    let text = error_text(&h);
    assert!(
        text.contains("static equilibrium") && text.contains("exceeds solver.displacementLimit"),
        "{text}"
    );
    assert_recovers(&h);
}

#[test]
fn huge_force_during_a_step_keeps_the_last_outputs() {
    let h = configured(&[], WHEEL_LOAD);
    assert_eq!(exit_init(&h), fmi2OK);
    assert_eq!(do_step(&h, 0.0, 1e-3), fmi2OK);
    let before = h.outputs();
    assert_eq!(h.set_real("wheel[1].F", 1e13), fmi2OK);
    // A diverged step is discarded: the model is back at the start of the
    // step and the instance waits in stepFailed for a restore or a reset.
    assert_eq!(do_step(&h, 1e-3, 1e-3), fmi2Discard);
    let text = error_text(&h);
    assert!(
        text.contains("diverged") && text.contains("exceeds solver.displacementLimit"),
        "{text}"
    );
    assert_eq!(
        h.outputs(),
        before,
        "outputs keep their values of the last good step"
    );
    assert!(before.iter().all(|v| v.is_finite()));
    assert_recovers(&h);
}

#[test]
fn huge_communication_step_is_refused_before_it_starts() {
    let h = configured(&[], WHEEL_LOAD);
    assert_eq!(exit_init(&h), fmi2OK);
    let before = h.outputs();
    assert_eq!(do_step(&h, 0.0, 1e4), fmi2Error);
    let text = error_text(&h);
    assert!(
        text.contains("communicationStepSize") && text.contains("solver.maxSubsteps"),
        "{text}"
    );
    assert_eq!(h.outputs(), before);
    // Refused arguments leave the instance where it was: it steps on.
    assert_eq!(do_step(&h, 0.0, 1e-3), fmi2OK, "{}", error_text(&h));
}

#[test]
fn near_zero_fastener_stiffness_is_reported() {
    let h = configured(&[("fastener.k", 1e-6)], WHEEL_LOAD);
    assert_eq!(exit_init(&h), fmi2Error);
    let text = error_text(&h);
    assert!(text.contains("static equilibrium"), "{text}");
    assert_recovers(&h);
}

#[test]
fn near_zero_mortar_stiffness_is_reported() {
    let h = configured(&[("ca.k", 1e-3), ("ca.c", 0.0)], WHEEL_LOAD);
    assert_eq!(exit_init(&h), fmi2Error);
    let text = error_text(&h);
    // Caught by the residual of the static solve or already by the
    // factorization: either way the message points at the supports.
    assert!(
        text.contains("nearly unsupported") && text.contains("ca.k"),
        "{text}"
    );
    assert_recovers(&h);
}

#[test]
fn defect_reaching_a_track_end_is_refused() {
    let h = configured(
        &[("mudPumping.start", 0.0), ("mudPumping.length", 60.48)],
        WHEEL_LOAD,
    );
    assert_eq!(exit_init(&h), fmi2Error);
    let text = error_text(&h);
    assert!(
        text.contains("mudPumping.start") && text.contains("mudPumping.residual = 0"),
        "{text}"
    );
    assert_recovers(&h);
}

#[test]
fn defect_with_almost_no_support_left_is_reported() {
    let h = configured(
        &[
            ("mudPumping.start", 0.0),
            ("mudPumping.length", 60.48),
            ("mudPumping.residual", 1e-6),
        ],
        WHEEL_LOAD,
    );
    assert_eq!(exit_init(&h), fmi2Error);
    // Refused before the build: the base cannot rest on so little support
    // and the zone reaches the track ends.
    let text = error_text(&h);
    assert!(
        text.contains("mudPumping.start") && text.contains("bending length"),
        "{text}"
    );
    assert_recovers(&h);
}
