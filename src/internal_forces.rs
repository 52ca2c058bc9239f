//! The right-hand side's product C v* + K u* of the Newmark step
//! ([`crate::newmark`]), from the upper half of C and K.
//!
//! The dofs are paired: dof d is slot d + `offset` of the padded vectors,
//! and slots (2r, 2r + 1) form pair r. The dofs of a node are numbered
//! together, so with the offset that aligns the pairs with the nodes (1
//! where the track's first rail node is pinned and has one dof) a block
//! is a node's 2 x 2 coupling to a node, with the (C, K) values of its two
//! columns side by side and zeros where an entry or a dof is absent. One
//! block feeds 4-wide registers from one index and one contiguous load of
//! (v*, u*) of its two columns.
//!
//! C and K are symmetric, so only the blocks on and above the diagonal are
//! kept: an upper block (r, q) adds its rows times (v*, u*) of pair q to
//! pair r, and its transpose times those of pair r to pair q. Pair q's
//! transposed sums are complete when the product reaches row pair q, since
//! they come from the row pairs before it. The product reads half the
//! values it would read from the whole matrices; the step is bound by the
//! values it reads, not by its arithmetic.

use crate::assembly::System;
use crate::sparse::Pattern;

/// (C, K) of a node's coupling to a node: per row of the pair, C and K of
/// its first column, then of its second.
type Block = [[f64; 4]; 2];

/// The upper blocks of C and K, and the transposed sums of a product.
pub(crate) struct InternalForces {
    /// Slots before dof 0: 0 or 1.
    pub(crate) offset: usize,
    upper: UpperBlocks,
    /// Per pair q, the transposed blocks' sums: lanes (0, 1) add up to row
    /// 2q, lanes (2, 3) to row 2q + 1. Zero between products.
    transposed: Vec<[f64; 4]>,
}

/// The blocks on and above the diagonal, by row pairs.
struct UpperBlocks {
    /// Per row pair r, where its blocks start in `columns` and `values`:
    /// its diagonal block (r, r) first, then those of column pairs q > r.
    block_start: Vec<usize>,
    /// Per block, its column pair q.
    columns: Vec<u32>,
    /// Per block, its (C, K) values.
    values: Vec<Block>,
}

impl InternalForces {
    /// With the offset that needs the fewer blocks.
    pub(crate) fn new(system: &System) -> InternalForces {
        let [even, odd] = [0, 1].map(|offset| block_count(&system.pattern, offset));
        InternalForces::with_offset(system, usize::from(odd < even))
    }

    fn with_offset(system: &System, offset: usize) -> InternalForces {
        let pattern = &system.pattern;
        let (damping, stiffness) = (&system.damping.0, &system.stiffness.0);
        let n = pattern.n;
        let pairs = slot_pairs(n, offset);
        let mut block_start = vec![0];
        let (mut columns, mut values) = (Vec::new(), Vec::new());
        let mut blocks = std::collections::BTreeMap::<u32, Block>::new();
        for r in 0..pairs {
            blocks.clear();
            // Kept even where empty, so that the product takes a row
            // pair's first block as its diagonal without a test.
            blocks.insert(r as u32, Block::default());
            for k in 0..2 {
                let Some(row) = (2 * r + k).checked_sub(offset).filter(|&d| d < n) else {
                    continue;
                };
                for p in pattern.col_ptr[row]..pattern.col_ptr[row + 1] {
                    let slot = pattern.rows[p] + offset;
                    if slot / 2 < r {
                        continue;
                    }
                    let block = blocks.entry((slot / 2) as u32).or_default();
                    block[k][2 * (slot % 2)] = damping[p];
                    block[k][2 * (slot % 2) + 1] = stiffness[p];
                }
            }
            columns.extend(blocks.keys());
            values.extend(blocks.values());
            block_start.push(columns.len());
        }
        InternalForces {
            offset,
            upper: UpperBlocks {
                block_start,
                columns,
                values,
            },
            transposed: vec![[0.0; 4]; pairs],
        }
    }

    /// Slots of the padded vectors: twice the pairs.
    pub(crate) fn slots(&self) -> usize {
        2 * self.transposed.len()
    }

