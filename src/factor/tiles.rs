//! The envelope factor L laid out again in 4 x 4 tiles, for its solves.
//!
//! The rows, in the envelope's order, go in groups of four (the last group
//! padded with rows of the identity). Group g holds one tile per group of
//! columns from the first its rows reach up to g - 1, each stored by
//! columns, and the inverse D of its lower-triangular diagonal block, by
//! rows. A pass then works on four rows at once:
//!
//! - down, y_g = D (b_g - sum_h L_gh y_h), each tile a column times a value
//!   of y_h, with no sum across lanes but in the product with D;
//! - up, x_g = D^T y_g, then y_h -= L_gh^T x_g for the groups h the tiles
//!   reach, each tile four sums of four products.
//!
//! What sits on the chain from one group to the next is one tile's product
//! and one 4 x 4 product with D, where a row-by-row pass has one row's
//! division and sums per row. Every value is added in an order fixed by the
//! source, lane by lane, so the code compiled for AVX2 and the baseline
//! code give the same bits.

/// Rows per group and columns per tile.
pub const WIDTH: usize = 4;

/// A 4 x 4 block, by columns: `tile[c][k]` is row k of column c.
type Tile = [[f64; WIDTH]; WIDTH];

/// L in tiles, with the solve's work vector.
pub struct Tiles {
    /// Per group, the first group of columns its rows reach.
    first: Vec<usize>,
    /// Per group, where its tiles start in `tiles`; one more entry than
    /// groups. Group g's tiles are those of column groups `first[g]..g`,
    /// then D by rows.
    start: Vec<usize>,
    tiles: Vec<Tile>,
    /// The right-hand side and solution in the envelope's order, by group.
    work: Vec<[f64; WIDTH]>,
}

impl Tiles {
    /// Room for the tiles of a factor of `n` rows whose row i reaches from
    /// column `first_column[i]` to its diagonal.
    pub fn empty(first_column: &[usize]) -> Tiles {
        let groups = first_column.len().div_ceil(WIDTH);
        let first: Vec<usize> = (0..groups)
            .map(|g| {
                let rows = WIDTH * g..(WIDTH * (g + 1)).min(first_column.len());
                first_column[rows].iter().min().map_or(g, |&f| f / WIDTH)
            })
            .collect();
        let mut start = vec![0];
        for (g, &f) in first.iter().enumerate() {
            start.push(start[g] + (g - f) + 1);
        }
        Tiles {
            tiles: vec![[[0.0; WIDTH]; WIDTH]; start[groups]],
            first,
            start,
            work: vec![[0.0; WIDTH]; groups],
        }
    }

    /// Values the tiles hold, the padding's zeros and D counted.
    pub fn stored_values(&self) -> usize {
        self.tiles.len() * WIDTH * WIDTH
    }

    /// Fills the tiles from L, given by `entry(i, j)` for row i and a
    /// column j within row i's envelope (else zero) and the row count `n`.
    pub fn fill(&mut self, n: usize, entry: impl Fn(usize, usize) -> f64) {
        let value = |i: usize, j: usize| match (i < n, j < n) {
            (true, true) => entry(i, j),
            // The padding rows are the identity's.
            _ => f64::from(u8::from(i == j)),
        };
        for (g, &f) in self.first.iter().enumerate() {
            let tiles = &mut self.tiles[self.start[g]..self.start[g + 1]];
            let (off, diagonal) = tiles.split_at_mut(g - f);
            for (h, tile) in (f..g).zip(off) {
                *tile = std::array::from_fn(|c| {
                    std::array::from_fn(|k| value(WIDTH * g + k, WIDTH * h + c))
                });
            }
            let block: Tile = std::array::from_fn(|c| {
                std::array::from_fn(|k| {
                    if c <= k {
                        value(WIDTH * g + k, WIDTH * g + c)
                    } else {
                        0.0
                    }
                })
            });
            let inverse = lower_inverse(&block);
            diagonal[0] = std::array::from_fn(|c| std::array::from_fn(|k| inverse[k][c]));
        }
    }

