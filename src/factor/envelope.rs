//! Cholesky factor stored by envelope (profile) rows in reverse
//! Cuthill–McKee order: the factor for the track's strip meshes.
//!
//! In that order the matrix of a strip is banded, and the factor L fills
//! exactly its envelope: row i of L holds the columns from the row's first
//! entry in A to the diagonal, contiguous. A solve is one pass down the rows
//! (dot products) and one pass up them (vector updates), both reading L in
//! storage order, without per-block set-up or index indirection.

use crate::cpu::has_avx2;
use crate::error::ModelError;
use crate::ordering::reverse_cuthill_mckee;
use crate::sparse::{Pattern, Values};

/// Where each row of the factor starts and which pattern entry goes where.
pub struct EnvelopeSymbolic {
    /// `order[k]`: the dof at position k.
    order: Vec<usize>,
    /// First column of each row of L (in positions).
    first: Vec<usize>,
    /// Start of each row of L in the value array; length n + 1. Row i holds
    /// columns `first[i]..=i`, the diagonal last.
    start: Vec<usize>,
    /// For each entry of the pattern, its place in L's values, or
    /// [`UPPER`] for an entry above the diagonal in the new order.
    slot: Vec<usize>,
}

/// Marks a pattern entry that the factorization does not read.
const UPPER: usize = usize::MAX;

impl EnvelopeSymbolic {
    /// Orders `pattern` and lays out the envelope of its factor.
    pub fn analyse(pattern: &Pattern) -> EnvelopeSymbolic {
        let n = pattern.n;
        let order = reverse_cuthill_mckee(pattern);
        let mut position = vec![0; n];
        for (k, &dof) in order.iter().enumerate() {
            position[dof] = k;
        }
        let mut first: Vec<usize> = (0..n).collect();
        for col in 0..n {
            for &row in &pattern.rows[pattern.col_ptr[col]..pattern.col_ptr[col + 1]] {
                let (i, j) = (position[row], position[col]);
                if j < i {
                    first[i] = first[i].min(j);
                }
            }
        }
        // Rows are widened by a few zeros so that the part of each row a
        // solve sums as a block is a whole number of lanes; a row's
        // factor is zero left of its first entry in A, so the zeros stay.
        for (i, f) in first.iter_mut().enumerate() {
            let width = i - *f;
            if width > RECENT {
                *f = i.saturating_sub(RECENT + (width - RECENT).div_ceil(LANES) * LANES);
            }
        }
        let mut start = Vec::with_capacity(n + 1);
        start.push(0);
        for (i, &f) in first.iter().enumerate() {
            start.push(start[i] + i - f + 1);
        }
        let mut slot = vec![UPPER; pattern.nnz()];
        for col in 0..n {
            for p in pattern.col_ptr[col]..pattern.col_ptr[col + 1] {
                let (i, j) = (position[pattern.rows[p]], position[col]);
                if j <= i {
                    slot[p] = start[i] + j - first[i];
                }
            }
        }
        EnvelopeSymbolic {
            order,
            first,
            start,
            slot,
        }
    }

    /// Number of stored values of the factor L.
    pub fn factor_nnz(&self) -> usize {
        self.start[self.order.len()]
    }

    /// Row i of L: its first column and its values, the diagonal last.
    fn row<'a>(&self, values: &'a [f64], i: usize) -> (usize, &'a [f64]) {
        (self.first[i], &values[self.start[i]..self.start[i + 1]])
    }
}

/// A numeric L L^T factorization with its solve work vector.
pub struct EnvelopeFactor {
    /// Whether the processor has AVX2, read once when the factor is made:
    /// the solve then runs in 4-wide registers, with the same arithmetic in
    /// the same order as in the 2-wide ones every x86-64 has.
    avx2: bool,
    values: Vec<f64>,
    /// 1 / L_ii: a solve multiplies, since a division's latency would sit
    /// on the chain from each row to the next.
    inverse_diagonal: Vec<f64>,
    work: Vec<f64>,
}

impl EnvelopeFactor {
    /// Room for a factor of `symbolic`'s shape, not yet factorized.
    pub fn empty(symbolic: &EnvelopeSymbolic) -> EnvelopeFactor {
        EnvelopeFactor {
            avx2: has_avx2(),
            values: vec![0.0; symbolic.factor_nnz()],
            inverse_diagonal: vec![0.0; symbolic.order.len()],
            work: vec![0.0; symbolic.order.len()],
        }
    }