    /// The rows of slots 2r and 2r + 1 of C v* + K u*, for `predicted`
    /// holding (v*, u*) of slots 2q and 2q + 1 per column pair q. A
    /// product takes every row pair once, in order: the upper blocks of
    /// row pair r add their transposes to the pairs after it.
    #[inline(always)]
    pub(crate) fn pair(&mut self, r: usize, predicted: &[[f64; 4]]) -> [f64; 2] {
        let own = predicted[r];
        let halves = [
            [own[0], own[1], own[0], own[1]],
            [own[2], own[3], own[2], own[3]],
        ];
        let mut sums = [[[0.0; 4]; 2]; 2];
        let (upper, transposed) = (&self.upper, &mut self.transposed);
        let diagonal = upper.diagonal(r);
        for lane in 0..4 {
            sums[0][0][lane] += diagonal[0][lane] * own[lane];
            sums[0][1][lane] += diagonal[1][lane] * own[lane];
        }
        upper.for_blocks_above(r, |parity, q, block| {
            let (p, sum, t) = (
                &predicted[q as usize],
                &mut sums[parity],
                &mut transposed[q as usize],
            );
            for lane in 0..4 {
                sum[0][lane] += block[0][lane] * p[lane];
                sum[1][lane] += block[1][lane] * p[lane];
                t[lane] += block[0][lane] * halves[0][lane] + block[1][lane] * halves[1][lane];
            }
        });
        let mine = std::mem::take(&mut transposed[r]);
        let row = |k: usize| {
            let [a, b] = [sums[0][k], sums[1][k]];
            let own_row = ((a[0] + b[0]) + (a[1] + b[1])) + ((a[2] + b[2]) + (a[3] + b[3]));
            own_row + (mine[2 * k] + mine[2 * k + 1])
        };
        [row(0), row(1)]
    }

    /// [`Self::pair`] in 4-wide registers: the same products and sums in
    /// the same order, so the same bits.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(crate) fn pair_avx2(&mut self, r: usize, predicted: &[[f64; 4]]) -> [f64; 2] {
        use std::arch::x86_64::*;
        let load = |x: &[f64; 4]| {
            // SAFETY: the load reads the four f64 of a [f64; 4].
            unsafe { _mm256_loadu_pd(x.as_ptr()) }
        };
        let own = load(&predicted[r]);
        // (v*, u*) of slot 2r in both halves, then of slot 2r + 1.
        let halves = [
            _mm256_permute4x64_pd::<0b01_00_01_00>(own),
            _mm256_permute4x64_pd::<0b11_10_11_10>(own),
        ];
        let (upper, transposed) = (&self.upper, &mut self.transposed);
        let diagonal = upper.diagonal(r);
        let zero = _mm256_setzero_pd();
        let mut sums = [
            [
                _mm256_add_pd(zero, _mm256_mul_pd(load(&diagonal[0]), own)),
                _mm256_add_pd(zero, _mm256_mul_pd(load(&diagonal[1]), own)),
            ],
            [zero; 2],
        ];
        upper.for_blocks_above(r, |parity, q, block| {
            let (p, a, b) = (
                load(&predicted[q as usize]),
                load(&block[0]),
                load(&block[1]),
            );
            let sum = &mut sums[parity];
            sum[0] = _mm256_add_pd(sum[0], _mm256_mul_pd(a, p));
            sum[1] = _mm256_add_pd(sum[1], _mm256_mul_pd(b, p));
            let t = &mut transposed[q as usize];
            let back = _mm256_add_pd(_mm256_mul_pd(a, halves[0]), _mm256_mul_pd(b, halves[1]));
            // SAFETY: the store writes the four f64 of a [f64; 4].
            unsafe { _mm256_storeu_pd(t.as_mut_ptr(), _mm256_add_pd(load(t), back)) };
        });
        let mine = load(&std::mem::take(&mut transposed[r]));
        // [a0 + a1, b0 + b1, a2 + a3, b2 + b3] of the two rows' sums a, b;
        // then its halves added, and the transposed sums' lanes pairwise.
        let lanes = _mm256_hadd_pd(
            _mm256_add_pd(sums[0][0], sums[1][0]),
            _mm256_add_pd(sums[0][1], sums[1][1]),
        );
        let own_rows = _mm_add_pd(
            _mm256_castpd256_pd128(lanes),
            _mm256_extractf128_pd::<1>(lanes),
        );
        let mine = _mm_hadd_pd(
            _mm256_castpd256_pd128(mine),
            _mm256_extractf128_pd::<1>(mine),
        );
        let mut rows = [0.0; 2];
        // SAFETY: the store writes the two f64 of `rows`.
        unsafe { _mm_storeu_pd(rows.as_mut_ptr(), _mm_add_pd(own_rows, mine)) };
        rows
    }
}

impl UpperBlocks {
    /// Row pair r's diagonal block.
    #[inline(always)]
    fn diagonal(&self, r: usize) -> &Block {
        &self.values[self.block_start[r]]
    }

    /// Calls `add(parity, q, block)` for row pair r's blocks above its
    /// diagonal: the last of an odd count first, with parity 1, then the
    /// rest in order, the parity alternating, so that two sums per row
    /// take turns (the diagonal block's being parity 0) and their
    /// additions do not wait on each other.
    #[inline(always)]
    fn for_blocks_above(&self, r: usize, mut add: impl FnMut(usize, u32, &Block)) {
        let range = self.block_start[r] + 1..self.block_start[r + 1];
        let (columns, values) = (&self.columns[range.clone()], &self.values[range]);
        let (columns2, values2) = (columns.chunks_exact(2), values.chunks_exact(2));
        for (&q, block) in columns2.remainder().iter().zip(values2.remainder()) {
            add(1, q, block);
        }
        for (q2, blocks2) in columns2.zip(values2) {
            add(0, q2[0], &blocks2[0]);
            add(1, q2[1], &blocks2[1]);
        }
    }
}

