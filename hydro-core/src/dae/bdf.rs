//! Variable-order (1-5), variable-step BDF in fixed-leading-coefficient form.
//!
//! The history is kept as IDA keeps it: modified divided differences
//! `phi[0..=k]` with `psi[i] = t_{n+1} - t_{n-i}`. Each step predicts,
//! corrects by modified Newton on the iteration matrix dF/dy + cj·dF/dy',
//! runs the local error test, then picks the next order and step size by
//! IDA's rules (start-up phase doubling h and raising k; afterwards h only
//! doubles or shrinks by 10-50%). Step and order selection, the error
//! estimates and the counters follow SUNDIALS IDA 6.4.1 as summarised in the
//! project notes, so that our counters can be compared with IDA's.

use super::linalg::{self, LinearSolver};
use super::newton::{DAMPED_AFTER, FAILURE_MEMORY, STALLED_FAILURES, Verify};
use super::{
    DaeSystem, ErrorTest, FIRST_STEP_GROWTH, FIRST_STEP_TRIES, FirstStep, NEARLY_CONSTANT, Options,
    OrderRise, SolveError, Stats, wrms,
};

/// How many times a step is corrected again after its continuous switches
/// changed sides at its end.
const SETTLE_PASSES: usize = 3;

/// Highest supported order.
pub(crate) const MAXORD: usize = 5;
const U: f64 = f64::EPSILON;

/// The error weights 1/(rtol·|y| + atol) of `y` into `ewt`; with
/// `scale`, 1/(rtol·max(|y|, scale) + atol).
fn weights(
    opts: &Options,
    y: &[f64],
    scale: Option<&[f64]>,
    ewt: &mut [f64],
) -> Result<(), SolveError> {
    let rtol = opts.rtol;
    // one loop for each case, none choosing per entry (`Ida::new` allows
    // one atol or one per unknown)
    let ok = match (scale, &opts.atol[..]) {
        (Some(scale), &[atol]) => fill(
            ewt,
            rtol,
            y.iter().zip(scale).map(|(y, s)| (y.abs().max(*s), atol)),
        ),
        (Some(scale), atol) => fill(
            ewt,
            rtol,
            y.iter()
                .zip(scale)
                .zip(atol)
                .map(|((y, s), a)| (y.abs().max(*s), *a)),
        ),
        (None, &[atol]) => fill(ewt, rtol, y.iter().map(|y| (y.abs(), atol))),
        (None, atol) => fill(ewt, rtol, y.iter().zip(atol).map(|(y, a)| (y.abs(), *a))),
    };
    if ok {
        return Ok(());
    }
    let i = (0..y.len())
        .find(|&i| !ewt[i].is_finite() || ewt[i] <= 0.0)
        .unwrap_or(0);
    Err(SolveError::Input(format!(
        "error weight of unknown {i} is zero (atol = 0 needs y != 0)"
    )))
}

/// 1/(rtol·m + a) of each (magnitude m, absolute tolerance a) into `ewt`;
/// whether every one is positive.
#[inline(always)]
fn fill(ewt: &mut [f64], rtol: f64, terms: impl Iterator<Item = (f64, f64)>) -> bool {
    ewt.iter_mut().zip(terms).fold(true, |ok, (w, (m, a))| {
        let d = rtol * m + a;
        *w = 1.0 / d;
        ok & (d > 0.0)
    })
}

/// The (pattern index, row, column) of every pattern entry in an equation
/// free of y', found from dF/dy and dF/dy' at (t, y, y'): what
/// [`ErrorTest::EquationScaled`] scales by and
/// [`Options::verify_algebraic`] checks.
fn derivative_free_entries<S: DaeSystem>(
    sys: &mut S,
    t: f64,
    y: &[f64],
    yp: &[f64],
    pattern: &[(usize, usize)],
) -> Vec<(usize, usize, usize)> {
    let mut j0 = vec![0.0; pattern.len()];
    let mut j1 = vec![0.0; pattern.len()];
    sys.jacobian(t, y, yp, 0.0, &mut j0);
    sys.jacobian(t, y, yp, 1.0, &mut j1);
    let mut with_yp = vec![false; y.len()];
    for (i, &(r, _)) in pattern.iter().enumerate() {
        with_yp[r] |= j1[i] != j0[i];
    }
    pattern
        .iter()
        .enumerate()
        .filter(|(_, (r, _))| !with_yp[*r])
        .map(|(i, &(r, c))| (i, r, c))
        .collect()
}

/// What [`ErrorTest::EquationScaled`] keeps: the pattern entries that lie
/// in equations without a derivative (found from dF/dy and dF/dy' at the
/// start), and the scale each algebraic unknown is measured against,
/// refreshed with the iteration matrix.
pub(crate) struct TermScale {
    /// (pattern index, row, column) of each entry in an equation free of y'.
    entries: Vec<(usize, usize, usize)>,
    /// Those of `entries` in an algebraic unknown's column (a differential
    /// unknown is never rescaled).
    algebraic: Vec<(usize, usize, usize)>,
    /// Per equation: its largest term |∂F/∂y_j · y_j| (scratch).
    row_max: Vec<f64>,
    /// Per unknown: the scale in its error weight (0 until the first matrix).
    scale: Vec<f64>,
    /// The error-test weights from the scales.
    ewt: Vec<f64>,
}

impl TermScale {
    /// Over `entries` (pattern index, row, column), all in equations free
    /// of y', for unknowns `differential` or not.
    fn of(entries: Vec<(usize, usize, usize)>, differential: &[bool]) -> Self {
        let n = differential.len();
        TermScale {
            algebraic: entries
                .iter()
                .copied()
                .filter(|&(_, _, c)| !differential[c])
                .collect(),
            entries,
            row_max: vec![0.0; n],
            scale: vec![0.0; n],
            ewt: vec![0.0; n],
        }
    }

    /// The scales from the iteration matrix's values `jvals` at `y`: an
    /// algebraic unknown's is, over the derivative-free equations it is in,
    /// the least ratio of the equation's largest term to its own
    /// coefficient (on these equations the matrix is dF/dy whatever cj).
    pub(crate) fn refresh(&mut self, jvals: &[f64], y: &[f64]) {
        self.row_max.iter_mut().for_each(|v| *v = 0.0);
        for &(i, r, c) in &self.entries {
            self.row_max[r] = self.row_max[r].max((jvals[i] * y[c]).abs());
        }
        self.scale.iter_mut().for_each(|v| *v = f64::INFINITY);
        for &(i, r, c) in &self.algebraic {
            if jvals[i] != 0.0 {
                self.scale[c] = self.scale[c].min(self.row_max[r] / jvals[i].abs());
            }
        }
        for v in &mut self.scale {
            if !v.is_finite() {
                *v = 0.0;
            }
        }
    }
}

