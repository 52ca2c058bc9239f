//! The track FMU as an [`Fmu2Model`]: parameters, the track model once
//! built, wheel inputs and their time derivatives, and the cache of outputs.

pub mod snapshot;
pub mod variables;

use super::model::Fmu2Model;
use super::serialize::{Reader, Writer};
use super::variables::{Start, VariableTable};
use crate::model::{SectionResponse, TrackModel, TrackState, WheelLoad};
use crate::params::{TrackParams, BOOLEAN_PARAMETERS, INTEGER_PARAMETERS, REAL_PARAMETERS};
use snapshot::TrackSnapshot;
use variables::{Binding, WHEELS};

/// Wheel inputs and their derivatives, per wheel (0-based).
#[derive(Debug, Clone, PartialEq)]
pub struct Inputs {
    /// Positions `wheel[i].x`, m.
    pub x: Vec<f64>,
    /// Forces `wheel[i].F`, N.
    pub force: Vec<f64>,
    /// d x / d t over the next step, m/s.
    pub dx: Vec<f64>,
    /// d F / d t over the next step, N/s.
    pub dforce: Vec<f64>,
}

impl Inputs {
    fn new(table: &VariableTable<Binding>) -> Self {
        let start = |binding: fn(usize) -> Binding, i| {
            table
                .variables
                .iter()
                .find(|v| v.binding == binding(i))
                .and_then(|v| match v.start {
                    Some(Start::Real(s)) => Some(s),
                    _ => None,
                })
                .unwrap_or(0.0)
        };
        let n = table.wheels;
        Self {
            x: (0..n).map(|i| start(Binding::WheelX, i)).collect(),
            force: (0..n).map(|i| start(Binding::WheelForce, i)).collect(),
            dx: vec![0.0; n],
            dforce: vec![0.0; n],
        }
    }

    /// Wheel loads `tau` s after the start of the step.
    fn loads(&self, tau: f64) -> Vec<WheelLoad> {
        (0..self.x.len())
            .map(|i| WheelLoad {
                x: self.x[i] + self.dx[i] * tau,
                force: self.force[i] + self.dforce[i] * tau,
            })
            .collect()
    }

    fn advance(&mut self, h: f64) {
        for i in 0..self.x.len() {
            self.x[i] += self.dx[i] * h;
            self.force[i] += self.dforce[i] * h;
        }
        self.dx.iter_mut().for_each(|d| *d = 0.0);
        self.dforce.iter_mut().for_each(|d| *d = 0.0);
    }
}

/// Outputs as of the last successful computation.
#[derive(Debug, Clone, PartialEq)]
pub struct Outputs {
    /// Rail displacement under each wheel, m.
    pub z: Vec<f64>,
    /// Rail velocity under each wheel, m/s.
    pub v: Vec<f64>,
    /// Irregularity under each wheel, m.
    pub eta: Vec<f64>,
    /// Monitoring-section responses.
    pub section: SectionResponse,
}

impl Outputs {
    fn zero(wheels: usize) -> Self {
        Self {
            z: vec![0.0; wheels],
            v: vec![0.0; wheels],
            eta: vec![0.0; wheels],
            section: SectionResponse::default(),
        }
    }

    fn evaluate(model: &TrackModel, x: &[f64]) -> Self {
        Self {
            z: x.iter().map(|&x| model.rail_displacement(x)).collect(),
            v: x.iter().map(|&x| model.rail_velocity(x)).collect(),
            eta: x.iter().map(|&x| model.irregularity(x)).collect(),
            section: model.section(),
        }
    }
}

/// The track behind the FMU.
pub struct TrackFmu {
    /// Parameter values (fixed once the model is built).
    pub params: TrackParams,
    /// The model, built at fmi2ExitInitializationMode.
    pub model: Option<TrackModel>,
    /// Wheel inputs.
    pub inputs: Inputs,
    /// Output cache.
    pub outputs: Outputs,
    /// The model built for outputs in initialization mode, and the inputs
    /// its static state was solved for; fmi2ExitInitializationMode takes it
    /// over when the parameters have not changed since.
    initial: Option<(TrackModel, Option<Inputs>)>,
}

impl Fmu2Model for TrackFmu {
    type Binding = Binding;
    type Snapshot = TrackSnapshot;
    type Checkpoint = TrackState;

    const MODEL_IDENTIFIER: &'static str = "TrackSubgrade";
    const STATE_MAGIC: &'static [u8; 8] = b"TSFMUST\0";

    fn table() -> VariableTable<Binding> {
        VariableTable::new(WHEELS)
    }

    fn new(table: &VariableTable<Binding>) -> Self {
        Self {
            params: TrackParams::default(),
            model: None,
            inputs: Inputs::new(table),
            outputs: Outputs::zero(table.wheels),
            initial: None,
        }
    }

    fn get_real(&self, binding: Binding) -> Option<f64> {
        let o = &self.outputs;
        Some(match binding {
            Binding::RealParameter(k) => (REAL_PARAMETERS[k].get)(&self.params),
            Binding::WheelX(i) => self.inputs.x[i],
            Binding::WheelForce(i) => self.inputs.force[i],
            Binding::WheelZ(i) => o.z[i],
            Binding::WheelV(i) => o.v[i],
            Binding::WheelEta(i) => o.eta[i],
            Binding::Monitor(m) => m.value(&o.section),
            Binding::IntegerParameter(_) | Binding::BooleanParameter(_) => return None,
        })
    }

