//! Messages to the host through its logger callback.
//!
//! The host's logger treats its fifth argument as a printf format. Passing a
//! message there would turn every `%` in it (a unit, a value) into a format
//! directive and read garbage from the stack, so the format is always the
//! constant `"%s"` and the message travels as its argument.
//!
//! Categories (declared in the modelDescription as LogCategories):
//! `logStatusError` is always on, since failing loudly is part of the
//! contract; `logStatusWarning` is on by default; `logAll` (informational
//! messages) follows the `loggingOn` flag. fmi2SetDebugLogging switches the
//! latter two.
//!
//! FMI 3.0's logger takes the message as a plain string, with no format
//! and no instance name: a [`Sink`] says which of the two the host gave.

use std::ffi::{c_char, c_int, c_void, CString};

use super::types::{fmi2CallbackFunctions, fmi2Status};

/// FMI 3.0's `fmi3LogMessageCallback`: instance environment, status (an
/// `fmi3Status`, whose values are those of [`fmi2Status`] up to fmi2Fatal),
/// category, message.
pub type Fmi3LogMessage = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

/// Where messages go: the host's callbacks of the FMI version it loaded.
#[derive(Clone, Copy)]
pub enum Sink {
    /// FMI 2.0: the callback struct of fmi2Instantiate.
    Fmi2(fmi2CallbackFunctions),
    /// FMI 3.0: the logMessage callback of fmi3InstantiateCoSimulation
    /// (NULL: nothing is logged) and the instance environment passed back.
    Fmi3 {
        /// The host's callback.
        log: Option<Fmi3LogMessage>,
        /// Passed back unchanged.
        environment: *mut c_void,
    },
}

/// A log category.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// Errors, always logged.
    Error,
    /// Warnings.
    Warning,
    /// Informational messages.
    All,
}

/// Declared categories: name and description, in [`Category`] order.
pub const CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Errors: a call failed; the message names the variable, value and valid range",
    ),
    (
        "logStatusWarning",
        "Warnings: the call succeeded but something is doubtful",
    ),
    (
        "logAll",
        "Informational messages: initialization, model size, steps",
    ),
];

impl Category {
    fn index(self) -> usize {
        self as usize
    }

    /// The declared name of the category.
    pub fn name(self) -> &'static str {
        CATEGORIES[self.index()].0
    }

    fn from_name(name: &str) -> Option<Category> {
        [Category::Error, Category::Warning, Category::All]
            .into_iter()
            .find(|c| c.name() == name)
    }
}

/// The host's callbacks and which categories are enabled.
pub struct Logger {
    sink: Sink,
    instance_name: CString,
    enabled: [bool; 3],
}

/// Turns text into a C string, replacing interior NULs, which C cannot carry.
fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

impl Logger {
    /// A logger for `instance_name`; `logging_on` enables `logAll`.
    pub fn new(callbacks: fmi2CallbackFunctions, instance_name: &str, logging_on: bool) -> Self {
        Self::to_sink(Sink::Fmi2(callbacks), instance_name, logging_on)
    }

    /// A logger that sends to `sink`, for `instance_name`; `logging_on`
    /// enables `logAll`.
    pub fn to_sink(sink: Sink, instance_name: &str, logging_on: bool) -> Self {
        Self {
            sink,
            instance_name: c_string(instance_name),
            enabled: [true, true, logging_on],
        }
    }

    /// The instance name given at instantiation.
    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("")
    }

    /// Whether `category` is currently enabled.
    pub fn is_enabled(&self, category: Category) -> bool {
        self.enabled[category.index()]
    }

    /// fmi2SetDebugLogging: with no categories, switches warnings and
    /// informational messages; otherwise only the named ones. Returns the
    /// names that are not declared categories.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Vec<String> {
        if categories.is_empty() {
            self.enabled[Category::Warning.index()] = on;
            self.enabled[Category::All.index()] = on;
            return Vec::new();
        }
        // All or nothing, as the setters: nothing changes when one name is
        // unknown.
        let unknown: Vec<String> = categories
            .iter()
            .filter(|name| Category::from_name(name).is_none())
            .cloned()
            .collect();
        if !unknown.is_empty() {
            return unknown;
        }
        for c in categories
            .iter()
            .filter_map(|name| Category::from_name(name))
        {
            // Errors stay on: a silent failure is worse than a noisy log.
            if c != Category::Error {
                self.enabled[c.index()] = on;
            }
        }
        unknown
    }

    /// Sends `message` to the host if its category is enabled.
    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        let category = c_string(category.name());
        let message = c_string(message);
        match self.sink {
            Sink::Fmi2(callbacks) => {
                let Some(logger) = callbacks.logger else {
                    return;
                };
                // SAFETY: the host gave us this logger in fmi2Instantiate and
                // must keep it valid until fmi2FreeInstance. All string
                // arguments are valid NUL-terminated strings that outlive the
                // call, and the format "%s" consumes exactly the one string
                // argument passed after it.
                unsafe {
                    logger(
                        callbacks.componentEnvironment,
                        self.instance_name.as_ptr(),
                        status,
                        category.as_ptr(),
                        c"%s".as_ptr(),
                        message.as_ptr(),
                    );
                }
            }
            Sink::Fmi3 { log, environment } => {
                let Some(log) = log else {
                    return;
                };
                // SAFETY: the host gave us this callback in
                // fmi3InstantiateCoSimulation and must keep it valid until
                // fmi3FreeInstance; both strings are NUL-terminated and
                // outlive the call, and the status is a valid fmi3Status.
                unsafe {
                    log(
                        environment,
                        status as c_int,
                        category.as_ptr(),
                        message.as_ptr(),
                    )
                };
            }
        }
    }

    /// Logs an error.
    pub fn error(&self, message: &str) {
        self.log(fmi2Status::fmi2Error, Category::Error, message);
    }

    /// Logs a warning.
    pub fn warning(&self, message: &str) {
        self.log(fmi2Status::fmi2Warning, Category::Warning, message);
    }

    /// Logs an informational message.
    pub fn info(&self, message: &str) {
        self.log(fmi2Status::fmi2OK, Category::All, message);
    }
}
