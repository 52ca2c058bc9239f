//! The track through its FMI 3.0 functions: the same run as through FMI
//! 2.0 bit for bit (one model, one variable table, two interfaces), states
//! that cross between the versions, and FMI 3.0's own arguments refused
//! with messages that name them.

use std::ffi::{c_char, c_int, c_void, CStr};
use std::ptr;
use std::sync::Mutex;

mod support;

use fmi2::types::fmi2Status::fmi2OK;
use fmi3::types::fmi3Status::{fmi3Error, fmi3OK};
use fmi3::types::{fmi3Instance, fmi3Status};
use support::{guid, vr, Host};
use track_fmu::exports::*;

mod v3 {
    #![allow(non_snake_case, clippy::missing_safety_doc)]
    fmi3::fmi3_functions!(track_fmu::TrackFmu);
}

/// The short track of tests/fmi2_stepping.rs, one wheel loaded.
const SETUP: [(&str, f64); 5] = [
    ("track.length", 60.48),
    ("mudPumping.start", 27.72),
    ("monitor.x", 32.76),
    ("wheel[1].x", 20.0),
    ("wheel[1].F", 68_700.0),
];
const H: f64 = 1e-3;
const SPEED: f64 = 69.4;

#[derive(Default)]
struct Log(Mutex<Vec<(c_int, String)>>);

/// FMI 3.0's logger: status, category, message.
unsafe extern "C" fn record(
    env: *mut c_void,
    status: c_int,
    _category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: `env` is the `Log` of a live `Host3`; the message is
    // NUL-terminated for the duration of the call.
    let (log, text) = unsafe { (&*(env as *const Log), CStr::from_ptr(message)) };
    if let Ok(mut m) = log.0.lock() {
        m.push((status, text.to_string_lossy().into_owned()));
    }
}

struct Host3 {
    log: Box<Log>,
    c: fmi3Instance,
}

impl Host3 {
    fn instantiate(token: &CStr, event_mode: bool) -> Self {
        let log = Box::<Log>::default();
        let env = (&*log as *const Log) as *mut c_void;
        // SAFETY: valid strings and a logger that outlives the instance.
        let c = unsafe {
            v3::fmi3InstantiateCoSimulation(
                c"test3".as_ptr(),
                token.as_ptr(),
                c"/tmp/track res/".as_ptr(),
                0,
                1,
                u8::from(event_mode),
                0,
                ptr::null(),
                0,
                env,
                Some(record),
                None,
            )
        };
        Host3 { log, c }
    }

    fn new() -> Self {
        let h = Self::instantiate(&guid(), false);
        assert!(!h.c.is_null(), "{:?}", h.messages());
        h
    }

    fn messages(&self) -> Vec<(c_int, String)> {
        self.log.0.lock().unwrap().clone()
    }

    fn logged_error(&self, needles: &[&str]) -> bool {
        self.messages()
            .iter()
            .any(|(s, m)| *s == fmi3Error as c_int && needles.iter().all(|n| m.contains(n)))
    }

    fn set(&self, name: &str, value: f64) -> fmi3Status {
        // SAFETY: one reference and one value.
        unsafe { v3::fmi3SetFloat64(self.c, [vr(name)].as_ptr(), 1, &value, 1) }
    }

    fn initialized() -> Self {
        let h = Self::new();
        // SAFETY: a live instance.
        assert_eq!(
            unsafe { v3::fmi3EnterInitializationMode(h.c, 0, 0.0, 0.0, 0, 0.0) },
            fmi3OK
        );
        for (name, value) in SETUP {
            assert_eq!(h.set(name, value), fmi3OK, "{name}");
        }
        // SAFETY: a live instance.
        assert_eq!(
            unsafe { v3::fmi3ExitInitializationMode(h.c) },
            fmi3OK,
            "{:?}",
            h.messages()
        );
        h
    }

