//! Consistent initial conditions (IDA's `IDACalcIC`) and start from steady state.
//!
//! [`InitMode::Derivatives`] keeps the differential unknowns at their given
//! values and solves F(t0, y, y') = 0 for the algebraic unknowns and the
//! derivatives of the differential ones (IDA_YA_YDP_INIT), by Newton with an
//! Armijo line search on the iteration matrix with cj = 1/h_ic.
//! [`InitMode::SteadyState`] solves F(t0, y, 0) = 0 for every unknown (the
//! Solver Configuration block's "Start simulation from steady state"); when
//! plain Newton fails it falls back to pseudo-transient continuation
//! (implicit Euler steps of growing size until y' vanishes).

use super::bdf::Ida;
use super::{DaeSystem, SolveError};

/// What the initial-condition calculation solves for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InitMode {
    /// Algebraic unknowns and derivatives of the differential ones.
    Derivatives,
    /// Every unknown, with y' = 0.
    SteadyState,
}

const EPICCON: f64 = 0.01 * 0.33;

/// Matrices and iterations a matrix of the initialisation's Newton: more
/// matrices than IDA's 4, since a far start (a quadratic loss from q ≈ 0)
/// needs full Newton.
const NEWTON: (usize, usize) = (20, 10);

/// The steady Newton tried after each step of the pseudo-transient
/// continuation: IDA's 4 matrices. Until the continuation nears the steady
/// state the trials fail, and each of 20 matrices cost a 1000-segment
/// line's start 0.2 s.
const TRIAL: (usize, usize) = (4, 10);

/// The least relative decrease of the Newton step's norm over one matrix
/// of the initialisation's Newton below which that matrix counts as
/// stalled ([`Ida::ic_newton`] gives up after two in a row, and no
/// shorter h_ic is tried after such a stall). Measured: the
/// restart of the single-acting cylinder demo at its pulse's edges, whose
/// plain Newton cannot meet the 2-Position Valve Actuator's equation (the
/// semi-smooth pass then does, in eight iterations), moved the norm by
/// 1e-8 … 1e-10 a matrix over fifteen matrices, at each of five lengths
/// of h_ic: 47 % of the demo's instructions. The slowest progress seen
/// that still converges (a Pressure-Compensated Flow Control Valve started
/// cold at full pressure) moves it by 6e-5 a matrix at the least.
const STALL: f64 = 1e-8;

impl<S: DaeSystem> Ida<S> {
    /// Makes (y0, y'0) consistent; `tout1` is the first output time (sizes h_ic).
    pub fn calc_ic(&mut self, mode: InitMode, tout1: f64) -> Result<(), SolveError> {
        let mut y = self.phi[0].clone();
        let mut yp = self.phi[1].clone();
        match mode {
            InitMode::Derivatives => {
                let (y0, yp0) = (y.clone(), yp.clone());
                if let Err(e) = self.ic_two_passes(&mut y, &mut yp, tout1) {
                    // without states that solve was over every unknown
                    // already, and IDA's Y_INIT below would repeat it
                    if !self.has_states() {
                        return Err(e);
                    }
                    // A differential unknown may be fixed by a constraint (a flow
                    // source through a fluid inertia, a velocity source on a mass:
                    // index 2): its start value cannot be kept. Solve for every
                    // unknown with y' held (IDA's Y_INIT), then for the derivatives.
                    y.copy_from_slice(&y0);
                    yp.copy_from_slice(&yp0);
                    self.set_weights(&y)?;
                    self.ic_newton(&mut y, &mut yp, 0.0, &vec![true; self.n], NEWTON)?;
                    self.ic_two_passes(&mut y, &mut yp, tout1)?;
                }
                let alg: Vec<bool> = self.differential.iter().map(|d| !d).collect();
                self.meet_constraint_tolerance(&mut y, &mut yp, &alg)?;
                self.algebraic_slopes(&y, &mut yp, tout1)?;
            }
            InitMode::SteadyState => {
                yp.iter_mut().for_each(|v| *v = 0.0);
                self.set_weights(&y)?;
                if self
                    .ic_newton(&mut y, &mut yp, 0.0, &vec![true; self.n], (NEWTON.0, 40))
                    .is_err()
                {
                    // the continuation starts from the given values, not
                    // from where the failed Newton stopped (a long line's
                    // last chamber held at the gas law's edge, −p_atm)
                    y.copy_from_slice(&self.phi[0]);
                    yp.iter_mut().for_each(|v| *v = 0.0);
                    self.pseudo_transient(&mut y, &mut yp)?;
                }
                self.meet_constraint_tolerance(&mut y, &mut yp, &vec![true; self.n])?;
            }
        }
        self.reinit(self.tn, &y, &yp)
    }

