//! The track FMU as an [`Fmu2Model`]: parameters, the track model once
//! built, and the cache of outputs. The instance holds the wheel inputs:
//! slot 2i is `wheel[i+1].x`, slot 2i + 1 is `wheel[i+1].F`.

use fmi2::bytes::{Reader, Writer};
use fmi2::error::ModelFailure;
use fmi2::inputs::Inputs;
use fmi2::model::Fmu2Model;
use fmi2::policy::StepPolicy;
use fmi2::variables::VariableTable;
use track_subgrade::line::LineState;
use track_subgrade::line_file;
use track_subgrade::model::WheelLoad;
use track_subgrade::params::{
    TrackParams, BOOLEAN_PARAMETERS, INTEGER_PARAMETERS, REAL_PARAMETERS,
};
use track_subgrade::track_or_line::TrackOrLine;
use track_subgrade::ModelError;

use crate::names::{failure, message};
use crate::outputs::Outputs;
use crate::snapshot::TrackSnapshot;
use crate::variables::{Binding, LINE_MONITORS, WHEELS};
use track_subgrade::params::features::refuse;

/// Fills `loads` from the input slots (x, F per wheel).
fn wheel_loads(inputs: &[f64], loads: &mut [WheelLoad]) {
    for (load, pair) in loads.iter_mut().zip(inputs.chunks_exact(2)) {
        *load = WheelLoad {
            x: pair[0],
            force: pair[1],
        };
    }
}

/// What was built, for the log: the degrees of freedom, and for a line
/// its window.
pub(crate) fn size(model: &TrackOrLine) -> String {
    match model {
        TrackOrLine::Fixed(m) => format!("{} degrees of freedom", m.dof_count()),
        TrackOrLine::Line(l) => format!(
            "{} degrees of freedom on a {} m window of a {} m line",
            l.model().dof_count(),
            l.span().length,
            l.line().track_length
        ),
    }
}

/// The track behind the FMU.
pub struct TrackFmu {
    /// Parameter values (fixed once the model is built).
    pub params: TrackParams,
    /// `solver.maxSubsteps`.
    pub policy: StepPolicy,
    /// The model, built at fmi2ExitInitializationMode.
    pub model: Option<TrackOrLine>,
    /// Output cache.
    pub outputs: Outputs,
    /// The wheel loads of the current substep, kept so that a step
    /// allocates nothing.
    loads: Vec<WheelLoad>,
    /// The substep s and substep count of the next step, as of the last.
    next_step: (f64, u64),
    /// `wheel[i].compliance[j]`, row-major, for the positions and the
    /// window start (m) it was computed at; `None` until asked for after a
    /// change.
    compliance: Option<(Vec<f64>, f64, Vec<f64>)>,
    /// Whether the warning of a wheel skipping elements was given.
    warned_travel: bool,
    /// The model built for outputs in initialization mode, and the inputs
    /// its static state was solved for; fmi2ExitInitializationMode takes it
    /// over when the parameters have not changed since.
    pub(crate) initial: Option<(TrackOrLine, Option<Vec<f64>>)>,
    /// Parameter `line.file`, as set.
    pub line_file: String,
    /// The line file `params.features` were read from, as set; `None`
    /// when they are to be read again.
    features_from: Option<String>,
    /// The FMU's resources directory, where relative line files are
    /// looked up first.
    resource_dir: Option<std::path::PathBuf>,
}

impl TrackFmu {
    fn loads_for(&mut self, inputs: &[f64]) -> &[WheelLoad] {
        wheel_loads(inputs, &mut self.loads);
        &self.loads
    }

    /// The model of the outputs in initialization mode, with the inputs its
    /// static state was solved for, when it was built for the current
    /// parameters; else a new model. Building means factorizing, so a
    /// model is built once however often the outputs are read.
    pub(crate) fn initial_model(&mut self) -> Result<(TrackOrLine, Option<Vec<f64>>), ModelError> {
        self.read_line_file()?;
        match self.initial.take() {
            Some((model, solved_for)) if *model.params() == self.params => Ok((model, solved_for)),
            _ => TrackOrLine::new(self.params.clone()).map(|model| (model, None)),
        }
    }

