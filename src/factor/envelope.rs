//! Cholesky factor by envelope (profile) rows in reverse Cuthill–McKee
//! order: the factor for the track's strip meshes.
//!
//! In that order the matrix of a strip is banded, and the factor L fills
//! exactly its envelope: row i of L holds the columns from the row's first
//! entry in A to the diagonal, contiguous. The factorization works on that
//! envelope; the solves read L from the 4 x 4 tiles of [`Tiles`], filled
//! from it, in storage order and without index indirection.

use super::tiles::Tiles;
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

    /// `order()[k]`: the dof at position k.
    pub fn order(&self) -> &[usize] {
        &self.order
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

/// A numeric L L^T factorization, kept in the tiles its solves read.
pub struct EnvelopeFactor {
    /// Whether the processor has AVX2, read once when the factor is made:
    /// the solve then runs in 4-wide registers, with the same arithmetic in
    /// the same order as in the 2-wide ones every x86-64 has.
    avx2: bool,
    tiles: Tiles,
}

impl EnvelopeFactor {
    /// Room for a factor of `symbolic`'s shape, not yet factorized.
    pub fn empty(symbolic: &EnvelopeSymbolic) -> EnvelopeFactor {
        EnvelopeFactor {
            avx2: has_avx2(),
            tiles: Tiles::empty(&symbolic.first),
        }
    }

    /// Factorizes new values on the same pattern. The envelope is
    /// factorized in a buffer of its own, dropped once the tiles are
    /// filled from it, so that the factor is kept once; on failure the
    /// tiles are left as they were.
    pub fn refactor(
        &mut self,
        symbolic: &EnvelopeSymbolic,
        pattern: &Pattern,
        values: &Values,
    ) -> Result<(), ModelError> {
        debug_assert_eq!(values.0.len(), pattern.nnz());
        let mut l = vec![0.0; symbolic.factor_nnz()];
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
        }
        self.tiles.fill(symbolic.order.len(), |i, j| {
            let (f, row) = symbolic.row(&l, i);
            j.checked_sub(f)
                .and_then(|k| row.get(k))
                .copied()
                .unwrap_or(0.0)
        });
        Ok(())
    }

    /// Values a solve reads.
    pub fn solve_values(&self) -> usize {
        self.tiles.stored_values()
    }

    /// Overwrites `rhs` with the solution of A x = rhs, in the tiles.
    pub fn solve_in_place(&mut self, symbolic: &EnvelopeSymbolic, rhs: &mut [f64]) {
        self.solve_ordered(&symbolic.order, rhs);
    }

    /// [`Self::solve_in_place`] of the values `rhs[order[k]]`, the row at
    /// position k being at `order[k]`: the symbolic order itself, or one
    /// that places the system's dofs in a longer vector.
    pub fn solve_ordered(&mut self, order: &[usize], rhs: &mut [f64]) {
        if self.avx2 {
            #[cfg(target_arch = "x86_64")]
            {
                // SAFETY: `avx2` is true only where the processor reports AVX2.
                unsafe { self.solve_avx2(order, rhs) };
                return;
            }
        }
        self.tiles.solve::<false>(order, rhs);
    }

    /// [`Tiles::solve`] compiled for AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn solve_avx2(&mut self, order: &[usize], rhs: &mut [f64]) {
        self.tiles.solve::<true>(order, rhs);
    }
}

/// The partial sums of [`dot`], so that the additions pipeline.
const LANES: usize = 4;

/// Dot product with [`LANES`] partial sums.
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

    /// Every size of the tiles' padding (n from 1 to 13, so each group
    /// fill and the last group's padding rows), rows of every envelope
    /// width up to 5, and a dof coupled to nothing: the solve matches
    /// nalgebra's dense Cholesky. The matrices are diagonally dominant
    /// (condition number below 10), so both solutions carry an error of a
    /// few n eps; 1e-13 relative is ten times that at n = 13.
    #[test]
    fn the_tiled_solve_matches_a_dense_cholesky_at_every_padding() {
        for n in 1..=13usize {
            let links: Vec<[Option<usize>; 2]> = (1..n)
                .map(|i| [Some(i - 1 - (i * 7) % i.min(5)), Some(i)])
                .filter(|link| !link.contains(&Some(n / 2)))
                .collect();
            let diagonal: Vec<[Option<usize>; 1]> = (0..n).map(|i| [Some(i)]).collect();
            let elements = links.iter().map(|l| l.as_slice());
            let pattern =
                Pattern::from_elements(n, elements.chain(diagonal.iter().map(|d| d.as_slice())));
            let mut a = Values::zeros(&pattern);
            let mut dense = nalgebra::DMatrix::<f64>::zeros(n, n);
            for (k, link) in links.iter().enumerate() {
                let off = -0.3 - 0.05 * (k % 3) as f64;
                a.add(&pattern, link, |i, j| if i == j { -off } else { off })
                    .unwrap();
                let (i, j) = (link[0].unwrap(), link[1].unwrap());
                dense[(i, j)] += off;
                dense[(j, i)] += off;
                dense[(i, i)] -= off;
                dense[(j, j)] -= off;
            }
            for i in 0..n {
                let d = 2.0 + 0.1 * i as f64;
                a.add(&pattern, &[Some(i)], |_, _| d).unwrap();
                dense[(i, i)] += d;
            }
            let symbolic = EnvelopeSymbolic::analyse(&pattern);
            let mut factor = EnvelopeFactor::empty(&symbolic);
            factor
                .refactor(&symbolic, &pattern, &a)
                .expect("positive definite");
            let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin() + 0.1).collect();
            let mut x = b.clone();
            factor.solve_in_place(&symbolic, &mut x);
            let oracle = dense
                .cholesky()
                .expect("positive definite")
                .solve(&nalgebra::DVector::from_vec(b));
            let scale = oracle.amax();
            for (i, (x, o)) in x.iter().zip(oracle.iter()).enumerate() {
                assert!(
                    (x - o).abs() < 1e-13 * scale,
                    "n = {n}, row {i}: {x} against {o}"
                );
            }
        }
    }

    /// A solve of a right-hand side with a NaN, as of a diverging step,
    /// leaves the next solves as they were: five rows, so three of
    /// padding, which the NaN reaches through zeros.
    #[test]
    fn a_solve_of_a_nan_does_not_reach_the_next_solves() {
        let links: Vec<[Option<usize>; 2]> = (1..5).map(|i| [Some(i - 1), Some(i)]).collect();
        let pattern = Pattern::from_elements(5, links.iter().map(|l| l.as_slice()));
        let mut a = Values::zeros(&pattern);
        for link in &links {
            a.add(&pattern, link, |i, j| if i == j { 2.0 } else { -0.5 })
                .unwrap();
        }
        let symbolic = EnvelopeSymbolic::analyse(&pattern);
        let mut factor = EnvelopeFactor::empty(&symbolic);
        factor
            .refactor(&symbolic, &pattern, &a)
            .expect("positive definite");
        let b = [1.0, -2.0, 0.5, 3.0, -1.0];
        let mut before = b;
        factor.solve_in_place(&symbolic, &mut before);
        let mut poisoned = [f64::NAN; 5];
        factor.solve_in_place(&symbolic, &mut poisoned);
        let mut after = b;
        factor.solve_in_place(&symbolic, &mut after);
        assert_eq!(before, after);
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
