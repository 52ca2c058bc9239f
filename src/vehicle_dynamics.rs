//! Time stepping of the half car of [`crate::vehicle`] on a prescribed
//! rail: Newmark average acceleration (beta = 1/4, gamma = 1/2), the same
//! form as the vehicle half of [`crate::coupled`],
//!
//! q+ = q_p + beta h^2 a+,  v+ = v_p + gamma h a+,
//! q_p = q + h v + (1/2 - beta) h^2 a,  v_p = v + (1 - gamma) h a,
//! (M + gamma h C + beta h^2 K) a+ = g - E F+ - C v_p - K q_p,
//!
//! where E puts the four wheel forces on the wheelset dofs. The end-of-step
//! Hertz forces F+ = F_H(z_w+(F+) - r+) against the end-of-step rail top r+
//! are solved implicitly by Newton on these four equations, so with the
//! same step the result is exactly the vehicle side of the monolithic fixed
//! point.

use crate::error::ModelError;
use crate::vehicle::{self, Matrix, Vector, VehicleParams, WHEELS};

const BETA: f64 = 0.25;
const GAMMA: f64 = 0.5;
/// Newton tolerance on the wheel forces, relative to the static wheel load.
const FORCE_TOLERANCE: f64 = 1e-11;
const MAX_NEWTON: usize = 50;

/// Displacement (m, rad), velocity and acceleration of the ten dofs, and
/// the wheel-rail forces (N, on the rail, downward positive) that go with
/// them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleMotion {
    /// Displacements q, m and rad.
    pub q: Vector,
    /// Velocities, m/s and rad/s.
    pub v: Vector,
    /// Accelerations, m/s^2 and rad/s^2.
    pub a: Vector,
    /// Wheel-rail forces, N.
    pub forces: [f64; WHEELS],
}

/// The vehicle's matrices and the effective matrix of the last step size.
#[derive(Debug, Clone)]
pub struct VehicleIntegrator {
    params: VehicleParams,
    mass: Matrix,
    damping: Matrix,
    stiffness: Matrix,
    gravity: Vector,
    hertz: f64,
    /// Step size, s, of `effective_inverse`.
    step: f64,
    effective_inverse: Matrix,
}

impl VehicleIntegrator {
    /// Checks the parameters and assembles the matrices.
    pub fn new(params: VehicleParams) -> Result<Self, ModelError> {
        params.validate()?;
        Ok(Self {
            mass: params.mass(),
            damping: params.damping(),
            stiffness: params.stiffness(),
            gravity: params.gravity(),
            hertz: params.hertz_coefficient(),
            step: f64::NAN,
            effective_inverse: Matrix::zeros(),
            params,
        })
    }

    /// The vehicle data.
    pub fn params(&self) -> &VehicleParams {
        &self.params
    }

    /// Static equilibrium on rail tops `rail_top` m (displacement plus
    /// irregularity): zero velocity, the acceleration that goes with it.
    pub fn equilibrium(&self, rail_top: &[f64; WHEELS]) -> Result<VehicleMotion, ModelError> {
        let q = vehicle::static_state(&self.params, rail_top)?;
        let forces = vehicle::contact_forces(&self.params, &q, rail_top);
        let mut load = self.gravity - self.stiffness * q;
        for w in 0..WHEELS {
            load[6 + w] -= forces[w];
        }
        // M is diagonal and positive (validated).
        let a = load.component_div(&self.mass.diagonal());
        Ok(VehicleMotion {
            q,
            v: Vector::zeros(),
            a,
            forces,
        })
    }

    fn prepare(&mut self, h: f64) -> Result<(), ModelError> {
        if self.step == h {
            return Ok(());
        }
        let effective = self.mass + self.damping * (GAMMA * h) + self.stiffness * (BETA * h * h);
        self.effective_inverse = effective
            .try_inverse()
            .ok_or_else(|| ModelError::Solver("vehicle effective matrix is singular".into()))?;
        self.step = h;
        Ok(())
    }

    /// One step of `h` s from `m` under wheel-rail forces `forces` N,
    /// upward on the wheels, held over the step: the vehicle's side of a
    /// track that solves the contact itself.
    pub fn step_with_forces(
        &mut self,
        m: &VehicleMotion,
        h: f64,
        forces: &[f64; WHEELS],
    ) -> Result<VehicleMotion, ModelError> {
        self.prepare(h)?;
        let q_pred = m.q + m.v * h + m.a * ((0.5 - BETA) * h * h);
        let v_pred = m.v + m.a * ((1.0 - GAMMA) * h);
        let mut contact = Vector::zeros();
        for w in 0..WHEELS {
            contact[6 + w] = forces[w];
        }
        let a = self.effective_inverse
            * (self.gravity - self.damping * v_pred - self.stiffness * q_pred - contact);
        Ok(VehicleMotion {
            q: q_pred + a * (BETA * h * h),
            v: v_pred + a * (GAMMA * h),
            a,
            forces: *forces,
        })
    }