    fn ic_two_passes(
        &mut self,
        y: &mut [f64],
        yp: &mut [f64],
        tout1: f64,
    ) -> Result<(), SolveError> {
        for _pass in 0..2 {
            self.set_weights(y)?;
            self.ic_derivatives_robust(y, yp, tout1)?;
        }
        Ok(())
    }

    /// Derivatives of the algebraic unknowns, which F = 0 fixes only through
    /// time. Along the solution dF/dt = F_t + F_y·y' + F_y'·y'' = 0; with
    /// the states' y' known, the unknowns are the algebraic y' and the
    /// states' y'', whose columns are those of the exact initialisation
    /// matrix (∂F/∂y for algebraic unknowns, ∂F/∂y' for states). The known
    /// part, F_t + F_y·y' over the states, is the residual's change over a
    /// small δ with the states advanced along their derivatives: a
    /// difference of residuals, so the consistent state's own residual
    /// cancels from it (differencing two solves instead, each as
    /// consistent as its tolerance, left that noise over δ in the slopes:
    /// 5 % on the hard stop demo's forces after each contact, whose first
    /// steps then failed their error test linearly in h). Without the
    /// slopes the first step's predictor misses every time-driven
    /// algebraic unknown by h·y', and the error test cannot pass.
    fn algebraic_slopes(
        &mut self,
        y: &[f64],
        yp: &mut [f64],
        tout1: f64,
    ) -> Result<(), SolveError> {
        // without the constraint tolerance the state is only as consistent
        // as IDA's test on the Newton step: the slopes stay zero, as IDA
        // leaves them
        if self.differential.iter().all(|d| *d) || !self.opts.constraint_tol.is_finite() {
            return Ok(());
        }
        let t0 = self.tn;
        let delta = 1e-7
            * (tout1 - t0)
                .abs()
                .max(1e-3 * (t0.abs() + 1.0) * f64::EPSILON.sqrt());
        let alg: Vec<bool> = self.differential.iter().map(|d| !d).collect();
        let (mut dy, dyp) = self.jacobian_pair(y, yp);
        // the algebraic unknowns are solved as y: their columns are ∂F/∂y
        if self.factor_exact(&alg, &mut dy, &dyp).is_err() {
            return Ok(()); // keep zero slopes: the step-size control still copes
        }
        let y1: Vec<f64> = y
            .iter()
            .zip(yp.iter())
            .zip(&self.differential)
            .map(|((a, b), d)| if *d { a + delta * b } else { *a })
            .collect();
        let mut g = vec![0.0; self.n];
        self.tn = t0 + delta;
        let evaluated = self.eval_res(&y1, yp, &mut g);
        self.tn = t0;
        evaluated?;
        // at t0 after t0 + δ: the residual there may have moved a
        // continuous switch, and this restores the modes of t0
        let mut r0 = vec![0.0; self.n];
        self.eval_res(y, yp, &mut r0)?;
        for (gi, ri) in g.iter_mut().zip(&r0) {
            *gi = (ri - *gi) / delta;
        }
        if self.lin.solve(&mut g).is_err() {
            return Ok(());
        }
        for i in 0..self.n {
            if !self.differential[i] {
                yp[i] = g[i];
            }
        }
        Ok(())
    }

