//! Linear solvers for the Newton iteration matrix, behind one interface.
//!
//! The matrix arrives as values over a fixed (row, column) pattern. Dense LU
//! (nalgebra, partial pivoting) serves small systems; faer's sparse LU with
//! its symbolic factorisation computed once and a numeric factorisation per
//! Jacobian update serves large ones. The switch point, 32 unknowns, comes
//! from the benchmark in the project notes (dense and faer sparse break even
//! near n = 30 on circuit-like matrices) and can be overridden with
//! [`Choice`]. Solutions are checked for NaN and infinity, since faer's sparse
//! LU does not report numerical singularity.

use faer::linalg::solvers::SolveCore;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{Pair, SparseColMat, SymbolicSparseColMat};
use faer::{Conj, MatMut};
use nalgebra::DMatrix;

/// Which linear solver a run uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Choice {
    /// Dense up to [`DENSE_LIMIT`] unknowns, sparse above.
    #[default]
    Auto,
    /// Dense LU whatever the size.
    Dense,
    /// Sparse LU whatever the size.
    Sparse,
}

/// Largest system that [`Choice::Auto`] solves densely.
pub const DENSE_LIMIT: usize = 32;

/// The matrix could not be factorised or the solution is not finite.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("singular iteration matrix")]
pub struct Singular;

/// A linear solver over a fixed sparsity pattern.
pub trait LinearSolver {
    /// Factorises the matrix whose non-zeros are `values` (in pattern order; duplicates add).
    fn factor(&mut self, values: &[f64]) -> Result<(), Singular>;
    /// Solves in place with the last factorisation.
    fn solve(&mut self, b: &mut [f64]) -> Result<(), Singular>;
}

/// Builds the solver `choice` selects for an n×n matrix with `pattern`.
pub fn build(
    choice: Choice,
    n: usize,
    pattern: &[(usize, usize)],
) -> Result<Box<dyn LinearSolver>, Singular> {
    let sparse = match choice {
        Choice::Auto => n > DENSE_LIMIT,
        Choice::Dense => false,
        Choice::Sparse => true,
    };
    Ok(if sparse {
        Box::new(SparseLu::new(n, pattern)?)
    } else {
        Box::new(DenseLu::new(n, pattern))
    })
}

/// Dense LU with partial pivoting.
pub struct DenseLu {
    pattern: Vec<(usize, usize)>,
    n: usize,
    lu: Option<nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>>,
}

impl DenseLu {
    /// A dense solver for an n×n matrix with `pattern`.
    pub fn new(n: usize, pattern: &[(usize, usize)]) -> Self {
        DenseLu {
            pattern: pattern.to_vec(),
            n,
            lu: None,
        }
    }
}

impl LinearSolver for DenseLu {
    fn factor(&mut self, values: &[f64]) -> Result<(), Singular> {
        let mut a = DMatrix::<f64>::zeros(self.n, self.n);
        for (&(r, c), v) in self.pattern.iter().zip(values) {
            a[(r, c)] += v;
        }
        let lu = a.lu();
        if !lu.is_invertible() {
            self.lu = None;
            return Err(Singular);
        }
        self.lu = Some(lu);
        Ok(())
    }

    fn solve(&mut self, b: &mut [f64]) -> Result<(), Singular> {
        let lu = self.lu.as_ref().ok_or(Singular)?;
        let mut v = nalgebra::DVectorViewMut::from_slice(b, self.n);
        if !lu.solve_mut(&mut v) || b.iter().any(|x| !x.is_finite()) {
            return Err(Singular);
        }
        Ok(())
    }
}

/// faer sparse LU: one symbolic analysis, numeric refactorisation per update.
pub struct SparseLu {
    symbolic: SymbolicSparseColMat<usize>,
    argsort: faer::sparse::Argsort<usize>,
    lu_symbolic: SymbolicLu<usize>,
    lu: Option<Lu<usize, f64>>,
    n: usize,
}

impl SparseLu {
    /// Analyses the pattern of an n×n matrix.
    pub fn new(n: usize, pattern: &[(usize, usize)]) -> Result<Self, Singular> {
        let pairs: Vec<Pair<usize, usize>> =
            pattern.iter().map(|&(r, c)| Pair::new(r, c)).collect();
        let (symbolic, argsort) =
            SymbolicSparseColMat::try_new_from_indices(n, n, &pairs).map_err(|_| Singular)?;
        let lu_symbolic = SymbolicLu::try_new(symbolic.as_ref()).map_err(|_| Singular)?;
        Ok(SparseLu {
            symbolic,
            argsort,
            lu_symbolic,
            lu: None,
            n,
        })
    }
}

impl LinearSolver for SparseLu {
    fn factor(&mut self, values: &[f64]) -> Result<(), Singular> {
        let a = SparseColMat::new_from_argsort(self.symbolic.clone(), &self.argsort, values)
            .map_err(|_| Singular)?;
        self.lu = Some(
            Lu::try_new_with_symbolic(self.lu_symbolic.clone(), a.as_ref())
                .map_err(|_| Singular)?,
        );
        Ok(())
    }

    fn solve(&mut self, b: &mut [f64]) -> Result<(), Singular> {
        let lu = self.lu.as_ref().ok_or(Singular)?;
        let rhs = MatMut::from_column_major_slice_mut(b, self.n, 1);
        lu.solve_in_place_with_conj(Conj::No, rhs);
        if b.iter().any(|x| !x.is_finite()) {
            return Err(Singular);
        }
        Ok(())
    }
}
