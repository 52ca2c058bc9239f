//! Bodies of the two fuzz targets, shared by the cargo-fuzz crate in
//! `fuzz/` (coverage-guided, nightly) and by `tests/fuzz_corpus.rs`
//! (a seeded random corpus on stable, in every test run).
//!
//! Both drive the track FMU through its C functions and check what must
//! hold for any input: no panic (libFuzzer aborts on one, even one the
//! panic boundary would catch), never fmi2Fatal, and outputs that are
//! finite whenever a step reports fmi2OK.

#![allow(dead_code)]

use std::ptr;
use std::sync::OnceLock;

use fmi2::policy::{StepPolicy, MAX_SUBSTEPS_NAME};
use fmi2::types::fmi2Status::{fmi2Error, fmi2Fatal, fmi2OK, fmi2Warning};
use fmi2::types::*;
use fmi2::variables::{Causality, VariableTable};
use track_fmu::exports::*;
use track_fmu::parameter_names::public;
use track_fmu::variables::{table as track_table, Binding, WHEELS};
use track_subgrade::params::{
    MudPumping, TrackParams, BOOLEAN_PARAMETERS, INTEGER_PARAMETERS, REAL_PARAMETERS,
};

/// The shortest valid track, so that one case costs about a millisecond;
/// wheel 1 stands loaded on the first slab.
const TINY_TRACK: [(&str, f64); 6] = [
    ("track.length", 10.08),
    // The longest layer the tiny track takes: a quarter of it.
    ("boundary.absorbingLength", 2.52),
    ("mudPumping.start", 5.0),
    ("monitor.x", 2.52),
    ("wheel[1].x", 3.0),
    ("wheel[1].F", 68_700.0),
];
/// Parameter sets whose mesh is larger than this are checked by
/// validation only, not built: a fuzzer must stay at many cases a second.
const MAX_BUILT_DOFS: f64 = 20_000.0;
const STEP: f64 = 1e-4;

/// One instance without a logger (a host may pass none); freed on drop.
struct Instance(fmi2Component);

impl Instance {
    fn new() -> Self {
        let callbacks = fmi2CallbackFunctions::silent();
        let guid = std::ffi::CString::new(table().guid()).unwrap();
        // SAFETY: valid NUL-terminated strings and a callback struct that
        // outlive the call (the FMU copies the struct).
        let c = unsafe {
            fmi2Instantiate(
                c"fuzz".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                ptr::null(),
                &callbacks,
                fmi2False,
                fmi2False,
            )
        };
        assert!(!c.is_null(), "instantiation failed");
        Self(c)
    }

    fn checked(status: fmi2Status) -> fmi2Status {
        assert_ne!(status, fmi2Fatal, "fmi2Fatal: the instance became unusable");
        status
    }

    fn enter_init(&self) {
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.0, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(self.0), fmi2OK);
        }
    }

    fn set_real(&self, vr: u32, value: f64) -> fmi2Status {
        // SAFETY: one value reference and one value.
        Self::checked(unsafe { fmi2SetReal(self.0, &vr, 1, &value) })
    }

    fn set_integer(&self, vr: u32, value: i32) -> fmi2Status {
        // SAFETY: one value reference and one value.
        Self::checked(unsafe { fmi2SetInteger(self.0, &vr, 1, &value) })
    }

    fn set_boolean(&self, vr: u32, value: bool) -> fmi2Status {
        let value = fmi2Boolean::from(value);
        // SAFETY: one value reference and one value.
        Self::checked(unsafe { fmi2SetBoolean(self.0, &vr, 1, &value) })
    }

    fn exit_init(&self) -> fmi2Status {
        // SAFETY: a live instance.
        Self::checked(unsafe { fmi2ExitInitializationMode(self.0) })
    }

    fn do_step(&self, t: f64) -> fmi2Status {
        // SAFETY: a live instance.
        Self::checked(unsafe { fmi2DoStep(self.0, t, STEP, fmi2True) })
    }

    fn time(&self) -> f64 {
        let mut t = f64::NAN;
        // SAFETY: one writable value.
        unsafe { fmi2GetRealStatus(self.0, fmi2LastSuccessfulTime, &mut t) };
        t
    }

    /// Every output, with the status of the read.
    fn outputs(&self) -> (fmi2Status, Vec<f64>) {
        let refs: Vec<u32> = table()
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| v.vr)
            .collect();
        let mut values = vec![f64::NAN; refs.len()];
        // SAFETY: matching lengths.
        let s = unsafe { fmi2GetReal(self.0, refs.as_ptr(), refs.len(), values.as_mut_ptr()) };
        (Self::checked(s), values)
    }

    /// Every output; asserts that the read succeeds and each is finite.
    fn assert_outputs_finite(&self) {
        let (status, values) = self.outputs();
        assert_eq!(status, fmi2OK);
        assert!(
            values.iter().all(|v| v.is_finite()),
            "non-finite output: {values:?}"
        );
    }

    fn serialize(&self) -> Vec<u8> {
        let mut state: fmi2FMUstate = ptr::null_mut();
        let mut size = 0;
        // SAFETY: a live instance and writable slots; the buffer has `size` bytes.
        unsafe {
            assert_eq!(fmi2GetFMUstate(self.0, &mut state), fmi2OK);
            assert_eq!(fmi2SerializedFMUstateSize(self.0, state, &mut size), fmi2OK);
            let mut bytes = vec![0 as fmi2Byte; size];
            assert_eq!(
                fmi2SerializeFMUstate(self.0, state, bytes.as_mut_ptr(), size),
                fmi2OK
            );
            assert_eq!(fmi2FreeFMUstate(self.0, &mut state), fmi2OK);
            bytes.into_iter().map(|b| b as u8).collect()
        }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { fmi2FreeInstance(self.0) };
    }
}

