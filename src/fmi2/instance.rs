//! The Rust side of an FMU instance, generic over its model: the state
//! machine state, the logger, the simulation clock and the checks every
//! model shares (value references, causality, variability, finite values,
//! step arguments). Methods return `Err(message)` for anything the host
//! should hear about; the exports log the message and return fmi2Error.
//!
//! Communication step `fmi2DoStep(t, h)`: n = ceil(h / solver.dt) equal
//! substeps of h / n; the model evaluates its inputs at the end of each
//! substep, u(t + tau) = u(t) + u' tau with u' the derivative set by
//! fmi2SetRealInputDerivatives (else 0). After a successful step the inputs
//! hold their end values and the derivatives are cleared, so a master that
//! sets nothing new continues without a jump.

use std::path::PathBuf;

use super::logger::Logger;
use super::model::Fmu2Model;
use super::state_machine::State;
use super::track::TrackFmu;
use super::variables::{Causality, Kind, Variable, VariableTable};

/// One FMU instance of model `M` (the track unless said otherwise).
pub struct Instance<M: Fmu2Model = TrackFmu> {
    /// State of the FMI state machine.
    pub state: State,
    /// Host logger.
    pub logger: Logger,
    /// Decoded resource directory, if the host gave a file URI.
    pub resource_dir: Option<PathBuf>,
    /// The variable table of this build.
    pub table: VariableTable<M::Binding>,
    /// Parameters, inputs, outputs and (once built) the model itself.
    pub fmu: M,
    /// Start time from fmi2SetupExperiment, s.
    pub start_time: f64,
    /// Current communication time, s.
    pub time: f64,
    /// End time of the last successful step (or the start time), s.
    pub last_successful_time: f64,
}

/// Decodes a resource location `file:///dir`, `file://localhost/dir` or
/// `file:/dir` (percent-encoded) into a path; `None` for any other scheme.
pub fn resource_path(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // An authority follows "//": only the local host is meaningful.
        let slash = after.find('/')?;
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        &after[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return None;
    }
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut k = 0;
    while k < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        if bytes[k] == b'%' && k + 2 < bytes.len() {
            if let (Some(hi), Some(lo)) = (hex(bytes[k + 1]), hex(bytes[k + 2])) {
                out.push((hi * 16 + lo) as u8);
                k += 3;
                continue;
            }
        }
        out.push(bytes[k]);
        k += 1;
    }
    String::from_utf8(out).ok().map(PathBuf::from)
}

impl<M: Fmu2Model> Instance<M> {
    /// A freshly instantiated instance with default parameters.
    pub fn new(logger: Logger, resource_dir: Option<PathBuf>) -> Self {
        let table = M::table();
        Self {
            state: State::Instantiated,
            logger,
            resource_dir,
            fmu: M::new(&table),
            table,
            start_time: 0.0,
            time: 0.0,
            last_successful_time: 0.0,
        }
    }

