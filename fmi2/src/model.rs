//! What a model must provide to be served by the generic FMI 2.0 layer.
//!
//! The layer (instance life cycle, state machine, logger, panic boundary,
//! argument and NaN checks, the inputs and their derivatives, substep
//! count, FMU-state framing and checksum) is written once; a model supplies
//! its variable table, its parameters and outputs behind
//! [`Fmu2Model::Binding`], the build at fmi2ExitInitializationMode, one
//! substep, and the payload of its saved state. [`crate::fmi2_functions!`]
//! then generates the 34 C functions for it.
//!
//! Inputs reach the model in input-slot order (the Real inputs in the order
//! of the variable table): as a slice of the current values, or within a
//! step as [`Inputs`] with the time into the step.

use crate::bytes::{Reader, Writer};
use crate::error::ModelFailure;
use crate::inputs::Inputs;
use crate::variables::VariableTable;

/// A model behind an FMI 2.0 Co-Simulation FMU.
pub trait Fmu2Model: Sized + 'static {
    /// What a variable of the table reads or writes.
    type Binding: Copy + std::fmt::Debug + PartialEq;
    /// The model's part of a saved FMU state.
    type Snapshot: Clone + std::fmt::Debug + PartialEq;
    /// The model's dynamic state at the start of a step, for rolling back.
    type Checkpoint;

    /// `modelIdentifier` and `modelName` of the FMU.
    const MODEL_IDENTIFIER: &'static str;
    /// First eight bytes of a serialized state of this FMU.
    const STATE_MAGIC: &'static [u8; 8];

    /// The variable table of this build.
    fn table() -> VariableTable<Self::Binding>;
    /// A fresh model: default parameters.
    fn new(table: &VariableTable<Self::Binding>) -> Self;

    /// Reads a Real parameter or output (`&mut`: an output may be computed
    /// on demand); `None` when the binding has another base type or is an
    /// input (the instance holds those).
    fn get_real(&mut self, binding: Self::Binding) -> Option<f64>;
    /// Reads an Integer variable.
    fn get_integer(&self, binding: Self::Binding) -> Option<i32>;
    /// Reads a Boolean variable.
    fn get_boolean(&self, binding: Self::Binding) -> Option<bool>;
    /// Writes an already checked (settable, finite) Real parameter.
    fn set_real(&mut self, binding: Self::Binding, value: f64);
    /// Writes an already checked Integer parameter.
    fn set_integer(&mut self, binding: Self::Binding, value: i32);
    /// Writes an already checked Boolean parameter.
    fn set_boolean(&mut self, binding: Self::Binding, value: bool);
    /// Reads a String variable; a model without any has no need to
    /// answer.
    fn get_string(&self, _binding: Self::Binding) -> Option<String> {
        None
    }
    /// Writes a String parameter (a model without any is never called).
    fn set_string(&mut self, _binding: Self::Binding, _value: &str) {}
    /// The FMU's unpacked resources directory, if the host gave one; a
    /// model that reads no files has no need of it.
    fn set_resource_dir(&mut self, _dir: Option<&std::path::Path>) {}

    /// Internal step `solver.dt`, s, as currently set.
    fn dt(&self) -> f64;
    /// Parameter `solver.maxSubsteps`: the most substeps one communication
    /// step may take.
    fn max_substeps(&self) -> u64;
    /// In initialization mode: brings the outputs up to date with the
    /// parameters and `inputs` set so far (the static state), so that a
    /// master can pass them on before fmi2ExitInitializationMode.
    fn initial_outputs(&mut self, inputs: &[f64]) -> Result<(), ModelFailure>;
    /// fmi2ExitInitializationMode: checks the parameters, builds the model
    /// and solves the initial equilibrium under `inputs` at `start_time` s
    /// (from fmi2SetupExperiment); returns an informational message.
    fn build(&mut self, start_time: f64, inputs: &[f64]) -> Result<String, ModelFailure>;
    /// The dynamic state before a step; `None` when there is no model.
    fn checkpoint(&self) -> Option<Self::Checkpoint>;
    /// Whether [`Self::undo_substep`] puts the dynamic state back after a
    /// failed communication step of one substep, so that the step takes no
    /// checkpoint. The default is no.
    fn undoes_one_substep(&self) -> bool {
        false
    }
    /// After the one substep of a communication step failed, where
    /// [`Self::undoes_one_substep`] said yes: puts the dynamic state back
    /// as it was before it.
    fn undo_substep(&mut self) -> Result<(), ModelFailure> {
        Ok(())
    }
    /// Puts the dynamic state back after a failed substep.
    fn rollback(&mut self, checkpoint: &Self::Checkpoint) -> Result<(), ModelFailure>;
    /// Before the substeps of the communication step from `t` s of `h` s:
    /// checks what the step needs from `inputs` beyond finite values and
    /// notes what it depends on, without changing the dynamic state. An
    /// error fails the step (fmi2Error) with the model as it was. The
    /// default needs nothing.
    fn begin_step(&mut self, _t: f64, _h: f64, _inputs: &Inputs) -> Result<(), ModelFailure> {
        Ok(())
    }
    /// One substep of `h` s ending `tau` s after the start of the
    /// communication step, where the model evaluates `inputs`.
    fn substep(&mut self, inputs: &Inputs, tau: f64, h: f64) -> Result<(), ModelFailure>;
    /// After a successful communication step of `substeps` substeps of
    /// `h` s: evaluates the outputs at the inputs' end values `inputs`.
    /// Returns a warning for the host when the step was done but its
    /// result is doubtful (the step then returns fmi2Warning).
    fn finish_step(&mut self, inputs: &[f64], h: f64, substeps: u64) -> Option<String>;

    /// Why fmi2SetRealInputDerivatives refuses a derivative of this input,
    /// if it does (an input whose slope over the step another input gives).
    /// The default accepts every input.
    fn derivative_refusal(_binding: Self::Binding) -> Option<&'static str> {
        None
    }

    /// d `unknown` / d `known` for fmi2GetDirectionalDerivative, an output
    /// with respect to an input, as of the last step; only called when the
    /// table provides directional derivatives. The default provides none.
    fn partial_derivative(
        &mut self,
        _unknown: Self::Binding,
        _known: Self::Binding,
    ) -> Result<f64, ModelFailure> {
        Err(ModelFailure::Invalid(
            "directional derivatives are not provided (providesDirectionalDerivative = false)"
                .to_owned(),
        ))
    }

    /// fmi2GetFMUstate: the model's part of the state.
    fn snapshot(&self) -> Self::Snapshot;
    /// Whether the snapshot holds a built model (then the instance resumes
    /// in stepComplete).
    fn snapshot_has_model(snapshot: &Self::Snapshot) -> bool;
    /// fmi2SetFMUstate: all or nothing.
    fn restore(&mut self, snapshot: &Self::Snapshot) -> Result<(), ModelFailure>;
    /// Appends the snapshot's bytes.
    fn write_snapshot(snapshot: &Self::Snapshot, w: &mut Writer);
    /// Parses a snapshot written by [`Self::write_snapshot`].
    fn read_snapshot(
        r: &mut Reader<'_>,
        table: &VariableTable<Self::Binding>,
    ) -> Result<Self::Snapshot, String>;
}
