//! TrackSubgradeContact with `window.enabled`, through its C functions:
//! wheels at a fixed height rolling at 250 km/h over 6.3 m of mud pumping
//! on a 10 080 m line get the wheel–rail forces and rail displacements of
//! the same stretch computed as a whole (a 201.6 m track), within 1 % in
//! the peaks, the moving window's tolerance for displacements
//! (docs/performance.md): the force is the Hertz spring's response to the
//! rail's displacement.

use std::ffi::CString;
use std::ptr;
use std::sync::OnceLock;

use fmi2::types::fmi2Status::{fmi2Discard, fmi2OK};
use fmi2::types::*;
use fmi2::variables::VariableTable;
use track_fmu::contact_exports::*;
use track_fmu::contact_table;
use track_fmu::Binding;

const WHEELS: usize = 4;
const DT: f64 = 1e-4;
const SPEED: f64 = 250.0 / 3.6;
const OFFSETS: [f64; WHEELS] = [0.0, 2.5, 17.5, 20.0];
/// Wheel height, m: about 0.8 mm of rail plus 0.09 mm of Hertz
/// compression under the static load on intact track.
const WHEEL_Z: f64 = 0.9e-3;

/// The contact track's variable table, built once: building it formats
/// every name, which costs more than a track step.
fn table() -> &'static VariableTable<Binding> {
    static TABLE: OnceLock<VariableTable<Binding>> = OnceLock::new();
    TABLE.get_or_init(|| contact_table(WHEELS))
}