    /// Factorizes new values on the same pattern, keeping the allocations.
    /// On failure the values are partly overwritten and the factor must not
    /// be used until a factorization succeeds.
    pub fn refactor(
        &mut self,
        symbolic: &EnvelopeSymbolic,
        pattern: &Pattern,
        values: &Values,
    ) -> Result<(), ModelError> {
        debug_assert_eq!(values.0.len(), pattern.nnz());
        let l = &mut self.values;
        l.fill(0.0);
        for (&slot, &value) in symbolic.slot.iter().zip(&values.0) {
            if slot != UPPER {
                l[slot] += value;
            }
        }
        // Row by row: L_ij = (A_ij - L_i . L_j) / L_jj over the columns both
        // rows hold, then L_ii = sqrt(A_ii - L_i . L_i).
        for i in 0..symbolic.order.len() {
            let (fi, si) = (symbolic.first[i], symbolic.start[i]);
            for j in fi..i {
                let (fj, sj) = (symbolic.first[j], symbolic.start[j]);
                let k0 = fi.max(fj);
                let (done, rest) = l.split_at_mut(si);
                let lj = &done[sj + k0 - fj..sj + j - fj];
                let ljj = done[sj + j - fj];
                let (li, lij) = rest.split_at_mut(j - fi);
                lij[0] = (lij[0] - dot(&li[k0 - fi..], lj)) / ljj;
            }
            let (li, lii) = l[si..=si + i - fi].split_at_mut(i - fi);
            let pivot = lii[0] - dot(li, li);
            if !(pivot > 0.0 && pivot.is_finite()) {
                return Err(ModelError::NotPositiveDefinite(format!(
                    "pivot {pivot:e} at dof {} of {}",
                    symbolic.order[i],
                    symbolic.order.len()
                )));
            }
            lii[0] = pivot.sqrt();
            self.inverse_diagonal[i] = 1.0 / lii[0];
        }
        Ok(())
    }

    /// Overwrites `rhs` with the solution of A x = rhs.
    ///
    /// Each row of a pass needs the value of the row just before it, so a
    /// pass is a chain of rows; what is on that chain is kept short: the
    /// [`RECENT`] previous rows' values go in one by one after the block
    /// sum of the rest, and in the backward pass the next row's value
    /// stays in a register.
    pub fn solve_in_place(&mut self, symbolic: &EnvelopeSymbolic, rhs: &mut [f64]) {
        if self.avx2 {
            #[cfg(target_arch = "x86_64")]
            {
                // SAFETY: `avx2` is true only where the processor reports AVX2.
                unsafe { self.solve_avx2(symbolic, rhs) };
                return;
            }
        }
        self.solve(symbolic, rhs);
    }

    /// [`Self::solve`] compiled for AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn solve_avx2(&mut self, symbolic: &EnvelopeSymbolic, rhs: &mut [f64]) {
        self.solve(symbolic, rhs);
    }

    #[inline(always)]
    fn solve(&mut self, symbolic: &EnvelopeSymbolic, rhs: &mut [f64]) {
        let y = &mut self.work;
        for (y, &dof) in y.iter_mut().zip(&symbolic.order) {
            *y = rhs[dof];
        }
        let inverse = &self.inverse_diagonal;
        // L y = b, row by row.
        for i in 0..y.len() {
            let (f, row) = symbolic.row(&self.values, i);
            let off = &row[..row.len() - 1];
            let (far, recent) = off.split_at(off.len().saturating_sub(RECENT));
            let (y_far, rest) = y[f..=i].split_at_mut(far.len());
            let (y_recent, yi) = rest.split_at_mut(recent.len());
            let mut sum = yi[0] - dot(far, y_far);
            for (l, x) in recent.iter().zip(y_recent.iter()) {
                sum -= l * x;
            }
            yi[0] = sum * inverse[i];
        }
        // L^T x = y: rows taken bottom up, each row's solved value removed
        // from the values above it; the row above's value is carried.
        let mut carried = y.last().copied().unwrap_or(0.0);
        for i in (0..y.len()).rev() {
            let (f, row) = symbolic.row(&self.values, i);
            let off = &row[..row.len() - 1];
            let x = carried * inverse[i];
            let (above, xi) = y[f..=i].split_at_mut(i - f);
            xi[0] = x;
            match (above.split_last_mut(), off.split_last()) {
                (Some((next, above)), Some((l_next, off))) => {
                    carried = *next - l_next * x;
                    *next = carried;
                    subtract_multiple(above, off, x);
                }
                _ => carried = if i > 0 { y[i - 1] } else { 0.0 },
            }
        }
        for (y, &dof) in y.iter().zip(&symbolic.order) {
            rhs[dof] = *y;
        }
    }
}

