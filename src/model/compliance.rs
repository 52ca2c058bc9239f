//! The compliance of the rail under the wheels over one step: C[i][j], m/N,
//! the change of the rail displacement under wheel i at the end of a step
//! per newton of wheel j's force held over that step, the wheels at fixed
//! positions. The model is linear, so C does not depend on the state.
//!
//! For one substep of dt (Newmark, see `newmark`), u' = u* + beta dt^2 a'
//! with A a' = f' - ..., so C[i][j] = beta dt^2 N_i^T A^-1 N_j, where N_j
//! is the rail's Hermite interpolation at x_j (four dofs) and A the
//! effective matrix. The columns of A^-1 at rail dofs are kept until dt
//! changes: a wheel needs new ones only when it enters a new rail element,
//! so a step costs a few dot products and, now and then, one solve per new
//! rail node. Over several substeps the unit responses are integrated
//! through the scheme, one solve per substep and wheel.

use std::collections::HashMap;

use super::TrackModel;
use crate::error::ModelError;
use crate::newmark::{Kinematics, BETA};

/// Columns of the inverse effective matrix kept for the rail dofs that
/// wheels have stood on, for one step size.
#[derive(Default)]
pub struct ComplianceCache {
    dt: f64,
    /// A^-1 e_d by dof d.
    pub(super) columns: HashMap<usize, Vec<f64>>,
    /// The rail interpolation at each wheel, kept so that a call allocates
    /// no list.
    interpolations: Vec<([Option<usize>; 4], nalgebra::SVector<f64, 4>)>,
}

/// Kept columns beyond which those no wheel stands on now are dropped
/// (each is one vector of the model's size): a wheel uses 4 at a time, 2
/// more when it enters the next rail element. A train of n wheels keeps
/// up to 6 n.
const MAX_COLUMNS: usize = 64;

impl TrackModel {
    /// The compliance C (row-major, `x.len()` squared, m/N) of the rail
    /// under wheels at `x` m over a step of `substeps` substeps of `dt` s.
    pub fn compliance(
        &mut self,
        x: &[f64],
        dt: f64,
        substeps: usize,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        self.integrator.set_dt(&self.system, &self.symbolic, dt)?;
        let dt = self.integrator.dt();
        if substeps <= 1 {
            self.one_substep(x, dt, out);
        } else {
            self.through_substeps(x, substeps, out)?;
        }
        Ok(())
    }

    fn one_substep(&mut self, x: &[f64], dt: f64, out: &mut [f64]) {
        let n = x.len();
        if self.compliance_cache.dt != dt {
            self.compliance_cache.dt = dt;
            self.compliance_cache.columns.clear();
        }
        let mut interpolations = std::mem::take(&mut self.compliance_cache.interpolations);
        interpolations.clear();
        interpolations.extend(x.iter().map(|&xi| self.rail_interpolation(xi)));
        let length = self.params.track_length;
        let on_track = |x: f64| (0.0..=length).contains(&x);
        for ((dofs, _), _) in interpolations.iter().zip(x).filter(|(_, &xi)| on_track(xi)) {
            for &d in dofs.iter().flatten() {
                if !self.compliance_cache.columns.contains_key(&d) {
                    let mut column = vec![0.0; self.mesh.dof_count];
                    column[d] = 1.0;
                    self.integrator.solve(&self.symbolic, &mut column);
                    self.compliance_cache.columns.insert(d, column);
                }
            }
        }
        let columns = &self.compliance_cache.columns;
        let scale = BETA * dt * dt;
        for i in 0..n {
            let (dofs_i, s_i) = &interpolations[i];
            for j in 0..n {
                let (dofs_j, s_j) = &interpolations[j];
                let mut c = 0.0;
                if !(on_track(x[i]) && on_track(x[j])) {
                    out[i * n + j] = 0.0;
                    continue;
                }
                for (dj, sj) in dofs_j.iter().zip(s_j.iter()) {
                    let Some(column) = dj.map(|d| &columns[&d]) else {
                        continue;
                    };
                    for (di, si) in dofs_i.iter().zip(s_i.iter()) {
                        if let Some(di) = di {
                            c += si * sj * column[*di];
                        }
                    }
                }
                out[i * n + j] = scale * c;
            }
        }
        if self.compliance_cache.columns.len() > MAX_COLUMNS.max(6 * n) {
            // Dropping only what no wheel uses keeps a long train from
            // solving for all its columns again at once.
            let in_use: std::collections::HashSet<usize> = interpolations
                .iter()
                .flat_map(|(dofs, _)| dofs.iter().flatten().copied())
                .collect();
            self.compliance_cache
                .columns
                .retain(|d, _| in_use.contains(d));
        }
        self.compliance_cache.interpolations = interpolations;
    }

    fn through_substeps(
        &mut self,
        x: &[f64],
        substeps: usize,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        let n = x.len();
        let dofs = self.mesh.dof_count;
        let mut unit = vec![0.0; dofs];
        let mut response = Kinematics::zeros(dofs);
        let length = self.params.track_length;
        for j in 0..n {
            unit.fill(0.0);
            if !(0.0..=length).contains(&x[j]) {
                (0..n).for_each(|i| out[i * n + j] = 0.0);
                continue;
            }
            let (dj, sj) = self.rail_interpolation(x[j]);
            for (d, s) in dj.iter().zip(sj.iter()) {
                if let Some(d) = d {
                    unit[*d] += s;
                }
            }
            response.u.fill(0.0);
            response.v.fill(0.0);
            response.a.fill(0.0);
            for _ in 0..substeps {
                self.integrator
                    .step(&self.symbolic, &mut response, &unit, f64::INFINITY)
                    .map_err(|cause| ModelError::Diverged {
                        time: self.time,
                        cause,
                    })?;
            }
            for i in 0..n {
                out[i * n + j] = self.rail_value(x[i], &response.u);
            }
        }
        Ok(())
    }
}