fn table() -> &'static VariableTable<Binding> {
    static TABLE: OnceLock<VariableTable<Binding>> = OnceLock::new();
    TABLE.get_or_init(|| track_table(WHEELS))
}

fn vr(name: &str) -> u32 {
    table()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

fn tiny_track(instance: &Instance) {
    for (name, value) in TINY_TRACK {
        assert_eq!(instance.set_real(vr(name), value), fmi2OK);
    }
}

/// Valid serialized states of the tiny track, as mutation bases: in
/// initialization mode and after two steps.
fn valid_states() -> &'static [Vec<u8>; 2] {
    static STATES: OnceLock<[Vec<u8>; 2]> = OnceLock::new();
    STATES.get_or_init(|| {
        let i = Instance::new();
        i.enter_init();
        tiny_track(&i);
        let in_init = i.serialize();
        assert_eq!(i.exit_init(), fmi2OK);
        assert_eq!(i.do_step(0.0), fmi2OK);
        assert_eq!(i.do_step(STEP), fmi2OK);
        [in_init, i.serialize()]
    })
}

/// FNV-1a-64, the state's checksum: recomputed so that mutations reach
/// the parser behind the checksum.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The bytes to deserialize. `data[0]` picks the mode: bit 0 raw bytes
/// (the rest of `data`) or a mutated valid state; bit 1 which valid state;
/// bit 2 re-seal the checksum; bit 3 truncate to `data[1]`/255 of the
/// length. Mutations are 3-byte records: position (u16, scaled to the
/// length) and the new byte.
pub fn state_bytes(data: &[u8]) -> Vec<u8> {
    let Some((&mode, rest)) = data.split_first() else {
        return Vec::new();
    };
    if mode & 1 == 1 {
        return rest.to_vec();
    }
    let mut bytes = valid_states()[usize::from(mode >> 1 & 1)].clone();
    for edit in rest.chunks_exact(3) {
        let at = usize::from(u16::from_le_bytes([edit[0], edit[1]])) * bytes.len() / 65_536;
        bytes[at] = edit[2];
    }
    if mode & 4 != 0 {
        let n = bytes.len() - 8;
        let sum = fnv1a(&bytes[..n]);
        bytes[n..].copy_from_slice(&sum.to_le_bytes());
    }
    if mode & 8 != 0 {
        let keep = bytes.len() * usize::from(rest.first().copied().unwrap_or(0)) / 255;
        bytes.truncate(keep);
    }
    bytes
}

