//! Linear solvers for the Newton iteration matrix, behind one interface.
//!
//! The matrix arrives as values over a fixed (row, column) pattern. A dense
//! LU with partial pivoting (in place, in storage kept for the run) serves
//! small systems; faer's sparse LU serves large ones, with the symbolic
//! analysis (COLAMD ordering, elimination tree) done once and only the
//! numeric factorisation per Jacobian update, into storage and workspace
//! kept for the run. Neither allocates after construction. The switch
//! point, [`DENSE_LIMIT`] unknowns, is the break-even measured on this
//! machine (`cargo bench -p hydro-core --bench solver -- linalg`, one
//! factorisation and one solve of a circuit-like matrix: dense 1.7 µs
//! against sparse 2.3 µs at 32 unknowns, 3.5 against 4.2 at 48, 9.7
//! against 4.4 at 64; the dense elimination skips zero multipliers, which
//! is what moved the break-even up from about 24 with nalgebra's LU) and
//! can be overridden with [`Choice`] (`SimOptions::linear_solver`). Solutions are checked
//! for NaN and infinity, since faer's sparse LU does not report numerical
//! singularity.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::lu::{LuRef, NumericLu, SymbolicLu, factorize_symbolic_lu};
use faer::sparse::{Pair, SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par};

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
pub const DENSE_LIMIT: usize = 48;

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
    /// Whether a factorisation is in place (the last `factor` succeeded).
    fn is_factored(&self) -> bool;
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

/// Dense LU with partial pivoting, column-major, factorised in place.
///
/// The solves read the factors' non-zeros only, gathered column by column
/// after each factorisation: a circuit's factors are mostly zeros (the
/// Translational Hard Stop demo's 17 unknowns give 49 non-zeros off the
/// diagonal of 272), and there are several solves a factorisation. Over
/// that demo (callgrind) the solves fell from 134M to 79M instructions and
/// the gathering added 26M to the factorisations, 4 % of the run in all.
/// The gathered solve performs the dense one's operations but those with
/// an exact zero, in the same order, so its results are the same to the
/// bit (every counter of the demos and the IDA anchors is unchanged).
pub struct DenseLu {
    pattern: Vec<(usize, usize)>,
    n: usize,
    /// The factors L (unit lower, below the diagonal) and U, column-major.
    lu: Vec<f64>,
    /// Row interchanged with row k at step k.
    pivots: Vec<usize>,
    /// The non-zeros of L below the diagonal, (row, value), column by column.
    lower: CompactColumns,
    /// The non-zeros of U above the diagonal, (row, value), column by column.
    upper: CompactColumns,
    factored: bool,
}

/// Non-zeros of a triangular factor, (row, value), column by column: the
/// entries of column k are `entries[start[k]..start[k + 1]]`.
struct CompactColumns {
    start: Vec<usize>,
    entries: Vec<(usize, f64)>,
}

impl CompactColumns {
    fn new(n: usize) -> Self {
        CompactColumns {
            start: Vec::with_capacity(n + 1),
            entries: Vec::with_capacity(n * n / 2),
        }
    }

    /// Gathers the non-zeros of column-major `column(k)` for every k.
    fn gather<'a>(&mut self, n: usize, column: impl Fn(usize) -> (usize, &'a [f64])) {
        self.start.clear();
        self.entries.clear();
        for k in 0..n {
            self.start.push(self.entries.len());
            let (first_row, values) = column(k);
            for (i, v) in values.iter().enumerate() {
                if *v != 0.0 {
                    self.entries.push((first_row + i, *v));
                }
            }
        }
        self.start.push(self.entries.len());
    }

    fn column(&self, k: usize) -> &[(usize, f64)] {
        &self.entries[self.start[k]..self.start[k + 1]]
    }
}

impl DenseLu {
    /// A dense solver for an n×n matrix with `pattern`.
    pub fn new(n: usize, pattern: &[(usize, usize)]) -> Self {
        DenseLu {
            pattern: pattern.to_vec(),
            n,
            lu: vec![0.0; n * n],
            pivots: vec![0; n],
            lower: CompactColumns::new(n),
            upper: CompactColumns::new(n),
            factored: false,
        }
    }
}