/// The previous rows whose values a forward row adds one by one after the
/// block sum of the rest, so that the chain from row to row holds few
/// additions.
const RECENT: usize = 2;

/// The block sums' width: the number of partial sums, and the multiple
/// that rows are widened to.
const LANES: usize = 4;

/// Dot product with [`LANES`] partial sums, so that the additions pipeline.
#[inline(always)]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut sums = [0.0; LANES];
    let (a4, b4) = (a.chunks_exact(LANES), b.chunks_exact(LANES));
    let tail: f64 = a4
        .remainder()
        .iter()
        .zip(b4.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in a4.zip(b4) {
        for k in 0..LANES {
            sums[k] += x[k] * y[k];
        }
    }
    (sums[0] + sums[2]) + (sums[1] + sums[3]) + tail
}

/// `a -= x l`, element by element.
#[inline(always)]
fn subtract_multiple(a: &mut [f64], l: &[f64], x: f64) {
    for (a, l) in a.iter_mut().zip(l) {
        *a -= l * x;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::TrackModel;

    /// The envelope is what the ordering makes of a strip: each row about
    /// two node columns long, nothing like the dense triangle.
    #[test]
    fn the_envelope_of_a_track_is_a_band() {
        let model = TrackModel::new(crate::TrackParams::default()).expect("the default track");
        let n = model.system().pattern.n;
        let symbolic = EnvelopeSymbolic::analyse(&model.system().pattern);
        let widest = (0..n).map(|i| i - symbolic.first[i]).max().unwrap();
        println!(
            "{n} dofs, envelope {}, widest row {widest}",
            symbolic.factor_nnz()
        );
        assert!(widest < 200, "widest row {widest}");
        assert!(symbolic.factor_nnz() < 200 * n);
    }

    /// The AVX2 solve does the portable one's arithmetic in the same order:
    /// the same bits, on the stiffness of a track.
    #[test]
    fn the_avx2_solve_gives_the_portable_solve_bit_for_bit() {
        if !has_avx2() {
            println!("no AVX2 on this processor: nothing to compare");
            return;
        }
        let model = TrackModel::new(crate::TrackParams::default()).expect("the default track");
        let system = model.system();
        let symbolic = EnvelopeSymbolic::analyse(&system.pattern);
        let mut factor = EnvelopeFactor::empty(&symbolic);
        factor
            .refactor(&symbolic, &system.pattern, &system.stiffness)
            .expect("positive definite");
        let b: Vec<f64> = (0..system.pattern.n)
            .map(|i| ((i * 7919) % 1000) as f64 * 1e-3 - 0.5)
            .collect();
        let (mut wide, mut portable) = (b.clone(), b);
        factor.solve_in_place(&symbolic, &mut wide);
        factor.avx2 = false;
        factor.solve_in_place(&symbolic, &mut portable);
        let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&wide), bits(&portable));
    }

    /// An indefinite matrix is refused, naming a dof, not factorized.
    #[test]
    fn an_indefinite_matrix_is_refused() {
        let links = [[Some(0), Some(1)], [Some(1), Some(2)]];
        let pattern = Pattern::from_elements(3, links.iter().map(|l| l.as_slice()));
        let mut a = Values::zeros(&pattern);
        a.add(&pattern, &[Some(0), Some(1)], |i, j| {
            if i == j {
                1.0
            } else {
                2.0
            }
        })
        .unwrap();
        a.add(&pattern, &[Some(1), Some(2)], |i, j| {
            if i == j {
                1.0
            } else {
                0.0
            }
        })
        .unwrap();
        let symbolic = EnvelopeSymbolic::analyse(&pattern);
        let mut factor = EnvelopeFactor::empty(&symbolic);
        match factor.refactor(&symbolic, &pattern, &a) {
            Err(ModelError::NotPositiveDefinite(detail)) => assert!(detail.contains("dof")),
            Err(other) => panic!("wrong error {other:?}"),
            Ok(()) => panic!("an indefinite matrix was factorized"),
        }
    }
}