    /// `ic_derivatives`, restarted from a nudged guess when the iteration
    /// matrix is singular at the start values: a quadratic loss p ∝ q·|q|
    /// has ∂p/∂q = 0 at q = 0, the usual start value of a flow. The algebraic
    /// unknowns (guesses only) move by their tolerance scale, then by ten and
    /// a hundred times that; the law itself stays exact.
    fn ic_derivatives_robust(
        &mut self,
        y: &mut [f64],
        yp: &mut [f64],
        tout1: f64,
    ) -> Result<(), SolveError> {
        let (y0, yp0) = (y.to_vec(), yp.to_vec());
        let mut scale = 1.0;
        loop {
            match self.ic_derivatives(y, yp, tout1) {
                Err(SolveError::Singular { .. }) if scale < 1e3 => {
                    for i in 0..self.n {
                        y[i] = y0[i];
                        yp[i] = yp0[i];
                        if !self.differential[i] {
                            y[i] += scale / self.ewt[i];
                        }
                    }
                    scale *= 10.0;
                }
                other => return other,
            }
        }
    }

    fn ic_derivatives(
        &mut self,
        y: &mut [f64],
        yp: &mut [f64],
        tout1: f64,
    ) -> Result<(), SolveError> {
        let mut hic = 0.001 * (tout1 - self.tn).abs();
        let ypn = self.norm(yp);
        if ypn > 0.5 / hic {
            hic = 0.5 / ypn;
        }
        if hic == 0.0 {
            hic = 1e-6;
        }
        let alg: Vec<bool> = self.differential.iter().map(|d| !d).collect();
        let (y0, yp0) = (y.to_vec(), yp.to_vec());
        let mut last = None;
        // with `exact_ic_jacobian`, the exact matrix first (IDA's fails
        // when h_ic is long against the circuit, and shrinking h_ic tenfold
        // at a time cost tens of Jacobians on a long interval, then gave
        // up with the derivatives unsolved); then IDA's matrix, h_ic ten
        // times shorter after each failure
        self.ic_exact = self.opts.exact_ic_jacobian;
        // h_ic enters the equations only through the derivatives of the
        // states: without states every length is the same solve (the
        // Graetz bridge's restart at 4 s repeated one failing Newton over
        // fourteen matrices at each of five lengths, 71 matrices in all)
        let lengths = if self.has_states() { 5 } else { 1 };
        let mut attempts = 0;
        // whether IDA's matrix stalled, the exact one tried after it
        let mut ida_stalled = false;
        while attempts < lengths {
            let solved = self.ic_newton(y, yp, 1.0 / hic, &alg, NEWTON);
            match solved {
                Ok(()) => {
                    self.ic_exact = false;
                    return Ok(());
                }
                Err(e) => {
                    last = Some(e);
                    y.copy_from_slice(&y0);
                    yp.copy_from_slice(&yp0);
                    // the exact matrix failed: IDA's at this length, unless
                    // that already stalled here
                    if std::mem::take(&mut self.ic_exact) {
                        if ida_stalled {
                            break;
                        }
                        continue;
                    }
                    // a stall on IDA's matrix is the law, not the length:
                    // the modes must follow the iterate (the semi-smooth
                    // pass), and a shorter h_ic stalls again (the
                    // single-acting cylinder's restarts at its pulse
                    // edges, five times). Or it is a length long against
                    // a time constant of the circuit, where IDA's matrix
                    // is wrong and the exact one is not: that is tried
                    // once before giving up (a hard stop of 1e9 N/m, its
                    // contact's k/d = 6.7e6 /s against cj = 5e5 /s,
                    // stalled at a contact, and the run stopped there),
                    // unless it came first; without states the two
                    // matrices are one
                    if self.ic_stalled {
                        if self.opts.exact_ic_jacobian || lengths == 1 {
                            break;
                        }
                        ida_stalled = true;
                        self.ic_exact = true;
                        continue;
                    }
                    hic *= 0.1;
                    attempts += 1;
                }
            }
        }
        Err(last.unwrap_or_else(|| SolveError::Initialization("no convergence".into())))
    }