/// What one call of [`Ida::step`] achieved.
#[derive(Clone, Debug, PartialEq)]
pub enum StepOutcome {
    /// A step was taken; the solver is now at this time.
    Step(f64),
    /// Root functions changed sign: time of the root and, per function, the direction (+1, -1) or 0.
    Root(f64, Vec<i32>),
}

/// The state of [`FirstStep::Searched`] within one first step.
struct FirstStepSearch {
    /// Tries left.
    tries: usize,
    /// The last h whose step passed its error test.
    passed: Option<f64>,
}

impl FirstStepSearch {
    /// After the first step passed with error `err` (order 1): the ratio
    /// to try it again with, if the estimate asks for a step at least four
    /// times longer (as long as hmax and `tstop` allow). The ratio aims at a
    /// quarter of the error test's bound (the error of backward Euler
    /// grows as h²), at most [`FIRST_STEP_GROWTH`] a try: at a step of
    /// 1e-11 s the estimate is mostly round-off, and a try too long costs
    /// one corrector solve before the search goes back.
    fn grow<S: DaeSystem>(
        &mut self,
        ida: &Ida<S>,
        err: f64,
        t: f64,
        tstop: Option<f64>,
    ) -> Option<f64> {
        if self.tries == 0 {
            return None;
        }
        self.tries -= 1;
        let mut longest = ida.opts.hmax;
        if let Some(ts) = tstop {
            longest = longest.min(step_short_of(t, ts).abs());
        }
        let wanted = (4.0 * err).sqrt().recip().min(FIRST_STEP_GROWTH);
        let eta = wanted.min(longest / ida.h.abs());
        if wanted < 4.0 || eta <= 1.0 {
            self.tries = 0;
            return None;
        }
        self.passed = Some(ida.h);
        Some(eta)
    }
}

/// The longest step from `t` towards the stop time `ts` that ends before
/// it: IDA's (ts − t)·(1 − 4U), shortened by ulps of `ts` while t + h still
/// rounds onto `ts` (it does whenever ts − t is short against ts). A stop
/// time is where a source's value or slope jumps (a pulse's edge); the
/// value at the stop is the one after it (the restart there starts from
/// it), so the step up to the stop must end short of it: ending on it, the
/// step saw the jump, failed its error test and was cut fourfold, again
/// and again down to 1e-11 s (fifteen failures at each of a 2-Position
/// Valve Actuator's pulse edges). Kept out of line: called only for a
/// step that would reach a stop time, inlined it made the step's hot path
/// 65 instructions a step dearer (callgrind, the hard stop demo: 446.8M →
/// 448.7M).
#[inline(never)]
fn step_short_of(t: f64, ts: f64) -> f64 {
    let mut h = (ts - t) * (1.0 - 4.0 * U);
    if ts > t {
        let ulp = ts - ts.next_down();
        while t + h >= ts && h > ulp {
            h -= ulp;
        }
    } else if ts < t {
        let ulp = ts.next_up() - ts;
        while t + h <= ts && h < -ulp {
            h += ulp;
        }
    }
    h
}

/// The integrator: owns the system and its history.
pub struct Ida<S: DaeSystem> {
    pub(crate) sys: S,
    pub(crate) opts: Options,
    pub(crate) n: usize,
    pub(crate) tn: f64,
    pub(crate) h: f64,
    hused: f64,
    pub(crate) k: usize,
    kused: usize,
    ns: usize,
    /// Accepted steps in a row at the order of the last, each within
    /// [`NEARLY_CONSTANT`] of the size of the one before
    /// ([`OrderRise::NearlyConstant`]).
    alike: usize,
    phase: u8,
    pub(crate) phi: Vec<Vec<f64>>,
    psi: [f64; MAXORD + 1],
    alpha: [f64; MAXORD + 1],
    beta: [f64; MAXORD + 1],
    sigma: [f64; MAXORD + 1],
    gamma: [f64; MAXORD + 1],
    pub(crate) cj: f64,
    pub(crate) cjold: f64,
    pub(crate) cjlast: f64,
    pub(crate) cjratio: f64,
    pub(crate) ss: f64,
    ck: f64,
    pub(crate) ewt: Vec<f64>,
    pub(crate) yy: Vec<f64>,
    pub(crate) yp: Vec<f64>,
    pub(crate) ee: Vec<f64>,
    pub(crate) lin: Box<dyn LinearSolver>,
    pub(crate) jvals: Vec<f64>,
    pub(crate) differential: Vec<bool>,
    mask: Option<Vec<bool>>,
    pub(crate) term_scale: Option<TermScale>,
    /// The check of accepted corrections ([`Options::verify_algebraic`]).
    pub(crate) verify: Option<Verify>,
    /// Counters.
    pub stats: Stats,
    pub(crate) roots: super::roots::RootState,
    /// The unknowns the root functions read (`DaeSystem::root_support`).
    pub(crate) root_support: Option<Vec<usize>>,
    pub(crate) first_step_done: bool,
    pub(crate) force_setup: bool,
    /// The step ratio a constraint failure of the corrector asks for.
    pub(crate) constraint_rr: Option<f64>,
    /// The next step is the first after a switch without restart.
    resumed: bool,
    /// The last correction's check ([`Options::verify_algebraic`]) found
    /// every continuous switch settled at the corrected point, which the
    /// constraints left as it was ([`DaeSystem::verified_settled`]): a
    /// settling pass there would change no mode.
    pub(crate) settled_by_verify: bool,
    /// The corrector's solves of recent steps that did not settle, decaying
    /// by 1/`FAILURE_MEMORY` a step; a restart keeps it, since a run's
    /// recovery restarts are at its state (`newton::STALLED_FAILURES`).
    recent_failures: f64,
    /// The initialisation's Newton uses the exact matrix (a retry).
    pub(crate) ic_exact: bool,
    /// The step count when the iteration matrix was last formed.
    pub(crate) matrix_step: usize,
    /// The initialisation's last Newton gave up on stalled matrices
    /// (`init::STALL`), not on a count.
    pub(crate) ic_stalled: bool,
    /// The initialisation's continuous switches follow every iterate, never
    /// frozen, as at the start: set for the re-initialisation that recovers
    /// a failed step (`network::simulate`).
    pub(crate) ic_follow: bool,
    /// What the initialisation's equations subtract from the residual:
    /// empty but in a start made by continuation
    /// (`network::simulate::initialize_by_continuation`), where it is a
    /// fraction of the residual at the start values.
    pub(crate) ic_shift: Vec<f64>,
    /// Whether the last step's failure lay in the algebraic unknowns alone:
    /// a corrector that did not settle whose largest correction is in one,
    /// or an error test that failed on them while the differential
    /// unknowns' local errors met it (weighted norm at most 1).
    pub(crate) failure_algebraic: bool,
    /// The predictor of the current step (y, y'), kept for Newton retries.
    pub(crate) ypred: Vec<f64>,
    pub(crate) yppred: Vec<f64>,
    /// Scratch of length n for the step (Newton residuals, error estimates).
    pub(crate) work: Vec<f64>,
    /// Scratch of [`Ida::correct_damped`], four vectors of length n from
    /// its first use.
    pub(crate) damped: Vec<Vec<f64>>,
}

