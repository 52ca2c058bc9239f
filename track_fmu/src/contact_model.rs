//! `TrackSubgradeContact` as an [`Fmu2Model`]: the track of [`TrackFmu`]
//! with the wheel–rail contact solved inside it (see
//! `track_subgrade::model::ContactWheel`). The instance holds the inputs:
//! slot 4i is `wheel[i+1].x`, 4i + 1 `wheel[i+1].zWheel`, 4i + 2
//! `wheel[i+1].vWheel` and 4i + 3 `wheel[i+1].aWheel`; the contact forces
//! are outputs and the state of the contact. Over a step a wheel's position follows its input derivative,
//! or else the line through its last two values (a master that passes
//! values only holds them over the step: at constant speed the line is
//! exact, where holding would put the wheel a step behind). A last move of
//! more than an element length per substep is a jump, not motion (a
//! master that starts its inputs at 0 makes one), and the position is held
//! for that step.

use fmi2::bytes::{Reader, Writer};
use fmi2::error::ModelFailure;
use fmi2::input_history::InputHistory;
use fmi2::inputs::Inputs;
use fmi2::model::Fmu2Model;
use fmi2::variables::VariableTable;
use track_subgrade::line::LineState;
use track_subgrade::model::ContactWheel;
use track_subgrade::vehicle::hertz_coefficient;
use track_subgrade::wheel_flat::WheelFlats;

use crate::contact_variables::{contact_table, DEFAULT_WHEEL_RADIUS};
use crate::model::{restore, TrackFmu};
use crate::names::{failure, message};
use crate::snapshot::TrackSnapshot;
use crate::variables::{Binding, WHEELS};

/// The contact track behind the FMU.
pub struct ContactFmu {
    /// The track: parameters, model, outputs.
    pub track: TrackFmu,
    /// `wheel.radius`, m.
    pub wheel_radius: f64,
    /// `wheel.flat.*` and `wheel[i].flat.depth`.
    pub flats: WheelFlats,
    /// Contact forces on the rail as of the last computation, N.
    pub forces: Vec<f64>,
    /// `forces` before the current substep, for [`Fmu2Model::undo_substep`].
    forces_before: Vec<f64>,
    /// The inputs of the last step, once one was made.
    pub history: Option<InputHistory>,
    /// The wheels of the current substep, kept so that a step allocates
    /// no wheel list.
    wheels: Vec<ContactWheel>,
    /// The inputs with the wheel positions where the last substep put
    /// them, for the outputs at the end of a step.
    at_end: Vec<f64>,
}

/// The contact track's part of a saved state.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactSnapshot {
    /// The track's part.
    pub track: TrackSnapshot,
    /// `wheel.radius`, m.
    pub wheel_radius: f64,
    /// The wheel flats.
    pub flats: WheelFlats,
    /// Contact forces, N.
    pub forces: Vec<f64>,
    /// The inputs of the last step.
    pub history: Option<InputHistory>,
}

/// Input slots per wheel: x, zWheel, vWheel, aWheel.
const SLOTS: usize = 4;

/// The wheels at the inputs' values, each with its flat's drop.
fn wheels_at(inputs: &[f64], wheels: &mut [ContactWheel], flats: &WheelFlats, radius: f64) {
    for (w, (wheel, slots)) in wheels
        .iter_mut()
        .zip(inputs.chunks_exact(SLOTS))
        .enumerate()
    {
        *wheel = ContactWheel {
            x: slots[0],
            wheel_z: slots[1],
        };
        with_flat(wheel, flats, w, radius);
    }
}

/// A flat lowers the wheel's contact point as a dip lowers the rail top:
/// the compression z_wheel - z_rail - eta loses the flat's drop.
fn with_flat(wheel: &mut ContactWheel, flats: &WheelFlats, w: usize, radius: f64) {
    wheel.wheel_z -= flats.drop(w, wheel.x, radius);
}