    /// Newton with line search. `solve_y[i]`: unknown i is y_i (else y'_i,
    /// updated with cj·δ); at most `matrices` matrices of `maxit_per_jac`
    /// iterations each.
    fn ic_newton(
        &mut self,
        y: &mut [f64],
        yp: &mut [f64],
        cj: f64,
        solve_y: &[bool],
        (matrices, maxit_per_jac): (usize, usize),
    ) -> Result<(), SolveError> {
        let n = self.n;
        let all_diff = solve_y.iter().all(|s| !s) && cj > 0.0;
        let mut r = vec![0.0; n];
        self.eval_res(y, yp, &mut r)?;
        let r_start = max_abs(&r);
        let mut stalled = 0;
        self.ic_stalled = false;
        for _jac in 0..matrices {
            // the exact matrix is singular where a differential unknown is
            // held by an algebraic equation in this mode (a rigid chamber's
            // wall deformation, dd = 0): IDA's then
            let exact = self.ic_exact
                && cj > 0.0
                && !solve_y.iter().all(|s| *s)
                && self.setup_exact_ic_matrix(y, yp, cj, solve_y).is_ok();
            if !exact {
                self.setup_matrix(y, yp, cj)?;
            }
            self.eval_res(y, yp, &mut r)?;
            self.lin
                .solve(&mut r)
                .map_err(|_| SolveError::Singular { t: self.tn })?;
            let mut delta = r.clone();
            let mut fnorm = self.ic_norm(&delta, cj, all_diff);
            // the norm at this matrix and after its last iteration (a
            // mode that followed the iterate counts as progress)
            let (round_start, mut round_end) = (fnorm, fnorm);
            // IDA (ida_ic.c, IDANewtonIC): a start point whose Newton step is
            // within the tolerance is accepted as it is
            if fnorm <= EPICCON {
                return Ok(());
            }
            for _it in 0..maxit_per_jac {
                self.stats.newton_iters += 1;
                // line search on f = ½‖J⁻¹F‖², the step first shortened to
                // keep the solved-for y within the constraints (IDA: 0.99 of
                // the way to the nearest bound)
                let f0 = 0.5 * fnorm * fnorm;
                let ratio = self.constrained_ratio(y, &delta, solve_y);
                let step_norm = fnorm * ratio;
                // a step of no finite size (a coefficient of 1e300 in the
                // matrix) cannot be shortened to a better point
                if !step_norm.is_finite() {
                    return Err(SolveError::Initialization(self.residual_message(y, yp)));
                }
                if step_norm <= f64::EPSILON.powf(2.0 / 3.0) {
                    return Err(SolveError::Initialization(
                        "the constraints leave no room for the Newton step".into(),
                    ));
                }
                delta.iter_mut().for_each(|d| *d *= ratio);
                let mut lambda = 1.0;
                let (ys, yps) = (y.to_vec(), yp.to_vec());
                let minlam = f64::EPSILON.powf(2.0 / 3.0) / step_norm.max(1e-300);
                loop {
                    for i in 0..n {
                        if solve_y[i] {
                            y[i] = ys[i] - lambda * delta[i];
                        } else {
                            yp[i] = yps[i] - lambda * cj * delta[i];
                        }
                    }
                    let ok = self.eval_res(y, yp, &mut r).is_ok() && self.lin.solve(&mut r).is_ok();
                    let fnew = if ok {
                        0.5 * self.ic_norm(&r, cj, all_diff).powi(2)
                    } else {
                        f64::INFINITY
                    };
                    if fnew <= f0 - 2e-4 * ratio * lambda * f0 || fnew < 0.5 * EPICCON * EPICCON {
                        break;
                    }
                    lambda *= 0.5;
                    if lambda < minlam {
                        y.copy_from_slice(&ys);
                        yp.copy_from_slice(&yps);
                        if self.residual_negligible(y, yp, r_start) {
                            return Ok(());
                        }
                        return Err(SolveError::Initialization(self.residual_message(y, yp)));
                    }
                }
                // piecewise laws: the modes follow the iterate (semi-smooth
                // Newton), so a valve whose opening depends on the pressure it
                // sets finds its region instead of flipping between solves
                if self.sys.refresh_modes(self.tn, y, yp) {
                    round_end = 0.0;
                    break;
                }
                let newnorm = self.ic_norm(&r, cj, all_diff);
                delta.copy_from_slice(&r);
                if newnorm <= EPICCON {
                    return Ok(());
                }
                round_end = newnorm;
                if newnorm > 0.9 * fnorm {
                    break; // slow: a fresh matrix
                }
                fnorm = newnorm;
            }
            // a fresh matrix that moves the norm by less than STALL twice
            // in a row: the line search only finds steps too short to move
            // the point, where the next matrix is the same one (a law whose
            // mode the iterate should leave: semi-smooth Newton's case)
            stalled = if round_end > (1.0 - STALL) * round_start {
                stalled + 1
            } else {
                0
            };
            if stalled == 2 {
                self.ic_stalled = true;
                break;
            }
        }
        if self.residual_negligible(y, yp, r_start) {
            return Ok(());
        }
        Err(SolveError::Initialization(self.residual_message(y, yp)))
    }