impl<S: DaeSystem> Ida<S> {
    /// Prepares a run from (t0, y0, y'0); call `calc_ic` first if they are not consistent.
    pub fn new(
        mut sys: S,
        t0: f64,
        y0: &[f64],
        yp0: &[f64],
        opts: Options,
    ) -> Result<Self, SolveError> {
        let n = sys.len();
        if y0.len() != n || yp0.len() != n {
            return Err(SolveError::Input(format!(
                "initial vectors have lengths {} and {}, the system has {n} unknowns",
                y0.len(),
                yp0.len()
            )));
        }
        if let Some(i) = (0..n).find(|&i| !y0[i].is_finite() || !yp0[i].is_finite()) {
            return Err(SolveError::Input(format!(
                "the start value of {} is {} (derivative {})",
                sys.unknown_name(i),
                y0[i],
                yp0[i]
            )));
        }
        if opts.rtol.is_nan() || opts.rtol < 0.0 || opts.atol.iter().any(|a| a.is_nan() || *a < 0.0)
        {
            return Err(SolveError::Input("tolerances must be non-negative".into()));
        }
        if opts.atol.len() != 1 && opts.atol.len() != n {
            return Err(SolveError::Input(format!(
                "atol has {} entries; give one or {n}",
                opts.atol.len()
            )));
        }
        if let Some(c) = &opts.constraints {
            if c.len() != n {
                return Err(SolveError::Input(format!(
                    "constraints has {} entries for {n} unknowns",
                    c.len()
                )));
            }
            if let Some(bad) = c.iter().find(|v| ![-2.0, -1.0, 0.0, 1.0, 2.0].contains(*v)) {
                return Err(SolveError::Input(format!(
                    "constraint code {bad} is not one of -2, -1, 0, 1, 2"
                )));
            }
            if let Some(i) = (0..n).find(|&i| super::violates(c[i], y0[i])) {
                return Err(SolveError::Input(format!(
                    "the start value of unknown {i} ({}) breaks its constraint {}",
                    y0[i], c[i]
                )));
            }
        }
        if !(1..=MAXORD).contains(&opts.max_order) {
            return Err(SolveError::Input(format!(
                "max_order must be 1 to {MAXORD}"
            )));
        }
        let pattern = sys.pattern();
        let lin = linalg::build(opts.linear_solver, n, &pattern)
            .map_err(|_| SolveError::Singular { t: t0 })?;
        let differential = sys.differential();
        let mask = (opts.error_test == ErrorTest::Differential).then(|| differential.clone());
        let scaled = opts.error_test == ErrorTest::EquationScaled;
        let entries = (scaled || opts.verify_algebraic)
            .then(|| derivative_free_entries(&mut sys, t0, y0, yp0, &pattern));
        let verify = entries
            .as_ref()
            .filter(|_| opts.verify_algebraic)
            .and_then(|e| Verify::new(e.clone(), n, sys.verified_rows()));
        let term_scale = entries
            .filter(|_| scaled)
            .map(|e| TermScale::of(e, &differential));
        let n_roots = sys.n_roots();
        let mut phi = vec![vec![0.0; n]; MAXORD + 1];
        phi[0].copy_from_slice(y0);
        phi[1].copy_from_slice(yp0);
        let root_support = sys.root_support();
        let mut ida = Ida {
            sys,
            opts,
            n,
            tn: t0,
            h: 0.0,
            hused: 0.0,
            k: 1,
            kused: 0,
            ns: 0,
            alike: 0,
            phase: 0,
            phi,
            psi: [0.0; MAXORD + 1],
            alpha: [0.0; MAXORD + 1],
            beta: [0.0; MAXORD + 1],
            sigma: [0.0; MAXORD + 1],
            gamma: [0.0; MAXORD + 1],
            cj: 0.0,
            cjold: 0.0,
            cjlast: 0.0,
            cjratio: 1.0,
            ss: 20.0,
            ck: 0.0,
            ewt: vec![0.0; n],
            yy: y0.to_vec(),
            yp: yp0.to_vec(),
            ee: vec![0.0; n],
            lin,
            jvals: vec![0.0; pattern.len()],
            differential,
            mask,
            term_scale,
            verify,
            stats: Stats::default(),
            roots: super::roots::RootState::new(n_roots, t0),
            root_support,
            first_step_done: false,
            force_setup: true,
            constraint_rr: None,
            resumed: false,
            settled_by_verify: false,
            recent_failures: 0.0,
            ic_exact: false,
            matrix_step: 0,
            ic_stalled: false,
            ic_follow: false,
            ic_shift: Vec::new(),
            failure_algebraic: false,
            ypred: vec![0.0; n],
            yppred: vec![0.0; n],
            work: vec![0.0; n],
            damped: Vec::new(),
        };
        ida.set_weights(y0)?;
        ida.init_roots();
        Ok(ida)
    }

    /// The system being solved.
    pub fn system(&self) -> &S {
        &self.sys
    }

    /// The system, the integrator consumed.
    pub fn into_system(self) -> S {
        self.sys
    }

    /// Mutable access to the system (e.g. to switch modes at an event, then [`Ida::reinit`]).
    pub fn system_mut(&mut self) -> &mut S {
        &mut self.sys
    }

    /// Current time of the integrator.
    pub fn time(&self) -> f64 {
        self.tn
    }

    /// Order used on the last step.
    pub fn last_order(&self) -> usize {
        self.kused
    }

    /// Step size used on the last step.
    pub fn last_step(&self) -> f64 {
        self.hused
    }

    pub(crate) fn set_weights(&mut self, y: &[f64]) -> Result<(), SolveError> {
        weights(&self.opts, y, None, &mut self.ewt)
    }

