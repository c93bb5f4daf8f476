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
        // incidence: which columns each row reaches (y-part, y'-part)
        let mut adj: Vec<Vec<Col>> = vec![Vec::new(); n];
        for (k, &(r, c)) in pattern.iter().enumerate() {
            if j0[k] != 0.0 && !adj[r].contains(&Col::Y(c)) {
                adj[r].push(Col::Y(c));
            }
            if j1[k] != j0[k] && !adj[r].contains(&Col::Yp(c)) {
                adj[r].push(Col::Yp(c));
            }
        }
        // the consistent initialisation's unknowns, matched
        let base = |j: usize| {
            if self.differential[j] {
                Col::Yp(j)
            } else {
                Col::Y(j)
            }
        };
        let mut allowed: Vec<Col> = (0..n).map(base).collect();
        let mut owner: Vec<(Col, usize)> = Vec::new();
        for r in 0..n {
            augment(r, &adj, &allowed, &mut owner, &mut vec![false; 2 * n]);
        }
        let candidates: Vec<Col> = (0..n)
            .filter(|&d| self.differential[d] && free[d])
            .map(Col::Y)
            .collect();
        let mut unmet = Vec::new();
        for &(t, _) in targets {
            let col = Col::Y(t);
            let Some(row) = owner
                .iter()
                .position(|(c, _)| *c == col)
                .map(|k| owner[k].1)
            else {
                unmet.push(t);
                continue;
            };
            let saved = (allowed.clone(), owner.clone());
            allowed.retain(|c| *c != col);
            owner.retain(|(c, _)| *c != col);
            let mut with_free = allowed.clone();
            with_free.extend(candidates.iter().filter(|c| !allowed.contains(c)));
            if augment(row, &adj, &with_free, &mut owner, &mut vec![false; 2 * n]) {
                // the freed state joins the unknowns
                for (c, _) in &owner {
                    if !allowed.contains(c) {
                        allowed.push(*c);
                    }
                }
            } else {
                (allowed, owner) = saved;
                unmet.push(t);
            }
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
        let index = |c: Col| allowed.iter().position(|x| *x == c);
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
            for (i, c) in allowed.iter().enumerate() {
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
            Ok(()) if r.iter().all(|v| v.is_finite()) => Ok(()),
            _ => Err(()),
        }
    }
}

/// An augmenting path from row `r` over the columns `allowed`; `owner`
/// holds the matched (column, row) pairs.
fn augment(
    r: usize,
    adj: &[Vec<Col>],
    allowed: &[Col],
    owner: &mut Vec<(Col, usize)>,
    seen: &mut [bool],
) -> bool {
    let n = adj.len();
    for &c in &adj[r] {
        let slot = match c {
            Col::Y(j) => j,
            Col::Yp(j) => n + j,
        };
        if seen[slot] || !allowed.contains(&c) {
            continue;
        }
        seen[slot] = true;
        match owner.iter().position(|(x, _)| *x == c) {
            None => {
                owner.push((c, r));
                return true;
            }
            Some(k) => {
                let other = owner[k].1;
                if augment(other, adj, allowed, owner, seen) {
                    let k = owner
                        .iter()
                        .position(|(x, _)| *x == c)
                        .expect("still matched");
                    owner[k].1 = r;
                    return true;
                }
            }
        }
    }
    false
}