/// Wheel `w` `tau` s into the step: its position extrapolated, unless its
/// last move exceeded `jump` m per s, and its displacement moved on with
/// its velocity and acceleration (and the acceleration's derivative, if
/// given).
fn wheel_in_step(
    inputs: &Inputs,
    history: Option<&InputHistory>,
    jump: f64,
    w: usize,
    tau: f64,
) -> ContactWheel {
    let (x, z, v, a) = (SLOTS * w, SLOTS * w + 1, SLOTS * w + 2, SLOTS * w + 3);
    let (u, du) = (inputs.values(), inputs.derivatives());
    let moving = history.filter(|h| (u[x] - h.values[x]).abs() <= jump * h.step);
    ContactWheel {
        x: InputHistory::extrapolate(moving, inputs, x, tau),
        wheel_z: u[z] + (u[v] + (0.5 * u[a] + du[a] * tau / 6.0) * tau) * tau,
    }
}

impl ContactFmu {
    fn hertz(&self) -> Result<f64, ModelFailure> {
        let r = self.wheel_radius;
        if !(r > 0.0 && r.is_finite()) {
            return Err(ModelFailure::Invalid(format!(
                "parameter wheel.radius = {r:e} is outside its valid range (0, inf) m"
            )));
        }
        Ok(hertz_coefficient(r))
    }

    /// The wheel flats' parameters checked, before a model is built on
    /// them.
    fn check_flats(&self) -> Result<(), ModelFailure> {
        self.flats
            .refusal()
            .map_or(Ok(()), |e| Err(ModelFailure::Invalid(e)))
    }
}

impl Fmu2Model for ContactFmu {
    type Binding = Binding;
    type Snapshot = ContactSnapshot;
    type Checkpoint = (LineState, Vec<f64>, Option<InputHistory>);

    const MODEL_IDENTIFIER: &'static str = "TrackSubgradeContact";
    const STATE_MAGIC: &'static [u8; 8] = b"TCFMUST\0";

    fn table() -> VariableTable<Binding> {
        contact_table(WHEELS)
    }

    fn new(table: &VariableTable<Binding>) -> Self {
        Self {
            track: TrackFmu::new(table),
            wheel_radius: DEFAULT_WHEEL_RADIUS,
            flats: WheelFlats::none(WHEELS),
            forces: vec![0.0; WHEELS],
            forces_before: vec![0.0; WHEELS],
            history: None,
            wheels: vec![
                ContactWheel {
                    x: 0.0,
                    wheel_z: 0.0
                };
                WHEELS
            ],
            at_end: vec![0.0; SLOTS * WHEELS],
        }
    }

    fn get_real(&mut self, binding: Binding) -> Option<f64> {
        match binding {
            Binding::ContactForce(i) => Some(self.forces[i]),
            Binding::WheelRadius => Some(self.wheel_radius),
            Binding::Flat(field) => Some(self.flats.get(field)),
            _ => self.track.get_real(binding),
        }
    }

    fn get_integer(&self, binding: Binding) -> Option<i32> {
        self.track.get_integer(binding)
    }

    fn get_boolean(&self, binding: Binding) -> Option<bool> {
        self.track.get_boolean(binding)
    }

    fn set_real(&mut self, binding: Binding, value: f64) {
        match binding {
            Binding::WheelRadius => self.wheel_radius = value,
            Binding::Flat(field) => self.flats.set(field, value),
            _ => self.track.set_real(binding, value),
        }
    }

    fn set_integer(&mut self, binding: Binding, value: i32) {
        self.track.set_integer(binding, value);
    }

    fn set_boolean(&mut self, binding: Binding, value: bool) {
        self.track.set_boolean(binding, value);
    }

    fn get_string(&self, binding: Binding) -> Option<String> {
        self.track.get_string(binding)
    }

    fn set_string(&mut self, binding: Binding, value: &str) {
        self.track.set_string(binding, value);
    }

    fn set_resource_dir(&mut self, dir: Option<&std::path::Path>) {
        self.track.set_resource_dir(dir);
    }

