//! Linear solvers for the Newton iteration matrix, behind one interface.
//!
//! The matrix arrives as values over a fixed (row, column) pattern. A sparse
//! LU serves every circuit: faer's COLAMD ordering once, faer's pivoting
//! factorisation the first time, and from then on a refactorisation with
//! the same pivots and patterns (KLU's refactor), which chooses pivots
//! again only when a kept one gets too small ([`SparseLu`]). A dense LU
//! with partial pivoting (in place, in storage kept for the run) is there
//! for IDA's dense configurations (the ROBER anchor) and by choice
//! ([`Choice`], `SimOptions::linear_solver`). Neither allocates after its
//! first factorisation. Measured (`cargo bench -p hydro-core --bench
//! solver -- linalg`, one factorisation and one solve of a circuit-like
//! matrix): sparse 76 ns against dense 99 ns at 3 unknowns, 225 against
//! 339 at 8, 966 against 3,229 at 32, 2,037 against 12,502 at 64; over
//! the demos (17 to 37 unknowns, callgrind) 11 to 19 % fewer instructions
//! than with the dense LU, which served up to 48 unknowns before the
//! refactorisation. Solutions are checked for NaN and infinity.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::perm::PermRef;
use faer::sparse::linalg::lu::factorize_symbolic_lu;
use faer::sparse::linalg::lu::simplicial::{self, SimplicialLu};
use faer::sparse::{Pair, SparseColMatRef, SymbolicSparseColMat};

/// Which linear solver a run uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Choice {
    /// The solver's choice: the sparse LU, faster than the dense one at
    /// every size measured (3 unknowns up).
    #[default]
    Auto,
    /// Dense LU whatever the size.
    Dense,
    /// Sparse LU whatever the size.
    Sparse,
}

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
    Ok(if choice != Choice::Dense {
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
        self.clear();
        for k in 0..n {
            let (first_row, values) = column(k);
            self.push_column(
                values
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| **v != 0.0)
                    .map(|(i, v)| (first_row + i, *v)),
            );
        }
    }

    fn clear(&mut self) {
        self.start.clear();
        self.start.push(0);
        self.entries.clear();
    }

    /// Appends the next column's entries.
    fn push_column(&mut self, entries: impl Iterator<Item = (usize, f64)>) {
        self.entries.extend(entries);
        self.start.push(self.entries.len());
    }

    fn column(&self, k: usize) -> &[(usize, f64)] {
        &self.entries[self.start[k]..self.start[k + 1]]
    }

    fn column_mut(&mut self, k: usize) -> &mut [(usize, f64)] {
        &mut self.entries[self.start[k]..self.start[k + 1]]
    }

    /// Solves L·x = b in place, L unit lower triangular with these
    /// columns below its diagonal.
    fn solve_unit_lower(&self, b: &mut [f64]) {
        for k in 0..b.len() {
            let bk = b[k];
            if bk != 0.0 {
                for &(r, l) in self.column(k) {
                    b[r] -= bk * l;
                }
            }
        }
    }

    /// Solves U·x = b in place, U upper triangular with these columns
    /// above its diagonal; `divide(k, v)` divides v by U's k-th diagonal
    /// entry.
    fn solve_upper(&self, divide: impl Fn(usize, f64) -> f64, b: &mut [f64]) {
        for k in (0..b.len()).rev() {
            b[k] = divide(k, b[k]);
            let bk = b[k];
            if bk != 0.0 {
                for &(r, u) in self.column(k) {
                    b[r] -= bk * u;
                }
            }
        }
    }
}

/// The sparse LU's triangular solves as two flat lists of operations
/// (row, column, factor entry), in the order the column-by-column solves
/// of [`CompactColumns`] perform them: L's columns first to last, U's last
/// to first, each column's entries in their stored order. A circuit's
/// factors have one or two entries in most columns and none in many (26
/// unknowns: 27 entries in L, 64 in U), so the solves' cost was the
/// columns' bookkeeping more than their arithmetic.
#[derive(Default)]
struct SolveOps {
    lower: Vec<(u32, u32, f64)>,
    upper: Vec<(u32, u32, f64)>,
    /// Where each of `upper`'s entries is in U's compact columns (`lower`
    /// is in the order of L's).
    upper_at: Vec<usize>,
}