    /// The wheel forces, N, to hold over the next step of `substeps`
    /// substeps of `dt` s from `m`, such that the Hertz contact closes at
    /// that step's end on a rail whose top there is `rail_top` m plus
    /// `compliance` (m/N, row-major) times the forces' change from `held`
    /// N: the vehicle's side of a track that takes the forces and reports
    /// its compliance. The wheels follow the forces linearly, so their end
    /// displacements are probed with one zero and one unit force each.
    pub fn forces_for_next_step(
        &mut self,
        m: &VehicleMotion,
        dt: f64,
        substeps: usize,
        rail_top: &[f64; WHEELS],
        compliance: &[[f64; WHEELS]; WHEELS],
        held: &[f64; WHEELS],
    ) -> Result<[f64; WHEELS], ModelError> {
        let scale = self.params.weight() / WHEELS as f64;
        let mut end = |forces: &[f64; WHEELS]| -> Result<[f64; WHEELS], ModelError> {
            let mut motion = *m;
            for _ in 0..substeps {
                motion = self.step_with_forces(&motion, dt, forces)?;
            }
            Ok(std::array::from_fn(|w| motion.q[6 + w]))
        };
        let free = end(&[0.0; WHEELS])?;
        // sensitivity[w][j]: m of wheel w's end displacement per N of force j.
        let mut sensitivity = [[0.0; WHEELS]; WHEELS];
        for j in 0..WHEELS {
            let mut unit = [0.0; WHEELS];
            unit[j] = scale;
            let probed = end(&unit)?;
            for w in 0..WHEELS {
                sensitivity[w][j] = (probed[w] - free[w]) / scale;
            }
        }
        close_contact(
            self.hertz,
            scale,
            &free,
            &sensitivity,
            rail_top,
            compliance,
            held,
            held.map(|x| x.max(0.0)),
        )
    }

    /// One step of `h` s from `m` to a rail whose top at the end of the
    /// step is `rail_top` m; the forces of `m` start the Newton iteration.
    pub fn step(
        &mut self,
        m: &VehicleMotion,
        h: f64,
        rail_top: &[f64; WHEELS],
    ) -> Result<VehicleMotion, ModelError> {
        self.prepare(h)?;
        let q_pred = m.q + m.v * h + m.a * ((0.5 - BETA) * h * h);
        let v_pred = m.v + m.a * ((1.0 - GAMMA) * h);
        // Acceleration without contact forces, and the wheel displacements
        // it gives.
        let free = self.effective_inverse
            * (self.gravity - self.damping * v_pred - self.stiffness * q_pred);
        let bh2 = BETA * h * h;
        // Each N of wheel force j moves wheel w by sensitivity[w][j] m.
        let sensitivity: [[f64; WHEELS]; WHEELS] = std::array::from_fn(|w| {
            std::array::from_fn(|j| -bh2 * self.effective_inverse[(6 + w, 6 + j)])
        });
        let z_free: [f64; WHEELS] = std::array::from_fn(|w| q_pred[6 + w] + bh2 * free[6 + w]);
        let scale = self.params.weight() / WHEELS as f64;
        let f = close_contact(
            self.hertz,
            scale,
            &z_free,
            &sensitivity,
            rail_top,
            &[[0.0; WHEELS]; WHEELS],
            &[0.0; WHEELS],
            m.forces.map(|x| x.max(0.0)),
        )?;
        let mut contact = Vector::zeros();
        for w in 0..WHEELS {
            contact[6 + w] = f[w];
        }
        let a = free - self.effective_inverse * contact;
        Ok(VehicleMotion {
            q: q_pred + a * bh2,
            v: v_pred + a * (GAMMA * h),
            a,
            forces: f,
        })
    }
}

