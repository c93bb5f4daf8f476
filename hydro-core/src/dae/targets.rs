//! High-priority start values of algebraic unknowns (Simscape's priority
//! "High" on a variable that no state carries).
//!
//! A consistent initialisation keeps every differential unknown at its start
//! value and solves the algebraic ones, so a start value declared on an
//! algebraic unknown (a spring's force rather than its stretch, or a state
//! that index reduction made algebraic) is only a guess there. To honour it,
//! the unknown is held at its value and a state that may move (a
//! low-priority one) is solved for instead, together with its derivative:
//! the unknowns of F(t, y, y') = 0 become the other algebraic y, every
//! differential y' and the freed states' y. The freed states are chosen by
//! augmenting paths on the incidence of dF/dy and dF/dy' at the consistent
//! point (one per target, keeping every other unknown solved for); the
//! system is then solved by Newton's method with the exact Jacobian. A
//! target that no free state can carry, or a solve that fails, leaves the
//! consistent state as it was and is reported back.

use super::{DaeSystem, Ida, SolveError, linalg};
use crate::matching::{Visited, augment};

/// An unknown of the target-holding solve.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Col {
    Y(usize),
    Yp(usize),
}

impl<S: DaeSystem> Ida<S> {
    /// Holds each target (unknown, value) at its value, freeing states that
    /// `free` allows, at the current consistent point; returns the targets
    /// that could not be held (they keep their consistent values). On
    /// success the solver restarts from the new consistent point.
    pub fn hold_targets(
        &mut self,
        targets: &[(usize, f64)],
        free: &[bool],
    ) -> Result<Vec<usize>, SolveError> {
        let n = self.n;
        let (mut y, mut yp) = (self.phi[0].clone(), self.phi[1].clone());
        let pattern = self.sys.pattern();
        let (mut j0, mut j1) = (vec![0.0; pattern.len()], vec![0.0; pattern.len()]);
        self.sys.jacobian(self.tn, &y, &yp, 0.0, &mut j0);
        self.sys.jacobian(self.tn, &y, &yp, 1.0, &mut j1);
        // incidence: the columns each row reaches, y_j as j and y'_j as n + j
        let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (k, &(r, c)) in pattern.iter().enumerate() {
            for (col, reached) in [(c, j0[k] != 0.0), (n + c, j1[k] != j0[k])] {
                if reached && !adj[r].contains(&col) {
                    adj[r].push(col);
                }
            }
        }
        let within = |allowed: &[bool]| -> Vec<Vec<usize>> {
            adj.iter()
                .map(|cs| cs.iter().copied().filter(|&c| allowed[c]).collect())
                .collect()
        };
        // the consistent initialisation's unknowns, matched
        let mut allowed = vec![false; 2 * n];
        for j in 0..n {
            allowed[if self.differential[j] { n + j } else { j }] = true;
        }
        let mut match_col = vec![usize::MAX; 2 * n];
        let base = within(&allowed);
        let mut visited = Visited::new(2 * n);
        for r in 0..n {
            augment(r, &base, &mut match_col, &mut visited);
        }
        let mut unmet = Vec::new();
        for &(t, _) in targets {
            let row = match_col[t];
            if row == usize::MAX {
                unmet.push(t);
                continue;
            }
            let saved = (allowed.clone(), match_col.clone());
            allowed[t] = false;
            match_col[t] = usize::MAX;
            // the row that held the target may take a free state instead
            let mut with_free = allowed.clone();
            for d in (0..n).filter(|&d| self.differential[d] && free[d]) {
                with_free[d] = true;
            }
            if augment(row, &within(&with_free), &mut match_col, &mut visited) {
                for (c, &r) in match_col.iter().enumerate() {
                    allowed[c] |= r != usize::MAX;
                }
            } else {
                (allowed, match_col) = saved;
                unmet.push(t);
            }
        }
        // the unknowns of the solve: every matched column
        let unknowns: Vec<Col> = (0..2 * n)
            .filter(|&c| allowed[c] && match_col[c] != usize::MAX)
            .map(|c| if c < n { Col::Y(c) } else { Col::Yp(c - n) })
            .collect();
        if unknowns.len() != n {
            return Ok(targets.iter().map(|t| t.0).collect());
        }
        let held: Vec<(usize, f64)> = targets
            .iter()
            .copied()
            .filter(|(t, _)| !unmet.contains(t))
            .collect();
        if held.is_empty() {
            return Ok(unmet);
        }
        for &(t, v) in &held {
            y[t] = v;
        }
        // Newton on the unknowns `allowed`, exact Jacobian rebuilt each iteration
        let index = |c: Col| unknowns.iter().position(|x| *x == c);
        let mut entries = Vec::new(); // (pattern entry, column, y'-part)
        let mut cols = Vec::new();
        for (k, &(r, c)) in pattern.iter().enumerate() {
            for (col, prime) in [(Col::Y(c), false), (Col::Yp(c), true)] {
                if let Some(i) = index(col) {
                    entries.push((k, prime));
                    cols.push((r, i));
                }
            }
        }
        let mut lin = linalg::build(self.opts.linear_solver, n, &cols)
            .map_err(|_| SolveError::Singular { t: self.tn })?;
        let (y_before, yp_before) = (self.phi[0].clone(), self.phi[1].clone());
        let mut r = vec![0.0; n];
        let mut values = vec![0.0; entries.len()];
        let mut converged = false;
        for _ in 0..25 {
            self.sys.jacobian(self.tn, &y, &yp, 0.0, &mut j0);
            self.sys.jacobian(self.tn, &y, &yp, 1.0, &mut j1);
            for (v, &(k, prime)) in values.iter_mut().zip(&entries) {
                *v = if prime { j1[k] - j0[k] } else { j0[k] };
            }
            self.stats.jacobian_evals += 1;
            if lin.factor(&values).is_err() || self.eval_target_residual(&y, &yp, &mut r).is_err() {
                break;
            }
            if lin.solve(&mut r).is_err() {
                break;
            }
            // converged when every correction is far below its tolerance
            let mut small = true;
            for (i, c) in unknowns.iter().enumerate() {
                match *c {
                    Col::Y(j) => {
                        y[j] -= r[i];
                        small &= r[i].abs() * self.ewt[j] <= 1e-6;
                    }
                    Col::Yp(j) => {
                        yp[j] -= r[i];
                        small &= r[i].abs() <= 1e-9 * (1.0 + yp[j].abs());
                    }
                }
            }
            if small {
                converged = true;
                break;
            }
        }
        if !converged {
            self.reinit(self.tn, &y_before, &yp_before)?;
            return Ok(targets.iter().map(|t| t.0).collect());
        }
        self.reinit(self.tn, &y, &yp)?;
        Ok(unmet)
    }

    fn eval_target_residual(&mut self, y: &[f64], yp: &[f64], r: &mut [f64]) -> Result<(), ()> {
        self.stats.residual_evals += 1;
        match self.sys.residual(self.tn, y, yp, r) {
            Ok(()) if super::all_finite(r) => Ok(()),
            _ => Err(()),
        }
    }
}
