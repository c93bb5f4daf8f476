//! The modified Newton corrector of one BDF step (IDA's `IDANls`).
//!
//! Unknown: the correction `ee` from the predictor, with `y = y_pred + ee`
//! and `y' = y'_pred + cj·ee`. The iteration matrix dF/dy + cj·dF/dy' is
//! re-evaluated on the first step, when cj/cj_old leaves [0.6, 5/3], and after
//! a convergence failure with a stale matrix; solutions with a stale matrix
//! are scaled by 2/(1 + cj/cj_old). Convergence test: rate-based, with
//! epcon = 0.33 and at most 4 iterations. With
//! [`Options::verify_algebraic`](super::Options) (circuits), a converged
//! correction is then checked against the derivative-free equations at
//! the corrected point, which IDA never evaluates.

use super::bdf::Ida;
use super::{DaeSystem, SolveError};

const EPCON: f64 = 0.33;
const MAXIT: usize = 4;
const DCJ: f64 = 0.25;

/// Corrections below this size are set to zero: 280 orders of magnitude
/// below any tolerance, and above the subnormal range (2.2e-308), whose
/// arithmetic costs x86 tens to hundreds of cycles an operation.
const NEGLIGIBLE: f64 = 1e-290;

/// Failed corrector solves in one step after which it tries
/// [`Ida::correct_damped`].
pub(crate) const DAMPED_AFTER: usize = 3;

/// The corrector's recent failures ([`Ida`]'s `recent_failures`: each
/// step's convergence failures added, the sum decaying by 1/[`FAILURE_MEMORY`] a
/// step) from which [`Ida::correct_damped`] is tried at a step's first
/// failure, before h is cut. A law without a bounded slope defeats the
/// modified Newton at every h but the tiniest: a Fixed Orifice with its
/// Re_cr at 1/100 of the default, whose √Δp law meets its 0.24 mPa
/// laminar band as the 2-way valve loop's piston settles, sent the
/// iterate from +Δp to about −Δp and back on a fresh matrix at every h
/// above 4e-9 s (500,000 steps at t = 0.5537 s). Each step then failed
/// once, h was cut fourfold, and the step passed short of the next
/// failure, so no step reached [`DAMPED_AFTER`]. Measured on the 18 demos:
/// trying the damped solve at every first failure cost the stick-slip
/// system 1.41x and the 2-way valve loop 1.23x their instructions (each
/// damped solve forms a matrix at every iterate, and where a switch
/// discontinuous in the residual made the corrector fail it failed too);
/// after sustained failures only, 1.7 % more matrices in the stick-slip
/// system, fewer steps in the 2-way valve loop, and no other demo moves.
/// Only iterations that did not settle count, and only such a failure
/// tries it: a matrix singular at absolute vacuum (a chamber's gas law
/// without bulk modulus) made the damped solve end its line search on
/// the vacuum, where the next predictor's matrix was singular too (the
/// variable chamber rig with a converter's area ×100 stopped there; with
/// the modified Newton's failures counted alone it runs to its end as
/// before).
pub(crate) const STALLED_FAILURES: f64 = 4.0;

/// Steps over which [`STALLED_FAILURES`] counts, as a decay time.
pub(crate) const FAILURE_MEMORY: f64 = 16.0;

/// Most iterations of [`Ida::correct_damped`].
const DAMPED_ITERATIONS: usize = 30;

/// The weighted correction below which [`Ida::correct_damped`] has
/// converged, and the shortest fraction of a correction it tries.
const DAMPED_TOL: f64 = 1e-3;

/// The residual of a derivative-free equation at an accepted correction,
/// as a fraction of the change its terms make over one tolerance of their
/// unknowns (Σ_j |∂F/∂y_j|·(rtol·|y_j| + atol) on the last matrix), above
/// which [`Options::verify_algebraic`](super::Options) looks again with a
/// fresh matrix. Measured over the 18 demos' accepted steps before the
/// check: 96 % below 0.03, 68 of about 47,000 above 0.3.
const VERIFY_TRIGGER: f64 = 0.1;

