//! The implicit DAE solver: F(t, y, y') = 0 of index 1, in the manner of SUNDIALS IDA.
//!
//! In: a [`DaeSystem`] (residual, sparse iteration matrix dF/dy + cj·dF/dy',
//! root functions, which unknowns are differential). Out: the solution at the
//! requested times, the located roots and IDA-like [`Stats`]. The solver never
//! panics on a failing model: every failure is a [`SolveError`] returned with
//! what was computed up to it.
//!
//! Modules: [`linalg`] (dense and sparse LU behind one interface), `bdf`
//! (the variable-order variable-step fixed-leading-coefficient BDF),
//! `newton` (the modified Newton corrector; full Newton for a system
//! without states and as a last resort), `init` (consistent initial
//! conditions), `roots` (zero-crossing location, Illinois method).

mod bdf;
mod init;
pub mod linalg;
mod newton;
mod roots;
mod targets;

pub(crate) use bdf::MAXORD;
pub use bdf::{Ida, StepOutcome};
pub use init::InitMode;
pub(crate) use roots::root_time_tolerance;

/// A residual evaluation that could not be completed (a variable left its domain).
///
/// The solver treats it as recoverable: it shrinks the step and tries again.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("residual evaluation failed: {0}")]
pub struct ResidualError(pub String);

/// A system F(t, y, y') = 0.
pub trait DaeSystem {
    /// Number of unknowns (and equations).
    fn len(&self) -> usize;
    /// True for a system with no unknowns.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Evaluates the residual into `r`.
    fn residual(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), ResidualError>;
    /// The structural non-zeros (row, column) of dF/dy + cj·dF/dy', fixed for the run.
    fn pattern(&self) -> Vec<(usize, usize)>;
    /// Fills the values of dF/dy + cj·dF/dy' in the order of [`DaeSystem::pattern`].
    fn jacobian(&mut self, t: f64, y: &[f64], yp: &[f64], cj: f64, values: &mut [f64]);
    /// For each unknown, whether its derivative appears (differential) or not (algebraic).
    fn differential(&self) -> Vec<bool>;
    /// Number of root functions.
    fn n_roots(&self) -> usize {
        0
    }
    /// Evaluates the root functions into `g`. A continuous switch's function
    /// (which is no event) is given as a constant that never crosses zero.
    fn roots(&mut self, _t: f64, _y: &[f64], _yp: &[f64], _g: &mut [f64]) {}
    /// The unknowns that [`DaeSystem::roots`] reads, if it reads only some
    /// (`None`: any). Root functions are evaluated on the interpolated
    /// solution after every step; only these unknowns are interpolated.
    fn root_support(&self) -> Option<Vec<usize>> {
        None
    }
    /// A new correction (Newton solve) begins: continuous switches may flip again.
    fn begin_correction(&mut self) {}
    /// At a step's converged end: sets the modes of the continuous switches
    /// (laws that agree on their switching surface, declared `no_event`)
    /// from the signs of their functions; whether any changed, in which case
    /// the step is corrected again with the new modes.
    fn settle_continuous(&mut self, _t: f64, _y: &[f64], _yp: &[f64]) -> bool {
        false
    }
    /// Whether the last [`DaeSystem::verify_residual`] left every continuous
    /// switch settled: each mode the side its function's sign gives at the
    /// point evaluated, so that [`DaeSystem::settle_continuous`] there would
    /// change none (false when that is not known).
    fn verified_settled(&self) -> bool {
        false
    }
    /// The equations [`DaeSystem::verify_residual`] evaluates; `None`: all.
    fn verified_rows(&self) -> Option<Vec<bool>> {
        None
    }
    /// The residual of the equations [`DaeSystem::verified_rows`] names
    /// into their rows of `r`, the other rows left as they are: what
    /// [`Options::verify_algebraic`] checks an accepted correction by.
    fn verify_residual(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), ResidualError> {
        self.residual(t, y, yp, r)
    }
    /// During initialisation: re-evaluates the modes at the iterate; whether any changed.
    fn refresh_modes(&mut self, _t: f64, _y: &[f64], _yp: &[f64]) -> bool {
        false
    }
    /// Whether the mode held for relation `k` contradicts the sign of its
    /// function `g` (a relation that sat at zero and moved off it to the
    /// other side: the root finder then reports an event where it left zero).
    fn mode_contradicts(&self, _k: usize, _g: f64) -> bool {
        false
    }
    /// A readable name of unknown `i`, for messages.
    fn unknown_name(&self, i: usize) -> String {
        format!("unknown {i}")
    }
    /// A readable name of equation `i`, for error messages.
    fn equation_name(&self, i: usize) -> String {
        format!("equation {i}")
    }
}