impl SolveOps {
    /// The operations of factors with new patterns (a pivoting
    /// factorisation).
    fn rebuild(&mut self, lower: &CompactColumns, upper: &CompactColumns) {
        let n = lower.start.len().saturating_sub(1);
        self.lower.clear();
        self.upper.clear();
        self.upper_at.clear();
        for k in 0..n {
            let entries = lower.column(k).iter();
            self.lower
                .extend(entries.map(|&(r, l)| (r as u32, k as u32, l)));
        }
        for k in (0..n).rev() {
            let (start, entries) = (upper.start[k], upper.column(k).iter());
            self.upper
                .extend(entries.map(|&(r, u)| (r as u32, k as u32, u)));
            self.upper_at.extend(start..upper.start[k + 1]);
        }
    }

    /// The values of factors with the patterns of the last
    /// [`SolveOps::rebuild`] (a refactorisation).
    fn refresh(&mut self, lower: &CompactColumns, upper: &CompactColumns) {
        for (op, e) in self.lower.iter_mut().zip(&lower.entries) {
            op.2 = e.1;
        }
        for (op, &at) in self.upper.iter_mut().zip(&self.upper_at) {
            op.2 = upper.entries[at].1;
        }
    }

    /// Solves L·U·x = b in place, L unit lower triangular, U's diagonal
    /// given by its reciprocals `inverse_diagonal`. The arithmetic is the
    /// column solves', to the bit: an entry of column k subtracts the
    /// multiple of x_k (of b_k·(1/u_kk) in U, formed again for each entry,
    /// the same product each time) unless that is zero, and every x_k of U
    /// is scaled at the end, when nothing subtracts from it any more.
    fn solve(&self, inverse_diagonal: &[f64], b: &mut [f64]) {
        for &(r, k, l) in &self.lower {
            let bk = b[k as usize];
            if bk != 0.0 {
                b[r as usize] -= bk * l;
            }
        }
        for &(r, k, u) in &self.upper {
            let xk = b[k as usize] * inverse_diagonal[k as usize];
            if xk != 0.0 {
                b[r as usize] -= xk * u;
            }
        }
        for (x, d) in b.iter_mut().zip(inverse_diagonal) {
            *x *= d;
        }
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
        self.lower.solve_unit_lower(b);
        self.upper.solve_upper(|k, v| v / self.lu[k * n + k], b);
        finite(b)
    }
}

