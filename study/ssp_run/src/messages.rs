//! The FMUs' log messages on stderr. fmu-runner hands every message an FMU
//! logs to the `log` crate's logger, with the instance name as its target;
//! without a logger installed they are dropped, and with them the reason
//! an FMU gives for a refusal.

use log::{Log, Metadata, Record};

struct Stderr;

impl Log for Stderr {
    fn enabled(&self, _: &Metadata) -> bool {
        // Every level: fmu-runner logs fmi2Discard, a refused step, at Trace.
        true
    }

    fn log(&self, record: &Record) {
        if self.enabled(record.metadata()) {
            eprintln!(
                "{} ({}): {}",
                record.target(),
                record.level(),
                record.args()
            );
        }
    }

    fn flush(&self) {}
}

static LOGGER: Stderr = Stderr;

/// Installs the logger; the first call wins, later ones change nothing.
pub fn show_on_stderr() {
    if log::set_logger(&LOGGER).is_ok() {
        log::set_max_level(log::LevelFilter::Trace);
    }
}
