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
//!
//! A few factors are kept, most recently used first, for masters that
//! alternate step sizes. A step size within [`SAME_STEP`] (relative) of a
//! factorized one reuses that factor and integrates with its step size: a
//! master that passes h as the difference of two time points t[k+1] - t[k]
//! makes h wobble by a few ulp of t, which is 1e-6 of h = 1e-4 s at t of
//! about 4e5 s. Integrating with a step 1e-6 off shifts the model's
//! frequencies by at most 1e-6 relative, far below the scheme's own period
//! error, (omega dt)^2 / 12.

use crate::assembly::System;
use crate::error::{Divergence, ModelError};
use crate::factor::{Factor, Symbolic};
use crate::sparse::Values;

/// Newmark beta of the average-acceleration scheme.
pub const BETA: f64 = 0.25;
/// Newmark gamma of the average-acceleration scheme.
pub const GAMMA: f64 = 0.5;

/// Relative difference of step sizes below which a factor is reused.
pub const SAME_STEP: f64 = 1e-6;
/// Number of factors kept (each as large as the factor of the model).
pub const CACHED_FACTORS: usize = 3;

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

/// The integrator: the factorized effective matrices of the last few step
/// sizes and the step's work vectors.
pub struct Newmark {
    /// (step size s, factor of M + gamma dt C + beta dt^2 K), the one in use
    /// first; never empty.
    factors: Vec<(f64, Factor)>,
    /// Factorizations of the effective matrix so far.
    factorizations: usize,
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
            factors: vec![(dt, effective)],
            factorizations: 1,
            u_pred: vec![0.0; n],
            v_pred: vec![0.0; n],
            rhs: vec![0.0; n],
        })
    }

    /// Overwrites `rhs` with A^-1 rhs for the effective matrix A in use.
    pub fn solve(&mut self, symbolic: &Symbolic, rhs: &mut [f64]) {
        self.factors[0].1.solve_in_place(symbolic, rhs);
    }

    /// Factorizations of the effective matrix since [`Newmark::new`].
    pub fn factorizations(&self) -> usize {
        self.factorizations
    }

    /// The step size of the factor in use, s.
    pub fn dt(&self) -> f64 {
        self.factors[0].0
    }

    /// Makes the factor for step `dt` s the one in use: a kept one within
    /// [`SAME_STEP`] of it, else a new factorization, which replaces the
    /// least recently used factor once [`CACHED_FACTORS`] are kept.
    pub fn set_dt(
        &mut self,
        system: &System,
        symbolic: &Symbolic,
        dt: f64,
    ) -> Result<(), ModelError> {
        if let Some(k) = self
            .factors
            .iter()
            .position(|(d, _)| (dt - d).abs() <= SAME_STEP * dt)
        {
            self.factors[..=k].rotate_right(1);
            return Ok(());
        }
        let values = effective_matrix(system, dt);
        self.factorizations += 1;
        if self.factors.len() < CACHED_FACTORS {
            let factor = Factor::new(symbolic, &system.pattern, &values)?;
            self.factors.insert(0, (dt, factor));
            return Ok(());
        }
        let last = self.factors.len() - 1;
        // A failed refactorization leaves partly overwritten values: the
        // entry is valid for no step until it is factorized again.
        self.factors[last].0 = f64::NAN;
        self.factors[last]
            .1
            .refactor(symbolic, &system.pattern, &values)?;
        self.factors[last].0 = dt;
        self.factors.rotate_right(1);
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
        let dt = self.dt();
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
        self.factors[0].1.solve_in_place(symbolic, &mut self.rhs);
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