/// A sparse LU: faer's COLAMD column order, computed once, and faer's
/// left-looking factorisation with partial pivoting (Gilbert–Peierls),
/// whose pivot rows and fill pattern are then kept. Later factorisations
/// are refactorisations (KLU's `klu_refactor`): the same pivot rows, the
/// same patterns of L and U, only the arithmetic, column by column (the
/// structural patterns of a pivoting factorisation hold every fill that
/// any values on the matrix's pattern can produce with those pivots). A
/// refactorisation whose pivot falls below [`REFACTOR_PIVOT`] times the
/// largest entry left in its column (a multiplier above 1/REFACTOR_PIVOT)
/// is abandoned for a pivoting factorisation, which chooses new pivots.
/// The solves run over flat lists of the factors' entries, in the order
/// of a column-by-column solve. Nothing is allocated after the first
/// factorisation but when a pivoting one's fill grows.
pub struct SparseLu {
    n: usize,
    /// The matrix's pattern, column by column, rows sorted.
    symbolic: SymbolicSparseColMat<usize>,
    /// For each pattern entry, the index of its value in column storage.
    position: Vec<usize>,
    values: Vec<f64>,
    /// Step j eliminates column `col_perm[j]` (COLAMD's order).
    col_perm: Vec<usize>,
    col_perm_inv: Vec<usize>,
    /// Step j's pivot is row `row_perm[j]`; `row_perm_inv` is the inverse.
    row_perm: Vec<usize>,
    row_perm_inv: Vec<usize>,
    /// Each matrix entry's row in pivot order, for refactorisations.
    pivot_row: Vec<usize>,
    /// The last pivoting factorisation, faer's storage kept for the next.
    pivoted: SimplicialLu<usize, f64>,
    factor_mem: MemBuffer,
    /// L below its unit diagonal and U above its diagonal, by columns in
    /// pivot order; U's rows ascending, the order a refactorisation needs.
    lower: CompactColumns,
    upper: CompactColumns,
    /// The solves' operations ([`SolveOps`]): rebuilt with a pivoting
    /// factorisation's patterns, their values refreshed after a
    /// refactorisation.
    ops: SolveOps,
    /// The reciprocals of U's diagonal: the back substitution's chain of
    /// dependent operations multiplies (a division's latency is three to
    /// four times a multiplication's; one line's solves: 5 % of its run).
    inverse_diagonal: Vec<f64>,
    /// A refactorisation's dense column, all zero between columns.
    column: Vec<f64>,
    /// The solve's right-hand side in pivot order.
    permuted: Vec<f64>,
    /// Whether pivots and patterns are in place for a refactorisation.
    pivots: bool,
    factored: bool,
    /// Factorisations that chose pivots, and that reused them.
    counts: (usize, usize),
}