    /// fmi2Reset: back to the freshly instantiated state.
    pub fn reset(&mut self) {
        self.state = State::Instantiated;
        self.fmu = M::new(&self.table);
        self.start_time = 0.0;
        self.time = 0.0;
        self.last_successful_time = 0.0;
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start_time: f64) -> Result<(), String> {
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time} is not finite"));
        }
        self.start_time = start_time;
        self.time = start_time;
        self.last_successful_time = start_time;
        Ok(())
    }

    /// fmi2ExitInitializationMode: builds the model and solves its initial
    /// equilibrium under the current inputs. A failure leaves the instance
    /// in the error state.
    pub fn exit_initialization(&mut self) -> Result<(), String> {
        match self.fmu.build(self.start_time) {
            Ok(info) => {
                self.logger.info(&info);
                self.state = State::StepComplete;
                Ok(())
            }
            Err(e) => {
                self.state = State::Error;
                Err(e)
            }
        }
    }

    /// fmi2DoStep(t, h). A model failure rolls the model back to the start
    /// of the step, keeps the previous outputs readable and moves to the
    /// error state.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let tolerance = 1e-9 * t.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > tolerance {
            return Err(format!(
                "currentCommunicationPoint = {t} s differs from the current time {} s",
                self.time
            ));
        }
        if !(h > 0.0 && h.is_finite()) {
            return Err(format!("communicationStepSize = {h} s is not in (0, inf)"));
        }
        let dt = self.fmu.dt();
        // The small slack keeps h = 3 dt from becoming 4 substeps by rounding.
        let n = (h / dt - 1e-9).ceil().max(1.0);
        let max = self.fmu.max_substeps();
        if n > max as f64 {
            return Err(format!(
                "communicationStepSize = {h} s needs {n:e} substeps of solver.dt = {dt} s, more than \
                 solver.maxSubsteps = {max}; valid range (0, {}] s",
                max as f64 * dt
            ));
        }
        let n = n as u64;
        let before = self.fmu.checkpoint()?;
        let sub = h / n as f64;
        for k in 1..=n {
            if let Err(e) = self.fmu.substep(k as f64 * sub, sub) {
                let rollback = match self.fmu.rollback(&before) {
                    Ok(()) => String::new(),
                    Err(r) => format!(" (rolling back failed as well: {r})"),
                };
                self.state = State::Error;
                return Err(format!(
                    "step from t = {t} s with h = {h} s failed in substep {k} of {n}: {e}; outputs keep their values at t = {} s{rollback}",
                    self.last_successful_time
                ));
            }
        }
        self.fmu.finish_step(h);
        self.time = t + h;
        self.last_successful_time = self.time;
        Ok(())
    }

    fn lookup(&self, vr: u32, kind: Kind) -> Result<&Variable<M::Binding>, String> {
        self.table
            .find(vr, kind)
            .ok_or_else(|| format!("unknown {kind:?} value reference {vr}"))
    }

    /// Whether `vr` is an output.
    pub fn is_output(&self, vr: u32) -> bool {
        self.table
            .find(vr, Kind::Real)
            .is_some_and(|v| v.causality == Causality::Output)
    }

    /// In initialization mode, recomputes the outputs from the parameters
    /// and inputs set so far; elsewhere nothing. On failure the outputs keep
    /// their last values and the reason is returned.
    pub fn refresh_initial_outputs(&mut self) -> Result<(), String> {
        if self.state != State::InitializationMode {
            return Ok(());
        }
        self.fmu.initial_outputs()
    }

    /// Reads a Real variable.
    pub fn get_real(&self, vr: u32) -> Result<f64, String> {
        let binding = self.lookup(vr, Kind::Real)?.binding;
        self.fmu
            .get_real(binding)
            .ok_or_else(|| format!("value reference {vr} is not a Real"))
    }

    /// Reads an Integer variable.
    pub fn get_integer(&self, vr: u32) -> Result<i32, String> {
        let binding = self.lookup(vr, Kind::Integer)?.binding;
        self.fmu
            .get_integer(binding)
            .ok_or_else(|| format!("value reference {vr} is not an Integer"))
    }

    /// Reads a Boolean variable.
    pub fn get_boolean(&self, vr: u32) -> Result<bool, String> {
        let binding = self.lookup(vr, Kind::Boolean)?.binding;
        self.fmu
            .get_boolean(binding)
            .ok_or_else(|| format!("value reference {vr} is not a Boolean"))
    }

    /// Checks that `vr` of `kind` may be set now; returns its binding.
    fn settable(&self, vr: u32, kind: Kind) -> Result<M::Binding, String> {
        let v = self.lookup(vr, kind)?;
        match v.causality {
            Causality::Output => Err(format!("{} is an output and cannot be set", v.name)),
            Causality::Parameter
                if !matches!(self.state, State::Instantiated | State::InitializationMode) =>
            {
                Err(format!(
                    "parameter {} has variability fixed: set it before fmi2ExitInitializationMode",
                    v.name
                ))
            }
            _ => Ok(v.binding),
        }
    }

    /// Sets Real variables, all or none: every value is checked first.
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        let mut bindings = Vec::with_capacity(vrs.len());
        for (&vr, &value) in vrs.iter().zip(values) {
            let binding = self.settable(vr, Kind::Real)?;
            if !value.is_finite() {
                let name = &self.lookup(vr, Kind::Real)?.name;
                return Err(format!("{name} = {value} is not finite"));
            }
            bindings.push(binding);
        }
        for (binding, &value) in bindings.into_iter().zip(values) {
            self.fmu.set_real(binding, value);
        }
        Ok(())
    }

    /// Sets Integer variables, all or none. Ranges are checked when the
    /// model is built, with the other cross-parameter checks.
    pub fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), String> {
        let bindings = vrs
            .iter()
            .map(|&vr| self.settable(vr, Kind::Integer))
            .collect::<Result<Vec<_>, _>>()?;
        for (binding, &value) in bindings.into_iter().zip(values) {
            self.fmu.set_integer(binding, value);
        }
        Ok(())
    }

    /// Sets Boolean variables, all or none.
    pub fn set_booleans(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), String> {
        let bindings = vrs
            .iter()
            .map(|&vr| self.settable(vr, Kind::Boolean))
            .collect::<Result<Vec<_>, _>>()?;
        for (binding, &value) in bindings.into_iter().zip(values) {
            self.fmu.set_boolean(binding, value);
        }
        Ok(())
    }

    /// fmi2SetRealInputDerivatives: only first derivatives of inputs.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), String> {
        let mut checked = Vec::with_capacity(vrs.len());
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let v = self.lookup(vr, Kind::Real)?;
            if v.causality != Causality::Input {
                return Err(format!("{} is not an input", v.name));
            }
            if order != 1 {
                return Err(format!(
                    "derivative order {order} of {} is not supported (only 1)",
                    v.name
                ));
            }
            if !value.is_finite() {
                return Err(format!("derivative of {} = {value} is not finite", v.name));
            }
            checked.push((v.binding, value));
        }
        for (binding, value) in checked {
            self.fmu.set_derivative(binding, value);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris() {
        let p = |s| resource_path(s).map(|p| p.to_string_lossy().into_owned());
        assert_eq!(p("file:///tmp/a%20b/res"), Some("/tmp/a b/res".into()));
        assert_eq!(p("file:/tmp/x"), Some("/tmp/x".into()));
        assert_eq!(p("file://localhost/tmp/x"), Some("/tmp/x".into()));
        assert_eq!(p("file://server/share"), None);
        assert_eq!(p("http://example.org/x"), None);
        assert_eq!(p("file:///bad%zzescape%"), Some("/bad%zzescape%".into()));
    }
}