/// Most fresh matrices the check of one correction forms.
const VERIFY_ROUNDS: usize = 2;

/// The check of accepted corrections against their derivative-free
/// equations ([`Options::verify_algebraic`](super::Options)).
pub(crate) struct Verify {
    /// (pattern index, row, column) of each entry in an equation free of y'.
    entries: Vec<(usize, usize, usize)>,
    /// The rows of those equations.
    rows: Vec<usize>,
    /// Per equation: the change of its residual over one tolerance (scratch).
    tol: Vec<f64>,
    /// The residual at the accepted correction (scratch).
    residual: Vec<f64>,
}

impl Verify {
    /// Over `entries` (pattern index, row, column) of a system of `n`
    /// equations, those in the `verified` rows (all when `None`); None if
    /// no entry is left.
    pub(crate) fn new(
        entries: Vec<(usize, usize, usize)>,
        n: usize,
        verified: Option<Vec<bool>>,
    ) -> Option<Self> {
        let entries: Vec<_> = match verified {
            Some(rows) => entries.into_iter().filter(|&(_, r, _)| rows[r]).collect(),
            None => entries,
        };
        let mut rows: Vec<usize> = entries.iter().map(|&(_, r, _)| r).collect();
        rows.sort_unstable();
        rows.dedup();
        (!entries.is_empty()).then(|| Verify {
            entries,
            rows,
            tol: vec![0.0; n],
            residual: vec![0.0; n],
        })
    }

    /// Each equation's change over one tolerance, times [`VERIFY_TRIGGER`],
    /// from a new matrix's values `jvals` and the weights `ewt` of its step.
    pub(crate) fn refresh(&mut self, jvals: &[f64], ewt: &[f64]) {
        self.tol.iter_mut().for_each(|v| *v = 0.0);
        for &(i, r, c) in &self.entries {
            self.tol[r] += VERIFY_TRIGGER * jvals[i].abs() / ewt[c];
        }
    }

    /// A derivative-free equation whose residual is above [`VERIFY_TRIGGER`]
    /// of its change over one tolerance, if one is: the first in order.
    fn off(&self) -> Option<usize> {
        self.rows
            .iter()
            .copied()
            .find(|&r| self.residual[r].abs() > self.tol[r])
    }
}

/// Sets an entry of a Newton correction below [`NEGLIGIBLE`] to zero.
/// In a line at rest the linear solve's coupling spreads every correction
/// over the whole line, decaying geometrically segment by segment; the
/// unexcited part's values then fall into the subnormal range and stay
/// there, in y and in every difference of the BDF history (2,500 of the
/// 6,000 values of a 1000-segment line): its step cost 3.7 ms instead of
/// 1 ms. Flushed, an unexcited value stays exactly zero until the wave
/// reaches it; the counters of the run do not change.
#[inline(always)]
fn flush_negligible(v: &mut f64) {
    // a select, not a branch: the loop it is in vectorises
    *v = if v.abs() < NEGLIGIBLE { 0.0 } else { *v };
}

impl<S: DaeSystem> Ida<S> {
    /// Re-evaluates and factorises the iteration matrix at the current iterate.
    pub(crate) fn setup_matrix(
        &mut self,
        y: &[f64],
        yp: &[f64],
        cj: f64,
    ) -> Result<(), SolveError> {
        self.stats.jacobian_evals += 1;
        self.sys.jacobian(self.tn, y, yp, cj, &mut self.jvals);
        self.matrix_step = self.stats.steps;
        if let Some(v) = &mut self.verify {
            v.refresh(&self.jvals, &self.ewt);
        }
        self.lin
            .factor(&self.jvals)
            .map_err(|_| SolveError::Singular { t: self.tn })
    }

