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
//! master that passes h as the difference of two time points `t[k+1] - t[k]`
//! makes h wobble by a few ulp of t, which is 1e-6 of h = 1e-4 s at t of
//! about 4e5 s. Integrating with a step 1e-6 off shifts the model's
//! frequencies by at most 1e-6 relative, far below the scheme's own period
//! error, (omega dt)^2 / 12.
//!
//! With the explicit soil ([`crate::assembly::ImplicitPart`]) the same
//! step is the implicit-explicit one of Hughes and Liu: the right-hand side
//! still takes every element's forces at the predictors, the effective
//! matrix only the implicit elements' C and K ([`Partition`]). The implicit
//! elements stay unconditionally stable; the explicit ones are stable up
//! to their stable step, which a larger step size is refused against.

use crate::assembly::System;
use crate::error::{Divergence, Input, InputValid, ModelError};
use crate::factor::{Factor, Symbolic};
use crate::internal_forces::InternalForces;
use crate::partition::Partition;
use crate::sparse::{Pattern, Values};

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
    /// Whether the processor has AVX2, read once: the step's product and
    /// updates then run in 4-wide registers, with the same arithmetic.
    avx2: bool,
    /// (step size s, factor of M + gamma dt C + beta dt^2 K), the one in use
    /// first; never empty. With the explicit soil, the factor of the
    /// reduced system and the inverses of the diagonal rows (else empty).
    factors: Vec<(f64, Factor, Vec<f64>)>,
    /// The split of the effective matrix with the explicit soil.
    partition: Option<Partition>,
    /// Factorizations of the effective matrix so far.
    factorizations: usize,
    forces: InternalForces,
    /// (v*, u*) of each dof, side by side as the product reads them, in
    /// the product's slots (zeros in the slots of no dof).
    predicted: Vec<[f64; 2]>,
    /// The right-hand side, then the new accelerations, in the same slots.
    rhs: Vec<f64>,
}

impl Newmark {
    /// Factorizes the effective matrix for step `dt` s.
    pub fn new(system: &System, symbolic: &Symbolic, dt: f64) -> Result<Newmark, ModelError> {
        let n = system.pattern.n;
        if u32::try_from(n).is_err() {
            return Err(ModelError::Solver(format!(
                "{n} dofs: the product indexes dofs by 32 bits"
            )));
        }
        let partition = system.implicit.as_ref().map(Partition::new).transpose()?;
        check_stable(partition.as_ref(), dt)?;
        let (layout, pattern, values, diagonal) =
            effective(system, symbolic, partition.as_ref(), dt)?;
        let effective = Factor::new(layout, pattern, &values)?;
        let forces = InternalForces::new(system);
        let slots = forces.slots();
        Ok(Newmark {
            avx2: crate::cpu::has_avx2(),
            factors: vec![(dt, effective, diagonal)],
            partition,
            factorizations: 1,
            forces,
            predicted: vec![[0.0; 2]; slots],
            rhs: vec![0.0; slots],
        })
    }

    /// Overwrites `rhs` with A^-1 rhs for the effective matrix A in use.
    pub fn solve(&mut self, symbolic: &Symbolic, rhs: &mut [f64]) {
        let (_, factor, diagonal) = &mut self.factors[0];
        match &mut self.partition {
            None => factor.solve_in_place(symbolic, rhs),
            Some(partition) => partition.solve(factor, diagonal, rhs),
        }
    }

    /// The dofs at which A^-1 b can be nonzero for a load b at the rail's
    /// dofs: with the explicit soil the reduced system's
    /// ([`Partition::coupled_dofs`]), else None, for all of them.
    pub fn responding_dofs(&self) -> Option<&[u32]> {
        self.partition.as_ref().map(Partition::coupled_dofs)
    }

    /// The explicit soil's stable step, s (None with the soil implicit).
    pub fn stable_step(&self) -> Option<f64> {
        self.partition.as_ref().map(Partition::stable_step)
    }

    /// Stored values of the factor of the effective matrix: with the
    /// explicit soil, of its reduced system's.
    pub fn factor_nnz(&self, symbolic: &Symbolic) -> usize {
        self.layout(symbolic).factor_nnz()
    }

    /// Values a solve with that factor reads ([`Factor::solve_values`]).
    pub fn solve_values(&self, symbolic: &Symbolic) -> usize {
        self.factors[0].1.solve_values(self.layout(symbolic))
    }

