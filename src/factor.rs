//! Sparse Cholesky factorization of matrices on the track's pattern (faer,
//! approximate-minimum-degree ordering). The symbolic analysis is done once;
//! numeric factorizations reuse it, and solves reuse one workspace, so a
//! solve allocates nothing.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, LltRef, SymbolicCholesky,
    SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

use crate::error::ModelError;
use crate::sparse::{Pattern, Values};

/// Symbolic analysis of a pattern, shared by its numeric factorizations.
pub struct Symbolic {
    inner: SymbolicCholesky<usize>,
}

impl Symbolic {
    /// Analyses `pattern` (fill-reducing ordering and elimination tree).
    pub fn analyse(pattern: &Pattern) -> Result<Symbolic, ModelError> {
        let view = structure(pattern);
        let inner = factorize_symbolic_cholesky(
            view,
            Side::Lower,
            SymmetricOrdering::Amd,
            // The supernodal variant factorizes these banded FE matrices
            // about three times faster than the simplicial one and solves
            // as fast.
            CholeskySymbolicParams {
                supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
                ..Default::default()
            },
        )
        .map_err(|e| ModelError::Solver(format!("symbolic analysis failed: {e:?}")))?;
        Ok(Symbolic { inner })
    }

    /// Number of stored values of the factor L.
    pub fn factor_nnz(&self) -> usize {
        self.inner.len_val()
    }
}

/// A numeric L L^T factorization with its solve workspace.
pub struct Factor {
    values: Vec<f64>,
    workspace: MemBuffer,
}

impl Factor {
    /// Factorizes the matrix with `values` on `pattern`; fails when it is not
    /// numerically positive definite.
    pub fn new(
        symbolic: &Symbolic,
        pattern: &Pattern,
        values: &Values,
    ) -> Result<Factor, ModelError> {
        let mut factor = Factor {
            values: vec![0.0; symbolic.inner.len_val()],
            workspace: MemBuffer::new(symbolic.inner.solve_in_place_scratch::<f64>(1, Par::Seq)),
        };
        factor.refactor(symbolic, pattern, values)?;
        Ok(factor)
    }

    /// Factorizes new values on the same pattern, keeping the allocations.
    pub fn refactor(
        &mut self,
        symbolic: &Symbolic,
        pattern: &Pattern,
        values: &Values,
    ) -> Result<(), ModelError> {
        let view = structure(pattern);
        let matrix = SparseColMatRef::new(view, &values.0);
        let scratch = symbolic
            .inner
            .factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default());
        let mut buffer = MemBuffer::new(scratch);
        symbolic
            .inner
            .factorize_numeric_llt(
                &mut self.values,
                matrix,
                Side::Lower,
                LltRegularization::default(),
                Par::Seq,
                MemStack::new(&mut buffer),
                Default::default(),
            )
            .map_err(|e| ModelError::NotPositiveDefinite(format!("{e:?}")))?;
        Ok(())
    }

    /// Overwrites `rhs` with the solution of A x = rhs.
    pub fn solve_in_place(&mut self, symbolic: &Symbolic, rhs: &mut [f64]) {
        let n = rhs.len();
        let factor = LltRef::new(&symbolic.inner, &self.values);
        factor.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, n, 1),
            Par::Seq,
            MemStack::new(&mut self.workspace),
        );
    }
}

/// faer's view of the pattern (both triangles; the factorization reads the lower one).
fn structure(pattern: &Pattern) -> SymbolicSparseColMatRef<'_, usize> {
    SymbolicSparseColMatRef::new_checked(
        pattern.n,
        pattern.n,
        &pattern.col_ptr,
        None,
        &pattern.rows,
    )
}