    /// Overwrites `rhs` with (L L^T)^-1 rhs, `rhs[order[k]]` being the
    /// value of row k; with `AVX2` (only where the processor has it) each
    /// group in 4-wide registers, with the same arithmetic.
    #[inline(always)]
    pub fn solve<const AVX2: bool>(&mut self, order: &[usize], rhs: &mut [f64]) {
        let (y, padding) = self.work.as_flattened_mut().split_at_mut(order.len());
        for (y, &dof) in y.iter_mut().zip(order) {
            *y = rhs[dof];
        }
        // The padding rows' values meet the others' only through zeros, but
        // a NaN left there by a solve of a NaN would not stay out.
        padding.fill(0.0);
        for g in 0..self.first.len() {
            let (f, tiles) = (self.first[g], &self.tiles[self.start[g]..self.start[g + 1]]);
            let (off, diagonal) = tiles.split_at(g - f);
            let (done, rest) = self.work.split_at_mut(g);
            let reached = &done[f..];
            rest[0] = match AVX2 {
                #[cfg(target_arch = "x86_64")]
                // SAFETY: the solve runs with AVX2 only where the processor
                // reports it.
                true => unsafe { forward_avx2(off, reached, &rest[0], &diagonal[0]) },
                _ => forward(off, reached, &rest[0], &diagonal[0]),
            };
        }
        for g in (0..self.first.len()).rev() {
            let (f, tiles) = (self.first[g], &self.tiles[self.start[g]..self.start[g + 1]]);
            let (off, diagonal) = tiles.split_at(g - f);
            let (before, rest) = self.work.split_at_mut(g);
            let reached = &mut before[f..];
            rest[0] = match AVX2 {
                #[cfg(target_arch = "x86_64")]
                // SAFETY: as above.
                true => unsafe { backward_avx2(off, reached, &rest[0], &diagonal[0]) },
                _ => backward(off, reached, &rest[0], &diagonal[0]),
            };
        }
        for (y, &dof) in self.work.as_flattened().iter().zip(order) {
            rhs[dof] = *y;
        }
    }
}

/// One group of the forward pass: D (b - sum_h L_gh y_h) for the group's
/// tiles `off`, the values `y` of the groups they reach and D by rows
/// `d_rows`. The last tile (the group just before, the one on the chain)
/// is summed apart from the older ones, which take one partial sum per
/// column so that their additions pipeline.
#[inline(always)]
fn forward(off: &[Tile], y: &[[f64; WIDTH]], b: &[f64; WIDTH], d_rows: &Tile) -> [f64; WIDTH] {
    let t = match off.split_last() {
        None => *b,
        Some((last, older)) => {
            let mut sums = [[0.0; WIDTH]; WIDTH];
            for (tile, y) in older.iter().zip(y) {
                for c in 0..WIDTH {
                    for k in 0..WIDTH {
                        sums[c][k] += tile[c][k] * y[c];
                    }
                }
            }
            let far = column_sum(&sums);
            let recent = scaled_columns(last, &y[older.len()]);
            std::array::from_fn(|k| (b[k] - far[k]) - recent[k])
        }
    };
    transposed_product(d_rows, &t)
}

/// One group of the backward pass: x = D^T y_g, then y_h -= L_gh^T x for
/// the groups `y` that its tiles `off` reach, the group just before first.
#[inline(always)]
fn backward(
    off: &[Tile],
    y: &mut [[f64; WIDTH]],
    y_g: &[f64; WIDTH],
    d_rows: &Tile,
) -> [f64; WIDTH] {
    let x = scaled_columns(d_rows, y_g);
    for (tile, y) in off.iter().zip(y).rev() {
        let update = transposed_product(tile, &x);
        for (y, u) in y.iter_mut().zip(update) {
            *y -= u;
        }
    }
    x
}

/// The sum of the four columns, pairwise.
#[inline(always)]
fn column_sum(columns: &Tile) -> [f64; WIDTH] {
    std::array::from_fn(|k| (columns[0][k] + columns[1][k]) + (columns[2][k] + columns[3][k]))
}

/// tile y: the columns of `tile` scaled by the values of `y`, summed
/// pairwise.
#[inline(always)]
fn scaled_columns(tile: &Tile, y: &[f64; WIDTH]) -> [f64; WIDTH] {
    column_sum(&std::array::from_fn(|c| {
        std::array::from_fn(|k| tile[c][k] * y[c])
    }))
}