    /// The change of the solution that a change `dr` of the residual asks
    /// for, in the weighted norm of the local error test: ‖M⁻¹·dr‖ with the
    /// last factorised iteration matrix M = dF/dy + cj·dF/dy'. `dr` is
    /// overwritten. None when no matrix is factorised.
    pub fn correction_norm(&mut self, dr: &mut [f64]) -> Option<f64> {
        self.lin.solve(dr).ok()?;
        Some(self.norm(dr))
    }

    /// [`Ida::correction_norm`] of `dr` at the state (y, y'), factorising a
    /// fresh iteration matrix there when none is (the last factorisation, a
    /// restart's, may have failed). `dr` is overwritten.
    pub(crate) fn correction_norm_at(
        &mut self,
        y: &[f64],
        yp: &[f64],
        dr: &mut [f64],
    ) -> Option<f64> {
        if !self.lin.is_factored() {
            self.setup_matrix(y, yp, self.cj).ok()?;
            self.force_setup = true;
        }
        self.correction_norm(dr)
    }

    /// Solves the corrector equation; on success `yy`, `yp`, `ee` hold the corrected step.
    pub(crate) fn correct(&mut self) -> Result<(), SolveError> {
        self.settled_by_verify = false;
        self.sys.begin_correction();
        self.predict();
        self.ypred.copy_from_slice(&self.yy);
        self.yppred.copy_from_slice(&self.yp);
        let mut call_setup = self.force_setup;
        self.cjratio = if self.cjold > 0.0 {
            self.cj / self.cjold
        } else {
            1.0
        };
        let lo = (1.0 - DCJ) / (1.0 + DCJ);
        if self.cjratio < lo || self.cjratio > 1.0 / lo {
            call_setup = true;
        }
        if self.cj != self.cjlast {
            self.ss = 100.0;
        }
        // a matrix past its age limit is formed afresh (CVODE's MSBP)
        if let Some(age) = self.opts.matrix_age
            && self.stats.steps >= self.matrix_step + age
        {
            call_setup = true;
        }
        let mut retried = false;
        loop {
            self.ee.iter_mut().for_each(|v| *v = 0.0);
            // a retry starts again from the predictor (the first try is there)
            if retried {
                self.yy.copy_from_slice(&self.ypred);
                self.yp.copy_from_slice(&self.yppred);
            }
            if call_setup {
                // at the predictor
                self.fresh_matrix()?;
            }
            match self.newton_iterate().and_then(|()| self.verify_converged()) {
                Ok(()) => return self.enforce_constraints(),
                Err(e) => {
                    self.stats.newton_fails += 1;
                    if !retried && !call_setup {
                        retried = true;
                        call_setup = true;
                        continue;
                    }
                    return Err(e);
                }
            }
        }
    }

    /// Forms and factorises the iteration matrix at the iterate for the
    /// modified Newton (the error test's scales with it).
    fn fresh_matrix(&mut self) -> Result<(), SolveError> {
        self.setup_at_iterate()?;
        if let Some(ts) = &mut self.term_scale {
            ts.refresh(&self.jvals, &self.yy);
        }
        self.cjold = self.cj;
        self.cjratio = 1.0;
        self.ss = 20.0;
        self.force_setup = false;
        Ok(())
    }

    /// Checks a correction the modified Newton accepted against the
    /// derivative-free equations ([`Options::verify_algebraic`](super::Options);
    /// nothing without it), those [`DaeSystem::verified_rows`] names (a
    /// circuit's blocks with relations; each check counts as a residual
    /// evaluation). Their residual at the corrected point, never evaluated
    /// by the corrector, is measured on the last matrix
    /// ([`VERIFY_TRIGGER`]); where one is too large, the iteration goes on
    /// from the corrected point on a fresh matrix formed there, and its
    /// result is checked again; still off after [`VERIFY_ROUNDS`] such
    /// matrices, the step fails naming the equation. A law steep where the matrix was
    /// formed and flat at the corrected point (a compensator's area at the
    /// end of its regulation range) takes its whole residual for a
    /// correction within the tolerance, and the last correction is never
    /// evaluated: even a matrix fresh at the predictor accepted such a
    /// point. Accepting the point when a fresh matrix's Newton step from
    /// it was within a tolerance (without taking it) left three of the
    /// nine Graetz-with-chamber runs stopping.
    fn verify_converged(&mut self) -> Result<(), SolveError> {
        let Some(mut v) = self.verify.take() else {
            return Ok(());
        };
        let result = self.verify_with(&mut v);
        self.verify = Some(v);
        result
    }

