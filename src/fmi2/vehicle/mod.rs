//! The vehicle FMU (the paper's CRH2C half car) as an [`Fmu2Model`]:
//! rail displacement and irregularity under each wheel in, wheel-rail
//! forces, wheel positions and car-body motion out. The physics is
//! [`crate::vehicle_dynamics`]; this module only holds inputs, parameters
//! and the clock.

pub mod settings;
pub mod snapshot;
pub mod variables;

use super::model::Fmu2Model;
use super::serialize::{Reader, Writer};
use super::variables::VariableTable;
use crate::vehicle::WHEELS;
use crate::vehicle_dynamics::{VehicleIntegrator, VehicleMotion};
use settings::VehicleSettings;
use snapshot::{VehicleDynamics, VehicleSnapshot};
use variables::{Binding, PARAMETERS};

/// Rail inputs under each wheel and their time derivatives, m and m/s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailInputs {
    /// `wheel[i].zRail`, m.
    pub z: [f64; WHEELS],
    /// `wheel[i].eta`, m.
    pub eta: [f64; WHEELS],
    /// d zRail / dt over the next step, m/s.
    pub dz: [f64; WHEELS],
    /// d eta / dt over the next step, m/s.
    pub deta: [f64; WHEELS],
}

impl RailInputs {
    /// Rail top (displacement plus irregularity) `tau` s into the step, m.
    pub fn rail_top(&self, tau: f64) -> [f64; WHEELS] {
        std::array::from_fn(|w| self.z[w] + self.eta[w] + (self.dz[w] + self.deta[w]) * tau)
    }

    fn advance(&mut self, h: f64) {
        for w in 0..WHEELS {
            self.z[w] += self.dz[w] * h;
            self.eta[w] += self.deta[w] * h;
        }
        self.dz = [0.0; WHEELS];
        self.deta = [0.0; WHEELS];
    }
}

/// The vehicle behind the FMU.
pub struct VehicleFmu {
    /// Parameters.
    pub settings: VehicleSettings,
    /// Rail inputs.
    pub inputs: RailInputs,
    /// Integrator, built at fmi2ExitInitializationMode.
    pub integrator: Option<VehicleIntegrator>,
    /// Time, s, and motion; zero before the build.
    pub dynamics: VehicleDynamics,
}

impl VehicleFmu {
    fn wheel_x(&self, w: usize) -> f64 {
        let centre = self.settings.start_x + self.settings.speed * self.dynamics.time;
        centre + self.settings.vehicle.wheel_offsets()[w]
    }
}

fn no_model() -> String {
    "no model: fmi2ExitInitializationMode did not succeed".to_owned()
}

impl Fmu2Model for VehicleFmu {
    type Binding = Binding;
    type Snapshot = VehicleSnapshot;
    type Checkpoint = VehicleDynamics;

    const MODEL_IDENTIFIER: &'static str = "VehicleCRH2C";
    const STATE_MAGIC: &'static [u8; 8] = b"VCFMUST\0";

    fn table() -> VariableTable<Binding> {
        variables::table()
    }

    fn new(_table: &VariableTable<Binding>) -> Self {
        Self {
            settings: VehicleSettings::default(),
            inputs: RailInputs::default(),
            integrator: None,
            dynamics: VehicleDynamics::default(),
        }
    }

    fn get_real(&self, binding: Binding) -> Option<f64> {
        let m = &self.dynamics.motion;
        Some(match binding {
            Binding::Parameter(k) => (PARAMETERS[k].get)(&self.settings),
            Binding::RailZ(w) => self.inputs.z[w],
            Binding::Eta(w) => self.inputs.eta[w],
            Binding::WheelX(w) => self.wheel_x(w),
            Binding::WheelForce(w) => m.forces[w],
            Binding::WheelZ(w) => m.q[6 + w],
            Binding::BodyZ => m.q[0],
            Binding::BodyA => m.a[0],
            Binding::BodyPitch => m.q[1],
            Binding::MaxSubsteps => return None,
        })
    }

    fn get_integer(&self, binding: Binding) -> Option<i32> {
        (binding == Binding::MaxSubsteps).then_some(self.settings.max_substeps)
    }

    fn get_boolean(&self, _binding: Binding) -> Option<bool> {
        None
    }

