//! The wheel–rail contact solved inside the track, for hosts that own the
//! wheelsets: given each wheel's position and vertical displacement, the
//! Hertz force F = (dz / G)^1.5 for a compression dz = z_wheel - (z_rail +
//! eta) > 0, else 0 (the paper's eq. 6), is solved together with the rail
//! in every substep.
//!
//! The rail under the wheels responds to the forces through the one-substep
//! compliance C of `compliance`: z_rail = z_free + C F, z_free the rail
//! after the substep without wheel forces. Newton's method solves
//! F - hertz(z_wheel - eta - z_free - C F) = 0 for the few forces, and the
//! substep is the free one plus F times the kept columns of the inverse
//! effective matrix: one solve per substep, as a step under given forces.

use super::dense::solve_dense;
use super::TrackModel;
use super::WheelLoad;
use crate::error::{Divergence, Input, InputValid, ModelError};
use crate::factor::Factor;
use crate::newmark::{Kinematics, BETA, GAMMA};
use crate::vehicle::{hertz_force, hertz_stiffness};

/// A wheel standing on the rail.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactWheel {
    /// Position along the track, m.
    pub x: f64,
    /// Vertical displacement of the wheel, downward positive, m, measured
    /// like the rail's (so the compression is z_wheel - z_rail - eta).
    pub wheel_z: f64,
}

/// The buffers of a substep with the contact, kept in the model so that a
/// step allocates no list.
#[derive(Default)]
pub struct ContactWork {
    x: Vec<f64>,
    compliance: Vec<f64>,
    free: Vec<f64>,
    newton: Newton,
    /// With the unilateral base contact: the free substep, the rail under
    /// the wheels with the base's forces, and the forces of the last pass.
    free_state: Option<Kinematics>,
    shifted: Vec<f64>,
    last: Vec<f64>,
    /// The response in accelerations to the wheels' forces (by one
    /// solve: first their load vector; see `add_wheel_forces`).
    response: Vec<f64>,
}

/// Passes of the wheel forces against the base contact's forces before
/// the substep is declared unsolvable.
const MAX_COUPLING_PASSES: usize = 30;

/// The buffers of Newton's method on the contact forces.
#[derive(Default)]
struct Newton {
    on_track: Vec<bool>,
    top: Vec<f64>,
    jacobian: Vec<f64>,
    residual: Vec<f64>,
}

/// Newton iterations before the contact is declared unsolvable.
const MAX_NEWTON: usize = 60;
/// Force residual accepted, relative to the largest force (or 1 kN).
const FORCE_TOLERANCE: f64 = 1e-10;