    fn verify_with(&mut self, v: &mut Verify) -> Result<(), SolveError> {
        let mut round = 0;
        let off = loop {
            self.stats.residual_evals += 1;
            let evaluated = self
                .sys
                .verify_residual(self.tn, &self.yy, &self.yp, &mut v.residual);
            self.residual_usable(evaluated, &v.residual, "the corrected step")?;
            let Some(row) = v.off() else {
                self.settled_by_verify = self.sys.verified_settled();
                return Ok(());
            };
            if round == VERIFY_ROUNDS {
                break row;
            }
            round += 1;
            self.fresh_matrix()?;
            self.newton_iterate()?;
        };
        self.failure_algebraic = true;
        Err(SolveError::Convergence {
            t: self.tn,
            h: self.h,
            detail: Some(format!(
                "the corrected step stays off {} on fresh matrices",
                self.sys.equation_name(off)
            )),
        })
    }

    /// Full Newton from the predictor, a fresh matrix at every iterate,
    /// the correction halved until its weighted norm shrinks (as the
    /// consistent initialisation's line search), the continuous switches
    /// following every iterate: the corrector of a system without states
    /// (`Ida::correct_settled`), and the last resort of one with states
    /// whose modified Newton has failed [`DAMPED_AFTER`] times in a step
    /// (each after a fresh matrix, h cut in between). A state that sits on
    /// a switching surface, where the two laws' slopes differ by orders
    /// (the Graetz bridge's Pressure Compensator regulating a 1/100
    /// opening), defeats the modified Newton at any h: with the matrix of
    /// one side, the iterate crosses to the other and moves back by a
    /// constant 1 kPa an iteration. Converged when the weighted correction
    /// is below [`DAMPED_TOL`], at most [`DAMPED_ITERATIONS`] iterations;
    /// a failure names the unknown of the largest last correction.
    pub(crate) fn correct_damped(&mut self) -> Result<(), SolveError> {
        self.settled_by_verify = false;
        self.predict();
        self.ypred.copy_from_slice(&self.yy);
        self.yppred.copy_from_slice(&self.yp);
        let mut scratch = std::mem::take(&mut self.damped);
        scratch.resize_with(4, || vec![0.0; self.n]);
        let result = self.damped_iterate(&mut scratch);
        self.damped = scratch;
        result?;
        for ((e, y), p) in self.ee.iter_mut().zip(&self.yy).zip(&self.ypred) {
            *e = y - p;
        }
        self.cjold = self.cj;
        self.cjratio = 1.0;
        self.force_setup = false;
        self.enforce_constraints()
    }

    /// [`Ida::correct_damped`]'s iterations from the predictor in `yy`,
    /// `yp`, with `scratch`'s four vectors (the correction, its direction,
    /// the iterate it starts from: y and y').
    fn damped_iterate(&mut self, scratch: &mut [Vec<f64>]) -> Result<(), SolveError> {
        // a residual or correction that is not a number names no unknown
        let not_finite = |ida: &mut Self| {
            ida.failure_algebraic = false;
            SolveError::Convergence {
                t: ida.tn,
                h: ida.h,
                detail: None,
            }
        };
        let [r, d, ys, yps] = scratch else {
            unreachable!("four scratch vectors")
        };
        for _ in 0..DAMPED_ITERATIONS {
            self.sys.begin_correction();
            self.setup_at_iterate()?;
            if !self.damped_correction(r) {
                return Err(not_finite(self));
            }
            let dn = self.norm(r);
            ys.copy_from_slice(&self.yy);
            yps.copy_from_slice(&self.yp);
            if dn <= DAMPED_TOL {
                self.move_by(ys, yps, r, 1.0);
                // the error test's scales, from this matrix
                if let Some(ts) = &mut self.term_scale {
                    ts.refresh(&self.jvals, &self.yy);
                }
                return Ok(());
            }
            d.copy_from_slice(r);
            let mut lambda = 1.0;
            loop {
                self.move_by(ys, yps, d, lambda);
                self.sys.begin_correction();
                if self.damped_correction(r) && self.norm(r) <= (1.0 - 1e-4 * lambda) * dn {
                    break;
                }
                lambda *= 0.5;
                if lambda < DAMPED_TOL {
                    // named by the direction of its last correction
                    return Err(self.slow_error(d));
                }
            }
        }
        Err(self.slow_error(d))
    }