    /// Reads `line.file` into the parameters' features, unless they were
    /// read from it already; an empty `line.file` means none.
    fn read_line_file(&mut self) -> Result<(), ModelError> {
        if self.features_from.as_ref() == Some(&self.line_file) {
            return Ok(());
        }
        self.params.features = if self.line_file.is_empty() {
            Default::default()
        } else {
            let given = std::path::Path::new(&self.line_file);
            let in_resources = self
                .resource_dir
                .as_ref()
                .map(|dir| dir.join(given))
                .filter(|p| given.is_relative() && p.is_file());
            let path = in_resources.unwrap_or_else(|| given.to_path_buf());
            let features = line_file::read(&path, &self.line_file)?;
            if let Some(extra) = features.monitors.get(LINE_MONITORS) {
                return Err(refuse(
                    &extra.origin,
                    "x",
                    extra.item,
                    format!("a monitor line among the first {LINE_MONITORS}: the FMU has outputs monitor[1..{LINE_MONITORS}]"),
                ));
            }
            features
        };
        self.features_from = Some(self.line_file.clone());
        Ok(())
    }

    /// A warning, once per instance, when a wheel moved more than an element
    /// length in one substep: its load then skips elements.
    fn travel_warning(&mut self, before: &[f64], substeps: u64) -> Option<String> {
        if self.warned_travel {
            return None;
        }
        let limit = self.params.element_length;
        let (w, travel) = before
            .iter()
            .zip(&self.outputs.x)
            .map(|(a, b)| (b - a).abs() / substeps as f64)
            .enumerate()
            .fold(
                (0, 0.0f64),
                |best, (w, t)| if t > best.1 { (w, t) } else { best },
            );
        (travel > limit).then(|| {
            self.warned_travel = true;
            format!(
                "wheel[{}].x moved {travel:e} m in one substep, more than mesh.elementLength = {limit} m: \
                 its load skips elements and the response is distorted; lower solver.dt \
                 (warned once)",
                w + 1
            )
        })
    }

    /// `wheel[i].compliance[j]` at the wheel positions of the outputs (the
    /// end of the last step), computed when they or the step changed;
    /// `None` before any model could be built (the outputs then keep their
    /// start value 0).
    fn compliance_now(&mut self) -> Option<&[f64]> {
        let x = &self.outputs.x;
        // In initialization mode, the model of the static outputs.
        let model = match (self.model.as_mut(), self.initial.as_mut()) {
            (Some(model), _) | (None, Some((model, _))) => model,
            (None, None) => return None,
        };
        let start = model.window_start();
        let current = matches!(&self.compliance, Some((at, s, _)) if at == x && *s == start);
        if !current {
            let (sub, n) = self.next_step;
            let mut c = vec![0.0; WHEELS * WHEELS];
            model.compliance(x, sub, n as usize, &mut c).ok()?;
            self.compliance = Some((x.clone(), start, c));
        }
        self.compliance.as_ref().map(|(_, _, c)| c.as_slice())
    }
}

impl Fmu2Model for TrackFmu {
    type Binding = Binding;
    type Snapshot = TrackSnapshot;
    type Checkpoint = LineState;

    const MODEL_IDENTIFIER: &'static str = "TrackSubgrade";
    const STATE_MAGIC: &'static [u8; 8] = b"TSFMUST\0";

    fn table() -> VariableTable<Binding> {
        crate::variables::table(WHEELS)
    }

    fn new(_table: &VariableTable<Binding>) -> Self {
        Self {
            params: TrackParams::default(),
            policy: StepPolicy::default(),
            model: None,
            outputs: Outputs::zero(WHEELS),
            loads: vec![WheelLoad { x: 0.0, force: 0.0 }; WHEELS],
            next_step: (TrackParams::default().dt, 1),
            compliance: None,
            warned_travel: false,
            initial: None,
            line_file: String::new(),
            features_from: Some(String::new()),
            resource_dir: None,
        }
    }

    fn get_string(&self, binding: Binding) -> Option<String> {
        (binding == Binding::LineFile).then(|| self.line_file.clone())
    }

    fn set_string(&mut self, binding: Binding, value: &str) {
        if binding == Binding::LineFile {
            self.line_file = value.to_owned();
            self.features_from = None;
        }
    }

    fn set_resource_dir(&mut self, dir: Option<&std::path::Path>) {
        self.resource_dir = dir.map(std::path::Path::to_path_buf);
    }