    /// The layout of that factor, "envelope" or "supernodal".
    pub fn factor_layout(&self, symbolic: &Symbolic) -> &'static str {
        self.layout(symbolic).layout()
    }

    /// The analysis the effective matrix's factor is made on: the model's
    /// `symbolic`, or the reduced system's.
    fn layout<'a>(&'a self, symbolic: &'a Symbolic) -> &'a Symbolic {
        self.partition.as_ref().map_or(symbolic, |p| p.reduced().0)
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
    /// least recently used factor once [`CACHED_FACTORS`] are kept. With
    /// the explicit soil a step above its stable step is refused.
    pub fn set_dt(
        &mut self,
        system: &System,
        symbolic: &Symbolic,
        dt: f64,
    ) -> Result<(), ModelError> {
        if let Some(k) = self
            .factors
            .iter()
            .position(|(d, _, _)| (dt - d).abs() <= SAME_STEP * dt)
        {
            self.factors[..=k].rotate_right(1);
            return Ok(());
        }
        check_stable(self.partition.as_ref(), dt)?;
        let (layout, pattern, values, diagonal) =
            effective(system, symbolic, self.partition.as_ref(), dt)?;
        self.factorizations += 1;
        if self.factors.len() < CACHED_FACTORS {
            let factor = Factor::new(layout, pattern, &values)?;
            self.factors.insert(0, (dt, factor, diagonal));
            return Ok(());
        }
        let last = self.factors.len() - 1;
        // A failed refactorization leaves partly overwritten values: the
        // entry is valid for no step until it is factorized again.
        self.factors[last].0 = f64::NAN;
        self.factors[last].1.refactor(layout, pattern, &values)?;
        self.factors[last].2 = diagonal;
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
        symbolic: &Symbolic,
        state: &mut Kinematics,
        force: &[f64],
        limit: f64,
    ) -> Result<(), Divergence> {
        self.step_dispatch(symbolic, None, state, Some(force), Some(limit))
    }

    /// [`Newmark::step`] from the state `from` into `into`, whose values are
    /// all overwritten, and only if the step succeeds: a caller that keeps
    /// its state until it accepts the step needs no copy of it.
    pub fn step_from(
        &mut self,
        symbolic: &Symbolic,
        from: &Kinematics,
        into: &mut Kinematics,
        force: &[f64],
        limit: f64,
    ) -> Result<(), Divergence> {
        self.step_dispatch(symbolic, Some(from), into, Some(force), Some(limit))
    }

    /// The step from `from` into `into`, as [`Newmark::step_from`] makes it,
    /// under `force` at the step's end (`None`: no force), without testing
    /// the result: for a caller that adds to `into` before accepting it and
    /// tests it then ([`out_of_bounds`]), so that the state is read once.
    pub fn trial_step(
        &mut self,
        symbolic: &Symbolic,
        from: &Kinematics,
        into: &mut Kinematics,
        force: Option<&[f64]>,
    ) {
        let untested = self.step_dispatch(symbolic, Some(from), into, force, None);
        debug_assert!(untested.is_ok(), "a step without a limit has no fault");
    }

    fn step_dispatch(
        &mut self,
        symbolic: &Symbolic,
        from: Option<&Kinematics>,
        into: &mut Kinematics,
        force: Option<&[f64]>,
        limit: Option<f64>,
    ) -> Result<(), Divergence> {
        if self.avx2 {
            #[cfg(target_arch = "x86_64")]
            {
                // SAFETY: `avx2` is true only where the processor reports AVX2.
                return unsafe { self.step_avx2(symbolic, from, into, force, limit) };
            }
        }
        self.step_in::<false>(symbolic, from, into, force, limit)
    }

    /// [`Self::step_in`] compiled for AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn step_avx2(
        &mut self,
        symbolic: &Symbolic,
        from: Option<&Kinematics>,
        into: &mut Kinematics,
        force: Option<&[f64]>,
        limit: Option<f64>,
    ) -> Result<(), Divergence> {
        self.step_in::<true>(symbolic, from, into, force, limit)
    }

    /// The step from `from` (else from `into` itself) into `into` under
    /// `force` (`None`: none), tested against `limit` (`None`: not tested),
    /// in the registers of the function it is compiled into; with `AVX2`
    /// (only where the processor has it) the product in
    /// [`InternalForces::pair_avx2`].
    #[inline(always)]
    fn step_in<const AVX2: bool>(
        &mut self,
        symbolic: &Symbolic,
        from: Option<&Kinematics>,
        into: &mut Kinematics,
        force: Option<&[f64]>,
        limit: Option<f64>,
    ) -> Result<(), Divergence> {
        let dt = self.dt();
        let state = from.unwrap_or(into);
        let n = state.u.len();
        debug_assert!([&into.u, &into.v, &into.a].iter().all(|x| x.len() == n));
        let dofs = self.forces.offset..self.forces.offset + n;
        let state_rows = state.u.iter().zip(&state.v).zip(&state.a);
        for (p, ((u, v), a)) in self.predicted[dofs.clone()].iter_mut().zip(state_rows) {
            *p = [
                v + (1.0 - GAMMA) * dt * a,
                u + dt * v + (0.5 - BETA) * dt * dt * a,
            ];
        }
        let (column_pairs, _) = self.predicted.as_flattened().as_chunks::<4>();
        for (r, rhs) in self.rhs.chunks_exact_mut(2).enumerate() {
            let product = match AVX2 {
                #[cfg(target_arch = "x86_64")]
                // SAFETY: the step runs with AVX2 only where the processor
                // reports it.
                true => unsafe { self.forces.pair_avx2(r, column_pairs) },
                _ => self.forces.pair(r, column_pairs),
            };
            // 0 - p here, so that a step without force needs no pass to
            // subtract it: (0 - p) + f is f - p to the bit, signed zeros
            // included, for any f that is not -0 (a load summed onto zeros).
            rhs.copy_from_slice(&[0.0 - product[0], 0.0 - product[1]]);
        }
        for (rhs, f) in self.rhs[dofs.clone()].iter_mut().zip(force.unwrap_or(&[])) {
            *rhs += f;
        }
        let (_, factor, diagonal) = &mut self.factors[0];
        let rhs = &mut self.rhs[dofs.clone()];
        match &mut self.partition {
            None => factor.solve_in_place(symbolic, rhs),
            Some(partition) => partition.solve(factor, diagonal, rhs),
        }
        let bdt2 = BETA * dt * dt;
        let new_u = |(&[_, u], &a): (&[f64; 2], &f64)| u + bdt2 * a;
        if let Some(limit) = limit {
            // As in `out_of_bounds`: blocks without a branch per value.
            let blocks = (self.predicted[dofs.clone()].chunks(BLOCK))
                .zip(self.rhs[dofs.clone()].chunks(BLOCK));
            for (predicted, a) in blocks {
                let values = || predicted.iter().zip(a).map(new_u);
                let faulty = values().fold(false, |any, u| any | beyond(u, limit));
                if let Some(fault) = faulty.then(|| first_beyond(values(), limit)).flatten() {
                    return Err(fault);
                }
            }
        }
        let state_rows = into.u.iter_mut().zip(&mut into.v).zip(&mut into.a);
        for (([v_pred, u_pred], &a_new), ((u, v), a)) in self.predicted[dofs.clone()]
            .iter()
            .zip(&self.rhs[dofs])
            .zip(state_rows)
        {
            *a = a_new;
            *u = u_pred + bdt2 * a_new;
            *v = v_pred + GAMMA * dt * a_new;
        }
        Ok(())
    }
}