    /// The exact Jacobian of the initialisation's Newton in its unknowns
    /// (y_i where `solve_y[i]`, else y'_i/cj): dF/dy on the first columns,
    /// cj·dF/dy' on the others, from two evaluations. IDA's matrix
    /// dF/dy + cj·dF/dy' also carries dF/dy on the columns of held
    /// unknowns, which is small beside cj·dF/dy' only while h_ic = 1/cj
    /// is short against the circuit's time constants; exact, the Newton
    /// converges whatever h_ic (a 1e11 s interval as a 1 s one).
    fn setup_exact_ic_matrix(
        &mut self,
        y: &[f64],
        yp: &[f64],
        cj: f64,
        solve_y: &[bool],
    ) -> Result<(), SolveError> {
        let pattern = self.sys.pattern();
        let mut dy = vec![0.0; pattern.len()];
        self.stats.jacobian_evals += 1;
        self.sys.jacobian(self.tn, y, yp, 0.0, &mut dy);
        self.sys.jacobian(self.tn, y, yp, cj, &mut self.jvals);
        // an equation of held unknowns only, with no derivative (a rigid
        // chamber's wall deformation dd = 0, in a law that has der(dd)
        // elsewhere) would be an empty row: it keeps IDA's entries
        let mut free_row = vec![false; self.n];
        for (k, &(i, j)) in pattern.iter().enumerate() {
            free_row[i] |= self.jvals[k] != dy[k] || (solve_y[j] && dy[k] != 0.0);
        }
        for (k, &(i, j)) in pattern.iter().enumerate() {
            if solve_y[j] {
                self.jvals[k] = dy[k];
            } else if free_row[i] {
                self.jvals[k] -= dy[k];
            }
        }
        self.lin
            .factor(&self.jvals)
            .map_err(|_| SolveError::Singular { t: self.tn })
    }

    /// The fraction of the Newton step `delta` that keeps every solved-for
    /// y within its constraint: 1 if the full step does, else 0.99 of the
    /// way to the nearest bound (IDA's IDALineSrch).
    fn constrained_ratio(&self, y: &[f64], delta: &[f64], solve_y: &[bool]) -> f64 {
        let Some(c) = &self.opts.constraints else {
            return 1.0;
        };
        let quotient = (0..self.n)
            .filter(|&i| solve_y[i] && delta[i] != 0.0 && super::violates(c[i], y[i] - delta[i]))
            .map(|i| y[i] / delta[i])
            .fold(f64::INFINITY, f64::min);
        if quotient.is_finite() {
            0.99 * quotient
        } else {
            1.0
        }
    }