fn vr(name: &str) -> u32 {
    table()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

struct Slave {
    c: fmi2Component,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Slave {
    fn set(&self, name: &str, value: f64) {
        let r = vr(name);
        // SAFETY: one reference and one value, both live.
        assert_eq!(
            unsafe { fmi2SetReal(self.c, &r, 1, &value) },
            fmi2OK,
            "{name}"
        );
    }

    fn get(&self, name: &str) -> f64 {
        let r = vr(name);
        let mut v = f64::NAN;
        // SAFETY: one reference and one slot, both live.
        assert_eq!(
            unsafe { fmi2GetReal(self.c, &r, 1, &mut v) },
            fmi2OK,
            "{name}"
        );
        v
    }

    fn place(&self, lead: f64) {
        for (w, offset) in OFFSETS.iter().enumerate() {
            self.set(&format!("wheel[{}].x", w + 1), lead - offset);
            self.set(&format!("wheel[{}].zWheel", w + 1), WHEEL_Z);
        }
    }

    /// A line of `length` m with 6.3 m of mud pumping centred on the
    /// monitoring section at `monitor` m, the leading wheel at `lead` m.
    fn started(length: f64, monitor: f64, window: bool, lead: f64) -> Self {
        let callbacks = Box::new(fmi2CallbackFunctions::silent());
        let name = CString::new("contact").unwrap();
        let guid = CString::new(table().guid()).unwrap();
        // SAFETY: valid strings and callbacks that outlive the instance.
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
        let s = Slave {
            c,
            _callbacks: callbacks,
        };
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(fmi2SetupExperiment(s.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(s.c), fmi2OK);
        }
        s.set("track.length", length);
        s.set("mudPumping.start", monitor - 3.15);
        s.set("mudPumping.length", 6.3);
        s.set("monitor.x", monitor);
        let r = vr("window.enabled");
        let on = fmi2Boolean::from(window);
        // SAFETY: one reference and one value, both live.
        assert_eq!(unsafe { fmi2SetBoolean(s.c, &r, 1, &on) }, fmi2OK);
        s.place(lead);
        // SAFETY: a live instance in initialization mode.
        assert_eq!(unsafe { fmi2ExitInitializationMode(s.c) }, fmi2OK);
        s
    }

    /// The instance's state as fmi2SerializeFMUstate writes it, but for
    /// the state machine's phase (stepFailed after a failed step) and the
    /// checksum of the bytes.
    fn serialized(&self) -> Vec<u8> {
        let mut state = ptr::null_mut();
        let mut size = 0;
        // SAFETY: a live instance; the state is freed before returning and
        // the buffer holds `size` bytes.
        unsafe {
            assert_eq!(fmi2GetFMUstate(self.c, &mut state), fmi2OK);
            assert_eq!(fmi2SerializedFMUstateSize(self.c, state, &mut size), fmi2OK);
            let mut bytes = vec![0 as fmi2Byte; size];
            assert_eq!(
                fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr(), size),
                fmi2OK
            );
            fmi2FreeFMUstate(self.c, &mut state);
            let bytes: Vec<u8> = bytes.iter().map(|&b| b as u8).collect();
            fmi2::serialize::without_phase_and_checksum(&bytes)
        }
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        // SAFETY: the instance is freed once, here.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// Peaks of the force and rail displacement under wheel 1 and of the rail
/// at the section, from 40 m before to 40 m past it.
fn passage(length: f64, monitor: f64, window: bool) -> [f64; 3] {
    let lead = monitor - 40.0 + OFFSETS[3];
    let s = Slave::started(length, monitor, window, lead);
    let mut peaks = [0.0f64; 3];
    for k in 0..(80.0 / SPEED / DT).round() as usize {
        let t = k as f64 * DT;
        s.place(lead + SPEED * t);
        // SAFETY: a live, initialized instance.
        assert_eq!(unsafe { fmi2DoStep(s.c, t, DT, fmi2False) }, fmi2OK);
        for (peak, name) in peaks
            .iter_mut()
            .zip(["wheel[1].F", "wheel[1].z", "monitor.rail.z"])
        {
            *peak = peak.max(s.get(name).abs());
        }
    }
    peaks
}

#[test]
fn the_contact_track_on_a_window_gives_the_forces_of_the_whole_track() {
    let whole = passage(201.6, 103.32, false);
    let moving = passage(10_080.0, 103.32 + 4939.2, true);
    for (i, name) in ["wheel[1].F", "wheel[1].z", "monitor.rail.z"]
        .iter()
        .enumerate()
    {
        let error = (moving[i] - whole[i]).abs() / whole[i];
        println!(
            "{name}: {:.6e} vs {:.6e}: {:.3} %",
            moving[i],
            whole[i],
            100.0 * error
        );
        assert!(error < 0.01, "{name} off by {error:e}");
    }
}

/// A step of one substep that fails (wheel 1 pressed 0.5 m into the rail,
/// which would move it beyond the displacement limit) returns fmi2Discard
/// and leaves the instance as it was: its saved state is the same bytes as
/// that of an instance with the same inputs that did not take the step,
/// at every step of 20 m of travel. The leading wheel starts at 65 m, 5.8
/// m before the default window (100.8 m, 30 m margins) must move, so some
/// of the failed steps moved the window first. The master then recovers
/// by setting the state it saved before the step, as FMI 2.0 has it.
#[test]
fn a_failed_step_leaves_the_instance_as_it_was() {
    let lead = 65.0;
    let failing = Slave::started(201.6, 103.32, true, lead);
    let reference = Slave::started(201.6, 103.32, true, lead);
    for k in 0..(20.0 / SPEED / DT).round() as usize {
        let t = k as f64 * DT;
        for s in [&failing, &reference] {
            s.place(lead + SPEED * t);
            s.set("wheel[1].zWheel", 0.5);
        }
        let mut saved = ptr::null_mut();
        // SAFETY: a live, initialized instance; `saved` is freed below.
        unsafe {
            assert_eq!(fmi2GetFMUstate(failing.c, &mut saved), fmi2OK);
            assert_eq!(
                fmi2DoStep(failing.c, t, DT, fmi2False),
                fmi2Discard,
                "step {k}"
            );
        }
        assert!(failing.serialized() == reference.serialized(), "step {k}");
        // SAFETY: as above.
        unsafe {
            assert_eq!(fmi2SetFMUstate(failing.c, saved), fmi2OK);
            fmi2FreeFMUstate(failing.c, &mut saved);
        }
        for s in [&failing, &reference] {
            s.place(lead + SPEED * t);
            // SAFETY: a live, initialized instance.
            assert_eq!(unsafe { fmi2DoStep(s.c, t, DT, fmi2False) }, fmi2OK);
        }
    }
}