/// The first displacement of `u` that is not a number or exceeds `limit` m.
pub fn out_of_bounds(u: &[f64], limit: f64) -> Option<Divergence> {
    // A block is tested without a branch per value, so that the test
    // vectorizes; the fault is then found within its block.
    u.chunks(BLOCK)
        .find(|block| block.iter().fold(false, |any, &x| any | beyond(x, limit)))
        .and_then(|block| first_beyond(block.iter().copied(), limit))
}

/// Values [`out_of_bounds`] tests at a time.
const BLOCK: usize = 64;

/// [`out_of_bounds`] of values computed one by one.
fn first_beyond(mut u: impl Iterator<Item = f64>, limit: f64) -> Option<Divergence> {
    u.find(|&x| beyond(x, limit))
        .map(|value| Divergence::DisplacementBeyondLimit { value, limit })
}

/// Whether `x` is not a number or exceeds `limit` in magnitude.
fn beyond(x: f64, limit: f64) -> bool {
    x.is_nan() | (x.abs() > limit)
}

/// The effective matrix for step `dt` s as its factor takes it, with the
/// analysis and pattern to factor it on: the whole matrix, or with a
/// partition the reduced system's values and the diagonal rows' inverses
/// (else empty).
fn effective<'a>(
    system: &'a System,
    symbolic: &'a Symbolic,
    partition: Option<&'a Partition>,
    dt: f64,
) -> Result<(&'a Symbolic, &'a Pattern, Values, Vec<f64>), ModelError> {
    match (partition, &system.implicit) {
        (Some(partition), Some(part)) => {
            let matrix = part.mass.combine(
                1.0,
                &part.damping,
                GAMMA * dt,
                &part.stiffness,
                BETA * dt * dt,
            );
            let (values, inverse) = partition.split(&matrix)?;
            let (layout, pattern) = partition.reduced();
            Ok((layout, pattern, values, inverse))
        }
        (None, _) => Ok((
            symbolic,
            &system.pattern,
            effective_matrix(system, dt),
            Vec::new(),
        )),
        (Some(_), None) => Err(ModelError::Solver(
            "a partition of the effective matrix without its implicit part".into(),
        )),
    }
}