impl LinearSolver for DenseLu {
    fn factor(&mut self, values: &[f64]) -> Result<(), Singular> {
        let n = self.n;
        self.factored = false;
        self.lu.iter_mut().for_each(|v| *v = 0.0);
        for (&(r, c), v) in self.pattern.iter().zip(values) {
            self.lu[c * n + r] += v;
        }
        for k in 0..n {
            // pivot: the largest magnitude in column k at or below the diagonal
            let col = &self.lu[k * n..(k + 1) * n];
            let (p, big) = (k..n)
                .map(|i| (i, col[i].abs()))
                .fold((k, -1.0), |a, b| if b.1 > a.1 { b } else { a });
            if big == 0.0 || !big.is_finite() {
                return Err(Singular);
            }
            self.pivots[k] = p;
            if p != k {
                for j in 0..n {
                    self.lu.swap(j * n + k, j * n + p);
                }
            }
            let (left, right) = self.lu.split_at_mut((k + 1) * n);
            let colk = &mut left[k * n..];
            let d = colk[k];
            for v in &mut colk[k + 1..] {
                *v /= d;
            }
            // rank-one update of the trailing columns
            for colj in right.chunks_exact_mut(n) {
                let a = colj[k];
                if a != 0.0 {
                    for (x, l) in colj[k + 1..].iter_mut().zip(&colk[k + 1..]) {
                        *x -= a * l;
                    }
                }
            }
        }
        let lu = &self.lu;
        self.lower
            .gather(n, |k| (k + 1, &lu[k * n + k + 1..(k + 1) * n]));
        self.upper.gather(n, |k| (0, &lu[k * n..k * n + k]));
        self.factored = true;
        Ok(())
    }

    fn is_factored(&self) -> bool {
        self.factored
    }

    fn solve(&mut self, b: &mut [f64]) -> Result<(), Singular> {
        if !self.factored {
            return Err(Singular);
        }
        let n = self.n;
        for k in 0..n {
            b.swap(k, self.pivots[k]);
        }
        // L y = b (unit diagonal), column by column
        for k in 0..n {
            let bk = b[k];
            if bk != 0.0 {
                for &(r, l) in self.lower.column(k) {
                    b[r] -= bk * l;
                }
            }
        }
        // U x = y, column by column from the last
        for k in (0..n).rev() {
            b[k] /= self.lu[k * n + k];
            let bk = b[k];
            if bk != 0.0 {
                for &(r, u) in self.upper.column(k) {
                    b[r] -= bk * u;
                }
            }
        }
        if b.iter().any(|x| !x.is_finite()) {
            return Err(Singular);
        }
        Ok(())
    }
}

/// faer sparse LU: one symbolic analysis, numeric refactorisation per
/// update into storage kept for the run.
pub struct SparseLu {
    symbolic: SymbolicSparseColMat<usize>,
    /// For each pattern entry, the index of its value in column storage.
    position: Vec<usize>,
    values: Vec<f64>,
    lu_symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    factor_mem: MemBuffer,
    solve_mem: MemBuffer,
    factored: bool,
    n: usize,
}