impl TrackModel {
    /// Advances one internal step of `dt` s with the contact solved at the
    /// step's end; `forces` (N, on the rail) start Newton's method and
    /// receive the solution. `hertz` is the coefficient G, m/N^(2/3). A
    /// wheel outside the track carries no force. On error the state is left
    /// as it was.
    pub fn step_with_contact(
        &mut self,
        dt: f64,
        wheels: &[ContactWheel],
        hertz: f64,
        forces: &mut [f64],
    ) -> Result<(), ModelError> {
        check(wheels)?;
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(ModelError::input(Input::StepSize, dt, InputValid::Positive));
        }
        self.integrator.set_dt(&self.system, &self.symbolic, dt)?;
        let factorized = self.integrator.dt();
        let mut trial = std::mem::replace(&mut self.trial, Kinematics::zeros(0));
        let mut work = std::mem::take(&mut self.contact_work);
        let result = self.contact_substep(factorized, wheels, hertz, forces, &mut trial, &mut work);
        self.contact_work = work;
        if result.is_ok() {
            std::mem::swap(&mut self.state, &mut trial);
            self.time += dt;
        }
        self.trial = trial;
        result
    }

    fn contact_substep(
        &mut self,
        dt: f64,
        wheels: &[ContactWheel],
        hertz: f64,
        forces: &mut [f64],
        trial: &mut Kinematics,
        work: &mut ContactWork,
    ) -> Result<(), ModelError> {
        // Only the base contact's settled load acts on the track here; the
        // wheels' forces are added after the step, through their columns.
        let force = match &self.base_contact {
            Some(contact) => {
                self.force.fill(0.0);
                contact.add_settled_load(&mut self.force);
                Some(self.force.as_slice())
            }
            None => None,
        };
        // Tested below, once the wheels' response is in.
        self.integrator
            .trial_step(&self.symbolic, &self.state, trial, force);
        let n = wheels.len();
        work.x.clear();
        work.x.extend(wheels.iter().map(|w| w.x));
        work.compliance.resize(n * n, 0.0);
        self.compliance(&work.x, dt, 1, &mut work.compliance)?;
        work.free.clear();
        work.free
            .extend(work.x.iter().map(|&xi| self.rail_value(xi, &trial.u)));
        // The step is tested at the end; a fault that already reaches the
        // wheels stops the contact's solve before it starts.
        if let Some(&value) = work.free.iter().find(|f| f.is_nan()) {
            return Err(ModelError::Diverged {
                time: self.time + dt,
                cause: Divergence::DisplacementBeyondLimit {
                    value,
                    limit: self.params.displacement_limit,
                },
            });
        }
        if let Some(mut contact) = self.base_contact.take() {
            // Out of the model while the passes borrow the model too.
            let mut columns = contact.take_columns(dt);
            let result = self.couple_base(
                dt,
                wheels,
                hertz,
                forces,
                trial,
                work,
                &mut contact,
                &mut columns,
            );
            contact.put_columns(columns);
            self.base_contact = Some(contact);
            result?;
        } else {
            self.solve_contact(
                wheels,
                &work.free,
                &work.compliance,
                hertz,
                forces,
                &mut work.newton,
            )?;
            self.add_wheel_forces(dt, wheels, forces, trial, &mut work.response);
        }
        if let Some(cause) = crate::newmark::out_of_bounds(&trial.u, self.params.displacement_limit)
        {
            return Err(ModelError::Diverged {
                time: self.time + dt,
                cause,
            });
        }
        Ok(())
    }

    /// Adds the substep's response to the wheel forces, A^-1 sum F_j N_j,
    /// to `trial`: as the sum of the kept columns A^-1 e_d, or, for a
    /// train whose columns hold more values than the two passes of a
    /// solve read, by one more solve of their load vector (`response`
    /// holds it).
    fn add_wheel_forces(
        &mut self,
        dt: f64,
        wheels: &[ContactWheel],
        forces: &[f64],
        trial: &mut Kinematics,
        response: &mut Vec<f64>,
    ) {
        let loaded = self.loaded_wheels(wheels, forces).count();
        let by_solve = self.responds_by_solve(loaded);
        self.add_wheel_response(dt, wheels, forces, trial, response, by_solve);
    }

    /// Whether the response to `loaded` wheels' forces is one more solve
    /// rather than the sum of their kept columns: where those columns
    /// hold more values than the two passes of a solve read.
    pub(super) fn responds_by_solve(&self, loaded: usize) -> bool {
        4 * loaded * self.kept_column_length() > 2 * self.solve_values()
    }

    /// (wheel, force) of the wheels that carry force and stand on the
    /// track.
    fn loaded_wheels<'a>(
        &self,
        wheels: &'a [ContactWheel],
        forces: &'a [f64],
    ) -> impl Iterator<Item = (&'a ContactWheel, &'a f64)> + 'a {
        let length = self.params.track_length;
        wheels
            .iter()
            .zip(forces)
            .filter(move |(w, &f)| f != 0.0 && (0.0..=length).contains(&w.x))
    }

    /// (dof, force times shape value) of each rail dof under a loaded
    /// wheel, four per wheel (a pinned end's dof as None).
    fn loaded_dofs<'a>(
        &'a self,
        wheels: &'a [ContactWheel],
        forces: &'a [f64],
    ) -> impl Iterator<Item = (Option<usize>, f64)> + 'a {
        self.loaded_wheels(wheels, forces).flat_map(|(w, &f)| {
            let (dofs, shape) = self.rail_interpolation(w.x);
            (0..4).map(move |k| (dofs[k], f * shape[k]))
        })
    }

    /// [`Self::add_wheel_forces`] by one solve or by the columns: either
    /// way the response in accelerations goes into `response` first (by
    /// the columns, over the dofs they hold only) and then, in one pass,
    /// into the accelerations, displacements and velocities.
    fn add_wheel_response(
        &mut self,
        dt: f64,
        wheels: &[ContactWheel],
        forces: &[f64],
        trial: &mut Kinematics,
        response: &mut Vec<f64>,
        by_solve: bool,
    ) {
        // The response starts at dof `first`, or at the `first` of the
        // reduced system's dofs where they are `indexed`.
        let (first, indexed) = if by_solve {
            response.clear();
            response.resize(self.mesh.dof_count, 0.0);
            for (d, load) in self.loaded_dofs(wheels, forces) {
                if let Some(d) = d {
                    response[d] += load;
                }
            }
            self.integrator.solve(&self.symbolic, response);
            (0, None)
        } else {
            let first = self.add_columns(wheels, forces, response);
            (first, self.integrator.responding_dofs())
        };
        let (bh2, gh) = (BETA * dt * dt, GAMMA * dt);
        let add = |a: &mut f64, u: &mut f64, v: &mut f64, da: f64| {
            *a += da;
            *u += bh2 * da;
            *v += gh * da;
        };
        let Kinematics { u, v, a } = trial;
        match indexed {
            None => {
                let range = first..first + response.len();
                let kinematics = a[range.clone()]
                    .iter_mut()
                    .zip(&mut u[range.clone()])
                    .zip(&mut v[range]);
                for (((a, u), v), &da) in kinematics.zip(response.iter()) {
                    add(a, u, v, da);
                }
            }
            Some(dofs) => {
                for (&i, &da) in dofs[first..].iter().zip(response.iter()) {
                    let i = i as usize;
                    add(&mut a[i], &mut u[i], &mut v[i], da);
                }
            }
        }
    }

    /// `response` = the loaded dofs' kept columns times their loads over
    /// the dofs from the first any of them holds, which it returns, to the
    /// last; four columns to a pass over `response` where they overlap,
    /// so that it is read and written a quarter as often as column by
    /// column, and each column alone beyond.
    fn add_columns(
        &mut self,
        wheels: &[ContactWheel],
        forces: &[f64],
        response: &mut Vec<f64>,
    ) -> usize {
        // The columns are kept by `compliance` for as many wheels on the
        // track; fewer loaded ones may still take this way.
        loop {
            let missing = self
                .loaded_dofs(wheels, forces)
                .filter_map(|(d, _)| d)
                .find(|d| !self.compliance_cache.columns.contains_key(d));
            let Some(d) = missing else { break };
            let column = self.column(d);
            self.keep_column(d, column);
        }
        let columns = &self.compliance_cache.columns;
        let terms = || {
            self.loaded_dofs(wheels, forces)
                .filter_map(|(d, load)| d.map(|d| (load, &columns[&d])))
        };
        let (first, end) = terms().fold((usize::MAX, 0), |(first, end), (_, c)| {
            (first.min(c.first), end.max(c.end()))
        });
        response.clear();
        if first >= end {
            return 0;
        }
        response.resize(end - first, 0.0);
        let avx2 = crate::cpu::has_avx2();
        let mut terms = terms();
        while let Some(head) = terms.next() {
            // A missing term adds zero times the first column.
            let rest = [(); 3].map(|()| terms.next().unwrap_or((0.0, head.1)));
            let group = [head, rest[0], rest[1], rest[2]];
            let lo = group.iter().map(|(_, c)| c.first).max().unwrap_or(0);
            let hi = group
                .iter()
                .map(|(_, c)| c.end())
                .min()
                .unwrap_or(0)
                .max(lo);
            if lo < hi {
                let loads = group.map(|(l, _)| l);
                let slices = group.map(|(_, c)| c.over(lo..hi));
                let out = &mut response[lo - first..hi - first];
                match avx2 {
                    #[cfg(target_arch = "x86_64")]
                    // SAFETY: taken only where the processor reports AVX2.
                    true => unsafe { add_four_avx2(out, loads, slices) },
                    _ => add_four(out, loads, slices),
                }
            }
            for (load, c) in group.iter().filter(|(load, _)| *load != 0.0) {
                let beyond = hi.max(c.first).min(c.end());
                for range in [c.first..lo.min(c.end()), beyond..c.end()] {
                    let values = c.over(range.clone());
                    let out = &mut response[range.start - first..range.end - first];
                    for (r, v) in out.iter_mut().zip(values) {
                        *r += load * v;
                    }
                }
            }
        }
        first
    }

    /// The substep's wheel forces and base-contact forces together, from
    /// the free substep in `trial`: the wheels' Newton solve on the rail
    /// moved by the base's forces of the last pass, then the base's
    /// active set on the state under those wheel forces, until the wheel
    /// forces stop changing. The base's forces move the rail under a wheel
    /// within one substep by a small fraction of what the wheel's own
    /// force does, so the passes converge fast.
    #[allow(clippy::too_many_arguments)]
    fn couple_base(
        &mut self,
        dt: f64,
        wheels: &[ContactWheel],
        hertz: f64,
        forces: &mut [f64],
        trial: &mut Kinematics,
        work: &mut ContactWork,
        contact: &mut super::base_contact::BaseContact,
        columns: &mut super::base_contact::Columns,
    ) -> Result<(), ModelError> {
        let free_state = work.free_state.get_or_insert_with(|| trial.clone());
        free_state.u.copy_from_slice(&trial.u);
        free_state.v.copy_from_slice(&trial.v);
        free_state.a.copy_from_slice(&trial.a);
        let (to_u, to_v) = (BETA * dt * dt, GAMMA * dt);
        let unknown = super::base_contact::Unknown { to_u, to_v };
        work.shifted.clear();
        work.shifted.extend_from_slice(&work.free);
        for pass in 0..MAX_COUPLING_PASSES {
            work.last.clear();
            work.last.extend_from_slice(forces);
            self.solve_contact(
                wheels,
                &work.shifted,
                &work.compliance,
                hertz,
                forces,
                &mut work.newton,
            )?;
            let free_state = work.free_state.as_ref().expect("set above");
            trial.u.copy_from_slice(&free_state.u);
            trial.v.copy_from_slice(&free_state.v);
            trial.a.copy_from_slice(&free_state.a);
            self.add_wheel_forces(dt, wheels, forces, trial, &mut work.response);
            let (integrator, symbolic) = (&mut self.integrator, &self.symbolic);
            contact
                .settle(&trial.u, Some(&trial.v), unknown, columns, &mut |x| {
                    integrator.solve(symbolic, x)
                })
                .map_err(|cause| ModelError::Diverged {
                    time: self.time + dt,
                    cause,
                })?;
            let scale = forces.iter().fold(1e3f64, |a, f| a.max(f.abs()));
            let settled = pass > 0
                && forces
                    .iter()
                    .zip(&work.last)
                    .all(|(f, l)| (f - l).abs() <= FORCE_TOLERANCE * scale);
            if settled {
                let Kinematics { u, v, a } = trial;
                contact.apply(columns, &mut [(a, 1.0), (u, to_u), (v, to_v)]);
                return Ok(());
            }
            for ((z, free), w) in work.shifted.iter_mut().zip(&work.free).zip(wheels) {
                *z = free + to_u * contact.response(columns, |c| self.rail_value(w.x, c));
            }
        }
        Err(ModelError::Diverged {
            time: self.time + dt,
            cause: Divergence::NoConvergence {
                iterations: MAX_COUPLING_PASSES,
            },
        })
    }

    /// Solves the static equilibrium of the track under wheels at fixed
    /// displacements, the contact forces with it; `forces` start Newton's
    /// method and receive the solution.
    pub fn equilibrate_with_contact(
        &mut self,
        wheels: &[ContactWheel],
        hertz: f64,
        forces: &mut [f64],
    ) -> Result<(), ModelError> {
        check(wheels)?;
        let n = wheels.len();
        let length = self.params.track_length;
        let mut stiffness =
            Factor::new(&self.symbolic, &self.system.pattern, &self.system.stiffness)?;
        // Static compliance N_i^T K^-1 N_j from the columns at the wheels' dofs.
        let interpolations: Vec<_> = wheels
            .iter()
            .map(|w| self.rail_interpolation(w.x))
            .collect();
        let mut columns = std::collections::HashMap::new();
        for (w, (dofs, _)) in wheels.iter().zip(&interpolations) {
            if !(0.0..=length).contains(&w.x) {
                continue;
            }
            for &d in dofs.iter().flatten() {
                columns.entry(d).or_insert_with(|| {
                    let mut column = vec![0.0; self.mesh.dof_count];
                    column[d] = 1.0;
                    stiffness.solve_in_place(&self.symbolic, &mut column);
                    column
                });
            }
        }
        let mut compliance = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                if !((0.0..=length).contains(&wheels[i].x) && (0.0..=length).contains(&wheels[j].x))
                {
                    continue;
                }
                let ((di, si), (dj, sj)) = (&interpolations[i], &interpolations[j]);
                let mut c = 0.0;
                for (dj, sj) in dj.iter().zip(sj.iter()) {
                    let Some(dj) = dj else { continue };
                    for (di, si) in di.iter().zip(si.iter()) {
                        if let Some(di) = di {
                            c += si * sj * columns[dj][*di];
                        }
                    }
                }
                compliance[i * n + j] = c;
            }
        }
        // The rail under the wheels without their forces: nothing, or
        // with the unilateral base contact what its forces add, which the
        // passes find.
        let mut shifted = vec![0.0; n];
        let mut newton = Newton::default();
        for pass in 0..MAX_COUPLING_PASSES {
            let last = forces.to_vec();
            self.solve_contact(wheels, &shifted, &compliance, hertz, forces, &mut newton)?;
            let loads: Vec<WheelLoad> = wheels
                .iter()
                .zip(forces.iter())
                .map(|(w, &force)| WheelLoad { x: w.x, force })
                .collect();
            self.equilibrate(&loads)?;
            if self.base_contact.is_none() {
                return Ok(());
            }
            let scale = forces.iter().fold(1e3f64, |a, f| a.max(f.abs()));
            if pass > 0
                && forces
                    .iter()
                    .zip(&last)
                    .all(|(f, l)| (f - l).abs() <= FORCE_TOLERANCE * scale)
            {
                return Ok(());
            }
            for (i, z) in shifted.iter_mut().enumerate() {
                let by_wheels: f64 = (0..n).map(|j| compliance[i * n + j] * forces[j]).sum();
                *z = self.rail_displacement(wheels[i].x) - by_wheels;
            }
        }
        Err(ModelError::Unsupported {
            cause: Divergence::NoConvergence {
                iterations: MAX_COUPLING_PASSES,
            },
        })
    }

    /// Newton's method for F - hertz(z_wheel - eta - free - C F) = 0.
    fn solve_contact(
        &self,
        wheels: &[ContactWheel],
        free: &[f64],
        compliance: &[f64],
        hertz: f64,
        forces: &mut [f64],
        work: &mut Newton,
    ) -> Result<(), ModelError> {
        let n = wheels.len();
        let length = self.params.track_length;
        let Newton {
            on_track,
            top,
            jacobian,
            residual,
        } = work;
        on_track.clear();
        on_track.extend(wheels.iter().map(|w| (0.0..=length).contains(&w.x)));
        top.clear();
        top.extend(
            wheels
                .iter()
                .zip(free)
                .map(|(w, z)| w.wheel_z - self.irregularity(w.x) - z),
        );
        for (f, &on) in forces.iter_mut().zip(on_track.iter()) {
            *f = if on && f.is_finite() { f.max(0.0) } else { 0.0 };
        }
        jacobian.resize(n * n, 0.0);
        residual.resize(n, 0.0);
        for _ in 0..MAX_NEWTON {
            let scale = forces.iter().fold(1e3f64, |a, f| a.max(f.abs()));
            for i in 0..n {
                let dz = top[i]
                    - (0..n)
                        .map(|j| compliance[i * n + j] * forces[j])
                        .sum::<f64>();
                let slope = if on_track[i] {
                    hertz_stiffness(dz, hertz)
                } else {
                    0.0
                };
                residual[i] = forces[i]
                    - if on_track[i] {
                        hertz_force(dz, hertz)
                    } else {
                        0.0
                    };
                for j in 0..n {
                    let identity = if i == j { 1.0 } else { 0.0 };
                    jacobian[i * n + j] = identity + slope * compliance[i * n + j];
                }
            }
            if residual.iter().all(|r| r.abs() <= FORCE_TOLERANCE * scale) {
                return Ok(());
            }
            solve_dense(n, jacobian, residual);
            for (f, d) in forces.iter_mut().zip(residual.iter()) {
                // A wheel that would pull on the rail has lost contact.
                *f = (*f - d).max(0.0);
            }
            if forces.iter().any(|f| !f.is_finite()) {
                break;
            }
        }
        Err(ModelError::Diverged {
            time: self.time,
            cause: Divergence::NoConvergence {
                iterations: MAX_NEWTON,
            },
        })
    }
}