    fn get_real(&mut self, binding: Binding) -> Option<f64> {
        if let Binding::Compliance(i, j) = binding {
            return Some(self.compliance_now().map_or(0.0, |c| c[i * WHEELS + j]));
        }
        let o = &self.outputs;
        Some(match binding {
            Binding::RealParameter(k) => (REAL_PARAMETERS[k].get)(&self.params),
            Binding::WheelZ(i) => o.z[i],
            Binding::WheelV(i) => o.v[i],
            Binding::WheelEta(i) => o.eta[i],
            Binding::Monitor(m) => m.value(o),
            Binding::LineMonitor(k, m) => m.at(&o.monitors[k]),
            _ => return None,
        })
    }

    fn get_integer(&self, binding: Binding) -> Option<i32> {
        match binding {
            Binding::IntegerParameter(k) => Some((INTEGER_PARAMETERS[k].get)(&self.params)),
            Binding::MaxSubsteps => Some(self.policy.max_substeps),
            _ => None,
        }
    }

    fn get_boolean(&self, binding: Binding) -> Option<bool> {
        match binding {
            Binding::BooleanParameter(k) => Some((BOOLEAN_PARAMETERS[k].get)(&self.params)),
            _ => None,
        }
    }

    fn set_real(&mut self, binding: Binding, value: f64) {
        if let Binding::RealParameter(k) = binding {
            (REAL_PARAMETERS[k].set)(&mut self.params, value);
        }
    }

    fn set_integer(&mut self, binding: Binding, value: i32) {
        match binding {
            Binding::IntegerParameter(k) => (INTEGER_PARAMETERS[k].set)(&mut self.params, value),
            Binding::MaxSubsteps => self.policy.max_substeps = value,
            _ => {}
        }
    }

    fn set_boolean(&mut self, binding: Binding, value: bool) {
        if let Binding::BooleanParameter(k) = binding {
            (BOOLEAN_PARAMETERS[k].set)(&mut self.params, value);
        }
    }

    fn dt(&self) -> f64 {
        self.params.dt
    }

    fn max_substeps(&self) -> u64 {
        self.policy.limit()
    }

    fn initial_outputs(&mut self, inputs: &[f64]) -> Result<(), ModelFailure> {
        let (mut model, solved_for) = self
            .initial_model()
            .map_err(|e| ModelFailure::Invalid(message(&e)))?;
        self.policy.validate().map_err(ModelFailure::Invalid)?;
        if solved_for.as_deref() == Some(inputs) {
            self.initial = Some((model, solved_for));
            return Ok(());
        }
        let solved = model.equilibrate(self.loads_for(inputs));
        if solved.is_ok() {
            self.outputs.evaluate(&model, inputs);
        }
        // Kept even when the inputs fail, so that the next read does not
        // rebuild it.
        self.initial = Some((model, solved.is_ok().then(|| inputs.to_vec())));
        solved.map_err(|e| ModelFailure::Invalid(message(&e)))
    }

    fn build(&mut self, _start_time: f64, inputs: &[f64]) -> Result<String, ModelFailure> {
        let context = "the track model could not be initialized: ";
        let (mut model, _) = self.initial_model().map_err(|e| failure(context, &e))?;
        self.policy
            .validate()
            .map_err(|e| ModelFailure::Invalid(format!("{context}{e}")))?;
        wheel_loads(inputs, &mut self.loads);
        model
            .equilibrate(&self.loads)
            .map_err(|e| failure(context, &e))?;
        let info = format!("model built: {}, static equilibrium solved", size(&model));
        self.outputs.evaluate(&model, inputs);
        self.model = Some(model);
        self.next_step = (self.params.dt, 1);
        self.compliance = None;
        Ok(info)
    }

    fn checkpoint(&self) -> Option<LineState> {
        self.model.as_ref().map(TrackOrLine::state)
    }

    fn rollback(&mut self, checkpoint: &LineState) -> Result<(), ModelFailure> {
        match self.model.as_mut() {
            Some(model) => model
                .restore(checkpoint)
                .map_err(|e| ModelFailure::Invalid(message(&e))),
            None => Ok(()),
        }
    }

    /// The step leaves the track's state as it was on error but for a
    /// move of the window, which the line undoes: a one-substep step
    /// copies no state (docs/performance.md, "A step without a copy of the
    /// state").
    fn undoes_one_substep(&self) -> bool {
        self.model.is_some()
    }

    fn undo_substep(&mut self) -> Result<(), ModelFailure> {
        match self.model.as_mut() {
            Some(model) => model
                .undo_failed_step()
                .map_err(|e| ModelFailure::Invalid(message(&e))),
            None => Ok(()),
        }
    }