    /// One step of `H` from `t`; returns lastSuccessfulTime.
    fn step(&self, t: f64) -> f64 {
        let (mut event, mut terminate, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        // SAFETY: a live instance and four writable values.
        let s = unsafe {
            v3::fmi3DoStep(
                self.c,
                t,
                H,
                0,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        assert_eq!(s, fmi3OK, "{:?}", self.messages());
        assert_eq!((event, terminate, early), (0, 0, 0));
        last
    }

    fn outputs(&self) -> Vec<f64> {
        let refs = output_refs();
        let mut values = vec![f64::NAN; refs.len()];
        // SAFETY: refs and values are live and refs.len() long.
        let s = unsafe {
            v3::fmi3GetFloat64(
                self.c,
                refs.as_ptr(),
                refs.len(),
                values.as_mut_ptr(),
                values.len(),
            )
        };
        assert_eq!(s, fmi3OK, "{:?}", self.messages());
        values
    }
}

impl Drop for Host3 {
    fn drop(&mut self) {
        // SAFETY: the instance (or NULL) of this host, freed once.
        unsafe { v3::fmi3FreeInstance(self.c) };
    }
}

/// Every Real output but the compliances, which describe the next step.
fn output_refs() -> Vec<u32> {
    track_fmu::variables::table(track_fmu::WHEELS)
        .variables
        .iter()
        .filter(|v| v.causality == fmi2::variables::Causality::Output)
        .filter(|v| !matches!(v.binding, track_fmu::Binding::Compliance(..)))
        .map(|v| v.vr)
        .collect()
}

fn initialized_fmi2() -> Host {
    let h = Host::new();
    h.enter_init();
    for (name, value) in SETUP {
        assert_eq!(h.set_real(name, value), fmi2OK, "{name}");
    }
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2OK);
    h
}

fn wheel_at(k: usize) -> f64 {
    20.0 + SPEED * H * k as f64
}

#[test]
fn the_same_run_as_through_fmi2_bit_for_bit() {
    let (two, three) = (initialized_fmi2(), Host3::initialized());
    assert_eq!(two.outputs(), three.outputs(), "static state");
    for k in 0..30 {
        let t = k as f64 * H;
        let x = wheel_at(k + 1);
        assert_eq!(two.set_real("wheel[1].x", x), fmi2OK);
        assert_eq!(three.set("wheel[1].x", x), fmi3OK);
        // SAFETY: a live instance.
        assert_eq!(unsafe { fmi2DoStep(two.c, t, H, 0) }, fmi2OK);
        let last = three.step(t);
        assert_eq!(last, t + H);
        assert_eq!(two.outputs(), three.outputs(), "step {k}");
    }
    let mut time = f64::NAN;
    // SAFETY: one reference and one value.
    let s = unsafe { v3::fmi3GetFloat64(three.c, [fmi3::TIME_VR].as_ptr(), 1, &mut time, 1) };
    assert_eq!((s, time), (fmi3OK, 29.0 * H + H));
}

#[test]
fn a_state_saved_through_fmi2_continues_through_fmi3() {
    let two = initialized_fmi2();
    for k in 0..5 {
        assert_eq!(two.set_real("wheel[1].x", wheel_at(k + 1)), fmi2OK);
        // SAFETY: a live instance.
        assert_eq!(unsafe { fmi2DoStep(two.c, k as f64 * H, H, 0) }, fmi2OK);
    }
    let mut state = ptr::null_mut();
    let mut size = 0;
    // SAFETY: a live instance and writable slots.
    unsafe {
        assert_eq!(fmi2GetFMUstate(two.c, &mut state), fmi2OK);
        assert_eq!(fmi2SerializedFMUstateSize(two.c, state, &mut size), fmi2OK);
    }
    let mut bytes = vec![0 as c_char; size];
    // SAFETY: a buffer of `size` bytes.
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(two.c, state, bytes.as_mut_ptr(), size) },
        fmi2OK
    );