    /// IDA stops the initial-condition Newton iteration on the size of the
    /// correction; Simscape also asks every equation's residual to meet the
    /// Constraint Residual Tolerance. Equation i passes when
    /// |F_i| ≤ tol · s_i, where s_i = Σ_j |∂F_i/∂y_j|·max(|y_j|, 1/w_j) +
    /// |∂F_i/∂y'_j|·|y'_j| is the linearised size of its terms (w the error
    /// weights) and, without automatic function scaling, s_i ≥ 1 in SI units.
    /// Full Newton iterations on the unknowns of the solve that came before
    /// (`solve_y[i]`: y_i, else y'_i) continue until every equation passes.
    fn meet_constraint_tolerance(
        &mut self,
        y: &mut [f64],
        yp: &mut [f64],
        solve_y: &[bool],
    ) -> Result<(), SolveError> {
        let tol = self.opts.constraint_tol;
        let pattern = self.sys.pattern();
        let mut r = vec![0.0; self.n];
        let mut worst = (0, 0.0);
        for _ in 0..8 {
            self.eval_res(y, yp, &mut r)?;
            let (mut dy, dyp) = self.jacobian_pair(y, yp);
            let floor = if self.opts.function_scaling {
                f64::MIN_POSITIVE
            } else {
                1.0
            };
            let mut size = vec![floor; self.n];
            for (k, &(i, j)) in pattern.iter().enumerate() {
                let ypart = (dyp[k] - dy[k]).abs() * yp[j].abs();
                size[i] += dy[k].abs() * y[j].abs().max(1.0 / self.ewt[j]) + ypart;
            }
            worst = (0, 0.0);
            for i in 0..self.n {
                let rel = r[i].abs() / (tol * size[i]);
                if rel > worst.1 {
                    worst = (i, rel);
                }
            }
            if worst.1 <= 1.0 {
                return Ok(());
            }
            let as_y = self.factor_exact(solve_y, &mut dy, &dyp)?;
            self.lin
                .solve(&mut r)
                .map_err(|_| SolveError::Singular { t: self.tn })?;
            for i in 0..self.n {
                if as_y[i] {
                    y[i] -= r[i];
                } else {
                    yp[i] -= r[i];
                }
            }
        }
        Err(SolveError::Initialization(format!(
            "the residual of {} stays {:.1e} times the Constraint Residual Tolerance {tol:e}",
            self.sys.equation_name(worst.0),
            worst.1
        )))
    }

    /// ∂F/∂y and ∂F/∂y + ∂F/∂y' at (y, y'), in pattern order.
    fn jacobian_pair(&mut self, y: &[f64], yp: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let nnz = self.sys.pattern().len();
        let (mut dy, mut dyp) = (vec![0.0; nnz], vec![0.0; nnz]);
        self.sys.jacobian(self.tn, y, yp, 0.0, &mut dy);
        self.sys.jacobian(self.tn, y, yp, 1.0, &mut dyp);
        (dy, dyp)
    }

    /// Factorises the exact Newton matrix from [`Ida::jacobian_pair`]'s
    /// `dy` and `dyp` (`dy` is overwritten): ∂F/∂y for the columns solved as
    /// y (`solve_y`), ∂F/∂y' else; a derivative that drops out here (a rigid
    /// wall's deformation) leaves its unknown to be solved as y. Returns
    /// which columns are solved as y.
    fn factor_exact(
        &mut self,
        solve_y: &[bool],
        dy: &mut [f64],
        dyp: &[f64],
    ) -> Result<Vec<bool>, SolveError> {
        let pattern = self.sys.pattern();
        let mut as_y = solve_y.to_vec();
        let mut has_yp = vec![false; self.n];
        for (k, &(_, j)) in pattern.iter().enumerate() {
            has_yp[j] |= dyp[k] != dy[k];
        }
        for j in 0..self.n {
            as_y[j] |= !has_yp[j];
        }
        for (k, &(_, j)) in pattern.iter().enumerate() {
            if !as_y[j] {
                dy[k] = dyp[k] - dy[k];
            }
        }
        self.stats.jacobian_evals += 1;
        self.lin
            .factor(dy)
            .map_err(|_| SolveError::Singular { t: self.tn })?;
        Ok(as_y)
    }

    /// The Newton correction can stall at round-off while the residual is
    /// already negligible: in a badly conditioned iteration matrix (an
    /// ideal source imposing a state, as an ideal velocity source driving a
    /// mass) the weighted correction stays large. Accept then when the
    /// residual is at most 1e-8 of what it was at the start (or below 1e-12).
    fn residual_negligible(&mut self, y: &[f64], yp: &[f64], r_start: f64) -> bool {
        let mut r = vec![0.0; self.n];
        self.eval_res(y, yp, &mut r).is_ok() && max_abs(&r) <= (1e-8 * r_start).max(1e-12)
    }