    pub(crate) fn norm(&self, v: &[f64]) -> f64 {
        wrms(v, &self.ewt, None)
    }

    /// The norm of the local error test: IDA's weights, or those of
    /// [`ErrorTest::EquationScaled`] (which the corrector's convergence
    /// test does not use: algebraic constraints stay converged to IDA's).
    fn err_norm(&self, v: &[f64]) -> f64 {
        let ewt = self.term_scale.as_ref().map_or(&self.ewt, |ts| &ts.ewt);
        wrms(v, ewt, self.mask.as_deref())
    }

    /// Restarts from a new consistent state after an event: history discarded, order 1.
    pub fn reinit(&mut self, t: f64, y: &[f64], yp: &[f64]) -> Result<(), SolveError> {
        self.tn = t;
        self.phi[0].copy_from_slice(y);
        self.phi[1].copy_from_slice(yp);
        self.yy.copy_from_slice(y);
        self.yp.copy_from_slice(yp);
        self.k = 1;
        self.kused = 0;
        self.hused = 0.0;
        self.ns = 0;
        self.alike = 0;
        self.phase = 0;
        self.first_step_done = false;
        self.force_setup = true;
        self.resumed = false;
        self.set_weights(y)?;
        self.init_roots();
        Ok(())
    }

    /// Goes on from `t` in the last step, [t_n − h_used, t_n], as if that
    /// step had ended at `t`: the same interpolating polynomial, with its
    /// newest node moved from t_n to `t` (its modified divided differences
    /// recomputed over t, t_{n−1}, …, t_{n−k}), the history and the step
    /// size kept. This is how a continuous switch at a located root goes on
    /// without a restart: the modes change at `t` and the next step starts
    /// there, at order 1. The residual is continuous across such a switch,
    /// so y' is too and the order-1 predictor y + h·y' stays second-order
    /// accurate; what jumps is y'' (a kink of y'), which a higher-order
    /// formula would carry into the step and its error estimate through the
    /// older points. The order rises again by the usual rules (measured on
    /// the long-line benchmark: fewer steps and spurious crossings than
    /// keeping the order). Root finding restarts at `t` with the current
    /// modes.
    ///
    /// Returns false, and changes nothing, when `t` is not inside the last
    /// step (before the first step, or in its first thousandth).
    pub fn resume_at(&mut self, t: f64) -> bool {
        let d = self.tn - t;
        // a root in the step's first thousandth (a function that left zero
        // where the step began) leaves no step to keep
        if !self.first_step_done || d < 0.0 || d >= 0.999 * self.hused {
            return false;
        }
        let k = self.kused.max(1);
        // nodes x_0 = t, x_m = t_{n−m} = t_n − psi[m−1]; values of the polynomial there
        let nodes: Vec<f64> = std::iter::once(t)
            .chain((0..k).map(|m| self.tn - self.psi[m]))
            .collect();
        let mut dd = vec![vec![0.0; self.n]; k + 1];
        let mut scratch = vec![0.0; self.n];
        for (m, x) in nodes.iter().enumerate() {
            self.solution_at(*x, &mut dd[m], &mut scratch);
        }
        // divided differences in place: dd[j] = f[x_0, …, x_j]
        for j in 1..=k {
            for m in (j..=k).rev() {
                let span = nodes[m] - nodes[m - j];
                let (lo, hi) = dd.split_at_mut(m);
                for (h, l) in hi[0].iter_mut().zip(&lo[m - 1]) {
                    *h = (*h - l) / span;
                }
            }
        }
        // modified divided differences: phi_j = psi'_0 ⋯ psi'_{j−1} · f[x_0, …, x_j]
        let mut scale = 1.0;
        for j in 0..=k {
            for (p, v) in self.phi[j].iter_mut().zip(&dd[j]) {
                *p = scale * v;
            }
            scale *= self.psi[j] - d;
        }
        for p in self.psi.iter_mut().take(k + 1) {
            *p -= d;
        }
        self.tn = t;
        self.hused = self.psi[0];
        self.ns = 0;
        self.alike = 0;
        self.k = 1;
        self.resumed = true;
        self.init_roots();
        true
    }

    /// `v` with the entries of the algebraic unknowns set to zero: what of
    /// it lies in the states.
    pub(crate) fn states_of(&self, v: &[f64]) -> Vec<f64> {
        v.iter()
            .zip(&self.differential)
            .map(|(v, d)| if *d { *v } else { 0.0 })
            .collect()
    }

