//! `VehicleCRH2CForceIn` as an [`Fmu2Model`]: the half car of
//! [`VehicleFmu`] driven by the wheel–rail forces of a track that holds the
//! contact (`TrackSubgradeContact`), returning the wheel motion. The
//! instance holds the inputs: slot 3i is `wheel[i+1].zRail`, 3i + 1
//! `wheel[i+1].eta` (both read only for the static state) and 3i + 2
//! `wheel[i+1].F`, and slot 3 WHEELS `track.time`.
//!
//! Over a step the forces follow their input derivatives where the master
//! sets them; otherwise they are extrapolated along the line through their
//! values at the last two communication points, which is what makes a plain
//! master's one-step-late forces second order in time. When `track.time`
//! says the forces are already those of the step's end (a Gauss–Seidel
//! master that stepped the track first), they go along the line from the
//! last step's values to them instead: extrapolating them a step further
//! would put them a step ahead.

use fmi2::bytes::{Reader, Writer};
use fmi2::error::ModelFailure;
use fmi2::input_history::InputHistory;
use fmi2::inputs::Inputs;
use fmi2::model::Fmu2Model;
use fmi2::variables::VariableTable;
use track_subgrade::vehicle::WHEELS;
use track_subgrade::vehicle_dynamics::{VehicleIntegrator, VehicleMotion};

use crate::model::{failure, VehicleFmu};
use crate::snapshot::{VehicleDynamics, VehicleSnapshot};
use crate::variables::{table_for, Binding, Interface, TRACK_TIME_UNSET};

/// Input slots per wheel: zRail, eta, F.
const SLOTS: usize = 3;

/// Input slot of `track.time`.
const TRACK_TIME: usize = SLOTS * WHEELS;

/// Which time the force inputs of a step hold for.
#[derive(Debug, Clone, Copy, PartialEq)]
enum ForceTiming {
    /// The step's start: a Jacobi master, or `track.time` not connected.
    StepStart,
    /// The step's end of a step of `h` s, from the forces `from` N at its
    /// start.
    StepEnd { h: f64, from: [f64; WHEELS] },
}

/// The timing `track.time` = `time` s gives the forces of a step from `t`
/// of `h` s. Both sides compute t + h in the same arithmetic, and the
/// track's time is its instance's, so a millionth of the step is ample.
fn force_timing(time: f64, t: f64, h: f64) -> Result<ForceTiming, String> {
    let tolerance = 1e-6 * h;
    if (time - (t + h)).abs() <= tolerance {
        Ok(ForceTiming::StepEnd {
            h,
            from: [0.0; WHEELS],
        })
    } else if (time - t).abs() <= tolerance || time == TRACK_TIME_UNSET {
        Ok(ForceTiming::StepStart)
    } else {
        Err(format!(
            "input track.time = {time} s is neither the step's start t = {t} s, nor its end t + h = {} s, nor {TRACK_TIME_UNSET} (not connected)",
            t + h
        ))
    }
}

/// The force-in vehicle behind the FMU.
pub struct ForceInVehicle {
    /// Parameters, integrator and motion, as in `VehicleCRH2C`.
    pub vehicle: VehicleFmu,
    /// The inputs of the last step, once one was made.
    pub history: Option<InputHistory>,
    /// Which time this step's forces hold for.
    timing: ForceTiming,
}

/// The force-in vehicle's part of a saved state.
#[derive(Debug, Clone, PartialEq)]
pub struct ForceInSnapshot {
    /// Parameters and motion.
    pub vehicle: VehicleSnapshot,
    /// The inputs of the last step.
    pub history: Option<InputHistory>,
}

fn input_forces(inputs: &[f64]) -> [f64; WHEELS] {
    std::array::from_fn(|w| inputs[SLOTS * w + 2])
}