    fn substep(&mut self, inputs: &Inputs, tau: f64, h: f64) -> Result<(), ModelFailure> {
        for (w, load) in self.loads.iter_mut().enumerate() {
            *load = WheelLoad {
                x: inputs.value_at(2 * w, tau),
                force: inputs.value_at(2 * w + 1, tau),
            };
        }
        match self.model.as_mut() {
            Some(model) => model.step(h, &self.loads).map_err(|e| failure("", &e)),
            None => Err(ModelFailure::Invalid("no model".to_owned())),
        }
    }

    fn finish_step(&mut self, inputs: &[f64], h: f64, substeps: u64) -> Option<String> {
        let before = self.outputs.x.clone();
        if let Some(model) = &self.model {
            self.outputs.evaluate(model, inputs);
        }
        if self.next_step != (h, substeps) {
            self.next_step = (h, substeps);
            self.compliance = None;
        }
        self.travel_warning(&before, substeps)
    }

    fn partial_derivative(
        &mut self,
        unknown: Binding,
        known: Binding,
    ) -> Result<f64, ModelFailure> {
        match (unknown, known) {
            (Binding::WheelZ(i), Binding::WheelForce(j)) => self
                .compliance_now()
                .map(|c| c[i * WHEELS + j])
                .ok_or_else(|| ModelFailure::Invalid("no model: the compliance needs a built model".to_owned())),
            _ => Err(ModelFailure::Invalid(format!(
                "directional derivatives are provided for wheel[i].z with respect to wheel[j].F only, not for {unknown:?} with respect to {known:?}"
            ))),
        }
    }

    fn snapshot(&self) -> TrackSnapshot {
        TrackSnapshot {
            params: self.params.clone(),
            line_file: self.line_file.clone(),
            features_read: self.features_from.as_ref() == Some(&self.line_file),
            policy: self.policy,
            outputs: self.outputs.clone(),
            model: self.model.as_ref().map(TrackOrLine::state),
            next_step: self.next_step,
        }
    }

    fn snapshot_has_model(snapshot: &TrackSnapshot) -> bool {
        snapshot.model.is_some()
    }

    fn restore(&mut self, saved: &TrackSnapshot) -> Result<(), ModelFailure> {
        restore(self, saved).map_err(ModelFailure::Invalid)
    }

    fn write_snapshot(snapshot: &TrackSnapshot, w: &mut Writer) {
        snapshot.write(w);
    }

    fn read_snapshot(
        r: &mut Reader<'_>,
        _table: &VariableTable<Binding>,
    ) -> Result<TrackSnapshot, String> {
        TrackSnapshot::read(r, WHEELS)
    }
}

/// fmi2SetFMUstate for the track, all or nothing. The model is rebuilt only
/// when the saved parameters differ from those of the current model
/// (rebuilding means refactorizing), so iterating on one step stays cheap.
pub(crate) fn restore(fmu: &mut TrackFmu, saved: &TrackSnapshot) -> Result<(), String> {
    let mut rebuilt = None;
    if let Some(track_state) = &saved.model {
        let reuse = fmu
            .model
            .as_ref()
            .is_some_and(|m| *m.params() == saved.params);
        if reuse {
            if let Some(model) = fmu.model.as_mut() {
                model.restore(track_state).map_err(|e| message(&e))?;
            }
        } else {
            let mut model = TrackOrLine::new(saved.params.clone()).map_err(|e| {
                format!("the saved parameters do not build a model: {}", message(&e))
            })?;
            model.restore(track_state).map_err(|e| message(&e))?;
            rebuilt = Some(model);
        }
    } else {
        fmu.model = None;
    }
    // The compliance depends on the parameters and the step only, so it
    // stays valid across a restore that keeps both.
    if rebuilt.is_some() || saved.model.is_none() || fmu.next_step != saved.next_step {
        fmu.compliance = None;
    }
    if rebuilt.is_some() {
        fmu.model = rebuilt;
    }
    fmu.next_step = saved.next_step;
    fmu.params = saved.params.clone();
    fmu.line_file = saved.line_file.clone();
    fmu.features_from = saved.features_read.then(|| saved.line_file.clone());
    fmu.policy = saved.policy;
    fmu.outputs = saved.outputs.clone();
    // The outputs are the saved ones now, whatever inputs the cached static
    // solve was made for: the next read in initialization mode solves again.
    if let Some((_, solved_for)) = fmu.initial.as_mut() {
        *solved_for = None;
    }
    Ok(())
}