    /// The entry of `v` largest in the weights `w` (|v_i·w_i|), None if `v`
    /// is empty: where a failed step's correction or error is.
    pub(crate) fn largest_weighted(&self, v: &[f64], w: &[f64]) -> Option<usize> {
        v.iter()
            .zip(w)
            .map(|(d, w)| (d * w).abs())
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(i, _)| i)
    }

    /// Solution and derivative at `t` by the interpolating polynomial (IDAGetSolution).
    pub fn solution_at(&self, t: f64, y: &mut [f64], yp: &mut [f64]) {
        let (c, d, k) = self.interpolation(t);
        if t == self.tn {
            // the newest node, where the root functions are checked after
            // every step: each c_j is zero, and y is φ₀
            y.copy_from_slice(&self.phi[0]);
            sums::<false, true>(&self.phi, k, (&c, &d), &mut [], yp);
            return;
        }
        sums::<true, true>(&self.phi, k, (&c, &d), y, yp);
    }

    /// The solution alone at `t` ([`Ida::solution_at`] without the
    /// derivative): what an output records.
    pub fn solution_y_at(&self, t: f64, y: &mut [f64]) {
        let (c, d, k) = self.interpolation(t);
        sums::<true, false>(&self.phi, k, (&c, &d), y, &mut []);
    }

    /// [`Ida::solution_at`] for the unknowns `only` (the others of `y` and
    /// `yp` are left as they are), with the same arithmetic.
    pub(crate) fn solution_at_only(&self, t: f64, only: &[usize], y: &mut [f64], yp: &mut [f64]) {
        let (c, d, k) = self.interpolation(t);
        for &i in only {
            let (mut yi, mut ypi) = (self.phi[0][i], 0.0);
            for j in 1..=k {
                yi += c[j] * self.phi[j][i];
                ypi += d[j] * self.phi[j][i];
            }
            (y[i], yp[i]) = (yi, ypi);
        }
    }

    /// The interpolating polynomial at `t`: y(t) = φ₀ + Σ c_j·φ_j and
    /// y'(t) = Σ d_j·φ_j over j = 1..=k. Before the first step is
    /// complete, the line through the start: c₁ = t − t_n, d₁ = 1.
    fn interpolation(&self, t: f64) -> ([f64; MAXORD + 1], [f64; MAXORD + 1], usize) {
        let (mut cs, mut ds) = ([0.0; MAXORD + 1], [0.0; MAXORD + 1]);
        if !self.first_step_done {
            (cs[1], ds[1]) = (t - self.tn, 1.0);
            return (cs, ds, 1);
        }
        let delt = t - self.tn;
        let mut c = 1.0;
        let mut d = 0.0;
        let mut gam = delt / self.psi[0];
        let kord = self.kused.max(1);
        for j in 1..=kord {
            d = d * gam + c / self.psi[j - 1];
            c *= gam;
            gam = (delt + self.psi[j - 1]) / self.psi[j];
            (cs[j], ds[j]) = (c, d);
        }
        (cs, ds, kord)
    }

    fn initial_step(&mut self, tout: f64, tstop: Option<f64>) {
        let span = (tout - self.tn).abs();
        let mut h = 0.001 * span;
        if h == 0.0 {
            h = 1e-6;
        }
        let ypnorm = self.norm(&self.phi[1]);
        if ypnorm > 0.5 / h {
            h = 0.5 / ypnorm;
        }
        // a step below the resolution of t would not advance it (a source
        // ramping by 24 in 1e-9 s gives y' = 2.4e10 after a restart there)
        h = h.max(100.0 * U * self.tn.abs());
        h = h.min(self.opts.hmax);
        if let Some(ts) = tstop {
            let left = step_short_of(self.tn, ts);
            if left > 0.0 && h > left {
                h = left;
            }
        }
        self.h = h;
        for v in self.phi[1].iter_mut() {
            *v *= h;
        }
        self.k = 1;
        self.kused = 0;
        self.hused = 0.0;
        self.psi[0] = h;
        self.cj = 1.0 / h;
        self.cjlast = self.cj;
        self.phase = 0;
        self.ns = 0;
        self.alike = 0;
    }

    /// Takes one step towards `tout` (used only to size the first step), never passing `tstop`.
    pub fn step(&mut self, tout: f64, tstop: Option<f64>) -> Result<StepOutcome, SolveError> {
        if let Some(root) = self.check_roots_after_previous()? {
            return Ok(root);
        }
        if !self.first_step_done {
            self.initial_step(tout, tstop);
        } else {
            weights(&self.opts, &self.phi[0], None, &mut self.ewt)?;
            // a step that would pass the stop time, or land on it exactly
            if let Some(ts) = tstop
                && (self.tn + self.h - ts) * self.h >= 0.0
            {
                self.h = step_short_of(self.tn, ts);
            }
        }
        if let Some(ts) = &mut self.term_scale {
            weights(&self.opts, &self.phi[0], Some(&ts.scale), &mut ts.ewt)?;
        }
        if self.stats.steps >= self.opts.max_steps {
            return Err(SolveError::TooManySteps(self.opts.max_steps, self.tn));
        }
        self.take_step(tstop)?;
        self.first_step_done = true;
        if let Some(root) = self.check_roots_after_step()? {
            return Ok(root);
        }
        Ok(StepOutcome::Step(self.tn))
    }

    fn set_coeffs(&mut self) {
        if self.h != self.hused || self.k != self.kused {
            self.ns = 0;
        }
        self.ns = (self.ns + 1).min(self.kused + 2);
        let k = self.k;
        if k + 1 >= self.ns {
            self.beta[0] = 1.0;
            self.alpha[0] = 1.0;
            self.sigma[0] = 1.0;
            self.gamma[0] = 0.0;
            let mut temp1 = self.h;
            for i in 1..=k {
                let temp2 = self.psi[i - 1];
                self.psi[i - 1] = temp1;
                self.beta[i] = self.beta[i - 1] * self.psi[i - 1] / temp2;
                temp1 = temp2 + self.h;
                self.alpha[i] = self.h / temp1;
                self.sigma[i] = i as f64 * self.sigma[i - 1] * self.alpha[i];
                self.gamma[i] = self.gamma[i - 1] + self.alpha[i - 1] / self.h;
            }
            self.psi[k] = temp1;
        }
        let mut alphas = 0.0;
        let mut alpha0 = 0.0;
        for i in 0..k {
            alphas -= 1.0 / (i as f64 + 1.0);
            alpha0 -= self.alpha[i];
        }
        self.cjlast = self.cj;
        self.cj = -alphas / self.h;
        self.ck = (self.alpha[k] + alphas - alpha0).abs().max(self.alpha[k]);
        if self.ns <= k {
            for i in self.ns..=k {
                let b = self.beta[i];
                self.phi[i].iter_mut().for_each(|v| *v *= b);
            }
        }
    }

    fn restore(&mut self, saved_t: f64) {
        self.tn = saved_t;
        for i in 1..=self.k {
            self.psi[i - 1] = self.psi[i] - self.h;
        }
        if self.ns <= self.k {
            for i in self.ns..=self.k {
                let b = self.beta[i];
                self.phi[i].iter_mut().for_each(|v| *v /= b);
            }
        }
    }

    pub(crate) fn predict(&mut self) {
        // y += 1·φ_j is y += φ_j to the bit
        let ones = [1.0; MAXORD + 1];
        sums::<true, true>(
            &self.phi,
            self.k,
            (&ones, &self.gamma[..]),
            &mut self.yy,
            &mut self.yp,
        );
    }

    /// Full Newton ([`Ida::correct_damped`]); where its fresh matrix is
    /// singular at an iterate, the modified Newton ([`Ida::correct`]),
    /// whose older matrix is not (the Graetz bridge's nodes all closed off
    /// at 2 s with its valve's maximum area tenfold). Any other failure
    /// stands: the step is cut, where the modified Newton could stop short
    /// again.
    fn correct_full(&mut self) -> Result<(), SolveError> {
        match self.correct_damped() {
            Err(SolveError::Singular { .. }) => self.correct(),
            other => other,
        }
    }

    /// Whether any unknown is differential. Only their derivatives carry
    /// h (cj) into the corrector's and the initialisation's equations.
    pub(crate) fn has_states(&self) -> bool {
        self.differential.iter().any(|d| *d)
    }

    /// The corrector, then the continuous switches: their modes are set
    /// from the signs at the converged end and, if one changed, the step is
    /// corrected again with the laws of the side it ends on (at most
    /// [`SETTLE_PASSES`] times: both laws agree on the surface, so a state
    /// still on it after that is right by either).
    ///
    /// A system without states is corrected by full Newton
    /// ([`Ida::correct_damped`]: a fresh matrix at every iterate, a line
    /// search), not the modified Newton. Its steps have no dynamics: each
    /// is the solution of the algebraic equations at t_n alone, which only
    /// the corrector finds; the predictor is a first guess and the error
    /// test measures how well the polynomial extrapolates those solutions,
    /// so a corrector that stops short of its equations leaves an error no
    /// test sees. The modified Newton's rate test does stop short at a
    /// kink: the Graetz bridge's compensator regulating within a tolerance
    /// of its closed end, where its flow moves 1e-7 m³/s per Pa of its
    /// outlet pressure, gave corrections of a third of a tolerance with
    /// the regulating side's matrix while its equation was off by the
    /// whole flow, and the steps after failed (openings of 1e-6 m to
    /// 5e-6 m at rtol 1e-3 and 1e-4, outputs every 0.5 to 5 ms: 18 of
    /// 24 runs stopped, none now).
    fn correct_settled(&mut self) -> Result<(), SolveError> {
        let correct = if self.has_states() {
            Self::correct
        } else {
            Self::correct_full
        };
        correct(self)?;
        for _ in 0..SETTLE_PASSES {
            let changed = if self.settled_by_verify {
                // the check followed every switch at this very point; what
                // a settling pass would still do is start the flips afresh
                self.sys.begin_correction();
                false
            } else {
                self.sys.settle_continuous(self.tn, &self.yy, &self.yp)
            };
            if !changed {
                break;
            }
            correct(self)?;
        }
        Ok(())
    }

    fn take_step(&mut self, tstop: Option<f64>) -> Result<(), SolveError> {
        let saved_t = self.tn;
        let mut ncf = 0;
        // of those, the iteration's own (a convergence failure, not a
        // singular matrix)
        let mut unsettled = 0;
        let mut nef = 0;
        // the first step's search: tries left, and the last h that passed
        let mut search = FirstStepSearch {
            tries: match self.opts.first_step {
                FirstStep::Searched if !self.first_step_done => FIRST_STEP_TRIES,
                _ => 0,
            },
            passed: None,
        };
        if !self.first_step_done {
            self.cjold = 1.0 / self.h;
            self.force_setup = true;
        }
        loop {
            self.set_coeffs();
            self.tn = saved_t + self.h;
            // Newton corrector; after DAMPED_AFTER failures in this step, or
            // at the first when recent steps failed too, a damped full
            // Newton if that was not the corrector (its own failure is not
            // reported: the corrector's says why)
            let mut nls = self.correct_settled();
            let stalled = self.recent_failures >= STALLED_FAILURES
                && matches!(nls, Err(SolveError::Convergence { .. }));
            if nls.is_err()
                && (ncf >= DAMPED_AFTER || stalled)
                && self.has_states()
                && self.correct_damped().is_ok()
            {
                nls = Ok(());
            }
            let (knew, err_knew, errs) = match nls {
                Ok(()) => {
                    let t = self.error_test();
                    if t.0 {
                        if let Some(eta) = search.grow(self, t.2, saved_t, tstop) {
                            self.restore(saved_t);
                            self.rescale_first_step(eta);
                            continue;
                        }
                        self.resumed = false;
                        self.recent_failures =
                            self.recent_failures * (1.0 - 1.0 / FAILURE_MEMORY) + unsettled as f64;
                        self.complete_step(t.1, t.2, t.3);
                        return Ok(());
                    }
                    (t.1, t.2, t.3)
                }
                Err(_) if search.passed.is_some() => {
                    self.restore(saved_t);
                    self.back_to_passed(&mut search);
                    continue;
                }
                Err(e) => {
                    self.restore(saved_t);
                    self.stats.step_newton_fails += 1;
                    ncf += 1;
                    if matches!(e, SolveError::Convergence { .. }) {
                        unsettled += 1;
                    }
                    self.phase = 1;
                    if ncf >= 10 || self.h.abs() <= 1e-14 * saved_t.abs().max(1.0) {
                        return Err(e);
                    }
                    let eta = self.constraint_rr.take().unwrap_or(0.25);
                    self.rescale_first_step(eta);
                    continue;
                }
            };
            let _ = errs;
            // Error-test failure.
            self.restore(saved_t);
            if search.passed.is_some() {
                self.back_to_passed(&mut search);
                continue;
            }
            self.stats.error_test_fails += 1;
            nef += 1;
            self.phase = 1;
            if nef >= 10 || self.h.abs() <= 1e-14 * saved_t.abs().max(1.0) {
                let ewt = self.term_scale.as_ref().map_or(&self.ewt, |ts| &ts.ewt);
                let worst = self.largest_weighted(&self.ee, ewt);
                self.failure_algebraic = worst.is_some_and(|i| !self.differential[i])
                    && self.err_norm(&self.states_of(&self.ee)) <= 1.0;
                return Err(SolveError::ErrorTest {
                    t: saved_t,
                    h: self.h,
                    detail: worst.map(|i| {
                        format!("the largest local error is in {}", self.sys.unknown_name(i))
                    }),
                });
            }
            // the ratio the error estimate asks for at the new order, at least `floor`
            let estimated = |k: usize, floor: f64| {
                (0.9 * (2.0 * err_knew + 1e-4).powf(-1.0 / (k as f64 + 1.0))).clamp(floor, 0.9)
            };
            let eta = match nef {
                // after a switch without restart the history spans a kink:
                // the estimate, not a fixed factor, says how far h must come down
                _ if self.resumed => {
                    self.k = if nef >= 3 { 1 } else { knew };
                    estimated(self.k, 1e-3)
                }
                1 => {
                    self.k = knew;
                    estimated(self.k, 0.25)
                }
                2 => {
                    self.k = knew;
                    0.25
                }
                _ => {
                    self.k = 1;
                    0.25
                }
            };
            self.rescale_first_step(eta);
        }
    }

    /// The accepted steps in a row that count as taken at one size and
    /// order for a rise of the order ([`Options::order_rise`]).
    fn steps_at_one_size(&self) -> usize {
        match self.opts.order_rise {
            OrderRise::Ida => self.ns,
            // steps of one size are within the window too: alike ≥ ns
            OrderRise::NearlyConstant => self.alike,
        }
    }

    /// Multiplies h by `eta` before a retry (the first step's φ₁ = h·y'₀ with it).
    fn rescale_first_step(&mut self, eta: f64) {
        self.h *= eta;
        if !self.first_step_done {
            self.psi[0] = self.h;
            self.phi[1].iter_mut().for_each(|v| *v *= eta);
        }
    }

    /// A try of the first step's search failed: back to the last h that passed, search over.
    fn back_to_passed(&mut self, search: &mut FirstStepSearch) {
        let h = search.passed.take().unwrap_or(self.h);
        search.tries = 0;
        // a ratio a constraint failure of the try asked for is the try's
        self.constraint_rr = None;
        self.rescale_first_step(h / self.h);
    }

    /// The local error test. Returns (passed, knew, err_knew, [err_{k-2}, err_{k-1}, err_k]).
    fn error_test(&mut self) -> (bool, usize, f64, [f64; 3]) {
        let k = self.k;
        let ewt = self.term_scale.as_ref().map_or(&self.ewt, |ts| &ts.ewt);
        let [enorm, norm_km1, norm_km2] = error_norms(
            &self.ee,
            (&self.phi[k], &self.phi[k - 1]),
            ewt,
            self.mask.as_deref(),
        );
        let errk = self.sigma[k] * enorm;
        let terk = (k as f64 + 1.0) * errk;
        let mut knew = k;
        let mut errkm1 = 0.0;
        let mut errkm2 = 0.0;
        if k > 1 {
            errkm1 = self.sigma[k - 1] * norm_km1;
            let terkm1 = k as f64 * errkm1;
            if k > 2 {
                errkm2 = self.sigma[k - 2] * norm_km2;
                let terkm2 = (k as f64 - 1.0) * errkm2;
                if terkm1.max(terkm2) <= terk {
                    knew = k - 1;
                }
            } else if terkm1 <= 0.5 * terk {
                knew = k - 1;
            }
        }
        let err_knew = if knew == k - 1 { errkm1 } else { errk };
        (
            self.ck * enorm <= 1.0,
            knew,
            err_knew,
            [errkm2, errkm1, errk],
        )
    }

    fn complete_step(&mut self, knew: usize, _err_knew: f64, errs: [f64; 3]) {
        let [_, errkm1, errk] = errs;
        let k = self.k;
        self.stats.steps += 1;
        let kdiff = k as isize - self.kused as isize;
        self.alike = if kdiff == 0 && (self.h / self.hused - 1.0).abs() <= NEARLY_CONSTANT {
            self.alike + 1
        } else {
            1
        };
        self.kused = k;
        self.hused = self.h;
        if knew == k.saturating_sub(1) && knew != k || k == self.opts.max_order {
            self.phase = 1;
        }
        if self.phase == 0 {
            if self.stats.steps > 1 {
                self.k += 1;
                let mut hnew = 2.0 * self.h;
                if hnew.abs() > self.opts.hmax {
                    hnew = self.opts.hmax * hnew.signum();
                }
                self.h = hnew;
            }
        } else {
            #[derive(PartialEq)]
            enum Action {
                Lower,
                Maintain,
                Raise,
            }
            let terk = (k as f64 + 1.0) * errk;
            let terkm1 = k as f64 * errkm1;
            let mut action = None;
            if knew + 1 == k {
                action = Some(Action::Lower);
            } else if k == self.opts.max_order || k + 1 >= self.steps_at_one_size() || kdiff == 1 {
                action = Some(Action::Maintain);
            }
            let mut errkp1 = 0.0;
            let action = action.unwrap_or_else(|| {
                let mut delta = std::mem::take(&mut self.work);
                for ((d, a), b) in delta.iter_mut().zip(&self.ee).zip(&self.phi[k + 1]) {
                    *d = a - b;
                }
                errkp1 = self.err_norm(&delta) / (k as f64 + 2.0);
                self.work = delta;
                let terkp1 = (k as f64 + 2.0) * errkp1;
                if k == 1 {
                    if terkp1 >= 0.5 * terk {
                        Action::Maintain
                    } else {
                        Action::Raise
                    }
                } else if terkm1 <= terk.min(terkp1) {
                    Action::Lower
                } else if terkp1 >= terk {
                    Action::Maintain
                } else {
                    Action::Raise
                }
            });
            let err_knew = match action {
                Action::Raise => {
                    self.k += 1;
                    errkp1
                }
                Action::Lower => {
                    self.k -= 1;
                    errkm1
                }
                Action::Maintain => errk,
            };
            let tmp = (2.0 * err_knew + 1e-4).powf(-1.0 / (self.k as f64 + 1.0));
            let eta = if tmp >= 2.0 {
                let mut e = tmp.min(2.0);
                if (e * self.h).abs() > self.opts.hmax {
                    e = self.opts.hmax / self.h.abs();
                }
                e
            } else if tmp <= 1.0 {
                tmp.clamp(0.5, 0.9)
            } else {
                1.0
            };
            self.h *= eta;
        }
        // Save ee for a possible order increase, then update the history.
        let ku = self.kused;
        if ku < self.opts.max_order {
            self.phi[ku + 1].copy_from_slice(&self.ee);
        }
        for (p, e) in self.phi[ku].iter_mut().zip(&self.ee) {
            *p += e;
        }
        for j in (0..ku).rev() {
            let (lo, hi) = self.phi.split_at_mut(j + 1);
            for (p, q) in lo[j].iter_mut().zip(&hi[0]) {
                *p += q;
            }
        }
    }
}

