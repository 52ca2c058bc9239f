//! The vehicle FMU's parameters: the half-car data plus running speed,
//! start position and internal step.

use crate::error::ModelError;
use crate::vehicle::VehicleParams;

/// Everything fixed at the end of initialization.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleSettings {
    /// Half-car data.
    pub vehicle: VehicleParams,
    /// Running speed, m/s.
    pub speed: f64,
    /// Car-body centre position at t = 0, m.
    pub start_x: f64,
    /// Internal step, s.
    pub dt: f64,
    /// Largest substep count of one communication step, -.
    pub max_substeps: i32,
}

impl Default for VehicleSettings {
    fn default() -> Self {
        Self {
            vehicle: VehicleParams::default(),
            speed: 250.0 / 3.6,
            start_x: 219.48,
            dt: 1e-4,
            max_substeps: 100_000,
        }
    }
}

impl VehicleSettings {
    /// Checks every value; the message names the parameter, the value and
    /// the valid range.
    pub fn validate(&self) -> Result<(), ModelError> {
        self.vehicle.validate()?;
        if !(self.speed >= 0.0 && self.speed <= 200.0) {
            return Err(ModelError::parameter(
                "vehicle.speed",
                self.speed,
                "[0, 200]",
            ));
        }
        if !self.start_x.is_finite() {
            return Err(ModelError::parameter(
                "vehicle.startX",
                self.start_x,
                "(-inf, inf)",
            ));
        }
        if !(self.dt >= 1e-7 && self.dt <= 1e-2) {
            return Err(ModelError::parameter("solver.dt", self.dt, "[1e-07, 0.01]"));
        }
        if self.max_substeps < 1 {
            return Err(ModelError::parameter(
                "solver.maxSubsteps",
                f64::from(self.max_substeps),
                "[1, 2147483647]",
            ));
        }
        Ok(())
    }
}