/// The wheel–rail forces, N, that close the Hertz contact (coefficient
/// `hertz`) at a step's end, by Newton's method from `start`: wheel w ends
/// at `free[w]` + sum_j `sensitivity[w][j]` F_j m, the rail top under it
/// at `rail_top[w]` + sum_j `compliance[w][j]` (F_j - `held[j]`) m.
/// Converged when every residual is below the tolerance times `scale` N.
#[allow(clippy::too_many_arguments)]
fn close_contact(
    hertz: f64,
    scale: f64,
    free: &[f64; WHEELS],
    sensitivity: &[[f64; WHEELS]; WHEELS],
    rail_top: &[f64; WHEELS],
    compliance: &[[f64; WHEELS]; WHEELS],
    held: &[f64; WHEELS],
    start: [f64; WHEELS],
) -> Result<[f64; WHEELS], ModelError> {
    let mut f = start;
    for _ in 0..MAX_NEWTON {
        let mut residual = nalgebra::SVector::<f64, WHEELS>::zeros();
        let mut jacobian = nalgebra::SMatrix::<f64, WHEELS, WHEELS>::identity();
        for w in 0..WHEELS {
            let wheel = free[w] + (0..WHEELS).map(|j| sensitivity[w][j] * f[j]).sum::<f64>();
            let rail = rail_top[w]
                + (0..WHEELS)
                    .map(|j| compliance[w][j] * (f[j] - held[j]))
                    .sum::<f64>();
            let dz = wheel - rail;
            residual[w] = f[w] - vehicle::hertz_force(dz, hertz);
            let slope = vehicle::hertz_stiffness(dz, hertz);
            for j in 0..WHEELS {
                jacobian[(w, j)] -= slope * (sensitivity[w][j] - compliance[w][j]);
            }
        }
        if residual.amax() < FORCE_TOLERANCE * scale {
            return Ok(f);
        }
        let delta = jacobian
            .lu()
            .solve(&residual)
            .ok_or_else(|| ModelError::Solver("vehicle contact Jacobian is singular".into()))?;
        for w in 0..WHEELS {
            f[w] -= delta[w];
        }
        if f.iter().any(|x| !x.is_finite()) {
            break;
        }
    }
    Err(ModelError::Solver(format!(
        "the wheel-rail forces did not converge in {MAX_NEWTON} Newton iterations"
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equilibrium_is_kept_on_a_rigid_rail() {
        let mut i = VehicleIntegrator::new(VehicleParams::default()).unwrap();
        let m0 = i.equilibrium(&[0.0; WHEELS]).unwrap();
        let mut m = m0;
        for _ in 0..100 {
            m = i.step(&m, 1e-4, &[0.0; WHEELS]).unwrap();
        }
        for w in 0..WHEELS {
            assert!((m.forces[w] - m0.forces[w]).abs() < 1e-9 * m0.forces[w]);
        }
    }

    #[test]
    fn forces_match_hertz_at_the_end_of_the_step() {
        let p = VehicleParams::default();
        let mut i = VehicleIntegrator::new(p.clone()).unwrap();
        let m0 = i.equilibrium(&[0.0; WHEELS]).unwrap();
        let rail = [1e-4, 0.0, -5e-5, 2e-5];
        let m = i.step(&m0, 1e-4, &rail).unwrap();
        let hertz = vehicle::contact_forces(&p, &m.q, &rail);
        for (f, h) in m.forces.iter().zip(hertz) {
            assert!((f - h).abs() < 1e-9 * m0.forces[0]);
        }
        assert!(m.forces[0] < m0.forces[0], "a lower rail unloads the wheel");
    }

    /// Held over the next step (two substeps), the predicted forces close
    /// the Hertz contact at its end with the wheels where the car's own
    /// steps put them and the rail where the compliance says, to the
    /// Newton tolerance.
    #[test]
    fn forces_for_the_next_step_close_the_contact_at_its_end() {
        let p = VehicleParams::default();
        let mut i = VehicleIntegrator::new(p.clone()).unwrap();
        let m0 = i.equilibrium(&[0.0; WHEELS]).unwrap();
        let rail = [1e-5, 0.0, -5e-6, 2e-6];
        let held = [60e3, 70e3, 65e3, 75e3];
        let mut compliance = [[0.0; WHEELS]; WHEELS];
        for (w, row) in compliance.iter_mut().enumerate() {
            row[w] = 1.1e-10;
            row[(w + 1) % WHEELS] = 1e-13;
        }
        let (dt, substeps) = (5e-5, 2);
        let f = i
            .forces_for_next_step(&m0, dt, substeps, &rail, &compliance, &held)
            .unwrap();
        let mut m = m0;
        for _ in 0..substeps {
            m = i.step_with_forces(&m, dt, &f).unwrap();
        }
        let load = p.weight() / WHEELS as f64;
        for w in 0..WHEELS {
            let top = rail[w]
                + (0..WHEELS)
                    .map(|j| compliance[w][j] * (f[j] - held[j]))
                    .sum::<f64>();
            let hertz = vehicle::hertz_force(m.q[6 + w] - top, p.hertz_coefficient());
            assert!(
                (f[w] - hertz).abs() < 1e-9 * load,
                "wheel {w}: {} vs {hertz} N",
                f[w]
            );
        }
    }

    /// On a rail that does not yield, the prediction for one substep is
    /// the implicit step's own end-of-step force.
    #[test]
    fn without_compliance_the_prediction_is_the_implicit_step() {
        let mut i = VehicleIntegrator::new(VehicleParams::default()).unwrap();
        let m0 = i.equilibrium(&[0.0; WHEELS]).unwrap();
        let rail = [1e-5, 0.0, -5e-6, 2e-6];
        let f = i
            .forces_for_next_step(&m0, 1e-4, 1, &rail, &[[0.0; WHEELS]; WHEELS], &m0.forces)
            .unwrap();
        let m = i.step(&m0, 1e-4, &rail).unwrap();
        for ((f, implicit), start) in f.iter().zip(m.forces).zip(m0.forces) {
            assert!((f - implicit).abs() < 1e-9 * start);
        }
    }
}