    let three = Host3::new();
    let mut restored = ptr::null_mut();
    // SAFETY: the bytes of a state of this FMU, and a NULL slot.
    unsafe {
        assert_eq!(
            v3::fmi3DeserializeFMUState(three.c, bytes.as_ptr().cast(), size, &mut restored),
            fmi3OK
        );
        assert_eq!(
            v3::fmi3SetFMUState(three.c, restored),
            fmi3OK,
            "{:?}",
            three.messages()
        );
        assert_eq!(v3::fmi3FreeFMUState(three.c, &mut restored), fmi3OK);
        assert_eq!(fmi2FreeFMUstate(two.c, &mut state), fmi2OK);
    }
    for k in 5..10 {
        let t = k as f64 * H;
        assert_eq!(two.set_real("wheel[1].x", wheel_at(k + 1)), fmi2OK);
        assert_eq!(three.set("wheel[1].x", wheel_at(k + 1)), fmi3OK);
        // SAFETY: a live instance.
        assert_eq!(unsafe { fmi2DoStep(two.c, t, H, 0) }, fmi2OK);
        three.step(t);
        assert_eq!(two.outputs(), three.outputs(), "step {k}");
    }
}

#[test]
fn instantiation_refuses_a_wrong_token_and_event_mode() {
    let wrong = Host3::instantiate(c"{00000000-0000-0000-0000-000000000000}", false);
    assert!(wrong.c.is_null());
    assert!(
        wrong.logged_error(&["instantiationToken", "does not match"]),
        "{:?}",
        wrong.messages()
    );
    let events = Host3::instantiate(&guid(), true);
    assert!(events.c.is_null());
    assert!(
        events.logged_error(&["eventModeUsed", "hasEventMode = false"]),
        "{:?}",
        events.messages()
    );
}

#[test]
fn fmi3_arguments_are_checked_by_name() {
    let h = Host3::initialized();
    let r = [vr("wheel[1].x")];
    let mut v = [0.0; 2];
    // SAFETY: the arrays hold at least the announced elements.
    let s = unsafe { v3::fmi3GetFloat64(h.c, r.as_ptr(), 1, v.as_mut_ptr(), 2) };
    assert_eq!(s, fmi3Error);
    assert!(
        h.logged_error(&["fmi3GetFloat64", "nValues = 2", "names 1 values"]),
        "{:?}",
        h.messages()
    );
    // SAFETY: one reference and one value.
    let s = unsafe { v3::fmi3SetFloat64(h.c, [fmi3::TIME_VR].as_ptr(), 1, &1.0, 1) };
    assert_eq!(s, fmi3Error);
    assert!(h.logged_error(&["fmi3SetFloat64", "time is the independent variable"]));
    // SAFETY: a live instance.
    assert_eq!(unsafe { v3::fmi3EnterEventMode(h.c) }, fmi3Error);
    assert!(h.logged_error(&["fmi3EnterEventMode", "hasEventMode = false"]));
    // SAFETY: a live instance.
    assert_eq!(unsafe { v3::fmi3EnterStepMode(h.c) }, fmi3Error);
    assert!(h.logged_error(&["fmi3EnterStepMode", "illegal call sequence"]));
    let mut f = 0.0f32;
    // SAFETY: one reference and one value; then none.
    unsafe {
        assert_eq!(v3::fmi3GetFloat32(h.c, r.as_ptr(), 1, &mut f, 1), fmi3Error);
        assert_eq!(
            v3::fmi3GetFloat32(h.c, ptr::null(), 0, ptr::null_mut(), 0),
            fmi3OK
        );
    }
    assert!(h.logged_error(&["fmi3GetFloat32", "unknown Float32 value reference"]));
    // The refusals left the instance stepping.
    h.step(0.0);
}