/// The error test's three weighted RMS norms in one pass over the
/// unknowns: of the error estimate e, of e + φ_k and of e + φ_k + φ_{k−1}
/// (the estimates at orders k, k − 1 and k − 2, before their σ), each
/// summed in the order [`wrms`] sums it, so that each is [`wrms`]'s to
/// the bit.
fn error_norms(
    e: &[f64],
    (phi_k, phi_km1): (&[f64], &[f64]),
    w: &[f64],
    mask: Option<&[bool]>,
) -> [f64; 3] {
    let n = e.len();
    let (phi_k, phi_km1, w) = (&phi_k[..n], &phi_km1[..n], &w[..n]);
    let mut s = [0.0; 3];
    for i in 0..n {
        if mask.is_some_and(|m| !m[i]) {
            continue;
        }
        let d1 = phi_k[i] + e[i];
        let d2 = d1 + phi_km1[i];
        s[0] += (e[i] * w[i]).powi(2);
        s[1] += (d1 * w[i]).powi(2);
        s[2] += (d2 * w[i]).powi(2);
    }
    let n = n.max(1) as f64;
    s.map(|s| (s / n).sqrt())
}

/// The sums over the differences φ₁..φ_k of the predictor and of the
/// interpolating polynomial, in one pass over the unknowns: y_i = φ₀,i +
/// Σ_j a_j·φ_j,i (if `Y`) and y'_i = 0 + Σ_j b_j·φ_j,i (if `YP`), j
/// ascending. That is the arithmetic, in the same order, of one pass per
/// difference, with each unknown's sums kept in registers across the
/// differences instead of stored and loaded k times.
fn sums<const Y: bool, const YP: bool>(
    phi: &[Vec<f64>],
    k: usize,
    coefficients: (&[f64], &[f64]),
    y: &mut [f64],
    yp: &mut [f64],
) {
    let run = match k.min(MAXORD) {
        0 => sums_of::<0, Y, YP>,
        1 => sums_of::<1, Y, YP>,
        2 => sums_of::<2, Y, YP>,
        3 => sums_of::<3, Y, YP>,
        4 => sums_of::<4, Y, YP>,
        _ => sums_of::<MAXORD, Y, YP>,
    };
    run(phi, coefficients, y, yp);
}