    fn dt(&self) -> f64 {
        self.track.dt()
    }

    fn max_substeps(&self) -> u64 {
        self.track.max_substeps()
    }

    fn initial_outputs(&mut self, inputs: &[f64]) -> Result<(), ModelFailure> {
        let hertz = self.hertz()?;
        self.check_flats()?;
        self.track
            .policy
            .validate()
            .map_err(ModelFailure::Invalid)?;
        let (mut model, solved_for) = self
            .track
            .initial_model()
            .map_err(|e| ModelFailure::Invalid(message(&e)))?;
        if solved_for.as_deref() == Some(inputs) {
            self.track.initial = Some((model, solved_for));
            return Ok(());
        }
        wheels_at(inputs, &mut self.wheels, &self.flats, self.wheel_radius);
        let mut forces = self.forces.clone();
        let solved = model.equilibrate_with_contact(&self.wheels, hertz, &mut forces);
        if solved.is_ok() {
            self.forces = forces;
            self.track.outputs.evaluate(&model, inputs);
        }
        self.track.initial = Some((model, solved.is_ok().then(|| inputs.to_vec())));
        solved.map_err(|e| ModelFailure::Invalid(message(&e)))
    }

    fn build(&mut self, _start_time: f64, inputs: &[f64]) -> Result<String, ModelFailure> {
        let context = "the track model could not be initialized: ";
        let hertz = self
            .hertz()
            .map_err(|e| ModelFailure::Invalid(format!("{context}{e}")))?;
        self.check_flats()
            .map_err(|e| ModelFailure::Invalid(format!("{context}{e}")))?;
        self.track
            .policy
            .validate()
            .map_err(|e| ModelFailure::Invalid(format!("{context}{e}")))?;
        let (mut model, _) = self
            .track
            .initial_model()
            .map_err(|e| failure(context, &e))?;
        wheels_at(inputs, &mut self.wheels, &self.flats, self.wheel_radius);
        let mut forces = self.forces.clone();
        model
            .equilibrate_with_contact(&self.wheels, hertz, &mut forces)
            .map_err(|e| failure(context, &e))?;
        self.forces = forces;
        self.history = None;
        let info = format!(
            "model built: {}, static contact solved, wheel forces {:?} N",
            crate::model::size(&model),
            self.forces
        );
        self.track.outputs.evaluate(&model, inputs);
        self.track.model = Some(model);
        Ok(info)
    }

    fn checkpoint(&self) -> Option<Self::Checkpoint> {
        self.track
            .checkpoint()
            .map(|state| (state, self.forces.clone(), self.history.clone()))
    }

    fn rollback(&mut self, checkpoint: &Self::Checkpoint) -> Result<(), ModelFailure> {
        self.forces.clone_from(&checkpoint.1);
        self.history.clone_from(&checkpoint.2);
        self.track.rollback(&checkpoint.0)
    }

    fn substep(&mut self, inputs: &Inputs, tau: f64, h: f64) -> Result<(), ModelFailure> {
        let hertz = self.hertz()?;
        let params = &self.track.params;
        let jump = params.element_length / params.dt;
        for (w, wheel) in self.wheels.iter_mut().enumerate() {
            *wheel = wheel_in_step(inputs, self.history.as_ref(), jump, w, tau);
            with_flat(wheel, &self.flats, w, self.wheel_radius);
        }
        self.forces_before.clone_from(&self.forces);
        match self.track.model.as_mut() {
            Some(model) => model
                .step_with_contact(h, &self.wheels, hertz, &mut self.forces)
                .map_err(|e| failure("", &e)),
            None => Err(ModelFailure::Invalid("no model".to_owned())),
        }
    }

    /// The contact step leaves the track's state as it was on error but
    /// for a move of the window, which the line undoes, and the forces,
    /// kept before the substep: a one-substep step copies no state
    /// (docs/performance.md, "A step without a copy of the state").
    fn undoes_one_substep(&self) -> bool {
        self.track.model.is_some()
    }

