//! The Rust side of an FMU instance, generic over its model: the state
//! machine state, the logger, the simulation clock, the inputs and their
//! derivatives, and the checks every model shares (value references,
//! causality, variability, finite values, step arguments). Methods return a
//! [`CallError`] for anything the host should hear about; `ffi` logs it,
//! moves the state machine and returns its status.
//!
//! Communication step `fmi2DoStep(t, h)`: n = ceil(h / solver.dt) equal
//! substeps of h / n; the model gets its inputs at the end of each
//! substep (see [`Inputs`]).

use std::path::PathBuf;

use super::error::{CallError, ModelFailure};
use super::inputs::Inputs;
use super::logger::Logger;
use super::model::Fmu2Model;
use super::state_machine::State;
use super::types::fmi2Status;
use super::variables::{Causality, Kind, Variable, VariableTable};

/// One FMU instance of model `M`.
pub struct Instance<M: Fmu2Model> {
    /// State of the FMI state machine.
    pub state: State,
    /// Host logger.
    pub logger: Logger,
    /// Decoded resource directory, if the host gave a file URI.
    pub resource_dir: Option<PathBuf>,
    /// The variable table of this build.
    pub table: VariableTable<M::Binding>,
    /// Inputs and their derivatives.
    pub inputs: Inputs,
    /// Parameters, outputs and (once built) the model itself.
    pub fmu: M,
    /// The strings of the last fmi2GetString, which the host may read
    /// until its next call (FMI 2.0, section 2.1.7).
    pub returned_strings: Vec<std::ffi::CString>,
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
            inputs: Inputs::new(&table),
            fmu: Self::fresh_model(&table, resource_dir.as_deref()),
            resource_dir,
            returned_strings: Vec::new(),
            table,
            start_time: 0.0,
            time: 0.0,
            last_successful_time: 0.0,
        }
    }

    fn fresh_model(table: &VariableTable<M::Binding>, resources: Option<&std::path::Path>) -> M {
        let mut fmu = M::new(table);
        fmu.set_resource_dir(resources);
        fmu
    }

    /// fmi2Reset: back to the freshly instantiated state.
    pub fn reset(&mut self) {
        self.state = State::Instantiated;
        self.inputs = Inputs::new(&self.table);
        self.fmu = Self::fresh_model(&self.table, self.resource_dir.as_deref());
        self.start_time = 0.0;
        self.time = 0.0;
        self.last_successful_time = 0.0;
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start_time: f64) -> Result<(), CallError> {
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time} is not finite").into());
        }
        self.start_time = start_time;
        self.time = start_time;
        self.last_successful_time = start_time;
        Ok(())
    }

    /// fmi2ExitInitializationMode: builds the model and solves its initial
    /// equilibrium under the current inputs. A failure leaves the instance
    /// in the error state.
    pub fn exit_initialization(&mut self) -> Result<(), CallError> {
        let info = self
            .fmu
            .build(self.start_time, self.inputs.values())
            .map_err(|e| CallError::Failed(e.message().to_owned()))?;
        self.logger.info(&info);
        self.state = State::StepComplete;
        Ok(())
    }

    /// fmi2DoStep(t, h). A model failure rolls the model back to the start
    /// of the step and keeps the previous outputs readable; a diverged step
    /// is discarded, a step that met an input the model cannot use failed.
    /// Returns the model's warning, if any.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Option<String>, CallError> {
        // A master's time points differ from t + h accumulated here by the
        // rounding of its own arithmetic, a few ulp of t; anything more is
        // a skipped or repeated interval, whatever the size of t.
        let tolerance = 16.0 * f64::EPSILON * t.abs().max(self.time.abs());
        if !t.is_finite() || (t - self.time).abs() > tolerance {
            return Err(format!(
                "currentCommunicationPoint = {t} s differs from the current time {} s",
                self.time
            )
            .into());
        }
        if !(h > 0.0 && h.is_finite()) {
            return Err(format!("communicationStepSize = {h:e} s is not in (0, inf)").into());
        }
        let dt = self.fmu.dt();
        // The small slack keeps h = 3 dt from becoming 4 substeps by rounding.
        let n = (h / dt - 1e-9).ceil().max(1.0);
        let max = self.fmu.max_substeps();
        if n > max as f64 {
            return Err(format!(
                "communicationStepSize = {h:e} s needs more than solver.maxSubsteps = {max} substeps \
                 of solver.dt = {dt:e} s; valid range (0, {:e}] s",
                max as f64 * dt
            )
            .into());
        }
        let n = n as u64;
        self.fmu
            .begin_step(t, h, &self.inputs)
            .map_err(|e| CallError::Refused(format!("step from t = {t} s with h = {h} s: {e}")))?;
        let before = if n == 1 && self.fmu.undoes_one_substep() {
            None
        } else {
            Some(
                self.fmu
                    .checkpoint()
                    .ok_or("no model: fmi2ExitInitializationMode did not succeed")?,
            )
        };
        let sub = h / n as f64;
        for k in 1..=n {
            if let Err(e) = self.fmu.substep(&self.inputs, k as f64 * sub, sub) {
                let undone = match &before {
                    Some(before) => self.fmu.rollback(before),
                    None => self.fmu.undo_substep(),
                };
                let rollback = match undone {
                    Ok(()) => String::new(),
                    Err(r) => format!(" (rolling back failed as well: {r})"),
                };
                let message = format!(
                    "step from t = {t} s with h = {h} s failed in substep {k} of {n}: {e}; outputs keep their values at t = {} s{rollback}",
                    self.last_successful_time
                );
                return Err(match (e, rollback.is_empty()) {
                    (ModelFailure::Diverged(_), true) => CallError::Discarded(message),
                    _ => CallError::Failed(message),
                });
            }
        }
        self.inputs.advance(h);
        let warning = self.fmu.finish_step(self.inputs.values(), sub, n);
        self.time = t + h;
        self.last_successful_time = self.time;
        Ok(warning)
    }

    fn lookup(&self, vr: u32, kind: Kind) -> Result<&Variable<M::Binding>, CallError> {
        self.table
            .find(vr, kind)
            .ok_or_else(|| format!("unknown {kind:?} value reference {vr}").into())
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
    pub fn refresh_initial_outputs(&mut self) -> Result<(), ModelFailure> {
        if self.state != State::InitializationMode {
            return Ok(());
        }
        self.fmu.initial_outputs(self.inputs.values())
    }

    /// Before `caller` reads `vrs`: in initialization mode, when one of
    /// them is an output, brings the outputs up to date with what has been
    /// set so far. Where they cannot be computed yet they keep their last
    /// values, with a warning: the status to return.
    pub fn refresh_before_reading(&mut self, vrs: &[u32], caller: &str) -> fmi2Status {
        if !vrs.iter().any(|&r| self.is_output(r)) {
            return fmi2Status::fmi2OK;
        }
        match self.refresh_initial_outputs() {
            Ok(()) => fmi2Status::fmi2OK,
            Err(e) => {
                self.logger.warning(&format!(
                    "{caller}: the outputs cannot be computed yet in initialization mode and keep their last values: {e}"
                ));
                fmi2Status::fmi2Warning
            }
        }
    }

    /// Reads a Real variable.
    pub fn get_real(&mut self, vr: u32) -> Result<f64, CallError> {
        let binding = self.lookup(vr, Kind::Real)?.binding;
        if self.table.time_output == Some(vr) {
            return Ok(self.time);
        }
        if let Some(slot) = self.table.input_slot(vr) {
            return Ok(self.inputs.values()[slot]);
        }
        self.fmu
            .get_real(binding)
            .ok_or_else(|| format!("value reference {vr} is not a Real").into())
    }

    /// fmi2GetDirectionalDerivative: `dv_unknown[u] = sum over k of
    /// d unknowns[u] / d knowns[k] dv_known[k]`, unknowns outputs and knowns
    /// inputs. All or nothing: `dv_unknown` is written only on success.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), CallError> {
        if !self.table.provides_directional_derivative {
            return Err(
                "directional derivatives are not provided (providesDirectionalDerivative = false)"
                    .into(),
            );
        }
        // Grown as each reference is validated, never sized by the
        // caller's count.
        let mut pairs = Vec::new();
        for (&vr, &dv) in knowns.iter().zip(dv_known) {
            let v = self.lookup(vr, Kind::Real)?;
            if v.causality != Causality::Input {
                return Err(format!("known {} is not an input", v.name).into());
            }
            if !dv.is_finite() {
                return Err(format!("dvKnown of {} = {dv} is not finite", v.name).into());
            }
            pairs.push((v.binding, dv));
        }
        let mut unknown_bindings = Vec::new();
        for &vr in unknowns {
            let v = self.lookup(vr, Kind::Real)?;
            if v.causality != Causality::Output {
                return Err(format!("unknown {} is not an output", v.name).into());
            }
            unknown_bindings.push(v.binding);
        }
        let mut results = Vec::with_capacity(unknowns.len());
        for unknown in unknown_bindings {
            let mut sum = 0.0;
            for &(known, dv) in &pairs {
                let d = self
                    .fmu
                    .partial_derivative(unknown, known)
                    .map_err(|e| CallError::Refused(e.message().to_owned()))?;
                sum += d * dv;
            }
            results.push(sum);
        }
        dv_unknown.copy_from_slice(&results);
        Ok(())
    }

    /// Reads an Integer variable.
    pub fn get_integer(&self, vr: u32) -> Result<i32, CallError> {
        let binding = self.lookup(vr, Kind::Integer)?.binding;
        self.fmu
            .get_integer(binding)
            .ok_or_else(|| format!("value reference {vr} is not an Integer").into())
    }

    /// Reads a Boolean variable.
    pub fn get_boolean(&self, vr: u32) -> Result<bool, CallError> {
        let binding = self.lookup(vr, Kind::Boolean)?.binding;
        self.fmu
            .get_boolean(binding)
            .ok_or_else(|| format!("value reference {vr} is not a Boolean").into())
    }

    /// Reads a String variable.
    pub fn get_string(&self, vr: u32) -> Result<String, CallError> {
        let binding = self.lookup(vr, Kind::String)?.binding;
        self.fmu
            .get_string(binding)
            .ok_or_else(|| format!("value reference {vr} is not a String").into())
    }

    /// Sets String variables, all or none.
    pub fn set_strings(&mut self, vrs: &[u32], values: &[String]) -> Result<(), CallError> {
        for &vr in vrs {
            self.settable(vr, Kind::String)?;
        }
        for (&vr, value) in vrs.iter().zip(values) {
            let binding = self.settable(vr, Kind::String)?;
            self.fmu.set_string(binding, value);
        }
        Ok(())
    }

    /// Checks that `vr` of `kind` may be set now; returns its binding.
    fn settable(&self, vr: u32, kind: Kind) -> Result<M::Binding, CallError> {
        let v = self.lookup(vr, kind)?;
        match v.causality {
            Causality::Output => Err(format!("{} is an output and cannot be set", v.name).into()),
            Causality::Parameter
                if !matches!(self.state, State::Instantiated | State::InitializationMode) =>
            {
                Err(format!(
                    "parameter {} has variability fixed: set it before fmi2ExitInitializationMode",
                    v.name
                )
                .into())
            }
            _ => Ok(v.binding),
        }
    }

    /// Sets Real variables, all or none: every value is checked first.
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), CallError> {
        for (&vr, &value) in vrs.iter().zip(values) {
            self.settable(vr, Kind::Real)?;
            if !value.is_finite() {
                let name = &self.lookup(vr, Kind::Real)?.name;
                return Err(format!("{name} = {value} is not finite").into());
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            match self.table.input_slot(vr) {
                Some(slot) => self.inputs.set(slot, value),
                None => {
                    let binding = self.settable(vr, Kind::Real)?;
                    self.fmu.set_real(binding, value);
                }
            }
        }
        Ok(())
    }

    /// Sets Integer variables, all or none. Ranges are checked when the
    /// model is built, with the other cross-parameter checks.
    pub fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), CallError> {
        for &vr in vrs {
            self.settable(vr, Kind::Integer)?;
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            let binding = self.settable(vr, Kind::Integer)?;
            self.fmu.set_integer(binding, value);
        }
        Ok(())
    }

    /// Sets Boolean variables, all or none.
    pub fn set_booleans(
        &mut self,
        vrs: &[u32],
        values: impl Iterator<Item = bool> + Clone,
    ) -> Result<(), CallError> {
        for &vr in vrs {
            self.settable(vr, Kind::Boolean)?;
        }
        for (&vr, value) in vrs.iter().zip(values) {
            let binding = self.settable(vr, Kind::Boolean)?;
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
    ) -> Result<(), CallError> {
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let v = self.lookup(vr, Kind::Real)?;
            if v.causality != Causality::Input {
                return Err(format!("{} is not an input", v.name).into());
            }
            if let Some(why) = M::derivative_refusal(v.binding) {
                return Err(format!("no derivative of {} can be set: {why}", v.name).into());
            }
            if order != 1 {
                return Err(format!(
                    "derivative order {order} of {} is not supported (only 1)",
                    v.name
                )
                .into());
            }
            if !value.is_finite() {
                return Err(format!("derivative of {} = {value} is not finite", v.name).into());
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            if let Some(slot) = self.table.input_slot(vr) {
                self.inputs.set_derivative(slot, value);
            }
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