/// The upper blocks of `pattern`'s rows in slot pairs after `offset` slots.
fn block_count(pattern: &Pattern, offset: usize) -> usize {
    let n = pattern.n;
    let mut pairs = Vec::new();
    (0..slot_pairs(n, offset))
        .map(|r| {
            pairs.clear();
            let rows = (2 * r).saturating_sub(offset)..(2 * r + 2 - offset).min(n);
            for row in rows {
                let entries = &pattern.rows[pattern.col_ptr[row]..pattern.col_ptr[row + 1]];
                pairs.extend(
                    entries
                        .iter()
                        .map(|&j| (j + offset) / 2)
                        .filter(|&q| q >= r),
                );
            }
            pairs.sort_unstable();
            pairs.dedup();
            pairs.len()
        })
        .sum()
}

/// Pairs of slots that hold `n` dofs after `offset` slots.
fn slot_pairs(n: usize, offset: usize) -> usize {
    (n + offset).div_ceil(2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{TrackModel, TrackParams};

    /// The product from the upper blocks against C v + K u summed entry
    /// by entry over the whole stored matrices, both soils, both offsets,
    /// portable and AVX2, twice in a row (the transposed sums must start
    /// from zero again). Tolerance 1e-13 of each row's sum of magnitudes:
    /// the two sum the same 20 to 40 products in other orders, a few
    /// times 40 eps at most. The AVX2 rows must be the portable rows'
    /// bits.
    #[test]
    fn the_upper_blocks_give_the_whole_product() {
        for explicit_soil in [false, true] {
            let model = TrackModel::new(TrackParams {
                explicit_soil,
                ..crate::passage::centred_case(60.48, 6.3)
            })
            .expect("a track");
            let system = model.system();
            let (pattern, n) = (&system.pattern, system.pattern.n);
            let v: Vec<f64> = (0..n).map(|i| ((i * 7919) % 1000) as f64 - 500.0).collect();
            let u: Vec<f64> = (0..n)
                .map(|i| 1e-3 * (((i * 104_729) % 977) as f64 - 488.0))
                .collect();
            let (mut whole, mut magnitude) = (vec![0.0; n], vec![0.0; n]);
            for j in 0..n {
                for p in pattern.col_ptr[j]..pattern.col_ptr[j + 1] {
                    let i = pattern.rows[p];
                    let (c, k) = (system.damping.0[p], system.stiffness.0[p]);
                    whole[i] += c * v[j] + k * u[j];
                    magnitude[i] += (c * v[j]).abs() + (k * u[j]).abs();
                }
            }
            for offset in [0, 1] {
                let mut forces = InternalForces::with_offset(system, offset);
                let mut predicted = vec![[0.0; 2]; forces.slots()];
                for d in 0..n {
                    predicted[d + offset] = [v[d], u[d]];
                }
                let (pairs, _) = predicted.as_flattened().as_chunks::<4>();
                let upper_blocks = forces.upper.columns.len();
                let whole_blocks: std::collections::BTreeSet<(usize, usize)> = (0..n)
                    .flat_map(|j| {
                        (pattern.col_ptr[j]..pattern.col_ptr[j + 1])
                            .map(move |p| ((pattern.rows[p] + offset) / 2, (j + offset) / 2))
                    })
                    .collect();
                println!(
                    "soil {}, offset {offset}: {} upper blocks of {} whole",
                    if explicit_soil {
                        "explicit"
                    } else {
                        "implicit"
                    },
                    upper_blocks,
                    whole_blocks.len()
                );
                let mut product = |avx2: bool| -> Vec<f64> {
                    (0..forces.slots() / 2)
                        .flat_map(|r| {
                            if avx2 {
                                #[cfg(target_arch = "x86_64")]
                                // SAFETY: called with AVX2 only where the
                                // processor reports it.
                                return unsafe { forces.pair_avx2(r, pairs) };
                            }
                            forces.pair(r, pairs)
                        })
                        .collect()
                };
                let portable = [product(false), product(false)];
                assert_eq!(portable[0], portable[1], "a second product differs");
                for d in 0..n {
                    let error = (portable[0][d + offset] - whole[d]).abs();
                    assert!(
                        error <= 1e-13 * magnitude[d],
                        "dof {d}, offset {offset}: {} against {} (sum of magnitudes {})",
                        portable[0][d + offset],
                        whole[d],
                        magnitude[d]
                    );
                }
                if crate::cpu::has_avx2() {
                    let bits = |x: &[f64]| x.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(&product(true)), bits(&portable[0]));
                }
            }
        }
    }
}