impl SparseLu {
    /// Analyses the pattern of an n×n matrix.
    pub fn new(n: usize, pattern: &[(usize, usize)]) -> Result<Self, Singular> {
        let pairs: Vec<Pair<usize, usize>> =
            pattern.iter().map(|&(r, c)| Pair::new(r, c)).collect();
        let (symbolic, _) =
            SymbolicSparseColMat::try_new_from_indices(n, n, &pairs).map_err(|_| Singular)?;
        let position = pattern
            .iter()
            .map(|&(r, c)| {
                let start = symbolic.col_ptr()[c];
                let rows = &symbolic.row_idx()[start..symbolic.col_ptr()[c + 1]];
                rows.binary_search(&r)
                    .map(|k| start + k)
                    .map_err(|_| Singular)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let lu_symbolic =
            factorize_symbolic_lu(symbolic.as_ref(), Default::default()).map_err(|_| Singular)?;
        let factor_mem = MemBuffer::new(
            lu_symbolic.factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default()),
        );
        let solve_mem = MemBuffer::new(lu_symbolic.solve_in_place_scratch::<f64>(1, Par::Seq));
        Ok(SparseLu {
            values: vec![0.0; symbolic.row_idx().len()],
            symbolic,
            position,
            lu_symbolic,
            numeric: NumericLu::new(),
            factor_mem,
            solve_mem,
            factored: false,
            n,
        })
    }
}

impl LinearSolver for SparseLu {
    fn factor(&mut self, values: &[f64]) -> Result<(), Singular> {
        self.factored = false;
        self.values.iter_mut().for_each(|v| *v = 0.0);
        for (&p, v) in self.position.iter().zip(values) {
            self.values[p] += v;
        }
        let a = SparseColMatRef::new(self.symbolic.as_ref(), &self.values);
        self.lu_symbolic
            .factorize_numeric_lu(
                &mut self.numeric,
                a,
                Par::Seq,
                MemStack::new(&mut self.factor_mem),
                Default::default(),
            )
            .map_err(|_| Singular)?;
        self.factored = true;
        Ok(())
    }

    fn is_factored(&self) -> bool {
        self.factored
    }

    fn solve(&mut self, b: &mut [f64]) -> Result<(), Singular> {
        if !self.factored {
            return Err(Singular);
        }
        let lu = LuRef::new_unchecked(&self.lu_symbolic, &self.numeric);
        let rhs = MatMut::from_column_major_slice_mut(b, self.n, 1);
        lu.solve_in_place_with_conj(Conj::No, rhs, Par::Seq, MemStack::new(&mut self.solve_mem));
        if b.iter().any(|x| !x.is_finite()) {
            return Err(Singular);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::{Choice, Singular, build};

    /// A·x for the matrix whose non-zeros are `values` over `pattern`.
    fn times(n: usize, pattern: &[(usize, usize)], values: &[f64], x: &[f64]) -> Vec<f64> {
        let mut b = vec![0.0; n];
        for (&(r, c), v) in pattern.iter().zip(values) {
            b[r] += v * x[c];
        }
        b
    }

    #[test]
    fn both_solvers_solve_a_sparse_system_that_needs_pivoting() {
        // a zero on the diagonal (row 0), a duplicate entry that adds
        // ((2, 2) twice), and a second factorisation with another set of
        // zeros in the same pattern: the solve reads only what the last
        // factorisation left
        let n = 4;
        let pattern = [
            (0, 1),
            (1, 0),
            (1, 1),
            (2, 2),
            (2, 2),
            (2, 3),
            (3, 0),
            (3, 3),
        ];
        let first = [2.0, 1.0, 3.0, 1.5, 2.5, -1.0, 4.0, 5.0];
        let second = [1.0, 0.5, 2.0, 3.0, 0.0, 0.0, 1.0, -2.0];
        let x = [1.0, -2.0, 0.5, 3.0];
        for choice in [Choice::Dense, Choice::Sparse] {
            let mut lin = build(choice, n, &pattern).unwrap();
            for values in [&first, &second] {
                lin.factor(values).unwrap();
                let mut b = times(n, &pattern, values, &x);
                lin.solve(&mut b).unwrap();
                for (got, want) in b.iter().zip(&x) {
                    assert!((got - want).abs() < 1e-12, "{choice:?}: {b:?}");
                }
            }
        }
    }

    #[test]
    fn a_singular_matrix_is_refused() {
        let pattern = [(0, 0), (0, 1), (1, 0), (1, 1)];
        let mut dense = build(Choice::Dense, 2, &pattern).unwrap();
        assert_eq!(dense.factor(&[1.0, 2.0, 2.0, 4.0]), Err(Singular));
        assert!(!dense.is_factored());
        assert_eq!(dense.solve(&mut [1.0, 1.0]), Err(Singular));
    }
}
