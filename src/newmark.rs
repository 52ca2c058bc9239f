//! Newmark average-acceleration integration (beta = 1/4, gamma = 1/2) of
//! M a + C v + K u = f in the acceleration form:
//!
//!   u* = u + dt v + (1/2 - beta) dt^2 a,   v* = v + (1 - gamma) dt a,
//!   (M + gamma dt C + beta dt^2 K) a' = f' - C v* - K u*,
//!   u' = u* + beta dt^2 a',   v' = v* + gamma dt a'.
//!
//! The track is linear, so the effective matrix is factorized once per step
//! size; a step is one fused product and two triangular solves, with no
//! allocation. Unconditionally stable and without numerical damping.

use crate::assembly::System;
use crate::error::{Divergence, ModelError};
use crate::factor::{Factor, Symbolic};
use crate::sparse::Values;

const BETA: f64 = 0.25;
const GAMMA: f64 = 0.5;

/// Displacement, velocity and acceleration of every free dof.
#[derive(Debug, Clone, PartialEq)]
pub struct Kinematics {
    /// Displacements, m or rad.
    pub u: Vec<f64>,
    /// Velocities, m/s or rad/s.
    pub v: Vec<f64>,
    /// Accelerations, m/s^2 or rad/s^2.
    pub a: Vec<f64>,
}

impl Kinematics {
    /// At rest with `n` dofs.
    pub fn zeros(n: usize) -> Kinematics {
        Kinematics {
            u: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
        }
    }
}

/// The integrator: the factorized effective matrix for one step size and the
/// step's work vectors.
pub struct Newmark {
    dt: f64,
    effective: Factor,
    u_pred: Vec<f64>,
    v_pred: Vec<f64>,
    rhs: Vec<f64>,
}

impl Newmark {
    /// Factorizes the effective matrix for step `dt` s.
    pub fn new(system: &System, symbolic: &Symbolic, dt: f64) -> Result<Newmark, ModelError> {
        let n = system.pattern.n;
        let effective = Factor::new(symbolic, &system.pattern, &effective_matrix(system, dt))?;
        Ok(Newmark {
            dt,
            effective,
            u_pred: vec![0.0; n],
            v_pred: vec![0.0; n],
            rhs: vec![0.0; n],
        })
    }

    /// The step size the effective matrix is factorized for, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Refactorizes for a new step size `dt` s.
    pub fn set_dt(
        &mut self,
        system: &System,
        symbolic: &Symbolic,
        dt: f64,
    ) -> Result<(), ModelError> {
        // A failed refactorization leaves partly overwritten values: mark
        // the factor as valid for no step, so the next step refactorizes.
        self.dt = f64::NAN;
        self.effective
            .refactor(symbolic, &system.pattern, &effective_matrix(system, dt))?;
        self.dt = dt;
        Ok(())
    }

    /// Advances `state` by one step under the load `force` at the step's end.
    /// The new state is committed only if every displacement is finite and
    /// within `limit` m; otherwise `state` is untouched and the fault is
    /// described.
    pub fn step(
        &mut self,
        system: &System,
        symbolic: &Symbolic,
        state: &mut Kinematics,
        force: &[f64],
        limit: f64,
    ) -> Result<(), Divergence> {
        let dt = self.dt;
        for i in 0..state.u.len() {
            self.u_pred[i] = state.u[i] + dt * state.v[i] + (0.5 - BETA) * dt * dt * state.a[i];
            self.v_pred[i] = state.v[i] + (1.0 - GAMMA) * dt * state.a[i];
        }
        self.rhs.copy_from_slice(force);
        let pattern = &system.pattern;
        let (c, k) = (&system.damping.0, &system.stiffness.0);
        for col in 0..pattern.n {
            let (vc, uc) = (self.v_pred[col], self.u_pred[col]);
            for p in pattern.col_ptr[col]..pattern.col_ptr[col + 1] {
                self.rhs[pattern.rows[p]] -= c[p] * vc + k[p] * uc;
            }
        }
        self.effective.solve_in_place(symbolic, &mut self.rhs);
        let bdt2 = BETA * dt * dt;
        let new_u = self.u_pred.iter().zip(&self.rhs).map(|(u, a)| u + bdt2 * a);
        if let Some(fault) = out_of_bounds(new_u, limit) {
            return Err(fault);
        }
        for i in 0..state.u.len() {
            let a = self.rhs[i];
            state.a[i] = a;
            state.u[i] = self.u_pred[i] + bdt2 * a;
            state.v[i] = self.v_pred[i] + GAMMA * dt * a;
        }
        Ok(())
    }
}

/// The first displacement that is not finite or exceeds `limit` m.
pub fn out_of_bounds(mut u: impl Iterator<Item = f64>, limit: f64) -> Option<Divergence> {
    u.find(|u| u.is_nan() || u.abs() > limit)
        .map(|value| Divergence::DisplacementBeyondLimit { value, limit })
}

/// M + gamma dt C + beta dt^2 K.
fn effective_matrix(system: &System, dt: f64) -> Values {
    system.mass.combine(
        1.0,
        &system.damping,
        GAMMA * dt,
        &system.stiffness,
        BETA * dt * dt,
    )
}
