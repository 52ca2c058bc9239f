//! A small dense linear solve for the few unknowns of a contact.

/// Solves a x = b in place (b becomes x) by Gaussian elimination with
/// partial pivoting; `a` is n x n row-major and is overwritten.
///
/// A row below the pivot with a zero in the pivot's column is left alone,
/// and the pivot row is taken only up to its last nonzero: a banded
/// matrix, as a train's contact gives (wheels far apart do not couple),
/// then costs n times the band squared, not n cubed, with the same result.
pub fn solve_dense(n: usize, a: &mut [f64], b: &mut [f64]) {
    for k in 0..n {
        let pivot = (k..n)
            .max_by(|&p, &q| a[p * n + k].abs().total_cmp(&a[q * n + k].abs()))
            .unwrap_or(k);
        if pivot != k {
            for j in 0..n {
                a.swap(k * n + j, pivot * n + j);
            }
            b.swap(k, pivot);
        }
        let end = (k..n)
            .rfind(|&j| a[k * n + j] != 0.0)
            .map_or(k + 1, |j| j + 1);
        let diagonal = a[k * n + k];
        for i in k + 1..n {
            if a[i * n + k] == 0.0 {
                continue;
            }
            let factor = a[i * n + k] / diagonal;
            let (above, below) = a.split_at_mut(i * n);
            let pivot_row = &above[k * n + k..k * n + end];
            for (x, p) in below[k..end].iter_mut().zip(pivot_row) {
                *x -= factor * p;
            }
            b[i] -= factor * b[k];
        }
    }
    for k in (0..n).rev() {
        let sum: f64 = (k + 1..n).map(|j| a[k * n + j] * b[j]).sum();
        b[k] = (b[k] - sum) / a[k * n + k];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the solution known beforehand: x chosen, b = a x formed, on
    /// a banded matrix, a full one, and one that needs a row swap. The matrices have condition numbers below 100, so the error
    /// is a few hundred eps at most; 1e-12 relative.
    #[test]
    fn solves_banded_full_and_pivoted_systems() {
        let n = 12;
        let banded = |i: usize, j: usize| match i.abs_diff(j) {
            0 => 4.0 + i as f64 * 0.1,
            1 => -1.0,
            2 => 0.25,
            _ => 0.0,
        };
        let full = |i: usize, j: usize| {
            1.0 / (1.0 + i.abs_diff(j) as f64) + f64::from(u8::from(i == j)) * 2.0
        };
        let swapped = |i: usize, j: usize| {
            // Rows 0 and 1 of the banded matrix exchanged: the first pivot
            // is found in row 1.
            let i = match i {
                0 => 1,
                1 => 0,
                i => i,
            };
            banded(i, j) * if i == 1 && j == 1 { 0.01 } else { 1.0 }
        };
        for entry in [&banded as &dyn Fn(usize, usize) -> f64, &full, &swapped] {
            let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.9).cos() + 0.2).collect();
            let mut a: Vec<f64> = (0..n * n).map(|k| entry(k / n, k % n)).collect();
            let mut b: Vec<f64> = (0..n)
                .map(|i| (0..n).map(|j| a[i * n + j] * x[j]).sum())
                .collect();
            solve_dense(n, &mut a, &mut b);
            for (i, (got, want)) in b.iter().zip(&x).enumerate() {
                assert!((got - want).abs() < 1e-12, "row {i}: {got} against {want}");
            }
        }
    }
}