    /// Forms and factorises the iteration matrix at the iterate (`yy`,
    /// `yp`), lent to [`Ida::setup_matrix`] without a copy.
    fn setup_at_iterate(&mut self) -> Result<(), SolveError> {
        let (y, yp) = (std::mem::take(&mut self.yy), std::mem::take(&mut self.yp));
        let setup = self.setup_matrix(&y, &yp, self.cj);
        (self.yy, self.yp) = (y, yp);
        setup
    }

    /// The Newton correction at the current iterate into `r`, with the
    /// factorised matrix; whether it is finite.
    fn damped_correction(&mut self, r: &mut [f64]) -> bool {
        self.stats.newton_iters += 1;
        self.stats.residual_evals += 1;
        self.sys.residual(self.tn, &self.yy, &self.yp, r).is_ok()
            && super::first_not_finite(r).is_none()
            && self.lin.solve(r).is_ok()
    }

    /// The iterate `(ys, yps)` moved by `lambda` times the correction `d`.
    fn move_by(&mut self, ys: &[f64], yps: &[f64], d: &[f64], lambda: f64) {
        let cj = self.cj;
        for ((((y, yp), y0), yp0), d) in
            self.yy.iter_mut().zip(&mut self.yp).zip(ys).zip(yps).zip(d)
        {
            *y = y0 - lambda * d;
            *yp = yp0 - lambda * cj * d;
        }
    }

    fn newton_iterate(&mut self) -> Result<(), SolveError> {
        let mut r = std::mem::take(&mut self.work);
        let result = self.newton_loop(&mut r);
        self.work = r;
        result
    }

    fn newton_loop(&mut self, r: &mut [f64]) -> Result<(), SolveError> {
        let mut oldnrm = 0.0;
        let toldel = 1e-4 * EPCON;
        for m in 0..MAXIT {
            self.stats.newton_iters += 1;
            self.stats.residual_evals += 1;
            let evaluated = self.sys.residual(self.tn, &self.yy, &self.yp, r);
            self.residual_usable(evaluated, r, "the iterate")?;
            self.lin
                .solve(r)
                .map_err(|_| SolveError::Singular { t: self.tn })?;
            if self.cjratio != 1.0 {
                let s = 2.0 / (1.0 + self.cjratio);
                r.iter_mut().for_each(|v| *v *= s);
            }
            let cj = self.cj;
            for (((e, y), yp), d) in self
                .ee
                .iter_mut()
                .zip(&mut self.yy)
                .zip(&mut self.yp)
                .zip(r.iter_mut())
            {
                flush_negligible(d);
                *e -= *d;
                *y -= *d;
                *yp -= cj * *d;
            }
            let delnrm = self.norm(r);
            if m == 0 {
                oldnrm = delnrm;
                if delnrm <= 1e-4 * toldel {
                    return Ok(());
                }
            } else {
                let rate = (delnrm / oldnrm).powf(1.0 / m as f64);
                if rate > 0.9 || !rate.is_finite() {
                    return Err(self.slow_error(r));
                }
                self.ss = rate / (1.0 - rate);
            }
            if self.ss * delnrm <= EPCON {
                return Ok(());
            }
        }
        Err(self.slow_error(r))
    }