/// Tolerances and limits of a run.
#[derive(Clone, Debug)]
pub struct Options {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance, one for all unknowns or one per unknown.
    pub atol: Vec<f64>,
    /// Largest step allowed (infinite by default).
    pub hmax: f64,
    /// Maximum BDF order (1 to 5).
    pub max_order: usize,
    /// How the local error test measures the unknowns.
    pub error_test: ErrorTest,
    /// How the first step after the start or a restart is sized.
    pub first_step: FirstStep,
    /// When the order may rise.
    pub order_rise: OrderRise,
    /// Steps after which the iteration matrix is formed afresh, whatever
    /// the corrector says (CVODE's `MSBP`; [`MATRIX_STEPS`] for circuits).
    /// `None` (the default) is IDA's rule: a matrix lives while cj stays
    /// within its band and the corrector converges.
    pub matrix_age: Option<usize>,
    /// The initialisation's Newton (YA_YDP_INIT) first tries its exact
    /// Jacobian, dF/dy' on the columns of the differential unknowns, then
    /// IDA's matrix dF/dy + dF/dy'/h_ic (h_ic = 1e-3 of the first output
    /// interval, shrunk tenfold after each failure). IDA's matrix is right
    /// only while h_ic is short against the system's time constants: on a
    /// long interval it fails (the start of a 1e11 s run cost 104
    /// Jacobians on 7 unknowns and left dp/dt = 0).
    pub exact_ic_jacobian: bool,
    /// Maximum number of steps per call to the integrator.
    pub max_steps: usize,
    /// Relative tolerance on the residual of every equation once the initial
    /// conditions are consistent (Solver Configuration's Constraint Residual
    /// Tolerance); see [`Ida::calc_ic`](bdf::Ida::calc_ic).
    pub constraint_tol: f64,
    /// Measure each equation's residual relative to its own size, not to at
    /// least 1 in SI units (Solver Configuration's automatic function scaling).
    pub function_scaling: bool,
    /// Linear solver choice.
    pub linear_solver: linalg::Choice,
    /// Whether a correction the modified Newton accepts is checked against
    /// the derivative-free equations at the corrected point, and iterated
    /// on a fresh matrix there when one misses (`newton.rs`, the verify
    /// step). False is IDA's corrector, which the IDA anchors pin; circuits
    /// set it. The corrector's test measures corrections, not residuals,
    /// and a matrix formed where a law is steep takes a residual where it
    /// is flat for a small correction: the Graetz bridge with a 10 cm³
    /// chamber at its valve's inlet accepted a 33 ms step whose Pressure
    /// Compensator's equation was off by 150 % of its flow, and stopped
    /// 26 ms later (openings of 1e-6 to 5e-6 m at rtol 1e-3 and 1e-4: five
    /// of six runs). It costs an evaluation of the equations
    /// [`DaeSystem::verified_rows`] names a step.
    pub verify_algebraic: bool,
    /// Inequality constraints per unknown, in IDA's codes: 0 none, 1 y ≥ 0,
    /// −1 y ≤ 0, 2 y > 0, −2 y < 0 (IDASetConstraints). A corrected step
    /// that violates them by less than the Newton tolerance is projected
    /// onto them; one that violates them by more is retried with a smaller
    /// step; the initialisation's Newton steps are shortened to stay inside.
    pub constraints: Option<Vec<f64>>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            rtol: 1e-4,
            atol: vec![1e-6],
            hmax: f64::INFINITY,
            max_order: 5,
            error_test: ErrorTest::All,
            first_step: FirstStep::Ida,
            order_rise: OrderRise::Ida,
            matrix_age: None,
            exact_ic_jacobian: false,
            max_steps: 500_000,
            constraint_tol: 1e-9,
            function_scaling: false,
            linear_solver: linalg::Choice::Auto,
            verify_algebraic: false,
            constraints: None,
        }
    }
}