/// tile^T x: per column c, the sum of its four products with x, pairwise.
#[inline(always)]
fn transposed_product(tile: &Tile, x: &[f64; WIDTH]) -> [f64; WIDTH] {
    std::array::from_fn(|c| {
        let p: [f64; WIDTH] = std::array::from_fn(|k| tile[c][k] * x[k]);
        (p[0] + p[1]) + (p[2] + p[3])
    })
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    //! The group kernels in 256-bit registers, each addition where the
    //! portable kernel makes it.
    use super::{Tile, WIDTH};
    use std::arch::x86_64::*;

    #[inline(always)]
    fn load(v: &[f64; WIDTH]) -> __m256d {
        // SAFETY: reads the four f64 of a [f64; 4].
        unsafe { _mm256_loadu_pd(v.as_ptr()) }
    }

    #[inline(always)]
    fn store(v: &mut [f64; WIDTH], value: __m256d) {
        // SAFETY: writes the four f64 of a [f64; 4].
        unsafe { _mm256_storeu_pd(v.as_mut_ptr(), value) }
    }

    /// [`super::scaled_columns`].
    #[target_feature(enable = "avx2")]
    pub fn scaled_columns(tile: &Tile, y: &[f64; WIDTH]) -> __m256d {
        let p: [__m256d; WIDTH] =
            std::array::from_fn(|c| _mm256_mul_pd(load(&tile[c]), _mm256_set1_pd(y[c])));
        _mm256_add_pd(_mm256_add_pd(p[0], p[1]), _mm256_add_pd(p[2], p[3]))
    }

    /// [`super::transposed_product`]: the pairs of each column added
    /// within lanes, then the two halves.
    #[target_feature(enable = "avx2")]
    pub fn transposed_product(tile: &Tile, x: __m256d) -> __m256d {
        let p: [__m256d; WIDTH] = std::array::from_fn(|c| _mm256_mul_pd(load(&tile[c]), x));
        let (p01, p23) = (_mm256_hadd_pd(p[0], p[1]), _mm256_hadd_pd(p[2], p[3]));
        _mm256_add_pd(
            _mm256_permute2f128_pd::<0x20>(p01, p23),
            _mm256_permute2f128_pd::<0x31>(p01, p23),
        )
    }

    /// [`super::forward`].
    #[target_feature(enable = "avx2")]
    pub fn forward(
        off: &[Tile],
        y: &[[f64; WIDTH]],
        b: &[f64; WIDTH],
        d_rows: &Tile,
    ) -> [f64; WIDTH] {
        let t = match off.split_last() {
            None => load(b),
            Some((last, older)) => {
                let mut sums = [_mm256_setzero_pd(); WIDTH];
                for (tile, y) in older.iter().zip(y) {
                    for (c, sum) in sums.iter_mut().enumerate() {
                        let product = _mm256_mul_pd(load(&tile[c]), _mm256_set1_pd(y[c]));
                        *sum = _mm256_add_pd(*sum, product);
                    }
                }
                let far = _mm256_add_pd(
                    _mm256_add_pd(sums[0], sums[1]),
                    _mm256_add_pd(sums[2], sums[3]),
                );
                let recent = scaled_columns(last, &y[older.len()]);
                _mm256_sub_pd(_mm256_sub_pd(load(b), far), recent)
            }
        };
        let mut out = [0.0; WIDTH];
        store(&mut out, transposed_product(d_rows, t));
        out
    }

    /// [`super::backward`].
    #[target_feature(enable = "avx2")]
    pub fn backward(
        off: &[Tile],
        y: &mut [[f64; WIDTH]],
        y_g: &[f64; WIDTH],
        d_rows: &Tile,
    ) -> [f64; WIDTH] {
        let x = scaled_columns(d_rows, y_g);
        for (tile, y) in off.iter().zip(y).rev() {
            let updated = _mm256_sub_pd(load(y), transposed_product(tile, x));
            store(y, updated);
        }
        let mut out = [0.0; WIDTH];
        store(&mut out, x);
        out
    }
}

#[cfg(target_arch = "x86_64")]
use avx2::{backward as backward_avx2, forward as forward_avx2};

/// The inverse of a lower-triangular block with a positive diagonal, by
/// columns: column c solves L d = e_c by substitution.
fn lower_inverse(block: &Tile) -> Tile {
    let mut inverse = [[0.0; WIDTH]; WIDTH];
    for (c, column) in inverse.iter_mut().enumerate() {
        for k in c..WIDTH {
            let mut sum = f64::from(u8::from(k == c));
            for j in c..k {
                sum -= block[j][k] * column[j];
            }
            column[k] = sum / block[k][k];
        }
    }
    inverse
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The inverse of a lower triangle times the triangle is the identity
    /// to round-off (entries of order one, so 1e-14).
    #[test]
    fn the_inverse_of_a_block_is_its_inverse() {
        let block: Tile = [
            [2.0, 0.5, -0.25, 1.0],
            [0.0, 1.5, 0.75, -0.5],
            [0.0, 0.0, 3.0, 0.125],
            [0.0, 0.0, 0.0, 0.8],
        ];
        let inverse = lower_inverse(&block);
        for (j, column) in inverse.iter().enumerate() {
            let product: [f64; WIDTH] =
                std::array::from_fn(|i| block.iter().zip(column).map(|(b, d)| b[i] * d).sum());
            for (i, value) in product.into_iter().enumerate() {
                let identity = f64::from(u8::from(i == j));
                assert!((value - identity).abs() < 1e-14, "({i}, {j}): {value}");
            }
        }
    }
}