/// The static state on the rail under the wheels. Placed on the rail it
/// is given, the car would load it with its static loads P and press it
/// down further than a track solve under forces F did. Where the track has
/// carried forces, the rail under wheel w is taken as zRail_w + c (P_w -
/// F_w): one Newton step on the joint static state, with c = sum(zRail) /
/// sum(F) the rail's deflection per newton in the track's own solve (the
/// Hertz part of the step is exact, as the car stands on the corrected rail
/// with its Hertz springs). A master passing values back and forth before
/// the first step so reaches the joint static state in a few passes, where
/// the plain fixed point, with the Hertz spring about 13 times stiffer than
/// the rail, needs dozens.
fn static_state(
    integrator: &VehicleIntegrator,
    inputs: &[f64],
) -> Result<VehicleMotion, track_subgrade::ModelError> {
    let rail: [f64; WHEELS] = std::array::from_fn(|w| inputs[SLOTS * w]);
    let eta: [f64; WHEELS] = std::array::from_fn(|w| inputs[SLOTS * w + 1]);
    let forces = input_forces(inputs);
    let on_given_rail = integrator.equilibrium(&std::array::from_fn(|w| rail[w] + eta[w]))?;
    let carried: f64 = forces.iter().sum();
    if carried <= 0.0 {
        return Ok(on_given_rail);
    }
    let compliance = rail.iter().sum::<f64>() / carried;
    let loaded: [f64; WHEELS] = std::array::from_fn(|w| {
        rail[w] + eta[w] + compliance * (on_given_rail.forces[w] - forces[w])
    });
    integrator.equilibrium(&loaded)
}

impl ForceInVehicle {
    /// Wheel forces `tau` s into the step, N.
    fn forces_at(&self, inputs: &Inputs, tau: f64) -> [f64; WHEELS] {
        std::array::from_fn(|w| {
            let slot = SLOTS * w + 2;
            match self.timing {
                ForceTiming::StepStart => {
                    InputHistory::extrapolate(self.history.as_ref(), inputs, slot, tau)
                }
                ForceTiming::StepEnd { h, from } => {
                    from[w] + (inputs.values()[slot] - from[w]) * tau / h
                }
            }
        })
    }
}

impl Fmu2Model for ForceInVehicle {
    type Binding = Binding;
    type Snapshot = ForceInSnapshot;
    type Checkpoint = (VehicleDynamics, Option<InputHistory>);

    const MODEL_IDENTIFIER: &'static str = "VehicleCRH2CForceIn";
    const STATE_MAGIC: &'static [u8; 8] = b"VFFMUST\0";

    fn table() -> VariableTable<Binding> {
        table_for(Interface::ForceIn)
    }

    fn new(table: &VariableTable<Binding>) -> Self {
        Self {
            vehicle: VehicleFmu::new(table),
            history: None,
            timing: ForceTiming::StepStart,
        }
    }

    fn get_real(&mut self, binding: Binding) -> Option<f64> {
        self.vehicle.get_real(binding)
    }

    fn get_integer(&self, binding: Binding) -> Option<i32> {
        self.vehicle.get_integer(binding)
    }

    fn get_boolean(&self, binding: Binding) -> Option<bool> {
        self.vehicle.get_boolean(binding)
    }

    fn set_real(&mut self, binding: Binding, value: f64) {
        self.vehicle.set_real(binding, value);
    }

    fn set_integer(&mut self, binding: Binding, value: i32) {
        self.vehicle.set_integer(binding, value);
    }

    fn set_boolean(&mut self, binding: Binding, value: bool) {
        self.vehicle.set_boolean(binding, value);
    }

    fn dt(&self) -> f64 {
        self.vehicle.dt()
    }

    fn max_substeps(&self) -> u64 {
        self.vehicle.max_substeps()
    }

    fn initial_outputs(&mut self, inputs: &[f64]) -> Result<(), ModelFailure> {
        let integrator = self.vehicle.validate("")?;
        self.vehicle.dynamics.motion =
            static_state(&integrator, inputs).map_err(|e| failure("", &e))?;
        Ok(())
    }