/// How the local error test measures the unknowns (error weights
/// 1/(rtol·|y| + atol), IDA's, unless said otherwise).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ErrorTest {
    /// Every unknown, against its own size (IDA's default).
    #[default]
    All,
    /// The differential unknowns only (IDA's `suppressalg`).
    Differential,
    /// Every unknown, an algebraic one against the size of the equations
    /// that determine it: its weight is 1/(rtol·max(|y|, s) + atol), with
    /// s, over the derivative-free equations it is in, the least ratio of
    /// the equation's largest term to the unknown's coefficient there
    /// (refreshed with the iteration matrix). An unknown that is the small
    /// difference of large terms (a spool's 2 mN inertial force between
    /// 700 N of pressure and spring forces) cannot be more accurate than
    /// those terms, which the tolerance on the states makes about
    /// rtol·700 N; measured against its own size it fails steps whose
    /// states are accurate (the Flapper-Nozzle demo: 10,731 error-test
    /// failures in 10,994 steps, 287 steps with this test at the same
    /// accuracy). An unknown as large as its terms keeps IDA's weight.
    EquationScaled,
}

/// How the first step after the start or a restart is sized.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FirstStep {
    /// IDA's: h = 0.001·|tout − t|, cut to 0.5/‖y'‖ (weighted RMS norm),
    /// then doubled every step while the order rises. The rule is of first
    /// order: it keeps y' · h within the tolerance, though backward Euler
    /// follows a linear change exactly. Where one unknown changes fast
    /// against its own size (a contact force rising at 5e5 N/s from 8 N
    /// with atol 1e-8), it starts a step of 1e-11 s that takes 17 doublings
    /// to reach the 2 µs the error test allows.
    #[default]
    Ida,
    /// IDA's first step, then searched: while the first step passes its
    /// error test with room to spare, it is taken again with h grown by
    /// the ratio its order-1 error estimate asks for, (4·err)^(−1/2) (a
    /// quarter of the test's bound), at most [`FIRST_STEP_GROWTH`] a try
    /// and [`FIRST_STEP_TRIES`] tries; a try that fails its corrector or
    /// its error test goes back to the last step that passed, and tries
    /// count as no failures. Backward Euler's error estimate,
    /// h·(y'(t+h) − y'(t)), is of second order in h, so the step is sized
    /// by y'' as CVODE's first-step estimate sizes it, at the cost of one
    /// corrector solve a try; then IDA's start-up doubling goes on.
    Searched,
}

/// When the BDF order may rise after an accepted step. Either way it rises
/// only where the estimate of the local error at order k + 1 is the
/// smaller (IDA's test, terk+1 < terk); what differs is which steps may
/// make that estimate, from the difference of the last two steps' error
/// estimates (the (k + 2)-th difference).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum OrderRise {
    /// IDA's: after k + 1 steps at one step size and order. After an
    /// error-test failure the accepted step is never of the size of the
    /// one before, so a run whose growth of h fails at every other step
    /// stays at order 1 (the Flapper-Nozzle circuit at rtol 1e-6: 5,503
    /// steps, 4,866 of them followed by a doubling that failed).
    #[default]
    Ida,
    /// After k + 1 steps at one order whose sizes are each within
    /// [`NEARLY_CONSTANT`] of the one before (steps of one size among
    /// them). The difference of error estimates over steps of ratio r
    /// carries a part (r^(k+1) − 1) of the estimate itself, which tends
    /// to make the order k + 1 look worse, not better, so at steps within
    /// 10 % the rise stays about as cautious as IDA's; and every step
    /// still passes its own error test at the order it is taken at.
    NearlyConstant,
}

/// The most a step's size may differ from the one before, as a fraction,
/// for [`OrderRise::NearlyConstant`] to count both as one size.
pub const NEARLY_CONSTANT: f64 = 0.1;

/// The age limit of circuits' iteration matrices, in steps
/// ([`Options::matrix_age`]; CVODE's `MSBP`). IDA keeps a matrix while cj
/// stays within its band and the corrector converges; on the 2-way valve
/// loop a matrix formed at an earlier state kept converging each step at
/// a rate of 0.1 while, at order 1, the predictor's extrapolation of the
/// algebraic flows through the 1 cm² rod-line orifice fed back what the
/// one iteration left: the flows alternated sign by twice their weight,
/// 480,000 steps of 2.2e-8 s in a row (a fresh matrix there ends it at
/// once).
pub const MATRIX_STEPS: usize = 20;