    fn get_integer(&self, binding: Binding) -> Option<i32> {
        match binding {
            Binding::IntegerParameter(k) => Some((INTEGER_PARAMETERS[k].get)(&self.params)),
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
        match binding {
            Binding::RealParameter(k) => (REAL_PARAMETERS[k].set)(&mut self.params, value),
            Binding::WheelX(i) => self.inputs.x[i] = value,
            Binding::WheelForce(i) => self.inputs.force[i] = value,
            _ => {}
        }
    }

    fn set_integer(&mut self, binding: Binding, value: i32) {
        if let Binding::IntegerParameter(k) = binding {
            (INTEGER_PARAMETERS[k].set)(&mut self.params, value);
        }
    }

    fn set_boolean(&mut self, binding: Binding, value: bool) {
        if let Binding::BooleanParameter(k) = binding {
            (BOOLEAN_PARAMETERS[k].set)(&mut self.params, value);
        }
    }

    fn set_derivative(&mut self, binding: Binding, value: f64) {
        match binding {
            Binding::WheelX(i) => self.inputs.dx[i] = value,
            Binding::WheelForce(i) => self.inputs.dforce[i] = value,
            _ => {}
        }
    }

    fn dt(&self) -> f64 {
        self.params.dt
    }

    fn max_substeps(&self) -> u64 {
        u64::try_from(self.params.max_substeps).unwrap_or(0)
    }

    fn initial_outputs(&mut self) -> Result<(), String> {
        let (mut model, solved_for) = match self.initial.take() {
            Some((model, inputs)) if *model.params() == self.params => (model, inputs),
            _ => (
                TrackModel::new(self.params.clone()).map_err(|e| e.to_string())?,
                None,
            ),
        };
        if solved_for.as_ref() == Some(&self.inputs) {
            self.initial = Some((model, solved_for));
            return Ok(());
        }
        let solved = model.equilibrate(&self.inputs.loads(0.0));
        if solved.is_ok() {
            self.outputs = Outputs::evaluate(&model, &self.inputs.x);
        }
        // Kept even when the inputs fail, so that the next read does not
        // rebuild it.
        self.initial = Some((model, solved.is_ok().then(|| self.inputs.clone())));
        solved.map_err(|e| e.to_string())
    }

    fn build(&mut self, _start_time: f64) -> Result<String, String> {
        let built = match self.initial.take() {
            Some((model, _)) if *model.params() == self.params => Ok(model),
            _ => TrackModel::new(self.params.clone()),
        };
        let model = built
            .and_then(|mut model| {
                model.equilibrate(&self.inputs.loads(0.0))?;
                Ok(model)
            })
            .map_err(|e| format!("the track model could not be initialized: {e}"))?;
        let info = format!(
            "model built: {} degrees of freedom, static equilibrium solved",
            model.dof_count()
        );
        self.outputs = Outputs::evaluate(&model, &self.inputs.x);
        self.model = Some(model);
        Ok(info)
    }

    fn checkpoint(&self) -> Result<TrackState, String> {
        self.model
            .as_ref()
            .map(TrackModel::state)
            .ok_or_else(|| "no model: fmi2ExitInitializationMode did not succeed".to_owned())
    }

    fn rollback(&mut self, checkpoint: &TrackState) -> Result<(), String> {
        match self.model.as_mut() {
            Some(model) => model.restore(checkpoint).map_err(|e| e.to_string()),
            None => Ok(()),
        }
    }

    fn substep(&mut self, tau: f64, h: f64) -> Result<(), String> {
        let loads = self.inputs.loads(tau);
        match self.model.as_mut() {
            Some(model) => model.step(h, &loads).map_err(|e| e.to_string()),
            None => Err("no model".to_owned()),
        }
    }

    fn finish_step(&mut self, h: f64) {
        self.inputs.advance(h);
        if let Some(model) = &self.model {
            self.outputs = Outputs::evaluate(model, &self.inputs.x);
        }
    }

    fn snapshot(&self) -> TrackSnapshot {
        TrackSnapshot {
            params: self.params.clone(),
            inputs: self.inputs.clone(),
            outputs: self.outputs.clone(),
            model: self.model.as_ref().map(TrackModel::state),
        }
    }

    fn snapshot_has_model(snapshot: &TrackSnapshot) -> bool {
        snapshot.model.is_some()
    }

    fn restore(&mut self, saved: &TrackSnapshot) -> Result<(), String> {
        snapshot::restore(self, saved)
    }

    fn write_snapshot(snapshot: &TrackSnapshot, w: &mut Writer) {
        snapshot.write(w);
    }

    fn read_snapshot(
        r: &mut Reader<'_>,
        table: &VariableTable<Binding>,
    ) -> Result<TrackSnapshot, String> {
        TrackSnapshot::read(r, table.wheels)
    }
}