#[test]
fn booleans_cross_as_bytes() {
    let h = Host3::new();
    let r = [vr("contact.unilateral"), vr("irregularity.enabled")];
    let mut read = [7u8; 2];
    // SAFETY: a live instance; two references, two values.
    unsafe {
        assert_eq!(
            v3::fmi3EnterInitializationMode(h.c, 0, 0.0, 0.0, 0, 0.0),
            fmi3OK
        );
        assert_eq!(
            v3::fmi3SetBoolean(h.c, r.as_ptr(), 2, [2u8, 0].as_ptr(), 2),
            fmi3OK
        );
        assert_eq!(
            v3::fmi3GetBoolean(h.c, r.as_ptr(), 2, read.as_mut_ptr(), 2),
            fmi3OK
        );
    }
    assert_eq!(read, [1, 0]);
    let seed = [vr("irregularity.seed")];
    let mut n = 0;
    // SAFETY: one reference and one value.
    unsafe {
        assert_eq!(v3::fmi3SetInt32(h.c, seed.as_ptr(), 1, &42, 1), fmi3OK);
        assert_eq!(v3::fmi3GetInt32(h.c, seed.as_ptr(), 1, &mut n, 1), fmi3OK);
    }
    assert_eq!(n, 42);
}

fn array_vr(name: &str) -> u32 {
    let table = track_fmu::variables::table(track_fmu::WHEELS);
    let a = table.arrays.iter().find(|a| a.name == name);
    a.unwrap_or_else(|| panic!("no array {name}")).vr
}

#[test]
fn an_array_reads_and_writes_its_scalars() {
    let h = Host3::initialized();
    let n = track_fmu::WHEELS;
    let mut xs = vec![f64::NAN; n];
    // SAFETY: one reference holding n values, twice.
    let s = unsafe {
        v3::fmi3GetFloat64(h.c, [array_vr("wheels.x")].as_ptr(), 1, xs.as_mut_ptr(), n);
        xs.iter_mut().for_each(|x| *x += SPEED * H);
        v3::fmi3SetFloat64(h.c, [array_vr("wheels.x")].as_ptr(), 1, xs.as_ptr(), n)
    };
    assert_eq!(s, fmi3OK, "{:?}", h.messages());
    h.step(0.0);
    let scalars: Vec<u32> = (1..=n).map(|i| vr(&format!("wheel[{i}].z"))).collect();
    let mut one_by_one = vec![f64::NAN; n];
    let mut as_array = vec![f64::NAN; n + 1];
    let refs = [vr("monitor.rail.z"), array_vr("wheels.z")];
    // SAFETY: the arrays hold the announced elements.
    unsafe {
        let s = v3::fmi3GetFloat64(h.c, scalars.as_ptr(), n, one_by_one.as_mut_ptr(), n);
        assert_eq!(s, fmi3OK);
        let s = v3::fmi3GetFloat64(h.c, refs.as_ptr(), 2, as_array.as_mut_ptr(), n + 1);
        assert_eq!(s, fmi3OK);
    }
    assert_eq!(as_array[1..], one_by_one[..]);
    // Wheel 1 alone is loaded and deflects the rail downward.
    assert!(one_by_one[0] > 5e-4, "{one_by_one:?}");
    let mut positions = vec![f64::NAN; n];
    let x_refs: Vec<u32> = (1..=n).map(|i| vr(&format!("wheel[{i}].x"))).collect();
    // SAFETY: n references and n values.
    unsafe { v3::fmi3GetFloat64(h.c, x_refs.as_ptr(), n, positions.as_mut_ptr(), n) };
    assert_eq!(positions, xs);
    // An array counts as its elements in nValues.
    // SAFETY: one reference, at most n values read.
    let s = unsafe {
        v3::fmi3GetFloat64(
            h.c,
            [array_vr("wheels.z")].as_ptr(),
            1,
            as_array.as_mut_ptr(),
            1,
        )
    };
    assert_eq!(s, fmi3Error);
    assert!(
        h.logged_error(&["nValues = 1", &format!("names {n} values")]),
        "{:?}",
        h.messages()
    );
    // SAFETY: one reference and one value.
    let s = unsafe { v3::fmi3GetInt32(h.c, [array_vr("wheels.z")].as_ptr(), 1, &mut 0, 1) };
    assert_eq!(s, fmi3Error);
    assert!(h.logged_error(&["wheels.z", "is not a Int32 array"]));
}