/// Most tries of [`FirstStep::Searched`] beyond IDA's first step.
pub const FIRST_STEP_TRIES: usize = 4;

/// Largest growth of h in one try of [`FirstStep::Searched`].
pub const FIRST_STEP_GROWTH: f64 = 1e4;

/// Work counters, named as IDA names them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Stats {
    /// Steps taken (nst).
    pub steps: usize,
    /// Residual evaluations by the corrector and initialisation (nre).
    pub residual_evals: usize,
    /// Jacobian evaluations (nje; one per linear-solver setup).
    pub jacobian_evals: usize,
    /// Newton iterations (nni).
    pub newton_iters: usize,
    /// Newton convergence failures, including those recovered by a fresh Jacobian (nnf).
    pub newton_fails: usize,
    /// Steps failed because the corrector did not converge (ncfn).
    pub step_newton_fails: usize,
    /// Error-test failures (netf).
    pub error_test_fails: usize,
    /// Root-function evaluations (nge).
    pub root_evals: usize,
    /// Located roots (events).
    pub roots: usize,
    /// Events followed by a consistent re-initialisation and a BDF restart
    /// at order 1; the other roots switched without one (their residual
    /// stayed continuous: see `network::simulate`).
    pub restarts: usize,
}

/// Why a run stopped early.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// The error test failed too often in one step, or the step became too small.
    #[error("error test failed repeatedly at t = {t:e} s with h = {h:e} s{}", detail.as_ref().map(|d| format!("; {d}")).unwrap_or_default())]
    ErrorTest {
        /// Time reached.
        t: f64,
        /// Last step size tried.
        h: f64,
        /// The unknown with the largest local error, if known.
        detail: Option<String>,
    },
    /// The corrector failed to converge too often in one step.
    #[error("newton iteration failed to converge at t = {t:e} s with h = {h:e} s{}", detail.as_ref().map(|d| format!("; {d}")).unwrap_or_default())]
    Convergence {
        /// Time reached.
        t: f64,
        /// Last step size tried.
        h: f64,
        /// The equation with the largest residual, if known.
        detail: Option<String>,
    },
    /// The iteration matrix is singular.
    #[error("iteration matrix is singular at t = {t:e} s")]
    Singular {
        /// Time reached.
        t: f64,
    },
    /// Consistent initial conditions could not be found.
    #[error("could not find consistent initial conditions: {0}")]
    Initialization(String),
    /// Too many steps.
    #[error("maximum number of steps ({0}) reached at t = {1:e} s")]
    TooManySteps(usize, f64),
    /// The inputs are unusable (bad tolerances, wrong sizes, ...).
    #[error("invalid solver input: {0}")]
    Input(String),
}

/// Whether `y` breaks the constraint of IDA code `c`.
pub(crate) fn violates(c: f64, y: f64) -> bool {
    match c as i32 {
        2 => y <= 0.0,
        1 => y < 0.0,
        -1 => y > 0.0,
        -2 => y >= 0.0,
        _ => false,
    }
}

/// Whether every entry of `x` is finite, in one pass without an early exit
/// (which vectorises: a residual or a solution is checked after every
/// evaluation, and is almost always finite).
pub(crate) fn all_finite(x: &[f64]) -> bool {
    x.iter().fold(true, |ok, v| ok & v.is_finite())
}

/// The first entry of `x` that is not finite, if any.
pub(crate) fn first_not_finite(x: &[f64]) -> Option<usize> {
    if all_finite(x) {
        None
    } else {
        x.iter().position(|v| !v.is_finite())
    }
}

/// Weighted root-mean-square norm with weights `w`, optionally masked.
pub(crate) fn wrms(v: &[f64], w: &[f64], mask: Option<&[bool]>) -> f64 {
    let n = v.len().max(1) as f64;
    let s: f64 = match mask {
        Some(m) => v
            .iter()
            .zip(w)
            .zip(m)
            .filter(|(_, keep)| **keep)
            .map(|((a, b), _)| (a * b).powi(2))
            .sum(),
        None => v.iter().zip(w).map(|(a, b)| (a * b).powi(2)).sum(),
    };
    (s / n).sqrt()
}