    fn ic_norm(&self, v: &[f64], cj: f64, all_diff: bool) -> f64 {
        let n = self.norm(v);
        if all_diff { n * cj.abs().max(1.0) } else { n }
    }

    fn eval_res(&mut self, y: &[f64], yp: &[f64], r: &mut [f64]) -> Result<(), SolveError> {
        self.stats.residual_evals += 1;
        // at the start (and in a recovery's re-initialisation) the
        // continuous switches follow every iterate of the line search, never
        // frozen (an iterate of a cut step would freeze a switch on a side
        // the solution is not on)
        if self.stats.steps == 0 || self.ic_follow {
            self.sys.begin_correction();
        }
        if let Err(e) = self.sys.residual(self.tn, y, yp, r) {
            return Err(SolveError::Initialization(format!(
                "the residual cannot be evaluated at the initial values: {}",
                e.0
            )));
        }
        for (r, s) in r.iter_mut().zip(&self.ic_shift) {
            *r -= s;
        }
        match super::first_not_finite(r) {
            Some(i) => Err(SolveError::Initialization(format!(
                "{} is {} at the initial values (a NaN or infinite input, a division by \
                 zero, a logarithm or root of a negative number)",
                self.sys.equation_name(i),
                r[i]
            ))),
            None => Ok(()),
        }
    }

    fn residual_message(&mut self, y: &[f64], yp: &[f64]) -> String {
        let mut r = vec![0.0; self.n];
        if self.sys.residual(self.tn, y, yp, &mut r).is_err() {
            return "the residual cannot be evaluated".into();
        }
        let (i, v) = r
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .map(|(i, v)| (i, *v))
            .unwrap_or((0, 0.0));
        format!(
            "largest remaining residual {v:e} in {}",
            self.sys.equation_name(i)
        )
    }

    /// Pseudo-transient continuation towards the steady state: implicit
    /// Euler steps of growing size τ, each followed by a trial of the
    /// steady Newton from its end. Each step's Newton is measured in the
    /// error weights of its own iterate (the weights of a start at rest,
    /// 1/atol, asked a 1 MPa pressure for 1e-12 Pa, below its round-off),
    /// and a trial that fails leaves the step's end as it was.
    fn pseudo_transient(&mut self, y: &mut [f64], yp: &mut [f64]) -> Result<(), SolveError> {
        let n = self.n;
        let mut tau = 1e-6;
        let solve_y = vec![true; n];
        for _ in 0..200 {
            let yold = y.to_vec();
            // implicit Euler: F(y, (y - yold)/tau) = 0, unknown y
            let cj = 1.0 / tau;
            let mut ok = false;
            for _ in 0..10 {
                let mut r = vec![0.0; n];
                for i in 0..n {
                    yp[i] = (y[i] - yold[i]) * cj;
                }
                if self.eval_res(y, yp, &mut r).is_err() {
                    break;
                }
                self.setup_matrix(y, yp, cj)?;
                if self.lin.solve(&mut r).is_err() {
                    break;
                }
                for i in 0..n {
                    if solve_y[i] {
                        y[i] -= r[i];
                    }
                }
                self.set_weights(y)?;
                if self.norm(&r) < 1e-6 {
                    ok = true;
                    break;
                }
            }
            if !ok {
                y.copy_from_slice(&yold);
                tau *= 0.25;
                continue;
            }
            yp.iter_mut().for_each(|v| *v = 0.0);
            let reached = y.to_vec();
            if self.ic_newton(y, yp, 0.0, &solve_y, TRIAL).is_ok() {
                return Ok(());
            }
            y.copy_from_slice(&reached);
            tau *= 4.0;
        }
        Err(SolveError::Initialization(
            "no steady state found (Newton and pseudo-transient continuation both failed)".into(),
        ))
    }
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}