/// [`sums`] over `K` differences.
fn sums_of<const K: usize, const Y: bool, const YP: bool>(
    phi: &[Vec<f64>],
    (a, b): (&[f64], &[f64]),
    y: &mut [f64],
    yp: &mut [f64],
) {
    let n = phi[0].len();
    let base = &phi[0][..n];
    let p: [&[f64]; K] = std::array::from_fn(|j| &phi[j + 1][..n]);
    let (a, b) = (&a[1..=K], &b[1..=K]);
    let y = if Y { &mut y[..n] } else { &mut [][..] };
    let yp = if YP { &mut yp[..n] } else { &mut [][..] };
    for i in 0..n {
        if Y {
            let mut s = base[i];
            for j in 0..K {
                s += a[j] * p[j][i];
            }
            y[i] = s;
        }
        if YP {
            let mut s = 0.0;
            for j in 0..K {
                s += b[j] * p[j][i];
            }
            yp[i] = s;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{MAXORD, TermScale, error_norms, sums};
    use crate::dae::wrms;

    #[test]
    fn an_algebraic_unknown_is_scaled_by_its_equations_largest_term() {
        // row 0: f + k·x − A·p = 0 (a force balance: 2 mN between 700 N
        // terms); row 1: 2·f − g = 0 with g = 10 (terms 4 mN and 10)
        let entries = vec![(0, 0, 0), (1, 0, 1), (2, 0, 2), (3, 1, 0), (4, 1, 3)];
        let differential = [false, true, true, false];
        let mut ts = TermScale::of(entries.clone(), &differential);
        let jvals = [1.0, 1e5, -1e-4, 2.0, -1.0];
        let y = [2e-3, 7e-3, 7e6, 10.0];
        ts.refresh(&jvals, &y);
        // f: least of 700/1 (row 0) and 10/2 (row 1); g: 10/1; states: none
        assert_eq!(ts.scale, vec![5.0, 0.0, 0.0, 10.0]);
        let mut ts = TermScale::of(entries[..3].to_vec(), &differential);
        ts.refresh(&jvals, &y);
        assert_eq!(ts.scale, vec![700.0, 0.0, 0.0, 0.0]);
    }

    #[test]
    fn the_fused_sums_are_one_pass_per_difference_to_the_bit() {
        // values of many magnitudes and signs, a negative zero among them,
        // so that any other order of the additions rounds differently
        let n = 7;
        let value = |j: usize, i: usize| {
            let x = ((j * 31 + i * 17) % 23) as f64 - 11.0;
            if x == 0.0 {
                -0.0
            } else {
                x * 10f64.powi((i * j) as i32 % 9 - 4) / 3.0
            }
        };
        let phi: Vec<Vec<f64>> = (0..=MAXORD + 1)
            .map(|j| (0..n).map(|i| value(j, i)).collect())
            .collect();
        let a: Vec<f64> = (0..=MAXORD).map(|j| 0.7f64.powi(j as i32) - 0.1).collect();
        let b: Vec<f64> = (0..=MAXORD).map(|j| 1.0 / (j as f64 + 0.3)).collect();
        for k in 0..=MAXORD {
            let (mut y, mut yp) = (phi[0].clone(), vec![0.0; n]);
            for j in 1..=k {
                for i in 0..n {
                    y[i] += a[j] * phi[j][i];
                    yp[i] += b[j] * phi[j][i];
                }
            }
            let (mut fy, mut fyp) = (vec![f64::NAN; n], vec![f64::NAN; n]);
            sums::<true, true>(&phi, k, (&a, &b), &mut fy, &mut fyp);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&fy), bits(&y), "y at order {k}");
            assert_eq!(bits(&fyp), bits(&yp), "y' at order {k}");
            let mut only_y = vec![f64::NAN; n];
            sums::<true, false>(&phi, k, (&a, &b), &mut only_y, &mut []);
            assert_eq!(bits(&only_y), bits(&y), "y alone at order {k}");
            let mut only_yp = vec![f64::NAN; n];
            sums::<false, true>(&phi, k, (&a, &b), &mut [], &mut only_yp);
            assert_eq!(bits(&only_yp), bits(&yp), "y' alone at order {k}");
        }
    }

    #[test]
    fn the_error_tests_norms_in_one_pass_are_those_of_each_vector() {
        // differences that nearly cancel, so that any other grouping of
        // the additions rounds differently
        let n: usize = 9;
        let e: Vec<f64> = (0..n).map(|i| (i as f64 + 1.0) * 3e-17).collect();
        let pk: Vec<f64> = (0..n).map(|i| (i as f64 + 1.0) / 3.0).collect();
        let pkm1: Vec<f64> = (0..n).map(|i| 1e-16 - (i as f64 + 1.0) / 3.0).collect();
        let w: Vec<f64> = (0..n).map(|i| 10f64.powi(i as i32 % 4 + 2)).collect();
        let d1: Vec<f64> = pk.iter().zip(&e).map(|(p, e)| p + e).collect();
        let d2: Vec<f64> = d1.iter().zip(&pkm1).map(|(d, p)| d + p).collect();
        let mask: Vec<bool> = (0..n).map(|i| i % 3 != 1).collect();
        for m in [None, Some(&mask[..])] {
            let got = error_norms(&e, (&pk, &pkm1), &w, m);
            let want = [wrms(&e, &w, m), wrms(&d1, &w, m), wrms(&d2, &w, m)];
            assert_eq!(got.map(f64::to_bits), want.map(f64::to_bits), "mask {m:?}");
        }
    }
}
