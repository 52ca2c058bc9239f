//! The compliance of the rail under the wheels over one step: C[i][j], m/N,
//! the change of the rail displacement under wheel i at the end of a step
//! per newton of wheel j's force held over that step, the wheels at fixed
//! positions. The model is linear, so C does not depend on the state.
//!
//! For one substep of dt (Newmark, see `newmark`), u' = u* + beta dt^2 a'
//! with A a' = f' - ..., so C[i][j] = beta dt^2 N_i^T A^-1 N_j, where N_j
//! is the rail's Hermite interpolation at x_j (four dofs) and A the
//! effective matrix. Each column A^-1 e_d at a rail dof d is solved for
//! when a wheel first stands on d and kept, at the rail's dofs only, until
//! dt changes or the kept columns outgrow their bound: every later wheel
//! on d, the train's next ones or the same wheel after a move of the
//! window, reads it again. The entries between the dofs of two wheels are
//! kept as one 4 x 4 block per pair of wheels until either wheel enters
//! another element, so a step costs 16 multiplications per pair, reading
//! the blocks in order. The columns that add a few wheels' response to
//! the state (`add_wheel_response`) are kept while wheels stand on them,
//! at the dofs a rail load can move within a step (all of them, or with
//! the explicit soil the reduced system's), and only between the first
//! and the last of those dofs where the column is not negligible: the
//! effective matrix is dominated by its mass, so its inverse falls off
//! by orders of magnitude per element along the track, and a column is
//! below round-off some 15 m on either side of its dof (a third of the
//! values on the 100.8 m track of `track_bench`, which prints them). Over
//! several substeps the unit responses are integrated through the scheme,
//! one solve per substep and wheel.

use std::collections::{HashMap, HashSet};
use std::hash::{BuildHasherDefault, Hasher};

use super::TrackModel;
use crate::error::ModelError;
use crate::newmark::{Kinematics, BETA};

/// Columns of the inverse effective matrix kept for the rail dofs that
/// wheels have stood on, for one step size.
#[derive(Default)]
pub struct ComplianceCache {
    dt: f64,
    /// A^-1 e_d by dof d at the dofs it can move
    /// ([`crate::newmark::Newmark::responding_dofs`]): all of them with the
    /// soil implicit, the reduced system's with the soil explicit.
    pub(super) columns: DofMap<KeptColumn>,
    /// The most values a kept column has held; 0 before the first.
    pub(super) longest_kept: usize,
    /// The values the kept columns hold.
    kept_values: usize,
    /// A^-1 e_d by dof d at the rail's dofs, by [`Self::rail_slot`],
    /// without its negligible ends.
    rail_columns: DofMap<KeptColumn>,
    /// The values the rail's kept columns hold.
    rail_values: usize,
    /// Per dof its place among the rail's dofs (rail node r, dof k at
    /// 2r + k), or `u32::MAX` off the rail; empty until first used.
    rail_slot: Vec<u32>,
    /// The rail interpolation at each wheel (no dofs off the track), kept
    /// so that a call allocates no list.
    interpolations: Vec<([Option<usize>; 4], nalgebra::SVector<f64, 4>)>,
    /// The rail dofs of each wheel that the blocks hold.
    block_dofs: Vec<[Option<usize>; 4]>,
    /// Row-major per pair of wheels (i, j): entry [b][a] is A^-1 between
    /// dof a of wheel i and dof b of wheel j, zero where either is absent.
    blocks: Vec<[[f64; 4]; 4]>,
    /// Per wheel, whether its blocks are to be read again in this call.
    stale: Vec<bool>,
}

/// A map by dof, hashed by one multiplication: its keys are the model's
/// own dof numbers, so a hash that resists chosen keys buys nothing, and
/// a train's step looks up hundreds of them.
pub(super) type DofMap<V> = HashMap<usize, V, BuildHasherDefault<DofHasher>>;

/// The hash of [`DofMap`]: the key times an odd constant (a bijection, so
/// consecutive dofs fall in distinct buckets), its high bits mixed by the
/// multiplication for the table's tags.
#[derive(Default)]
pub(super) struct DofHasher(u64);