/// A refactorisation keeps its pivot while it is at least this fraction
/// of the largest entry below it in its column (UMFPACK's and MA48's
/// default threshold): multipliers stay within 10 in magnitude.
pub const REFACTOR_PIVOT: f64 = 0.1;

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
        let ordering =
            factorize_symbolic_lu(symbolic.as_ref(), Default::default()).map_err(|_| Singular)?;
        let (col_perm, col_perm_inv) = ordering.col_perm().arrays();
        let factor_mem = MemBuffer::new(simplicial::factorize_simplicial_numeric_lu_scratch::<
            usize,
            f64,
        >(n, n));
        let nnz = symbolic.row_idx().len();
        Ok(SparseLu {
            n,
            values: vec![0.0; nnz],
            pivot_row: vec![0; nnz],
            symbolic,
            position,
            col_perm: col_perm.to_vec(),
            col_perm_inv: col_perm_inv.to_vec(),
            row_perm: vec![0; n],
            row_perm_inv: vec![0; n],
            pivoted: SimplicialLu::new(),
            factor_mem,
            lower: CompactColumns::new(0),
            upper: CompactColumns::new(0),
            ops: SolveOps::default(),
            inverse_diagonal: vec![0.0; n],
            column: vec![0.0; n],
            permuted: vec![0.0; n],
            pivots: false,
            factored: false,
            counts: (0, 0),
        })
    }

    /// How many factorisations chose pivots, and how many reused them.
    pub fn counts(&self) -> (usize, usize) {
        self.counts
    }

    /// Factorises `values` with partial pivoting and keeps the pivots and
    /// the patterns of the factors.
    fn factor_pivoting(&mut self) -> Result<(), Singular> {
        self.pivots = false;
        self.counts.0 += 1;
        let n = self.n;
        let a = SparseColMatRef::new(self.symbolic.as_ref(), &self.values);
        simplicial::factorize_simplicial_numeric_lu(
            &mut self.row_perm,
            &mut self.row_perm_inv,
            &mut self.pivoted,
            a,
            PermRef::new_checked(&self.col_perm, &self.col_perm_inv, n),
            MemStack::new(&mut self.factor_mem),
        )
        .map_err(|_| Singular)?;
        // faer's columns: L's starts with its unit diagonal, U's ends with
        // the pivot, both in an unsorted order; rows are in pivot order
        let (l, u) = (
            self.pivoted.l_factor_unsorted(),
            self.pivoted.u_factor_unsorted(),
        );
        self.lower.clear();
        self.upper.clear();
        for j in 0..n {
            let rows = l.row_idx_of_col_raw(j).iter();
            self.lower.push_column(
                rows.zip(l.val_of_col(j))
                    .filter(|(r, _)| **r != j)
                    .map(|(r, v)| (*r, *v)),
            );
            let rows = u.row_idx_of_col_raw(j).iter();
            let mut pivot = 0.0;
            self.upper.push_column(
                rows.zip(u.val_of_col(j))
                    .filter(|(r, v)| {
                        if **r == j {
                            pivot = **v;
                        }
                        **r != j
                    })
                    .map(|(r, v)| (*r, *v)),
            );
            self.upper.column_mut(j).sort_unstable_by_key(|e| e.0);
            if pivot == 0.0 || !pivot.is_finite() {
                return Err(Singular);
            }
            self.inverse_diagonal[j] = 1.0 / pivot;
        }
        for (p, &r) in self.pivot_row.iter_mut().zip(self.symbolic.row_idx()) {
            *p = self.row_perm_inv[r];
        }
        self.pivots = true;
        Ok(())
    }

    /// Refactorises `values` with the kept pivots and patterns (left-looking:
    /// column j of U is L⁻¹ times the matrix's column, then L's column is
    /// what is left below the pivot over the pivot). False, with nothing
    /// usable left, when a pivot falls below [`REFACTOR_PIVOT`].
    fn refactor(&mut self) -> bool {
        let x = &mut self.column;
        let (col_ptr, values) = (self.symbolic.col_ptr(), &self.values);
        for j in 0..self.n {
            let c = self.col_perm[j];
            for p in col_ptr[c]..col_ptr[c + 1] {
                x[self.pivot_row[p]] = values[p];
            }
            for e in self.upper.column_mut(j) {
                let ukj = x[e.0];
                x[e.0] = 0.0;
                e.1 = ukj;
                if ukj != 0.0 {
                    for &(i, l) in self.lower.column(e.0) {
                        x[i] -= l * ukj;
                    }
                }
            }
            let pivot = x[j];
            x[j] = 0.0;
            let largest = self
                .lower
                .column(j)
                .iter()
                .fold(0.0f64, |m, e| m.max(x[e.0].abs()));
            // a non-finite pivot is refused here; a NaN below it reaches
            // the solution, which the solve refuses
            let kept = pivot != 0.0 && pivot.is_finite() && pivot.abs() >= REFACTOR_PIVOT * largest;
            if !kept {
                x.iter_mut().for_each(|v| *v = 0.0);
                return false;
            }
            self.inverse_diagonal[j] = 1.0 / pivot;
            for e in self.lower.column_mut(j) {
                e.1 = x[e.0] / pivot;
                x[e.0] = 0.0;
            }
        }
        self.counts.1 += 1;
        true
    }
}

impl LinearSolver for SparseLu {
    fn factor(&mut self, values: &[f64]) -> Result<(), Singular> {
        self.factored = false;
        self.values.iter_mut().for_each(|v| *v = 0.0);
        for (&p, v) in self.position.iter().zip(values) {
            self.values[p] += v;
        }
        if self.pivots && self.refactor() {
            self.ops.refresh(&self.lower, &self.upper);
        } else {
            self.factor_pivoting()?;
            self.ops.rebuild(&self.lower, &self.upper);
        }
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
        let c = &mut self.permuted;
        for (cj, &r) in c.iter_mut().zip(&self.row_perm) {
            *cj = b[r];
        }
        self.ops.solve(&self.inverse_diagonal, c);
        for (cj, &col) in c.iter().zip(&self.col_perm) {
            b[col] = *cj;
        }
        finite(b)
    }
}

/// A solution with a NaN or an infinity is refused.
fn finite(x: &[f64]) -> Result<(), Singular> {
    if super::all_finite(x) {
        Ok(())
    } else {
        Err(Singular)
    }
}

#[cfg(test)]
mod tests {
    use super::{Choice, LinearSolver, Singular, SparseLu, build};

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