    fn set_real(&mut self, binding: Binding, value: f64) {
        match binding {
            Binding::Parameter(k) => (PARAMETERS[k].set)(&mut self.settings, value),
            Binding::RailZ(w) => self.inputs.z[w] = value,
            Binding::Eta(w) => self.inputs.eta[w] = value,
            _ => {}
        }
    }

    fn set_integer(&mut self, binding: Binding, value: i32) {
        if binding == Binding::MaxSubsteps {
            self.settings.max_substeps = value;
        }
    }

    fn set_boolean(&mut self, _binding: Binding, _value: bool) {}

    fn set_derivative(&mut self, binding: Binding, value: f64) {
        match binding {
            Binding::RailZ(w) => self.inputs.dz[w] = value,
            Binding::Eta(w) => self.inputs.deta[w] = value,
            _ => {}
        }
    }

    fn dt(&self) -> f64 {
        self.settings.dt
    }

    fn max_substeps(&self) -> u64 {
        u64::try_from(self.settings.max_substeps).unwrap_or(0)
    }

    fn initial_outputs(&mut self) -> Result<(), String> {
        self.settings.validate().map_err(|e| e.to_string())?;
        let integrator =
            VehicleIntegrator::new(self.settings.vehicle.clone()).map_err(|e| e.to_string())?;
        self.dynamics.motion = integrator
            .equilibrium(&self.inputs.rail_top(0.0))
            .map_err(|e| e.to_string())?;
        Ok(())
    }

    fn build(&mut self, start_time: f64) -> Result<String, String> {
        let fail =
            |e: crate::ModelError| format!("the vehicle model could not be initialized: {e}");
        self.settings.validate().map_err(fail)?;
        let integrator = VehicleIntegrator::new(self.settings.vehicle.clone()).map_err(fail)?;
        let motion = integrator
            .equilibrium(&self.inputs.rail_top(0.0))
            .map_err(fail)?;
        self.dynamics = VehicleDynamics {
            time: start_time,
            motion,
        };
        self.integrator = Some(integrator);
        Ok(format!(
            "vehicle built: static equilibrium solved, wheel forces {:?} N",
            motion.forces
        ))
    }

    fn checkpoint(&self) -> Result<VehicleDynamics, String> {
        self.integrator
            .as_ref()
            .map(|_| self.dynamics)
            .ok_or_else(no_model)
    }

    fn rollback(&mut self, checkpoint: &VehicleDynamics) -> Result<(), String> {
        self.dynamics = *checkpoint;
        Ok(())
    }

    fn substep(&mut self, tau: f64, h: f64) -> Result<(), String> {
        let rail_top = self.inputs.rail_top(tau);
        let integrator = self.integrator.as_mut().ok_or_else(no_model)?;
        let motion: VehicleMotion = integrator
            .step(&self.dynamics.motion, h, &rail_top)
            .map_err(|e| e.to_string())?;
        self.dynamics = VehicleDynamics {
            time: self.dynamics.time + h,
            motion,
        };
        Ok(())
    }

    fn finish_step(&mut self, h: f64) {
        self.inputs.advance(h);
    }

    fn snapshot(&self) -> VehicleSnapshot {
        VehicleSnapshot {
            settings: self.settings.clone(),
            inputs: self.inputs,
            dynamics: self.integrator.as_ref().map(|_| self.dynamics),
        }
    }

    fn snapshot_has_model(snapshot: &VehicleSnapshot) -> bool {
        snapshot.dynamics.is_some()
    }

    fn restore(&mut self, saved: &VehicleSnapshot) -> Result<(), String> {
        let integrator = match saved.dynamics {
            Some(_) => Some(
                VehicleIntegrator::new(saved.settings.vehicle.clone())
                    .map_err(|e| format!("the saved parameters do not build a model: {e}"))?,
            ),
            None => None,
        };
        self.integrator = integrator;
        self.settings = saved.settings.clone();
        self.inputs = saved.inputs;
        self.dynamics = saved.dynamics.unwrap_or_default();
        Ok(())
    }

    fn write_snapshot(snapshot: &VehicleSnapshot, w: &mut Writer) {
        snapshot.write(w);
    }

    fn read_snapshot(
        r: &mut Reader<'_>,
        _table: &VariableTable<Binding>,
    ) -> Result<VehicleSnapshot, String> {
        VehicleSnapshot::read(r)
    }
}