    /// A residual evaluation's failure, or an equation whose residual `r`
    /// is not a number at `at`, as the corrector's failure naming it.
    fn residual_usable(
        &mut self,
        evaluated: Result<(), super::ResidualError>,
        r: &[f64],
        at: &str,
    ) -> Result<(), SolveError> {
        let failed = match evaluated {
            Err(e) => Some(e.0),
            Ok(()) => super::first_not_finite(r)
                .map(|i| format!("{} is {} at {at}", self.sys.equation_name(i), r[i])),
        };
        let Some(detail) = failed else {
            return Ok(());
        };
        self.failure_algebraic = false;
        Err(SolveError::Convergence {
            t: self.tn,
            h: self.h,
            detail: Some(detail),
        })
    }

    /// A corrector that converges too slowly, naming the unknown that took
    /// the largest last correction `r` (weighted); whether that unknown is
    /// algebraic is kept in `failure_algebraic`.
    fn slow_error(&mut self, r: &[f64]) -> SolveError {
        let worst = self.largest_weighted(r, &self.ewt);
        self.failure_algebraic = worst.is_some_and(|i| !self.differential[i]);
        SolveError::Convergence {
            t: self.tn,
            h: self.h,
            detail: worst.map(|i| {
                format!(
                    "the corrector does not settle; its largest correction is in {}",
                    self.sys.unknown_name(i)
                )
            }),
        }
    }

    /// IDA's treatment of inequality constraints after a converged
    /// corrector: violations smaller than the Newton tolerance (in the
    /// weighted norm) are projected away (strict ones to a tenth of a
    /// tolerance inside); larger ones fail the step with the ratio
    /// 0.9·min(φ₀/(φ₀ − y)) over the violating unknowns (at least 0.1).
    fn enforce_constraints(&mut self) -> Result<(), SolveError> {
        let Some(c) = &self.opts.constraints else {
            return Ok(());
        };
        let mut v = vec![0.0; self.n];
        let mut any = false;
        for i in 0..self.n {
            if super::violates(c[i], self.yy[i]) {
                any = true;
                let strict = if c[i].abs() == 2.0 { c[i] } else { 0.0 };
                v[i] = self.yy[i] - 0.1 * strict / self.ewt[i];
            }
        }
        if !any {
            return Ok(());
        }
        if self.norm(&v) <= EPCON {
            // the corrected point moves: the check was of another
            self.settled_by_verify = false;
            for i in 0..self.n {
                self.ee[i] -= v[i];
                self.yy[i] -= v[i];
                self.yp[i] -= self.cj * v[i];
            }
            return Ok(());
        }
        let rr = (0..self.n)
            .filter(|&i| v[i] != 0.0 && self.phi[0][i] != self.yy[i])
            .map(|i| self.phi[0][i] / (self.phi[0][i] - self.yy[i]))
            .fold(f64::INFINITY, f64::min);
        self.constraint_rr = Some((0.9 * rr).max(0.1));
        self.failure_algebraic = false;
        Err(SolveError::Convergence {
            t: self.tn,
            h: self.h,
            detail: Some("the corrected step breaks an inequality constraint".into()),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::Verify;

    #[test]
    fn a_residual_is_off_above_a_tenth_of_its_change_over_one_tolerance() {
        // row 0: 2·y0 − 3·y1 with tolerances 0.5 and 0.25 changes by
        // 2·0.5 + 3·0.25 = 1.75 over one tolerance; row 1 is not checked
        let mut v = Verify::new(
            vec![(0, 0, 0), (1, 0, 1), (2, 1, 1)],
            2,
            Some(vec![true, false]),
        )
        .unwrap();
        v.refresh(&[2.0, -3.0, 1.0], &[2.0, 4.0]);
        v.residual.copy_from_slice(&[0.17, 100.0]);
        assert_eq!(v.off(), None);
        v.residual[0] = -0.18;
        assert_eq!(v.off(), Some(0));
        // no entry left: nothing to check
        assert!(Verify::new(vec![(0, 1, 0)], 2, Some(vec![true, false])).is_none());
    }
}
