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

use fmi2::types::fmi2Status::fmi2OK;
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