/// fmi2DeSerializeFMUstate on arbitrary or mutated bytes; a state that is
/// accepted must also set and step (or fail the step with fmi2Error).
/// Returns whether the bytes were accepted.
pub fn deserialize_state(data: &[u8]) -> bool {
    let bytes: Vec<fmi2Byte> = state_bytes(data)
        .into_iter()
        .map(|b| b as fmi2Byte)
        .collect();
    let i = Instance::new();
    let mut state: fmi2FMUstate = ptr::null_mut();
    // SAFETY: `bytes.len()` readable bytes and a writable slot.
    let status = Instance::checked(unsafe {
        fmi2DeSerializeFMUstate(i.0, bytes.as_ptr(), bytes.len(), &mut state)
    });
    if status != fmi2OK {
        assert_eq!(status, fmi2Error);
        assert!(state.is_null(), "a rejected state must not be handed out");
        return false;
    }
    // SAFETY: a state this instance made.
    let set = Instance::checked(unsafe { fmi2SetFMUstate(i.0, state) });
    // SAFETY: freed once.
    assert_eq!(unsafe { fmi2FreeFMUstate(i.0, &mut state) }, fmi2OK);
    if set == fmi2OK && i.do_step(i.time()) == fmi2OK {
        i.assert_outputs_finite();
    }
    true
}

/// A parameter set on the tiny track: `data` is a list of 10-byte records,
/// (table, index, 8 value bytes). A Real value is either the raw f64 or
/// the default scaled by 2^(k/4) for a signed byte k, so that both garbage
/// and plausible values are tried. The FMU must accept exactly what
/// `TrackParams::validate` accepts (or fail the static solve with
/// fmi2Error), and step with finite outputs once built. Returns whether the
/// set was built.
pub fn parameter_set(data: &[u8]) -> bool {
    let i = Instance::new();
    i.enter_init();
    tiny_track(&i);
    let mut params = TrackParams {
        track_length: 10.08,
        absorbing_length: 2.52,
        mud_pumping: MudPumping {
            start: 5.0,
            ..TrackParams::default().mud_pumping
        },
        monitor_x: 2.52,
        ..TrackParams::default()
    };
    let mut policy = StepPolicy::default();
    for record in data.chunks_exact(10) {
        let bits: [u8; 8] = record[2..].try_into().unwrap();
        let index = usize::from(record[1]);
        match record[0] % 3 {
            0 => {
                let p = &REAL_PARAMETERS[index % REAL_PARAMETERS.len()];
                let value = if bits[0] & 1 == 0 {
                    f64::from_le_bytes(bits)
                } else {
                    (p.get)(&params) * 2f64.powf(f64::from(bits[1] as i8) / 4.0)
                };
                if i.set_real(vr(public(p.key).0), value) == fmi2OK {
                    (p.set)(&mut params, value);
                }
            }
            1 => {
                let value = if bits[0] & 1 == 0 {
                    i32::from_le_bytes(bits[..4].try_into().unwrap())
                } else {
                    i32::from(bits[1] as i8)
                };
                // The FMU's Integer parameters: the track's, then solver.maxSubsteps.
                match INTEGER_PARAMETERS.get(index % (INTEGER_PARAMETERS.len() + 1)) {
                    Some(p) => {
                        if i.set_integer(vr(public(p.key).0), value) == fmi2OK {
                            (p.set)(&mut params, value);
                        }
                    }
                    None => {
                        if i.set_integer(vr(MAX_SUBSTEPS_NAME), value) == fmi2OK {
                            policy.max_substeps = value;
                        }
                    }
                }
            }
            _ => {
                let p = &BOOLEAN_PARAMETERS[index % BOOLEAN_PARAMETERS.len()];
                let value = bits[0] & 1 == 1;
                assert_eq!(i.set_boolean(vr(public(p.key).0), value), fmi2OK);
                (p.set)(&mut params, value);
            }
        }
    }
    // A line on a moving window is checked as a line (its length may pass
    // the longest whole track).
    let checked = if params.window_enabled {
        params.validate_as_line()
    } else {
        params.validate()
    };
    let valid = checked.is_ok() && policy.validate().is_ok();
    if valid && params.estimated_dofs() > MAX_BUILT_DOFS {
        return false;
    }
    // In initialization mode the outputs are the static state of the set so
    // far, or their last values with a warning while it cannot be built.
    let (status, values) = i.outputs();
    assert!(status == fmi2OK || status == fmi2Warning, "{status:?}");
    assert!(
        values.iter().all(|v| v.is_finite()),
        "non-finite output: {values:?}"
    );
    let status = i.exit_init();
    if !valid {
        assert_eq!(
            status, fmi2Error,
            "accepted a set that validation rejects: {params:?}"
        );
        return false;
    }
    if status != fmi2OK {
        return false;
    }
    i.assert_outputs_finite();
    if i.do_step(0.0) == fmi2OK {
        i.assert_outputs_finite();
    }
    true
}