    fn undo_substep(&mut self) -> Result<(), ModelFailure> {
        self.forces.clone_from(&self.forces_before);
        match self.track.model.as_mut() {
            Some(model) => model
                .undo_failed_step()
                .map_err(|e| ModelFailure::Invalid(message(&e))),
            None => Ok(()),
        }
    }

    fn finish_step(&mut self, inputs: &[f64], h: f64, substeps: u64) -> Option<String> {
        InputHistory::record(&mut self.history, inputs, h);
        // The outputs under the wheels where the contact was solved, which
        // is ahead of the held input for a position that was extrapolated.
        self.at_end.copy_from_slice(inputs);
        for (w, wheel) in self.wheels.iter().enumerate() {
            self.at_end[SLOTS * w] = wheel.x;
        }
        self.track.finish_step(&self.at_end, h, substeps)
    }

    fn derivative_refusal(binding: Binding) -> Option<&'static str> {
        matches!(
            binding,
            Binding::WheelDisplacement(_) | Binding::WheelVelocity(_)
        )
        .then_some(
            "the wheel moves with its velocity and acceleration inputs over the step; set \
             wheel[i].vWheel and wheel[i].aWheel (and the derivative of aWheel) instead",
        )
    }

    fn snapshot(&self) -> ContactSnapshot {
        ContactSnapshot {
            track: self.track.snapshot(),
            wheel_radius: self.wheel_radius,
            flats: self.flats.clone(),
            forces: self.forces.clone(),
            history: self.history.clone(),
        }
    }

    fn snapshot_has_model(snapshot: &ContactSnapshot) -> bool {
        snapshot.track.model.is_some()
    }

    fn restore(&mut self, saved: &ContactSnapshot) -> Result<(), ModelFailure> {
        restore(&mut self.track, &saved.track).map_err(ModelFailure::Invalid)?;
        self.wheel_radius = saved.wheel_radius;
        self.flats.clone_from(&saved.flats);
        self.forces.clone_from(&saved.forces);
        self.history.clone_from(&saved.history);
        Ok(())
    }

    fn write_snapshot(snapshot: &ContactSnapshot, w: &mut Writer) {
        snapshot.track.write(w);
        w.f64(snapshot.wheel_radius);
        w.f64(snapshot.flats.length);
        w.f64(snapshot.flats.x);
        w.reals(&snapshot.flats.depths);
        w.reals(&snapshot.forces);
        InputHistory::write(snapshot.history.as_ref(), w);
    }

    fn read_snapshot(
        r: &mut Reader<'_>,
        _table: &VariableTable<Binding>,
    ) -> Result<ContactSnapshot, String> {
        let track = TrackSnapshot::read(r, WHEELS)?;
        let wheel_radius = r.f64("wheel.radius")?;
        if !wheel_radius.is_finite() {
            return Err(format!("wheel.radius = {wheel_radius} is not finite"));
        }
        let length = r.f64("wheel.flat.length")?;
        let x = r.f64("wheel.flat.x")?;
        let depths = r.reals("wheel flat depths")?;
        let flats = WheelFlats { length, x, depths };
        if flats.depths.len() != WHEELS {
            return Err(format!(
                "{} wheel flat depths: {WHEELS} expected",
                flats.depths.len()
            ));
        }
        if let Some(refusal) = flats.refusal() {
            return Err(refusal);
        }
        let forces = r.reals("contact forces")?;
        if forces.len() != WHEELS || forces.iter().any(|f| !(f.is_finite() && *f >= 0.0)) {
            return Err(format!(
                "contact forces {forces:?}: {WHEELS} finite, non-negative values expected"
            ));
        }
        let history = InputHistory::read(r, SLOTS * WHEELS)?;
        Ok(ContactSnapshot {
            track,
            wheel_radius,
            flats,
            forces,
            history,
        })
    }
}