impl Hasher for DofHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }

    fn write_u64(&mut self, key: u64) {
        self.0 = (self.0 ^ key).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }

    fn write_usize(&mut self, key: usize) {
        self.write_u64(key as u64);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

/// A column of the inverse effective matrix at the dofs a rail load moves
/// within a step, from the first one at which it is not negligible to the
/// last ([`NEGLIGIBLE`]).
pub(super) struct KeptColumn {
    /// Where `values` start among those dofs.
    pub(super) first: usize,
    pub(super) values: Vec<f64>,
}

impl KeptColumn {
    /// `column` without its ends' values at or below [`NEGLIGIBLE`] times
    /// its largest.
    pub(super) fn of(column: &[f64]) -> KeptColumn {
        let largest = column.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let kept = |v: &f64| v.abs() > NEGLIGIBLE * largest;
        let first = column.iter().position(kept).unwrap_or(0);
        let end = column.iter().rposition(kept).map_or(first, |i| i + 1);
        KeptColumn {
            first,
            values: column[first..end].to_vec(),
        }
    }

    /// One past the last dof it holds, among those a rail load moves.
    pub(super) fn end(&self) -> usize {
        self.first + self.values.len()
    }

    /// Its value at dof `i` of those dofs: zero beyond its ends.
    pub(super) fn at(&self, i: usize) -> f64 {
        i.checked_sub(self.first)
            .and_then(|k| self.values.get(k))
            .copied()
            .unwrap_or(0.0)
    }

    /// Its values over `range` of those dofs, which it holds.
    pub(super) fn over(&self, range: std::ops::Range<usize>) -> &[f64] {
        &self.values[range.start - self.first..range.end - self.first]
    }
}

/// Relative size of a column's value, to its largest, at or below which
/// the column's ends are dropped: about the round-off of the solve that
/// gives it (the effective matrix's condition number, well under 1e4 at
/// `solver.dt`, times the unit round-off 1.1e-16, relative to the largest
/// value), so that the response differs from the whole columns' by less
/// than their own error.
const NEGLIGIBLE: f64 = 1e-15;

/// Columns of the model's size whose values the kept columns may hold
/// before those no wheel stands on now are dropped: a wheel uses 4 at a
/// time, 2 more when it enters the next rail element, so a train of n
/// wheels is given 6 n. Without their negligible ends they hold a third
/// of that each on a 100.8 m track, less on a longer one (their length
/// does not grow with the track's), so that the rail dofs of a window for
/// a train keep theirs as the train runs over them and none is solved for
/// twice.
const MAX_COLUMNS: usize = 64;

/// The kept columns at the rail's dofs may hold this many times the values
/// the whole columns may (`MAX_COLUMNS.max(6 n)` of the model's size)
/// before those no wheel stands on now are dropped: enough for the rail of
/// a window that holds the train even at the columns' full length (eight
/// cars: 5.3 million values against 6.2 million allowed, by the test
/// below), and no more memory on a long fixed track than twice the whole
/// columns'.
const RAIL_VALUES_PER_WHOLE: usize = 2;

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
            self.compliance_cache.longest_kept = 0;
            self.compliance_cache.kept_values = 0;
            self.compliance_cache.rail_columns.clear();
            self.compliance_cache.rail_values = 0;
            self.compliance_cache.blocks.clear();
        }
        if self.compliance_cache.rail_slot.is_empty() {
            let mut slot = vec![u32::MAX; self.mesh.dof_count];
            for (r, node) in self.mesh.rail_dofs.iter().enumerate() {
                for (k, dof) in node.iter().enumerate() {
                    if let Some(d) = dof {
                        slot[*d] = (2 * r + k) as u32;
                    }
                }
            }
            self.compliance_cache.rail_slot = slot;
        }
        let mut interpolations = std::mem::take(&mut self.compliance_cache.interpolations);
        interpolations.clear();
        let length = self.params.track_length;
        // A wheel off the track stands on no dofs: its compliance is zero.
        interpolations.extend(x.iter().map(|&xi| match (0.0..=length).contains(&xi) {
            true => self.rail_interpolation(xi),
            false => ([None; 4], nalgebra::SVector::zeros()),
        }));
        let on_track = interpolations
            .iter()
            .filter(|(dofs, _)| dofs.iter().any(Option::is_some))
            .count();
        for (dofs, _) in &interpolations {
            for &d in dofs.iter().flatten() {
                let cache = &self.compliance_cache;
                let known = cache.rail_columns.contains_key(&d);
                if known && (cache.columns.contains_key(&d) || self.responds_by_solve(on_track)) {
                    continue;
                }
                let column = self.column(d);
                if !known {
                    let cache = &mut self.compliance_cache;
                    let mut rail = vec![0.0; 2 * self.mesh.rail_dofs.len()];
                    for (c, &slot) in column.iter().zip(&cache.rail_slot) {
                        if slot != u32::MAX {
                            rail[slot as usize] = *c;
                        }
                    }
                    // Without its negligible ends: a train's blocks then
                    // read columns that stay in cache, and wheels far
                    // apart are not coupled at all, so the contact's
                    // Newton matrix is banded.
                    let kept = KeptColumn::of(&rail);
                    cache.rail_values += kept.values.len();
                    cache.rail_columns.insert(d, kept);
                }
                // Kept even where the response is by solve: it is solved
                // for already, and it tells how long the kept columns are.
                self.keep_column(d, column);
            }
        }
        self.refresh_blocks(&interpolations);
        let scale = BETA * dt * dt;
        let blocks = &self.compliance_cache.blocks;
        for (i, (_, s_i)) in interpolations.iter().enumerate() {
            for (j, (_, s_j)) in interpolations.iter().enumerate() {
                let block = &blocks[i * n + j];
                let mut c = 0.0;
                for (row, sj) in block.iter().zip(s_j.iter()) {
                    for (g, si) in row.iter().zip(s_i.iter()) {
                        c += si * sj * g;
                    }
                }
                out[i * n + j] = scale * c;
            }
        }
        let cache = &mut self.compliance_cache;
        let whole_columns = MAX_COLUMNS.max(6 * n);
        let whole_over = cache.kept_values > whole_columns * self.mesh.dof_count;
        let rail_over =
            cache.rail_values > RAIL_VALUES_PER_WHOLE * whole_columns * self.mesh.dof_count;
        if whole_over || rail_over {
            // Dropping only what no wheel uses keeps a long train from
            // solving for all its columns again at once.
            let in_use: HashSet<usize, BuildHasherDefault<DofHasher>> = interpolations
                .iter()
                .flat_map(|(dofs, _)| dofs.iter().flatten().copied())
                .collect();
            if whole_over {
                cache.columns.retain(|d, _| in_use.contains(d));
                cache.kept_values = cache.columns.values().map(|c| c.values.len()).sum();
            }
            if rail_over {
                cache.rail_columns.retain(|d, _| in_use.contains(d));
                cache.rail_values = cache.rail_columns.values().map(|c| c.values.len()).sum();
            }
        }
        self.compliance_cache.interpolations = interpolations;
    }

    /// Brings the blocks up to the wheels' dofs in `interpolations`: a
    /// pair's block is read again from the columns when either wheel's
    /// dofs changed since the last call, or all of them for a new number
    /// of wheels or a new step size (whose columns are new).
    fn refresh_blocks(
        &mut self,
        interpolations: &[([Option<usize>; 4], nalgebra::SVector<f64, 4>)],
    ) {
        let n = interpolations.len();
        let cache = &mut self.compliance_cache;
        let fresh = cache.block_dofs.len() != n || cache.blocks.is_empty();
        if fresh {
            cache.block_dofs = vec![[None; 4]; n];
            cache.blocks = vec![[[0.0; 4]; 4]; n * n];
        }
        cache.stale.clear();
        for (i, (dofs, _)) in interpolations.iter().enumerate() {
            cache.stale.push(fresh || cache.block_dofs[i] != *dofs);
            cache.block_dofs[i] = *dofs;
        }
        if !cache.stale.contains(&true) {
            return;
        }
        let (columns, slot, dofs) = (&cache.rail_columns, &cache.rail_slot, &cache.block_dofs);
        // By wheel j, so that each of its columns is looked up once for all
        // the blocks that read it.
        for j in 0..n {
            let columns_j = dofs[j].map(|dj| dj.map(|dj| &columns[&dj]));
            for i in (0..n).filter(|&i| cache.stale[i] || cache.stale[j]) {
                cache.blocks[i * n + j] = columns_j.map(|column| match column {
                    Some(column) => {
                        dofs[i].map(|di| di.map_or(0.0, |di| column.at(slot[di] as usize)))
                    }
                    None => [0.0; 4],
                });
            }
        }
    }

    /// A^-1 e_d, whole: one solve.
    pub(super) fn column(&mut self, d: usize) -> Vec<f64> {
        let mut column = vec![0.0; self.mesh.dof_count];
        column[d] = 1.0;
        self.integrator.solve(&self.symbolic, &mut column);
        column
    }

    /// Keeps rail dof d's whole `column` as [`ComplianceCache::columns`]
    /// keeps it: at the dofs it can move, without its negligible ends.
    pub(super) fn keep_column(&mut self, d: usize, column: Vec<f64>) {
        let kept = match self.integrator.responding_dofs() {
            None => KeptColumn::of(&column),
            Some(dofs) => {
                let responding: Vec<f64> = dofs.iter().map(|&i| column[i as usize]).collect();
                KeptColumn::of(&responding)
            }
        };
        let cache = &mut self.compliance_cache;
        cache.longest_kept = cache.longest_kept.max(kept.values.len());
        cache.kept_values += kept.values.len();
        if let Some(old) = cache.columns.insert(d, kept) {
            cache.kept_values -= old.values.len();
        }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::passage::centred_case;

    /// The rail of a window for eight cars (100.8 m and 25 m per further
    /// car, as `study/bench_train.py` sets it) fits the kept columns'
    /// bound whole: every rail dof's column at every rail dof, for 32
    /// wheels, so no column of it is dropped and solved for again.
    #[test]
    fn the_rail_of_an_eight_car_window_fits_the_kept_columns() {
        let model = TrackModel::new(centred_case(100.8 + 7.0 * 25.0, 0.0)).expect("a valid track");
        let mesh = model.mesh();
        let rail = 2 * mesh.rail_dofs.len();
        let bound = RAIL_VALUES_PER_WHOLE * MAX_COLUMNS.max(6 * 32) * mesh.dof_count;
        println!(
            "{} dofs, {rail} of them the rail's: {} values against {bound} allowed",
            mesh.dof_count,
            rail * rail
        );
        assert!(rail * rail <= bound);
    }
}