    /// A line-like matrix (a band with a few long-range couplings), its
    /// values from a deterministic sequence.
    fn line_matrix(n: usize, seed: u64) -> (Vec<(usize, usize)>, Vec<f64>) {
        let mut state = seed;
        let mut next = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let mut pattern = Vec::new();
        for i in 0..n {
            for j in [i.wrapping_sub(1), i, i + 1, (i * 7 + 3) % n] {
                if j < n && !pattern.contains(&(i, j)) {
                    pattern.push((i, j));
                }
            }
        }
        let values = pattern
            .iter()
            .map(|&(i, j)| if i == j { 0.5 * next() } else { next() })
            .collect();
        (pattern, values)
    }

    /// The values of a run's later iteration matrices: `base` drifted by a
    /// few per cent (as an iteration matrix's values drift), and every
    /// fourth seed fresh values with weak diagonals.
    fn drifted(n: usize, base: &[f64], seed: u64) -> Vec<f64> {
        let (_, fresh) = line_matrix(n, seed);
        if seed.is_multiple_of(4) {
            fresh
        } else {
            base.iter()
                .zip(&fresh)
                .map(|(b, e)| b * (1.0 + 0.05 * e))
                .collect()
        }
    }

    #[test]
    fn refactorisations_solve_like_a_fresh_dense_factorisation() {
        // the sparse solver's later factorisations reuse the first one's
        // pivots and patterns, or choose new pivots when a kept one gets
        // too small: on values that drift by a few per cent (as an
        // iteration matrix's do) and on fresh ones with weak diagonals,
        // each solution matches the dense LU's
        let n = 120;
        let (pattern, base) = line_matrix(n, 0);
        let mut sparse = SparseLu::new(n, &pattern).unwrap();
        let mut dense = build(Choice::Dense, n, &pattern).unwrap();
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        for seed in 1..20 {
            let values = drifted(n, &base, seed);
            sparse.factor(&values).unwrap();
            dense.factor(&values).unwrap();
            let b = times(n, &pattern, &values, &x);
            let (mut xs, mut xd) = (b.clone(), b);
            sparse.solve(&mut xs).unwrap();
            dense.solve(&mut xd).unwrap();
            for ((s, d), want) in xs.iter().zip(&xd).zip(&x) {
                assert!(
                    (s - want).abs() < 1e-8 && (s - d).abs() < 1e-8,
                    "seed {seed}: {s} {d} {want}"
                );
            }
        }
        let (pivoting, reusing) = sparse.counts();
        assert!(pivoting >= 5 && reusing >= 5, "{pivoting} {reusing}");
    }

    #[test]
    fn the_flat_solves_are_the_column_solves_to_the_bit() {
        // after pivoting factorisations and refactorisations alike, the
        // solve's operation lists give the column-by-column solves' bits
        let n = 60;
        let (pattern, base) = line_matrix(n, 0);
        let mut lu = SparseLu::new(n, &pattern).unwrap();
        for seed in 1..12 {
            let values = drifted(n, &base, seed);
            lu.factor(&values).unwrap();
            // a right-hand side with zeros, so that the skipped columns count
            let b: Vec<f64> = (0..n)
                .map(|i| {
                    if i % 5 == 2 {
                        0.0
                    } else {
                        (i as f64 * 0.71).cos() / 3.0
                    }
                })
                .collect();
            let mut flat = b.clone();
            lu.solve(&mut flat).unwrap();
            let mut c: Vec<f64> = lu.row_perm.iter().map(|&r| b[r]).collect();
            lu.lower.solve_unit_lower(&mut c);
            lu.upper
                .solve_upper(|k, v| v * lu.inverse_diagonal[k], &mut c);
            let mut columns = vec![0.0; n];
            for (cj, &col) in c.iter().zip(&lu.col_perm) {
                columns[col] = *cj;
            }
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&flat), bits(&columns), "seed {seed}");
        }
        let (pivoting, reusing) = lu.counts();
        assert!(pivoting >= 2 && reusing >= 2, "{pivoting} {reusing}");
    }
}
