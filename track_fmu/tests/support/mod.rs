//! Test host: instantiates the FMU through its C functions with a C logger
//! (tests/support/logger.c) that formats messages like a real importer and
//! records them here.

#![allow(dead_code)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr;
use std::sync::{Mutex, OnceLock};

use fmi2::state_machine::{State, ALL_CALLS};
use fmi2::types::*;
use fmi2::variables::VariableTable;
use track_fmu::exports::*;
use track_fmu::variables::WHEELS;
use track_fmu::Binding;

extern "C" {
    fn fmi2_test_logger(
        env: fmi2ComponentEnvironment,
        instance: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        format: fmi2String,
        ...
    );
}

/// One logged message.
#[derive(Debug, Clone)]
pub struct Message {
    pub status: c_int,
    pub category: String,
    pub text: String,
}

/// Messages of one host; `env` of the callbacks points here.
#[derive(Default)]
pub struct Log(Mutex<Vec<Message>>);

/// Called by the C logger with the formatted message.
///
/// # Safety
/// `env` is the `Log` of a live `Host`; the strings are NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fmi2_test_log_sink(
    env: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let log = &*(env as *const Log);
    let text = |p: *const c_char| CStr::from_ptr(p).to_string_lossy().into_owned();
    if let Ok(mut m) = log.0.lock() {
        m.push(Message {
            status,
            category: text(category),
            text: text(message),
        });
    }
}

/// A host holding one instance.
pub struct Host {
    pub log: Box<Log>,
    pub callbacks: Box<fmi2CallbackFunctions>,
    pub c: fmi2Component,
}

/// The track's variable table, built once: building it formats every
/// name, which costs more than a track step.
pub fn table() -> &'static VariableTable<Binding> {
    static TABLE: OnceLock<VariableTable<Binding>> = OnceLock::new();
    TABLE.get_or_init(|| track_fmu::variables::table(WHEELS))
}

pub fn guid() -> CString {
    CString::new(table().guid()).unwrap()
}