/// A step size the explicit soil is not stable at is refused.
fn check_stable(partition: Option<&Partition>, dt: f64) -> Result<(), ModelError> {
    match partition.map(Partition::stable_step) {
        Some(limit) if dt > limit => Err(ModelError::input(
            Input::StepSize,
            dt,
            InputValid::ExplicitSoilStable { limit },
        )),
        _ => Ok(()),
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{TrackModel, TrackParams};

    /// The block-wise test finds the first fault, in any block and at
    /// any place in it, and lets a value of exactly the limit pass.
    #[test]
    fn out_of_bounds_finds_the_first_fault() {
        let limit = 0.5;
        for n in [1, 63, 64, 65, 200] {
            let mut u: Vec<f64> = (0..n).map(|i| -0.5 + i as f64 / n as f64).collect();
            u[0] = -limit;
            assert_eq!(out_of_bounds(&u, limit), None, "n = {n}");
            for first in [0, n / 2, n - 1] {
                for fault in [f64::NAN, 0.51, -f64::INFINITY] {
                    let mut v = u.clone();
                    v[first] = fault;
                    if first + 1 < n {
                        v[n - 1] = 7.0;
                    }
                    let Some(Divergence::DisplacementBeyondLimit { value, .. }) =
                        out_of_bounds(&v, limit)
                    else {
                        panic!("n = {n}: {fault} at {first} not found");
                    };
                    assert!(
                        value.to_bits() == fault.to_bits(),
                        "n = {n}, at {first}: {value} for {fault}"
                    );
                }
            }
        }
    }

    /// The step's product and updates in 4-wide registers give the
    /// portable ones' bits: 50 steps of the default track, the soil
    /// implicit and explicit, under a load at every dof, from rest. (Both
    /// runs solve with the factor's own choice; `factor::envelope`
    /// compares the two solves.)
    #[test]
    fn the_avx2_step_gives_the_portable_step_bit_for_bit() {
        if !crate::cpu::has_avx2() {
            println!("no AVX2 on this processor: nothing to compare");
            return;
        }
        for explicit_soil in [false, true] {
            compare_avx2_and_portable_steps(TrackParams {
                explicit_soil,
                ..TrackParams::default()
            });
        }
    }

    fn compare_avx2_and_portable_steps(p: TrackParams) {
        let model = TrackModel::new(p).expect("the default track");
        let system = model.system();
        let symbolic = Symbolic::analyse(&system.pattern).expect("a factor layout");
        let n = system.pattern.n;
        let force: Vec<f64> = (0..n).map(|i| ((i * 7919) % 1000) as f64 - 500.0).collect();
        let runs = [true, false].map(|avx2| {
            let mut newmark = Newmark::new(system, &symbolic, 1e-4).expect("factorized");
            newmark.avx2 = avx2;
            let mut state = Kinematics::zeros(n);
            for _ in 0..50 {
                newmark
                    .step(&symbolic, &mut state, &force, 1.0)
                    .expect("a bounded step");
            }
            state
        });
        let [wide, portable] = &runs;
        assert!(wide.u.iter().any(|&u| u != 0.0), "the load moved nothing");
        assert_eq!(bits(wide), bits(portable));
    }

    /// The bits of every displacement, velocity and acceleration of `k`.
    fn bits(k: &Kinematics) -> Vec<u64> {
        k.u.iter()
            .chain(&k.v)
            .chain(&k.a)
            .map(|x| x.to_bits())
            .collect()
    }

    /// A trial step without a force gives the step under a force of zeros
    /// to the bit, signed zeros included: from rest, where every product is
    /// zero, and then from the state a load has set moving.
    #[test]
    fn a_trial_step_without_force_is_the_step_under_zeros_bit_for_bit() {
        let model = TrackModel::new(TrackParams::default()).expect("the default track");
        let system = model.system();
        let symbolic = Symbolic::analyse(&system.pattern).expect("a factor layout");
        let n = system.pattern.n;
        let zeros = vec![0.0; n];
        let load: Vec<f64> = (0..n).map(|i| ((i * 7919) % 1000) as f64 - 500.0).collect();
        let mut newmark = Newmark::new(system, &symbolic, 1e-4).expect("factorized");
        let mut from = Kinematics::zeros(n);
        for loaded in [false, true] {
            if loaded {
                newmark
                    .step(&symbolic, &mut from, &load, 1.0)
                    .expect("a bounded step");
            }
            let (mut zero_force, mut no_force) = (Kinematics::zeros(n), Kinematics::zeros(n));
            newmark
                .step_from(&symbolic, &from, &mut zero_force, &zeros, 1.0)
                .expect("a bounded step");
            newmark.trial_step(&symbolic, &from, &mut no_force, None);
            assert_eq!(
                bits(&no_force),
                bits(&zero_force),
                "loaded before: {loaded}"
            );
        }
    }

    /// The stable step is a bound the explicit soil needs: stepped past
    /// the mesh's true limit (twice the bound; without damping the true
    /// limit lies about 1.4 times above the bound, the elements' own
    /// masses being less than the nodes') with the refusal bypassed, free
    /// vibration from a field exciting every mode grows past 1e6 times its
    /// energy within 3000 steps, or diverges; at the bound the energy stays
    /// below 10 times (as in `tests/explicit_soil.rs`). A first version
    /// held the largest displacement to twice the initial; an undamped
    /// field's modes add up to more than that (2.9 times at the bound), so
    /// it measures energy, which a stable scheme bounds.
    #[test]
    fn the_explicit_soil_grows_past_its_limit_and_not_at_the_bound() {
        let model = TrackModel::new(TrackParams {
            explicit_soil: true,
            damping_ratio: 0.0,
            ..crate::passage::centred_case(60.48, 6.3)
        })
        .expect("an explicit-soil track");
        let system = model.system();
        let symbolic = Symbolic::analyse(&system.pattern).expect("a factor layout");
        let bound = model.stable_step().expect("a stable step");
        let n = system.pattern.n;
        let field: Vec<f64> = (0..n)
            .map(|i| 1e-6 * (((i * 7919) % 1000) as f64 / 500.0 - 1.0))
            .collect();
        let growth = |dt: f64| {
            let mut newmark = Newmark::new(system, &symbolic, 1e-4).expect("factorized");
            let (layout, pattern, values, diagonal) =
                effective(system, &symbolic, newmark.partition.as_ref(), dt).expect("values");
            let factor = Factor::new(layout, pattern, &values).expect("positive definite");
            newmark.factors = vec![(dt, factor, diagonal)];
            let mut state = Kinematics::zeros(n);
            state.u.copy_from_slice(&field);
            let initial = energy(system, &state);
            let zero = vec![0.0; n];
            let mut largest = initial;
            for _ in 0..3000 {
                if newmark.step(&symbolic, &mut state, &zero, 1.0).is_err() {
                    return f64::INFINITY;
                }
                largest = largest.max(energy(system, &state));
            }
            largest / initial
        };
        let (at_bound, past) = (growth(bound), growth(2.0 * bound));
        println!(
            "largest energy over the initial: {at_bound:.3} at the bound, {past:e} at twice it"
        );
        assert!(at_bound < 10.0, "{at_bound}");
        assert!(past > 1e6, "{past}");
    }

    /// 1/2 v^T M v + 1/2 u^T K u, J.
    fn energy(system: &System, state: &Kinematics) -> f64 {
        let pattern = &system.pattern;
        let (u, v) = (&state.u, &state.v);
        0.5 * system.mass.form(pattern, v, v) + 0.5 * system.stiffness.form(pattern, u, u)
    }
}