fn check(wheels: &[ContactWheel]) -> Result<(), ModelError> {
    for (i, w) in wheels.iter().enumerate() {
        if !w.x.is_finite() {
            return Err(ModelError::input(
                Input::WheelPosition(i),
                w.x,
                InputValid::Finite,
            ));
        }
        if !w.wheel_z.is_finite() {
            return Err(ModelError::input(
                Input::WheelDisplacement(i),
                w.wheel_z,
                InputValid::Finite,
            ));
        }
    }
    Ok(())
}

/// `response[i] += (l[0] c[0][i] + l[1] c[1][i]) + (l[2] c[2][i] + l[3]
/// c[3][i])`, in the registers of the function it is compiled into.
#[inline(always)]
fn add_four(response: &mut [f64], l: [f64; 4], c: [&[f64]; 4]) {
    let columns = c[0].iter().zip(c[1]).zip(c[2]).zip(c[3]);
    for (r, (((c0, c1), c2), c3)) in response.iter_mut().zip(columns) {
        *r += (l[0] * c0 + l[1] * c1) + (l[2] * c2 + l[3] * c3);
    }
}

/// [`add_four`] compiled for AVX2: the same operations on each value, four
/// at a time, so the same bits.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn add_four_avx2(response: &mut [f64], l: [f64; 4], c: [&[f64]; 4]) {
    add_four(response, l, c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::MudPumping;
    use crate::TrackParams;

    /// The column sum gives the same bits with and without AVX2, at every
    /// length's tail.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn the_avx2_column_sum_gives_the_portable_bits() {
        if !crate::cpu::has_avx2() {
            println!("no AVX2 on this processor: nothing to compare");
            return;
        }
        let value = |k: usize| ((k * 7919) % 1009) as f64 / 1009.0 - 0.4;
        for n in [1, 3, 4, 5, 17, 1000] {
            let columns: Vec<Vec<f64>> = (0..4)
                .map(|j| (0..n).map(|i| value(4 * i + j)).collect())
                .collect();
            let c = [0, 1, 2, 3].map(|j| columns[j].as_slice());
            let loads = [6.1e4, -3.3e3, 7.7e4, 1.0e-3];
            let initial: Vec<f64> = (0..n).map(|i| value(i + 5)).collect();
            let (mut portable, mut avx2) = (initial.clone(), initial.clone());
            add_four(&mut portable, loads, c);
            // SAFETY: the processor reports AVX2 (checked above).
            unsafe { add_four_avx2(&mut avx2, loads, c) };
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&portable), bits(&avx2), "n = {n}");
            assert_ne!(bits(&portable), bits(&initial), "n = {n}: the sum ran");
        }
    }

    /// The two ways of adding the wheels' response compute the same
    /// linear map in another order: they agree to round-off, bounded here
    /// by 1e-10 of the largest value (the effective matrix's condition
    /// number at dt = 1e-4 s, well under 1e4, times the 48 summed columns
    /// times the unit round-off is far below it; the columns' dropped ends
    /// add at most 1e-15 of a column's largest value per dof and column).
    /// With the explicit soil the columns are kept at the reduced system's
    /// dofs only, and the solve's response must be zero at the others.
    #[test]
    fn one_solve_is_the_sum_of_the_columns() {
        // A train's wheels 1.7 m apart, whose groups of four columns are a
        // wheel's; and three wheels far apart, the first on the element of
        // the rail's pinned first node (0 to 0.02 m, three dofs), so that
        // groups hold columns that do not overlap (0.01 and 45 m) or do in
        // part (45 and 58 m).
        let train: Vec<f64> = (0..12).map(|k| 20.0 + 1.7 * k as f64).collect();
        for explicit_soil in [false, true] {
            compare_solve_and_columns(explicit_soil, &train);
            compare_solve_and_columns(explicit_soil, &[0.01, 45.0, 58.0]);
        }
    }

    fn compare_solve_and_columns(explicit_soil: bool, x: &[f64]) {
        let centre = 32.76;
        let p = TrackParams {
            explicit_soil,
            track_length: 60.48,
            monitor_x: centre,
            mud_pumping: MudPumping {
                start: centre - 3.15,
                length: 6.3,
                ..TrackParams::default().mud_pumping
            },
            ..TrackParams::default()
        };
        let mut m = TrackModel::new(p).expect("valid parameters");
        let wheels: Vec<ContactWheel> = x
            .iter()
            .map(|&x| ContactWheel { x, wheel_z: 8e-4 })
            .collect();
        let forces: Vec<f64> = (0..x.len()).map(|k| 6e4 + 1e3 * k as f64).collect();
        let dt = 1e-4;
        // The compliance keeps the columns the first way reads.
        let mut compliance = vec![0.0; x.len() * x.len()];
        m.compliance(x, dt, 1, &mut compliance).expect("compliance");
        let mut by_columns = Kinematics::zeros(m.mesh.dof_count);
        let mut by_solve = by_columns.clone();
        let mut buffer = Vec::new();
        m.add_wheel_response(dt, &wheels, &forces, &mut by_columns, &mut buffer, false);
        m.add_wheel_response(dt, &wheels, &forces, &mut by_solve, &mut buffer, true);
        let peak = by_solve.a.iter().fold(0.0f64, |p, a| p.max(a.abs()));
        assert!(peak > 0.0);
        let responding = m
            .integrator
            .responding_dofs()
            .map_or(m.mesh.dof_count, <[u32]>::len);
        println!(
            "explicit soil {explicit_soil}, {} wheels: kept columns of up to {} of {responding} values",
            x.len(),
            m.kept_column_length()
        );
        assert!(
            m.kept_column_length() < responding,
            "no column lost its negligible ends"
        );
        if let Some(dofs) = m.integrator.responding_dofs() {
            assert!(dofs.len() < m.mesh.dof_count, "no dof is explicit");
            let mut responding = vec![false; m.mesh.dof_count];
            dofs.iter().for_each(|&d| responding[d as usize] = true);
            let moved = (0..m.mesh.dof_count).find(|&d| !responding[d] && by_solve.a[d] != 0.0);
            assert_eq!(
                moved, None,
                "the solve moved a dof outside the kept columns"
            );
        }
        for (name, x, y) in [
            ("a", &by_columns.a, &by_solve.a),
            ("u", &by_columns.u, &by_solve.u),
            ("v", &by_columns.v, &by_solve.v),
        ] {
            let scale = y.iter().fold(0.0f64, |p, v| p.max(v.abs()));
            let worst = x
                .iter()
                .zip(y)
                .fold(0.0f64, |w, (a, b)| w.max((a - b).abs()));
            println!(
                "{name}: largest difference {:.1e} of the largest value",
                worst / scale
            );
            assert!(worst <= 1e-10 * scale, "{name}: {worst:e} of {scale:e}");
        }
    }
}
