//! Sparse symmetric matrices sharing one pattern: mass, damping and
//! stiffness of the track. The pattern is built once from the element
//! degree-of-freedom lists; values are then scattered into it. Both triangles
//! are stored so that products need no special casing; the factorization
//! reads the lower one.

/// A compressed-sparse-column pattern, both triangles, rows sorted.
#[derive(Debug, Clone)]
pub struct Pattern {
    /// Matrix dimension.
    pub n: usize,
    /// Start of each column in `rows`, length n + 1.
    pub col_ptr: Vec<usize>,
    /// Row index of each stored entry.
    pub rows: Vec<usize>,
}

impl Pattern {
    /// The pattern holding every pair of free degrees of freedom that share
    /// an element.
    pub fn from_elements<'a>(
        n: usize,
        elements: impl Iterator<Item = &'a [Option<usize>]>,
    ) -> Pattern {
        let mut columns: Vec<Vec<usize>> = vec![Vec::new(); n];
        for dofs in elements {
            for a in dofs.iter().flatten() {
                for b in dofs.iter().flatten() {
                    columns[*b].push(*a);
                }
            }
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut rows = Vec::new();
        col_ptr.push(0);
        for mut column in columns {
            column.sort_unstable();
            column.dedup();
            rows.extend_from_slice(&column);
            col_ptr.push(rows.len());
        }
        Pattern { n, col_ptr, rows }
    }

    /// Position of entry (row, col) in the value arrays.
    pub fn position(&self, row: usize, col: usize) -> Option<usize> {
        let range = self.col_ptr[col]..self.col_ptr[col + 1];
        self.rows[range.clone()]
            .binary_search(&row)
            .ok()
            .map(|k| range.start + k)
    }

    /// Calls `visit(i, j, position)` for each pair of free dofs of the
    /// element `dofs` (i, j its local indices, column j outer), with the
    /// pair's position in the value arrays. Fails, naming the entry, when a
    /// pair is not in the pattern.
    pub fn for_each_position(
        &self,
        dofs: &[Option<usize>],
        mut visit: impl FnMut(usize, usize, usize),
    ) -> Result<(), String> {
        for (j, dj) in dofs.iter().enumerate() {
            let Some(col) = dj else { continue };
            for (i, di) in dofs.iter().enumerate() {
                let Some(row) = di else { continue };
                let pos = self.position(*row, *col).ok_or_else(|| {
                    format!("entry ({row}, {col}) is not in the sparsity pattern")
                })?;
                visit(i, j, pos);
            }
        }
        Ok(())
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.rows.len()
    }
}

/// Values of one matrix on a [`Pattern`].
#[derive(Debug, Clone)]
pub struct Values(pub Vec<f64>);

impl Values {
    /// All-zero values on `pattern`.
    pub fn zeros(pattern: &Pattern) -> Values {
        Values(vec![0.0; pattern.nnz()])
    }

    /// Adds a dense element matrix `m` (row-major, `dofs.len()` square).
    /// Fails, naming the entry, when a pair of free dofs is not in the
    /// pattern: that would be an assembly defect, never to be skipped.
    pub fn add(
        &mut self,
        pattern: &Pattern,
        dofs: &[Option<usize>],
        m: impl Fn(usize, usize) -> f64,
    ) -> Result<(), String> {
        pattern.for_each_position(dofs, |i, j, pos| self.0[pos] += m(i, j))
    }

    /// x^T A y for the symmetric matrix A with these values on `pattern`
    /// (both triangles stored): with x = y = u, twice the energy of u, in
    /// the unit of A times those of x and y.
    pub fn form(&self, pattern: &Pattern, x: &[f64], y: &[f64]) -> f64 {
        (0..pattern.n)
            .map(|col| {
                (pattern.col_ptr[col]..pattern.col_ptr[col + 1])
                    .map(|p| x[pattern.rows[p]] * self.0[p] * y[col])
                    .sum::<f64>()
            })
            .sum()
    }

    /// a * self + b * other + c * third, entry by entry.
    pub fn combine(&self, a: f64, other: &Values, b: f64, third: &Values, c: f64) -> Values {
        Values(
            self.0
                .iter()
                .zip(&other.0)
                .zip(&third.0)
                .map(|((x, y), z)| a * x + b * y + c * z)
                .collect(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pattern_and_product_match_a_dense_assembly() {
        let elements: Vec<Vec<Option<usize>>> = vec![
            vec![Some(0), Some(1)],
            vec![Some(1), None, Some(2)],
            vec![Some(2), Some(3)],
        ];
        let pattern = Pattern::from_elements(4, elements.iter().map(|e| e.as_slice()));
        let mut values = Values::zeros(&pattern);
        let mut dense = [[0.0; 4]; 4];
        for (e, dofs) in elements.iter().enumerate() {
            let m = |i: usize, j: usize| (1 + e + i + j) as f64;
            values.add(&pattern, dofs, m).unwrap();
            for (i, di) in dofs.iter().enumerate() {
                for (j, dj) in dofs.iter().enumerate() {
                    if let (Some(a), Some(b)) = (di, dj) {
                        dense[*a][*b] += m(i, j);
                    }
                }
            }
        }
        assert_eq!(pattern.nnz(), 10);
        let x = [1.0, -2.0, 0.5, 3.0];
        let mut y = [0.0; 4];
        for (col, &xc) in x.iter().enumerate() {
            for p in pattern.col_ptr[col]..pattern.col_ptr[col + 1] {
                y[pattern.rows[p]] += values.0[p] * xc;
            }
        }
        for i in 0..4 {
            let expected: f64 = (0..4).map(|j| dense[i][j] * x[j]).sum();
            assert!((y[i] - expected).abs() < 1e-12);
        }
    }
}