pub fn vr(name: &str) -> fmi2ValueReference {
    table()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

impl Host {
    /// Callbacks with the recording logger, no instance yet.
    pub fn callbacks_only() -> Self {
        let log = Box::<Log>::default();
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(fmi2_test_logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: (&*log as *const Log) as *mut c_void,
        });
        Host {
            log,
            callbacks,
            c: ptr::null_mut(),
        }
    }

    /// A Co-Simulation instance with the right GUID and logging on.
    pub fn new() -> Self {
        let mut h = Self::callbacks_only();
        h.c = h.instantiate(
            "test",
            fmi2CoSimulation,
            &guid(),
            c"file:///tmp/track%20res",
        );
        assert!(!h.c.is_null(), "instantiate failed: {:?}", h.messages());
        h
    }

    pub fn instantiate(&self, name: &str, kind: c_int, guid: &CStr, res: &CStr) -> fmi2Component {
        let name = CString::new(name).unwrap();
        unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                kind,
                guid.as_ptr(),
                res.as_ptr(),
                &*self.callbacks,
                fmi2False,
                fmi2True,
            )
        }
    }

    pub fn messages(&self) -> Vec<Message> {
        self.log.0.lock().unwrap().clone()
    }

    pub fn clear(&self) {
        self.log.0.lock().unwrap().clear();
    }

    /// Whether an error message containing every needle was logged.
    pub fn logged_error(&self, needles: &[&str]) -> bool {
        self.messages().iter().any(|m| {
            m.status == fmi2Status::fmi2Error as c_int
                && m.category == "logStatusError"
                && needles.iter().all(|n| m.text.contains(n))
        })
    }

    pub fn set_real(&self, name: &str, value: f64) -> fmi2Status {
        let r = [vr(name)];
        unsafe { fmi2SetReal(self.c, r.as_ptr(), 1, &value) }
    }

    pub fn get_real(&self, name: &str) -> f64 {
        let r = [vr(name)];
        let mut v = f64::NAN;
        let s = unsafe { fmi2GetReal(self.c, r.as_ptr(), 1, &mut v) };
        assert_eq!(s, fmi2Status::fmi2OK, "{name}: {:?}", self.messages());
        v
    }

    pub fn enter_init(&self) {
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0),
                fmi2Status::fmi2OK
            );
            assert_eq!(fmi2EnterInitializationMode(self.c), fmi2Status::fmi2OK);
        }
    }

    /// Puts the instance into the error state with an invalid parameter.
    pub fn fail_initialization(&self) {
        self.enter_init();
        assert_eq!(self.set_real("fastener.k", -1.0), fmi2Status::fmi2OK);
        assert_eq!(
            unsafe { fmi2ExitInitializationMode(self.c) },
            fmi2Status::fmi2Error
        );
    }

    /// Every real output of the track's response, in table order: all but
    /// `wheel[i].compliance[j]`, which describes the next step and depends
    /// on the size of the last (tests/compliance_outputs.rs checks those).
    pub fn outputs(&self) -> Vec<f64> {
        let values = self.try_outputs();
        assert!(values.is_some(), "{:?}", self.messages());
        values.unwrap_or_default()
    }

    /// [`Host::outputs`], or `None` where fmi2GetReal does not return fmi2OK.
    pub fn try_outputs(&self) -> Option<Vec<f64>> {
        let t = table();
        let refs: Vec<u32> = t
            .variables
            .iter()
            .filter(|v| v.causality == fmi2::variables::Causality::Output)
            .filter(|v| !matches!(v.binding, track_fmu::Binding::Compliance(..)))
            .map(|v| v.vr)
            .collect();
        let mut values = vec![f64::NAN; refs.len()];
        // SAFETY: refs and values are live and refs.len() long.
        let s = unsafe { fmi2GetReal(self.c, refs.as_ptr(), refs.len(), values.as_mut_ptr()) };
        (s == fmi2Status::fmi2OK).then_some(values)
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// Calls the function `name` on `c` with harmless, valid arguments.
pub fn invoke(name: &str, c: fmi2Component) -> fmi2Status {
    let r = [100u32];
    let mut real = [0.0f64];
    let mut int = [0i32];
    let mut string: [fmi2String; 1] = [ptr::null()];
    let order = [1i32];
    let mut state: fmi2FMUstate = ptr::null_mut();
    let mut size = 0usize;
    let mut bytes = [0 as fmi2Byte; 8];
    let mut status = fmi2Status::fmi2OK;
    unsafe {
        match name {
            "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, fmi2True, 0, ptr::null()),
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2Terminate(c),
            "fmi2Reset" => fmi2Reset(c),
            "fmi2GetReal" => fmi2GetReal(c, r.as_ptr(), 1, real.as_mut_ptr()),
            "fmi2GetInteger" => fmi2GetInteger(c, r.as_ptr(), 0, int.as_mut_ptr()),
            "fmi2GetBoolean" => fmi2GetBoolean(c, r.as_ptr(), 0, int.as_mut_ptr()),
            "fmi2GetString" => fmi2GetString(c, r.as_ptr(), 0, string.as_mut_ptr()),
            "fmi2SetReal" => fmi2SetReal(c, r.as_ptr(), 1, real.as_ptr()),
            "fmi2SetInteger" => fmi2SetInteger(c, r.as_ptr(), 0, int.as_ptr()),
            "fmi2SetBoolean" => fmi2SetBoolean(c, r.as_ptr(), 0, int.as_ptr()),
            "fmi2SetString" => fmi2SetString(c, r.as_ptr(), 0, string.as_ptr()),
            "fmi2GetFMUstate" => fmi2GetFMUstate(c, &mut state),
            "fmi2SetFMUstate" => fmi2SetFMUstate(c, state),
            "fmi2FreeFMUstate" => fmi2FreeFMUstate(c, &mut state),
            "fmi2SerializedFMUstateSize" => fmi2SerializedFMUstateSize(c, state, &mut size),
            "fmi2SerializeFMUstate" => fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), 8),
            "fmi2DeSerializeFMUstate" => fmi2DeSerializeFMUstate(c, bytes.as_ptr(), 8, &mut state),
            "fmi2GetDirectionalDerivative" => fmi2GetDirectionalDerivative(
                c,
                r.as_ptr(),
                0,
                r.as_ptr(),
                0,
                real.as_ptr(),
                real.as_mut_ptr(),
            ),
            "fmi2SetRealInputDerivatives" => {
                fmi2SetRealInputDerivatives(c, r.as_ptr(), 1, order.as_ptr(), real.as_ptr())
            }
            "fmi2GetRealOutputDerivatives" => {
                fmi2GetRealOutputDerivatives(c, r.as_ptr(), 1, order.as_ptr(), real.as_mut_ptr())
            }
            "fmi2DoStep" => fmi2DoStep(c, 0.0, 1e-3, fmi2False),
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => fmi2GetStatus(c, fmi2DoStepStatus, &mut status),
            "fmi2GetRealStatus" => fmi2GetRealStatus(c, fmi2LastSuccessfulTime, real.as_mut_ptr()),
            "fmi2GetIntegerStatus" => fmi2GetIntegerStatus(c, 0, int.as_mut_ptr()),
            "fmi2GetBooleanStatus" => fmi2GetBooleanStatus(c, fmi2Terminated, int.as_mut_ptr()),
            "fmi2GetStringStatus" => fmi2GetStringStatus(c, fmi2PendingStatus, string.as_mut_ptr()),
            other => panic!("no invocation for {other}"),
        }
    }
}

/// Every function that is illegal in `state` returns fmi2Error, logs
/// "illegal call sequence" with its name and the state.
/// Returns how many calls were checked.
pub fn check_illegal_calls(host: &Host, state: State) -> usize {
    let mut checked = 0;
    for call in ALL_CALLS.iter().filter(|c| !c.allowed_in(state)) {
        host.clear();
        let status = invoke(call.name, host.c);
        assert_eq!(status, fmi2Status::fmi2Error, "{} in {state:?}", call.name);
        assert!(
            host.logged_error(&[call.name, "illegal call sequence", state.name()]),
            "{} in {state:?}: {:?}",
            call.name,
            host.messages()
        );
        checked += 1;
    }
    checked
}
