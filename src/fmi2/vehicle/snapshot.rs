//! The vehicle's part of a saved FMU state and its bytes.
//!
//! Payload layout (after the generic header, see `fmi2::serialize`): the
//! Real parameters as count u32 + f64s in [`PARAMETERS`] order; the four
//! rail-input vectors as count u32 + f64s; dynamics flag u8 and, if set,
//! time f64 and q, v, a, forces as count u32 + f64s.

use super::settings::VehicleSettings;
use super::variables::PARAMETERS;
use super::RailInputs;
use crate::fmi2::serialize::{Reader, Writer};
use crate::vehicle::{Vector, DOFS, WHEELS};
use crate::vehicle_dynamics::VehicleMotion;

/// Time and motion of the vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleDynamics {
    /// Simulation time, s.
    pub time: f64,
    /// Motion and wheel forces at `time`.
    pub motion: VehicleMotion,
}

impl Default for VehicleDynamics {
    fn default() -> Self {
        Self {
            time: 0.0,
            motion: VehicleMotion {
                q: Vector::zeros(),
                v: Vector::zeros(),
                a: Vector::zeros(),
                forces: [0.0; WHEELS],
            },
        }
    }
}

/// Parameters, inputs and (once built) dynamics of the vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleSnapshot {
    /// Parameters.
    pub settings: VehicleSettings,
    /// Rail inputs and their derivatives.
    pub inputs: RailInputs,
    /// Time and motion, once the model is built.
    pub dynamics: Option<VehicleDynamics>,
}

fn fixed<const N: usize>(r: &mut Reader<'_>, what: &str) -> Result<[f64; N], String> {
    let v = r.reals(what)?;
    v.try_into()
        .map_err(|v: Vec<f64>| format!("{what}: {} values where this FMU has {N}", v.len()))
}

impl VehicleSnapshot {
    /// Appends the payload.
    pub fn write(&self, w: &mut Writer) {
        let params: Vec<f64> = PARAMETERS.iter().map(|p| (p.get)(&self.settings)).collect();
        w.reals(&params);
        w.u32(self.settings.max_substeps as u32);
        let i = &self.inputs;
        for v in [&i.z, &i.eta, &i.dz, &i.deta] {
            w.reals(v);
        }
        match &self.dynamics {
            None => w.u8(0),
            Some(d) => {
                w.u8(1);
                w.f64(d.time);
                let m = &d.motion;
                for v in [&m.q, &m.v, &m.a] {
                    w.reals(v.as_slice());
                }
                w.reals(&m.forces);
            }
        }
    }

    /// Parses the payload.
    pub fn read(r: &mut Reader<'_>) -> Result<Self, String> {
        let mut settings = VehicleSettings::default();
        r.expect_len("Real parameters", PARAMETERS.len())?;
        for p in PARAMETERS {
            (p.set)(&mut settings, r.f64(p.name)?);
        }
        settings.max_substeps = r.u32("solver.maxSubsteps")? as i32;
        let inputs = RailInputs {
            z: fixed(r, "rail displacements")?,
            eta: fixed(r, "irregularities")?,
            dz: fixed(r, "rail displacement derivatives")?,
            deta: fixed(r, "irregularity derivatives")?,
        };
        let dynamics = match r.u8("dynamics flag")? {
            0 => None,
            1 => {
                let time = r.f64("time")?;
                let q: [f64; DOFS] = fixed(r, "displacements")?;
                let v: [f64; DOFS] = fixed(r, "velocities")?;
                let a: [f64; DOFS] = fixed(r, "accelerations")?;
                Some(VehicleDynamics {
                    time,
                    motion: VehicleMotion {
                        q: Vector::from(q),
                        v: Vector::from(v),
                        a: Vector::from(a),
                        forces: fixed(r, "wheel forces")?,
                    },
                })
            }
            f => return Err(format!("dynamics flag {f} is neither 0 nor 1")),
        };
        Ok(Self {
            settings,
            inputs,
            dynamics,
        })
    }
}