    fn build(&mut self, start_time: f64, inputs: &[f64]) -> Result<String, ModelFailure> {
        let context = "the vehicle model could not be initialized: ";
        let integrator = self.vehicle.validate(context)?;
        let motion = static_state(&integrator, inputs).map_err(|e| failure(context, &e))?;
        self.vehicle.dynamics = VehicleDynamics {
            time: start_time,
            motion,
        };
        self.vehicle.integrator = Some(integrator);
        self.history = None;
        Ok(format!(
            "vehicle built: static state solved, wheel loads {:?} N",
            motion.forces
        ))
    }

    fn checkpoint(&self) -> Option<Self::Checkpoint> {
        self.vehicle
            .checkpoint()
            .map(|dynamics| (dynamics, self.history.clone()))
    }

    fn rollback(&mut self, checkpoint: &Self::Checkpoint) -> Result<(), ModelFailure> {
        self.history.clone_from(&checkpoint.1);
        self.vehicle.rollback(&checkpoint.0)
    }

    fn begin_step(&mut self, t: f64, h: f64, inputs: &Inputs) -> Result<(), ModelFailure> {
        let mut timing =
            force_timing(inputs.values()[TRACK_TIME], t, h).map_err(ModelFailure::Invalid)?;
        if let ForceTiming::StepEnd { from, .. } = &mut timing {
            // The forces at the step's start: the last step's inputs, or
            // before the first step the static state's.
            *from = std::array::from_fn(|w| {
                self.history
                    .as_ref()
                    .map_or(self.vehicle.dynamics.motion.forces[w], |history| {
                        history.values[SLOTS * w + 2]
                    })
            });
            if let Some(w) = (0..WHEELS).find(|w| inputs.derivatives()[SLOTS * w + 2] != 0.0) {
                return Err(ModelFailure::Invalid(format!(
                    "wheel[{}].F has an input derivative, but track.time says the forces are the step's end values, which have none",
                    w + 1
                )));
            }
        }
        self.timing = timing;
        Ok(())
    }

    fn substep(&mut self, inputs: &Inputs, tau: f64, h: f64) -> Result<(), ModelFailure> {
        let forces = self.forces_at(inputs, tau);
        let v = &mut self.vehicle;
        let integrator = v
            .integrator
            .as_mut()
            .ok_or_else(|| ModelFailure::Invalid("no model".to_owned()))?;
        let motion = integrator
            .step_with_forces(&v.dynamics.motion, h, &forces)
            .map_err(|e| failure("", &e))?;
        v.dynamics = VehicleDynamics {
            time: v.dynamics.time + h,
            motion,
        };
        Ok(())
    }

    fn finish_step(&mut self, inputs: &[f64], h: f64, _substeps: u64) -> Option<String> {
        InputHistory::record(&mut self.history, inputs, h);
        None
    }

    fn snapshot(&self) -> ForceInSnapshot {
        ForceInSnapshot {
            vehicle: self.vehicle.snapshot(),
            history: self.history.clone(),
        }
    }

    fn snapshot_has_model(snapshot: &ForceInSnapshot) -> bool {
        VehicleFmu::snapshot_has_model(&snapshot.vehicle)
    }

    fn restore(&mut self, saved: &ForceInSnapshot) -> Result<(), ModelFailure> {
        self.vehicle.restore(&saved.vehicle)?;
        self.history.clone_from(&saved.history);
        Ok(())
    }

    fn write_snapshot(snapshot: &ForceInSnapshot, w: &mut Writer) {
        snapshot.vehicle.write(w);
        InputHistory::write(snapshot.history.as_ref(), w);
    }

    fn read_snapshot(
        r: &mut Reader<'_>,
        _table: &VariableTable<Binding>,
    ) -> Result<ForceInSnapshot, String> {
        let vehicle = VehicleSnapshot::read(r)?;
        let history = InputHistory::read(r, TRACK_TIME + 1)?;
        Ok(ForceInSnapshot { vehicle, history })
    }
}
