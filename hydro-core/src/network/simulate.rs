//! Running a network: consistent start, integration, events, output.
//!
//! The driver: set the modes from the start values, find consistent initial
//! conditions (or the steady state, per the Solver Configuration block),
//! iterate modes until they agree with the state (event iteration), then
//! step. Source discontinuities are hit exactly as stop times and followed
//! by a restart. A located zero crossing switches the mode of its relation;
//! then one of two things happens:
//! - **a continuous switch** (the residual with the new modes equals the
//!   residual with the old ones at the root, to [`CONTINUOUS_SWITCH`] of the
//!   error tolerance, and no event action changed a discrete value): the
//!   integrator goes on from the root with its history
//!   ([`Ida::resume_at`]), no re-initialisation. The orifice law at its
//!   critical pressure, the tube regimes, ramps, saturations, dead zones
//!   and valve openings switch this way: the state is consistent for both
//!   laws at the root, so nothing is lost, and the error test guards the
//!   kink the next steps see. If the first step after it fails, the switch
//!   is restarted after all.
//! - **a discontinuous one** (a contact force with damping, an event action,
//!   a root at a stop time): re-initialise consistently and restart the BDF
//!   at order 1 ([`Stats::restarts`](crate::dae::Stats::restarts) counts them).

use crate::dae::linalg::Choice;
use crate::dae::root_time_tolerance;
use crate::dae::{
    DaeSystem, ErrorTest, FirstStep, Ida, InitMode, MATRIX_STEPS, Options, OrderRise, SolveError,
    Stats, StepOutcome,
};
use crate::fluid::P_ATM;
use crate::results::Results;

use super::Network;

/// Options of a simulation run.
#[derive(Clone, Debug)]
pub struct SimOptions {
    /// Start time \[s\].
    pub t0: f64,
    /// Stop time \[s\].
    pub t1: f64,
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// Largest step \[s\].
    pub max_step: f64,
    /// Output interval \[s\] (the stop time is an output too, whether or
    /// not the interval divides the run); `None` records every step.
    pub output_step: Option<f64>,
    /// Most events allowed within one `chatter_window` before the run is stopped as chattering.
    pub chatter_events: usize,
    /// Window for chattering detection \[s\].
    pub chatter_window: f64,
    /// Linear solver of the Newton iteration (the sparse LU by default).
    pub linear_solver: Choice,
    /// Most steps a run may take before it stops with an error.
    pub max_steps: usize,
    /// How the local error test measures the unknowns:
    /// [`ErrorTest::EquationScaled`] by default (an algebraic unknown
    /// against the size of the equations that determine it);
    /// [`ErrorTest::All`] is IDA's own test.
    pub error_test: ErrorTest,
    /// How the first step after the start or a restart is sized:
    /// [`FirstStep::Searched`] by default (grown by its own error
    /// estimate); [`FirstStep::Ida`] is IDA's own rule.
    pub first_step: FirstStep,
    /// When the order may rise: [`OrderRise::NearlyConstant`] by default
    /// (after k + 1 steps within 10 % of one size); [`OrderRise::Ida`] is
    /// IDA's own rule (k + 1 steps at one size).
    pub order_rise: OrderRise,
    /// Steps after which the iteration matrix is formed afresh
    /// ([`Options::matrix_age`]): [`MATRIX_STEPS`] by default, CVODE's
    /// rule; `None` is IDA's own (a matrix kept while it serves).
    pub matrix_age: Option<usize>,
    /// Highest order of the BDF formulas, 1 to 5 (5 by default, as IDA's
    /// `maxord` and ode15s's `MaxOrder`). Orders 1 and 2 are A-stable: no
    /// lightly damped mode is amplified by the method at any step, at the
    /// cost of more steps where the solution is smooth. Orders 3 and 4
    /// amplify such a mode over a wider band of h·ω than order 5 does (an
    /// undamped one: from h·ω ≈ 0.05 and 0.13, against 0.72), so a cap of 3
    /// or 4 is no safer than 5: a segmented line of 400 segments without
    /// trapped air (its tubes laminar) came out 67-130 % off with it, and
    /// 8e-4 off with 2 (docs/solver-experiments.md, "Long lines").
    pub max_order: usize,
}

impl Default for SimOptions {
    fn default() -> Self {
        SimOptions {
            t0: 0.0,
            t1: 1.0,
            rtol: 1e-4,
            atol: 1e-6,
            max_step: f64::INFINITY,
            output_step: None,
            chatter_events: 100,
            chatter_window: 1e-9,
            linear_solver: Choice::Auto,
            max_steps: 500_000,
            error_test: ErrorTest::EquationScaled,
            first_step: FirstStep::Searched,
            order_rise: OrderRise::NearlyConstant,
            matrix_age: Some(MATRIX_STEPS),
            max_order: MAX_ORDER,
        }
    }
}

/// The highest order of the BDF formulas, and [`SimOptions::max_order`]'s default.
pub const MAX_ORDER: usize = crate::dae::MAXORD;

/// Most output points a run records when `output_step` is given.
pub const MAX_OUTPUTS: f64 = 1e8;

impl SimOptions {
    /// Checks the options before a run; the error names the option.
    pub fn validate(&self) -> Result<(), String> {
        let finite = [
            ("t0", self.t0),
            ("t1", self.t1),
            ("rtol", self.rtol),
            ("atol", self.atol),
        ];
        if let Some((name, v)) = finite.iter().find(|(_, v)| !v.is_finite()) {
            return Err(format!("`{name}` must be a finite number, not {v}"));
        }
        if self.t1 <= self.t0 {
            return Err(format!(
                "`t1` ({:e} s) must be after `t0` ({:e} s)",
                self.t1, self.t0
            ));
        }
        if self.rtol < 0.0 || self.atol < 0.0 || self.rtol == 0.0 && self.atol == 0.0 {
            return Err(format!(
                "`rtol` ({:e}) and `atol` ({:e}) must be non-negative, not both zero",
                self.rtol, self.atol
            ));
        }
        if self.max_step.is_nan() || self.max_step <= 0.0 {
            return Err(format!(
                "`max_step` must be positive (infinite for no limit), not {:e}",
                self.max_step
            ));
        }
        if let Some(dt) = self.output_step {
            if !dt.is_finite() || dt <= 0.0 {
                return Err(format!(
                    "`output_step` must be a positive number of seconds, not {dt:e}"
                ));
            }
            let points = (self.t1 - self.t0) / dt;
            if points > MAX_OUTPUTS {
                return Err(format!(
                    "`output_step` {dt:e} s over {:e} s would record {points:.1e} points; at most \
                     {MAX_OUTPUTS:.0e}",
                    self.t1 - self.t0
                ));
            }
        }
        if !(1..=MAX_ORDER).contains(&self.max_order) {
            return Err(format!(
                "`max_order` must be 1 to {MAX_ORDER}, not {}",
                self.max_order
            ));
        }
        if self.max_steps == 0 {
            return Err("`max_steps` must be at least 1".into());
        }
        if self.chatter_events == 0 || !self.chatter_window.is_finite() || self.chatter_window < 0.0
        {
            return Err(format!(
                "`chatter_events` ({}) must be at least 1 and `chatter_window` ({:e} s) finite and \
                 non-negative",
                self.chatter_events, self.chatter_window
            ));
        }
        Ok(())
    }
}

/// A run that stopped before its end: what was computed, and why.
#[derive(thiserror::Error)]
#[error("simulation stopped at t = {t:e} s: {reason}")]
pub struct SimError {
    /// Time reached.
    pub t: f64,
    /// The reason.
    pub reason: String,
    /// The results up to the failure.
    pub partial: Box<Results>,
}

impl std::fmt::Debug for SimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "SimError {{ t: {:e}, reason: {:?}, partial: {} points }}",
            self.t,
            self.reason,
            self.partial.time.len()
        )
    }
}

/// Simulates `net` over `[t0, t1]`.
pub fn simulate(net: Network, opts: &SimOptions) -> Result<Results, SimError> {
    simulate_observed(net, opts, &mut |_| {})
}

/// [`simulate`], calling `progress` with the time reached after every
/// step (a progress bar's feed).
pub fn simulate_observed(
    net: Network,
    opts: &SimOptions,
    progress: &mut dyn FnMut(f64),
) -> Result<Results, SimError> {
    let mut results = Results::new(&net);
    // a run that stops returns what it computed, with the solver's counters
    let fail = |mut results: Results, stats: Stats, t: f64, reason: String| {
        results.stats = stats;
        SimError {
            t,
            reason,
            partial: Box::new(results),
        }
    };
    if let Err(e) = opts.validate() {
        let reason = format!("bad option: {e}");
        return Err(fail(results, Stats::default(), opts.t0, reason));
    }
    if net.names().is_empty() {
        let reason = "the circuit has no unknowns: nothing to simulate".into();
        return Err(fail(results, Stats::default(), opts.t0, reason));
    }
    let steady = net.settings().steady_state;
    let y0 = net.start();
    let n = y0.len();
    let yp0 = vec![0.0; n];
    let solver_opts = Options {
        rtol: opts.rtol,
        atol: vec![opts.atol],
        hmax: opts.max_step,
        constraint_tol: net.settings().constraint_tolerance,
        function_scaling: net.settings().function_scaling,
        linear_solver: opts.linear_solver,
        error_test: opts.error_test,
        first_step: opts.first_step,
        order_rise: opts.order_rise,
        matrix_age: opts.matrix_age,
        max_steps: opts.max_steps,
        max_order: opts.max_order,
        exact_ic_jacobian: true,
        verify_algebraic: true,
        ..Options::default()
    };
    // a circuit whose index could not be reduced is refused: its results
    // would not be trustworthy
    if let Some(note) = net.index_diagnostic() {
        return Err(fail(results, Stats::default(), opts.t0, note));
    }
    let mut net = net;
    net.set_modes(opts.t0, &y0, &yp0);
    let mut ida = match Ida::new(net, opts.t0, &y0, &yp0, solver_opts) {
        Ok(i) => i,
        Err(e) => return Err(fail(results, Stats::default(), opts.t0, e.to_string())),
    };
    let first_out = opts
        .output_step
        .unwrap_or((opts.t1 - opts.t0) * 1e-3)
        .min(opts.t1 - opts.t0);
    let mode = if steady {
        InitMode::SteadyState
    } else {
        InitMode::Derivatives
    };
    // a start that finds no consistent state from the start values, then
    // by continuation from them, reports why the first search failed
    if let Err(e) = initialize(&mut ida, mode, opts.t0 + first_out)
        && initialize_by_continuation(&mut ida, mode, opts.t0 + first_out, &y0, &yp0).is_err()
    {
        return Err(fail(results, ida.stats, opts.t0, describe(&mut ida, e)));
    }
    if !steady {
        match hold_start_values(&mut ida, &y0, opts, opts.t0 + first_out) {
            Ok(w) => results.warnings.extend(w),
            Err(e) => return Err(fail(results, ida.stats, opts.t0, e.to_string())),
        }
    }
    let mut y = vec![0.0; n];
    let mut yp = vec![0.0; n];
    ida.solution_at(opts.t0, &mut y, &mut yp);
    // blocks act on their inputs from the start: every event action runs
    // once at t0, for the branch whose relation holds there (an actuator
    // started extended with no signal retracts, as the manual's demo says)
    let not_yet: Vec<bool> = ida.system().modes().iter().map(|m| !m).collect();
    if ida
        .system_mut()
        .run_event_actions(opts.t0, &y, &yp, &not_yet)
    {
        let settled = ida
            .reinit(opts.t0, &y, &yp)
            .and_then(|()| initialize(&mut ida, mode, opts.t0 + first_out));
        if let Err(e) = settled {
            return Err(fail(results, ida.stats, opts.t0, e.to_string()));
        }
        ida.solution_at(opts.t0, &mut y, &mut yp);
    }
    // restarts keep IDA's initialisation matrix: their h_ic is 1e-3 of the
    // output step, short against the circuit, and there a re-solve to full
    // convergence moved the algebraic unknowns back across a relation the
    // event held (a 2-way valve circuit then chattered: 4,089 restarts
    // instead of none)
    ida.opts.exact_ic_jacobian = false;
    results.push(opts.t0, &y);
    let mut stops = ida.system().time_events(opts.t0, opts.t1);
    stops.push(opts.t1);
    // the next output time, t0 + k·dt, and k (a product, not a running
    // sum: 800 sums of 0.005 s ended a 4 s run at 3.999999999999937 s)
    let mut next_out = opts.output_step.map(|dt| opts.t0 + dt);
    let mut out_k: u32 = 1;
    let mut recent_events: Vec<f64> = Vec::new();
    let mut crossings = Crossings::default();
    // the switch a step goes on from without restart, until that step succeeds
    let mut resumed: Option<Switch> = None;
    // the last restart at a located event until its first step is kept, and
    // how often that step was cut (`crossed_back_at_once`)
    let mut restarted: Option<(Switch, u32)> = None;
    // the last point a failed step was recovered from by a restart
    let mut recovered_at: Option<f64> = None;
    // points passed over since the last step that converged
    let mut passed_over = 0;
    // a stop time counts as reached within this distance (round-off of the step sum)
    let reach = 1e-12 * (opts.t1 - opts.t0).abs().max(opts.t1.abs());
    for stop in stops {
        while ida.time() < stop - reach {
            progress(ida.time());
            let outcome = match ida.step(opts.t1, Some(stop)) {
                Ok(o) => {
                    resumed = None;
                    passed_over = 0;
                    o
                }
                // the first step after a switch without restart failed (a
                // mode the state leaves at once, a branch undefined past
                // its surface): restart at the switch instead
                Err(_) if resumed.is_some() => {
                    let Some(Switch { t, y, yp, dirs }) = resumed.take() else {
                        unreachable!("checked by the guard")
                    };
                    if let Err(e) = restart_at_event(&mut ida, t, &y, &yp, &dirs, first_out) {
                        return Err(fail(results, ida.stats, t, describe(&mut ida, e)));
                    }
                    continue;
                }
                // the corrector or the error test gave up: once per point
                // reached, settle the state there by a consistent
                // re-initialisation (its Newton iterates to convergence
                // with a fresh matrix, where the corrector has four
                // iterations) and go on from there
                Err(SolveError::Convergence { .. } | SolveError::ErrorTest { .. })
                    if recovered_at != Some(ida.time()) =>
                {
                    let t = ida.time();
                    recovered_at = Some(t);
                    ida.solution_at(t, &mut y, &mut yp);
                    let (yy, yyp) = (y.clone(), yp.clone());
                    ida.stats.restarts += 1;
                    // its switches never frozen: the failed step's last
                    // point may hold one on the side it should leave (the
                    // power unit's relief valve, its pump node 12 kPa off
                    // on the closed side, settled 27 kPa off with the
                    // freezing of event restarts)
                    ida.ic_follow = true;
                    let recovered = restart(&mut ida, t, &yy, &yyp, t + first_out);
                    ida.ic_follow = false;
                    if let Err(e) = recovered {
                        return Err(fail(results, ida.stats, t, describe(&mut ida, e)));
                    }
                    continue;
                }
                // and again from the settled state: no step from this
                // point converges (a bridge of check valves whose flows all
                // reverse at once, between nodes without capacity). Where
                // the states move by less than their tolerance over a short
                // span, the run goes on from a consistent state that much
                // later, the states carried there by the solution's
                // polynomial (not past a pole, where they run away)
                Err(e @ (SolveError::Convergence { .. } | SolveError::ErrorTest { .. }))
                    if passed_over < PASS_OVER_LIMIT =>
                {
                    let t = ida.time();
                    let Some((later, yy, yyp)) = pass_over_point(&mut ida, stop, first_out) else {
                        return Err(fail(results, ida.stats, t, describe(&mut ida, e)));
                    };
                    ida.stats.restarts += 1;
                    ida.ic_follow = true;
                    let settled = pass_over_settle(&mut ida, later, &yy, &yyp, first_out);
                    ida.ic_follow = false;
                    // the consistent state there must not run away either
                    // (past a pole, a flow of 1e12 m³/s into a chamber)
                    if settled.is_err() || !states_still(&mut ida, later - t) {
                        return Err(fail(results, ida.stats, t, describe(&mut ida, e)));
                    }
                    passed_over += 1;
                    recovered_at = Some(later);
                    results.warnings.push(format!(
                        "at t = {t:e} s no step converged from the consistent state; the run \
                         went on from the consistent state at {later:e} s"
                    ));
                    continue;
                }
                Err(e) => return Err(fail(results, ida.stats, ida.time(), describe(&mut ida, e))),
            };
            if let Some((event, cuts)) = restarted.take() {
                ida.opts.hmax = opts.max_step;
                if cuts < FIRST_STEP_CUTS && crossed_back_at_once(&event, &outcome, ida.time()) {
                    // the restart's first step again, a tenth as long; the
                    // crossing it found is no event
                    ida.stats.roots -= 1;
                    ida.opts.hmax = (ida.time() - event.t) / 10.0;
                    if let Err(e) = restart_at_event(
                        &mut ida,
                        event.t,
                        &event.y,
                        &event.yp,
                        &event.dirs,
                        first_out,
                    ) {
                        return Err(fail(results, ida.stats, event.t, describe(&mut ida, e)));
                    }
                    restarted = Some((event, cuts + 1));
                    continue;
                }
            }
            let t_now = match &outcome {
                StepOutcome::Step(t) => *t,
                StepOutcome::Root(t, _) => *t,
            };
            // outputs up to t_now
            match &mut next_out {
                Some(to) => {
                    let dt = opts.output_step.unwrap_or(1.0);
                    while *to <= t_now * (1.0 + 1e-12) && *to <= opts.t1 * (1.0 + 1e-12) {
                        ida.solution_y_at(*to, &mut y);
                        results.push(*to, &y);
                        out_k += 1;
                        *to = opts.t0 + f64::from(out_k) * dt;
                    }
                }
                None => {
                    ida.solution_y_at(t_now, &mut y);
                    results.push(t_now, &y);
                }
            }
            if let StepOutcome::Root(t, dirs) = outcome {
                recent_events.retain(|e| t - e <= opts.chatter_window);
                recent_events.push(t);
                if recent_events.len() > opts.chatter_events {
                    let net = ida.system();
                    let crossed: Vec<String> = (0..dirs.len())
                        .filter(|&k| dirs[k] != 0)
                        .map(|k| net.relation_name(k))
                        .collect();
                    return Err(fail(
                        results,
                        ida.stats,
                        t,
                        format!(
                            "chattering: {} events within {:e} s, the last of {}",
                            recent_events.len(),
                            opts.chatter_window,
                            crossed.join(", ")
                        ),
                    ));
                }
                ida.solution_at(t, &mut y, &mut yp);
                let (yy, yyp) = (y.clone(), yp.clone());
                let before = ida.system().modes();
                // a switch at a stop time restarts there anyway: it is held
                // through that restart; elsewhere the residual before the
                // switch is what the one after it is compared with
                let mut r_before = vec![0.0; n];
                ida.system_mut().begin_correction();
                let evaluated = t < stop - reach
                    && ida
                        .system_mut()
                        .residual(t, &yy, &yyp, &mut r_before)
                        .is_ok();
                ida.system_mut().set_modes_at_event(t, &yy, &yyp, &dirs);
                let acted = ida.system_mut().run_event_actions(t, &yy, &yyp, &before);
                let switch = if evaluated && !acted {
                    switch_without_restart(&mut ida, t, &yy, &yyp, (&before, r_before), &dirs)
                } else {
                    Kind::Jump
                };
                let followed = match switch {
                    Kind::Jump => Vec::new(),
                    _ => crossings.record(t, &dirs, opts.chatter_window),
                };
                for &r in &followed {
                    ida.system_mut().follow_instead(r);
                }
                if let Some(&r) = followed.last() {
                    ida.init_roots();
                    results.warnings.push(format!(
                        "at t = {t:e} s {} kept crossing at one instant and is followed \
                         without events from there",
                        ida.system().relation_name(r)
                    ));
                }
                if switch == Kind::Resumed {
                    resumed = Some(Switch {
                        t,
                        y: yy,
                        yp: yyp,
                        dirs,
                    });
                    continue;
                }
                if let Err(e) = restart_at_event(&mut ida, t, &yy, &yyp, &dirs, first_out) {
                    return Err(fail(results, ida.stats, t, describe(&mut ida, e)));
                }
                ida.solution_at(t, &mut y, &mut yp);
                results.push(t, &y);
                let event = Switch {
                    t,
                    y: yy,
                    yp: yyp,
                    dirs,
                };
                restarted = Some((event, 0));
            }
        }
        // restart after a source discontinuity
        if stop < opts.t1 {
            ida.solution_at(stop, &mut y, &mut yp);
            let (yy, yyp) = (y.clone(), yp.clone());
            if let Err(e) = restart(&mut ida, stop, &yy, &yyp, stop + first_out) {
                return Err(fail(results, ida.stats, stop, describe(&mut ida, e)));
            }
            ida.solution_at(stop, &mut y, &mut yp);
            results.push(stop, &y);
        }
    }
    // the stop time is an output whether or not the output step divides
    // the interval (a 5 s run every 3e-5 s ended its results at 4.99998 s)
    if results.time.last().is_some_and(|&t| t < opts.t1 - reach) {
        ida.solution_y_at(opts.t1, &mut y);
        results.push(opts.t1, &y);
    }
    results.stats = ida.stats;
    results
        .warnings
        .extend(pressure_warnings(&results, ida.system()));
    Ok(results)
}

/// Most points in a row that a run passes over (no step from a settled
/// consistent state converged there) before it stops.
const PASS_OVER_LIMIT: usize = 10;

/// Where a run may go on from after no step converged from a settled
/// state: the point [`pass_over_span`] past the solver's time (at most
/// `stop`) and the solution's polynomial there, if the failure lay in the
/// algebraic unknowns alone (`Ida::failure_algebraic`: those the
/// consistent state there solves afresh) and the differential unknowns
/// move by less than their tolerance from here to there (weighted norm at
/// most 1). None else: a flow with a pole fails its error test in the
/// state it fills too, which passing over would carry wrongly.
fn pass_over_point(
    ida: &mut Ida<Network>,
    stop: f64,
    first_out: f64,
) -> Option<(f64, Vec<f64>, Vec<f64>)> {
    if !ida.failure_algebraic {
        return None;
    }
    let t = ida.time();
    let later = (t + pass_over_span(t, first_out)).min(stop);
    let n = ida.system().len();
    let (mut y, mut yp) = (vec![0.0; n], vec![0.0; n]);
    ida.solution_at(t, &mut y, &mut yp);
    let (mut y1, mut yp1) = (vec![0.0; n], vec![0.0; n]);
    ida.solution_at(later, &mut y1, &mut yp1);
    let moved: Vec<f64> = y1.iter().zip(&y).map(|(a, b)| a - b).collect();
    (later > t && ida.norm(&ida.states_of(&moved)) <= 1.0).then_some((later, y1, yp1))
}

/// Settles the consistent state at `later` that a pass-over goes on from
/// (`y`, `yp` there by the solution's polynomial): the start's search, by
/// continuation if it fails (not [`restart`]'s fallback on the state as it
/// is: a pass-over that cannot settle stops); the relations that flipped
/// over the span since the failed point run their event actions, as at a
/// restart.
fn pass_over_settle(
    ida: &mut Ida<Network>,
    later: f64,
    y: &[f64],
    yp: &[f64],
    first_out: f64,
) -> Result<(), SolveError> {
    let (mut y0, mut yp0) = (y.to_vec(), yp.to_vec());
    settle_with_actions(ida, later, y, yp, |ida| {
        // the continuation starts where this round does
        ida.solution_at(later, &mut y0, &mut yp0);
        let tout1 = later + first_out;
        initialize(ida, InitMode::Derivatives, tout1)
            .or_else(|_| initialize_by_continuation(ida, InitMode::Derivatives, tout1, &y0, &yp0))
    })?
}

/// Whether the differential unknowns of the solver's (consistent) state
/// move by less than their tolerance over `span` at their derivatives
/// there (weighted norm of span·y' at most 1).
fn states_still(ida: &mut Ida<Network>, span: f64) -> bool {
    let n = ida.system().len();
    let (mut y, mut yp) = (vec![0.0; n], vec![0.0; n]);
    ida.solution_at(ida.time(), &mut y, &mut yp);
    let moved: Vec<f64> = yp.iter().map(|v| span * v).collect();
    ida.norm(&ida.states_of(&moved)) <= 1.0
}

/// How far past a point where no step converges the run goes on from: a
/// millionth of the first output interval (5 ns for the Graetz bridge's
/// 5 ms outputs, whose failed steps were cut to 1e-12 s and less), at least
/// a thousand roundings of t. The states are carried there by the
/// solution's polynomial, whose error over so short a span (h²·y''/2) is
/// far below any tolerance; the algebraic unknowns are solved afresh.
fn pass_over_span(t: f64, first_out: f64) -> f64 {
    (1e-6 * first_out).max(1e3 * f64::EPSILON * t.abs())
}

/// Crossings of one located relation within the chatter window after
/// which, its switches having all been continuous, it is followed without
/// events ([`Network::follow_instead`]). Both laws agree on the surface, so
/// following it is as accurate as locating it: the error test guards the
/// kink, as for the `no_event` switches. (Seen with a step-size rule
/// tried on the closed-loop actuator: a valve orifice at its critical
/// pressure crossed its regime 100 times in 1e-13 s, each crossing a
/// restart at the start of a step, and the run stopped as chattering.)
const FOLLOW_AFTER: usize = 10;

/// The continuous switches of the located relations, by time, within the
/// chatter window.
#[derive(Default)]
struct Crossings {
    recent: Vec<(f64, usize)>,
}

impl Crossings {
    /// Records the continuous switch of the relations that crossed at `t`
    /// (`dirs`); returns those that crossed [`FOLLOW_AFTER`] times within
    /// `window`, to be followed from now on.
    fn record(&mut self, t: f64, dirs: &[i32], window: f64) -> Vec<usize> {
        self.recent.retain(|(s, _)| t - s <= window);
        let mut follow = Vec::new();
        for r in (0..dirs.len()).filter(|&r| dirs[r] != 0) {
            self.recent.push((t, r));
            if self.recent.iter().filter(|(_, q)| *q == r).count() >= FOLLOW_AFTER {
                self.recent.retain(|(_, q)| *q != r);
                follow.push(r);
            }
        }
        follow
    }
}

/// A switch the integrator went on from without restart: where, the
/// state there, and the relations that crossed.
struct Switch {
    t: f64,
    y: Vec<f64>,
    yp: Vec<f64>,
    dirs: Vec<i32>,
}

/// Most times the first step after a restart at a located event is cut
/// tenfold because a relation that crossed there crossed back at once.
const FIRST_STEP_CUTS: u32 = 6;

/// Whether the first step after the restart at `event`, ending at `t_end`,
/// found a relation that crossed at the event crossing back within the
/// first thousandth of the step. The crossing is located on the step's
/// interpolant, at order 1 a line, which does not bend back: a long first
/// step that carries a root function away and back (a contact leaving at
/// 1.6 mm/s and pushed back at 2.4 m/s², 1.3 ms of flight, in one
/// backward-Euler step of 1.3 ms that the error test passes at rtol 1e-3)
/// puts the return at the step's start, where the restart's own state moves
/// away from it: the hard stop demo then bounced at one instant until it
/// stopped as chattering. A step short enough to follow the flight finds
/// no such root.
fn crossed_back_at_once(event: &Switch, outcome: &StepOutcome, t_end: f64) -> bool {
    let StepOutcome::Root(t, dirs) = outcome else {
        return false;
    };
    let back = event
        .dirs
        .iter()
        .zip(dirs)
        .any(|(before, now)| *before != 0 && *now == -*before);
    back && t_end > event.t && t - event.t <= 1e-3 * (t_end - event.t)
}

/// How far, at most, a switch may move the corrector's solution to go on
/// without a restart: a fraction of the local error tolerance (weighted norm).
const CONTINUOUS_SWITCH: f64 = 1e-3;

/// A switch at a located root whose residual stays continuous: the change
/// of the residual the new modes make on the switching surface moves the
/// solution by less than [`CONTINUOUS_SWITCH`] of the error tolerance.
/// Then the integrator goes on from the root with its history, at order 1
/// ([`Ida::resume_at`]); the laws are those of the new modes from there.
/// Returns what it found; nothing changed but the modes unless
/// [`Kind::Resumed`].
///
/// The root is located to a time tolerance, not on the surface: there the
/// two laws of a continuous switch differ by their slope times the
/// distance, which against a tight absolute tolerance (1e-12 on a dead
/// zone's output, the root 1e-13 s past its surface) looks like a jump.
/// So the change is taken at a second point of the step, [`SECOND_POINT`]
/// before the root, too, and both are extrapolated along the trajectory
/// to where the crossing relation's function is zero: ΔR* = ΔR₁ − (ΔR₂ −
/// ΔR₁)·g₁/(g₂ − g₁). A continuous switch's change vanishes there, a
/// jump's is what it is. (Several relations crossing at once: the change
/// at the root, as is.)
fn switch_without_restart(
    ida: &mut Ida<Network>,
    t: f64,
    y: &[f64],
    yp: &[f64],
    (before, r_before): (&[bool], Vec<f64>),
    dirs: &[i32],
) -> Kind {
    let after = ida.system().modes();
    let Some(mut change) = mode_change(ida, t, y, yp, before, &after, Some(r_before)) else {
        return Kind::Jump;
    };
    let crossed: Vec<usize> = (0..dirs.len()).filter(|&k| dirs[k] != 0).collect();
    let step_start = ida.time() - ida.last_step();
    let ttol = root_time_tolerance(t, ida.last_step());
    let t2 = t - (SECOND_POINT * ttol).min(0.5 * (t - step_start));
    if let ([j], true) = (crossed.as_slice(), t - t2 > 10.0 * ttol) {
        let n = y.len();
        let (mut y2, mut yp2) = (vec![0.0; n], vec![0.0; n]);
        ida.solution_at(t2, &mut y2, &mut yp2);
        let mut g1 = vec![0.0; dirs.len()];
        let mut g2 = g1.clone();
        ida.system_mut().roots(t, y, yp, &mut g1);
        ida.system_mut().roots(t2, &y2, &yp2, &mut g2);
        let change2 = mode_change(ida, t2, &y2, &yp2, before, &after, None);
        if let (Some(change2), true) = (change2, g2[*j] != g1[*j]) {
            let s = g1[*j] / (g2[*j] - g1[*j]);
            for (c1, c2) in change.iter_mut().zip(&change2) {
                *c1 -= (c2 - *c1) * s;
            }
        }
    }
    ida.system_mut().set_mode_values(&after);
    let jump = ida.correction_norm_at(y, yp, &mut change);
    if !jump.is_some_and(|j| j <= CONTINUOUS_SWITCH) {
        Kind::Jump
    } else if ida.resume_at(t) {
        Kind::Resumed
    } else {
        Kind::ContinuousAtStepStart
    }
}

/// How far before a located root, in root-location tolerances, the second
/// evaluation of a switch's change is made (at most half the way back to
/// the step's start): far enough that the root's distance to its surface
/// is a ten-thousandth of it, near enough that the laws are linear there.
const SECOND_POINT: f64 = 1e4;

/// The residual with the modes `after` less the one with `before` at
/// (t, y, y'), the latter given if known; None if either fails. The modes
/// are left as the last evaluation set them (`after` unless `before`
/// failed).
fn mode_change(
    ida: &mut Ida<Network>,
    t: f64,
    y: &[f64],
    yp: &[f64],
    before: &[bool],
    after: &[bool],
    r_before: Option<Vec<f64>>,
) -> Option<Vec<f64>> {
    let net = ida.system_mut();
    let mut evaluate = |modes: &[bool]| {
        let mut r = vec![0.0; y.len()];
        net.set_mode_values(modes);
        net.begin_correction();
        net.residual(t, y, yp, &mut r).ok().map(|()| r)
    };
    let mut change = match r_before {
        Some(r) => r,
        None => evaluate(before)?,
    };
    let r_after = evaluate(after)?;
    for (c, a) in change.iter_mut().zip(&r_after) {
        *c = a - *c;
    }
    Some(change)
}

/// What a located switch is, seen at its root.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    /// The residual stays continuous; the integrator went on with its history.
    Resumed,
    /// The residual stays continuous, but the root is at the start of the
    /// last step (no step to keep): a restart.
    ContinuousAtStepStart,
    /// The residual jumps (or an event action ran): a restart.
    Jump,
}

/// The restart after a located event (modes set, event actions run): the
/// crossing, located on the integrated trajectory, sets the modes of the
/// relations that crossed (`dirs`), and the restart's re-solve (to its
/// tolerance) may not undo them.
fn restart_at_event(
    ida: &mut Ida<Network>,
    t: f64,
    y: &[f64],
    yp: &[f64],
    dirs: &[i32],
    first_out: f64,
) -> Result<(), SolveError> {
    ida.stats.restarts += 1;
    ida.system_mut().held = dirs.iter().map(|d| *d != 0).collect();
    let restarted = restart(ida, t, y, yp, t + first_out);
    ida.system_mut().held.iter_mut().for_each(|h| *h = false);
    restarted
}

/// Restart after an event or a source discontinuity: re-initialise
/// consistently; if that fails (a badly conditioned re-initialisation),
/// restart from the interpolated state and let the first step's corrector
/// settle the algebraic unknowns.
fn restart(
    ida: &mut Ida<Network>,
    t: f64,
    y: &[f64],
    yp: &[f64],
    tout1: f64,
) -> Result<(), SolveError> {
    let settled = settle_with_actions(ida, t, y, yp, |ida| {
        initialize(ida, InitMode::Derivatives, tout1)
    })?;
    if settled.is_err() {
        ida.reinit(t, y, yp)?;
    }
    Ok(())
}

/// Restarts the solver at (`t`, `y`, `yp`) and settles its state there by
/// `settle`, then runs the event actions of the relations that flipped
/// from the current modes while settling (a source's step seen by a
/// `when`), settling again after each round that changed a discrete value,
/// at most 10 rounds. The outer error is the solver's own (a state it
/// refuses); the inner one says why a settling failed, the state left as
/// that search left it.
fn settle_with_actions(
    ida: &mut Ida<Network>,
    t: f64,
    y: &[f64],
    yp: &[f64],
    mut settle: impl FnMut(&mut Ida<Network>) -> Result<(), SolveError>,
) -> Result<Result<(), SolveError>, SolveError> {
    let mut before = ida.system().modes();
    ida.reinit(t, y, yp)?;
    let n = ida.system().len();
    let (mut ys, mut yps) = (vec![0.0; n], vec![0.0; n]);
    for _ in 0..10 {
        if let Err(e) = settle(ida) {
            return Ok(Err(e));
        }
        let now = ida.system().modes();
        ida.solution_at(t, &mut ys, &mut yps);
        if !ida.system_mut().run_event_actions(t, &ys, &yps, &before) {
            break;
        }
        before = now;
        ida.reinit(t, &ys, &yps)?;
    }
    Ok(Ok(()))
}

/// Consistent initialisation with event iteration on the modes.
pub(super) fn initialize(
    ida: &mut Ida<Network>,
    mode: InitMode,
    tout1: f64,
) -> Result<(), SolveError> {
    let n = ida.system().len();
    let (mut y, mut yp) = (vec![0.0; n], vec![0.0; n]);
    let t = ida.time();
    ida.solution_at(t, &mut y, &mut yp);
    let (y0, yp0) = (y.clone(), yp.clone());
    // why the plain event iteration failed, if it did
    let mut plain_failure = None;
    // event iteration; when it cycles (a valve whose opening depends on the
    // pressure it sets), once more with the modes following the Newton iterate
    for semi_smooth in [false, true] {
        ida.system_mut().semi_smooth = semi_smooth;
        ida.reinit(t, &y0, &yp0)?;
        for _ in 0..20 {
            if let Err(e) = ida.calc_ic(mode, tout1) {
                if !semi_smooth {
                    plain_failure = Some(e);
                }
                break;
            }
            ida.solution_at(t, &mut y, &mut yp);
            if !ida.system_mut().update_modes(t, &y, &yp, true) {
                ida.system_mut().semi_smooth = false;
                return Ok(());
            }
        }
    }
    ida.system_mut().semi_smooth = false;
    // one more plain attempt, from the modes the semi-smooth pass left
    // (what the callers go on from); its failure is reported as the first
    // plain attempt's, since those modes may not be the start's (they made
    // a check valve's orifice turbulent at Δp = 0, whose derivative is not
    // a number, and the report a singular matrix)
    ida.reinit(t, &y0, &yp0)?;
    if let Err(e) = ida.calc_ic(mode, tout1) {
        return Err(plain_failure.unwrap_or(e));
    }
    Err(SolveError::Initialization(
        "modes do not settle: the event iteration did not converge".into(),
    ))
}

/// Smallest fraction of the way a start by continuation may advance by
/// ([`initialize_by_continuation`]) before it gives up.
const CONTINUATION_STEP: f64 = 1.0 / 1024.0;

/// The start when [`initialize`] finds no consistent state from the start
/// values (y₀, y'₀): a Newton homotopy. The residual F is shifted by
/// (1 − λ)·F(y₀, y'₀), so that the start values solve the shifted
/// equations at λ = 0, and λ goes to 1 in steps (a quarter first, doubled
/// after a success up to a half, halved after a failure), each solve
/// starting from the last one's solution. A source's equation is linear in
/// its value, so the shift scales what the sources impose by λ, the
/// circuit starting from rest (a circuit simulator's source stepping); a
/// circuit whose consistent state a far start misses (the Graetz bridge
/// started cold at −4.8 MPa, its check valves' Newton from zero flows)
/// finds it along the way. At λ = 1 the equations are the circuit's own:
/// the state found is consistent with them to the initialisation's
/// tolerances, whatever the path. Fails when a step of
/// [`CONTINUATION_STEP`] fails too, or at once when the residual at the
/// start values is not a number; the shift is removed either way, and a
/// failure leaves the state and modes as the failed search left them.
fn initialize_by_continuation(
    ida: &mut Ida<Network>,
    mode: InitMode,
    tout1: f64,
    y0: &[f64],
    yp0: &[f64],
) -> Result<(), SolveError> {
    let t = ida.time();
    let n = y0.len();
    // what the failed search left, for its report if this fails too
    let (mut left_y, mut left_yp) = (vec![0.0; n], vec![0.0; n]);
    ida.solution_at(t, &mut left_y, &mut left_yp);
    let left_modes = ida.system().modes();
    let mut f0 = vec![0.0; n];
    let net = ida.system_mut();
    net.set_modes(t, y0, yp0);
    net.begin_correction();
    let reached = match net.residual(t, y0, yp0, &mut f0) {
        // a residual that is not a number at the start values stays so
        // along the way
        Ok(()) if crate::dae::all_finite(&f0) => continuation_steps(ida, mode, tout1, &f0, y0, yp0),
        _ => Err(SolveError::Initialization(
            "the residual at the start values is not finite".into(),
        )),
    };
    ida.ic_shift.clear();
    if reached.is_err() {
        ida.reinit(t, &left_y, &left_yp)?;
        ida.system_mut().set_mode_values(&left_modes);
    }
    reached
}

/// [`initialize_by_continuation`]'s steps in λ from the start values
/// (`y0`, `yp0`), whose residual is `f0`.
fn continuation_steps(
    ida: &mut Ida<Network>,
    mode: InitMode,
    tout1: f64,
    f0: &[f64],
    y0: &[f64],
    yp0: &[f64],
) -> Result<(), SolveError> {
    let t = ida.time();
    let (mut y, mut yp) = (y0.to_vec(), yp0.to_vec());
    let (mut lambda, mut step) = (0.0, 0.25);
    loop {
        let next = f64::min(lambda + step, 1.0);
        ida.ic_shift = if next < 1.0 {
            f0.iter().map(|f| (1.0 - next) * f).collect()
        } else {
            Vec::new()
        };
        ida.reinit(t, &y, &yp)?;
        ida.system_mut().set_modes(t, &y, &yp);
        if initialize(ida, mode, tout1).is_ok() {
            if next == 1.0 {
                return Ok(());
            }
            ida.solution_at(t, &mut y, &mut yp);
            lambda = next;
            step = f64::min(2.0 * step, 0.5);
        } else {
            step *= 0.5;
            if step < CONTINUATION_STEP {
                return Err(SolveError::Initialization(format!(
                    "the start by continuation stopped at {lambda} of the way"
                )));
            }
        }
    }
}

/// High-priority start values: differential ones are kept by the
/// consistent initialisation; algebraic ones (declared so, or states that
/// index reduction made algebraic) are held by freeing low-priority states
/// (`Ida::hold_targets`) and the initialisation settled again. Returns a
/// warning for each that the circuit's constraints still override.
fn hold_start_values(
    ida: &mut Ida<Network>,
    y0: &[f64],
    opts: &SimOptions,
    tout1: f64,
) -> Result<Vec<String>, SolveError> {
    let net = ida.system();
    let (high, differential) = (net.high_priority(), DaeSystem::differential(net));
    let n = y0.len();
    let (mut y, mut yp) = (vec![0.0; n], vec![0.0; n]);
    let met = |y: &[f64], j: usize| (y[j] - y0[j]).abs() <= opts.atol + opts.rtol * y0[j].abs();
    ida.solution_at(ida.time(), &mut y, &mut yp);
    let targets: Vec<(usize, f64)> = (0..n)
        .filter(|&j| high[j] && !differential[j] && !met(&y, j))
        .map(|j| (j, y0[j]))
        .collect();
    if targets.is_empty() {
        return Ok(Vec::new());
    }
    let free: Vec<bool> = (0..n).map(|j| differential[j] && !high[j]).collect();
    let unmet = ida.hold_targets(&targets, &free)?;
    if unmet.len() < targets.len() {
        initialize(ida, InitMode::Derivatives, tout1)?;
    }
    ida.solution_at(ida.time(), &mut y, &mut yp);
    let net = ida.system();
    Ok(targets
        .iter()
        .filter(|(j, _)| !met(&y, *j))
        .map(|&(j, v)| {
            format!(
                "high-priority start value of `{}` not met: {v:e} {unit} requested, {:e} {unit} \
                 consistent with the circuit's constraints",
                net.names()[j],
                y[j],
                unit = net.units()[j]
            )
        })
        .collect())
}

/// The failure's message; a singular iteration matrix names the unknowns
/// it leaves undetermined, and a pressure at absolute vacuum is named.
fn describe(ida: &mut Ida<Network>, e: SolveError) -> String {
    let message = match (&e, undetermined(ida)) {
        (SolveError::Singular { .. }, Some(names)) if !names.is_empty() => format!(
            "{e}: nothing fixes {} (a hydraulic loop without a Hydraulic Reference, a \
             mechanical one without a reference, an electrical one without an Electrical \
             Reference, or two sources imposing one quantity?)",
            names.join(", ")
        ),
        _ => e.to_string(),
    };
    match at_vacuum(ida) {
        Some(names) => format!(
            "{message}; at absolute vacuum (-p_atm = {:e} Pa): {}, where a fluid with \
             entrained gas has no bulk modulus left and the fluid model ends (a chamber \
             expanded faster than its inlets can fill it, a pump or motor starved?)",
            -P_ATM,
            names.join(", ")
        ),
        None => message,
    }
}

/// How close to absolute vacuum a pressure counts as at it \[Pa\].
pub const VACUUM_BAND: f64 = 1e-3 * P_ATM;

/// Which unknowns are pressures of a fluid volume: in Pa and differential
/// (a chamber's or an accumulator's, integrated through the fluid's bulk
/// modulus; a node without capacity is algebraic, and a source may impose
/// any gauge pressure there, as the Graetz demo's line does).
fn volume_pressures(net: &Network) -> Vec<usize> {
    let differential = net.differential();
    (0..net.names().len())
        .filter(|&i| net.units()[i] == "Pa" && differential[i])
        .collect()
}

/// The pressures of fluid volumes ([`volume_pressures`]) of the solution
/// reached that are within [`VACUUM_BAND`] of −p_atm or below, if any.
fn at_vacuum(ida: &Ida<Network>) -> Option<Vec<String>> {
    let n = ida.system().len();
    let (mut y, mut yp) = (vec![0.0; n], vec![0.0; n]);
    ida.solution_at(ida.time(), &mut y, &mut yp);
    let net = ida.system();
    let names: Vec<String> = volume_pressures(net)
        .into_iter()
        .filter(|&i| y[i] <= VACUUM_BAND - P_ATM)
        .map(|i| format!("`{}` = {:.6e} Pa", net.names()[i], y[i]))
        .collect();
    (!names.is_empty()).then_some(names)
}

/// A pressure beyond any hydraulic component's range \[Pa\] (10,000 bar).
pub const RUNAWAY_PRESSURE: f64 = 1e9;

/// Warnings for pressures that ran away or reached absolute vacuum: a run
/// that is mathematically right but physically meaningless (a tiny
/// chamber fed at constant flow, a blocked pump; a chamber drawn faster
/// than it is filled), named with where and when the pressure first passed
/// [`RUNAWAY_PRESSURE`], or a fluid volume's ([`volume_pressures`]
/// of `net`) came within [`VACUUM_BAND`] of −p_atm.
fn pressure_warnings(r: &Results, net: &Network) -> Vec<String> {
    let pressures: Vec<usize> = (0..r.units().len())
        .filter(|&i| r.units()[i] == "Pa")
        .collect();
    let volumes = volume_pressures(net);
    let first = |columns: &[usize], past: &dyn Fn(f64) -> bool, what: &str| {
        r.first_where(columns, past)
            .into_iter()
            .zip(columns)
            .filter_map(|(first, &i)| {
                let (k, v) = first?;
                Some(format!(
                    "`{}` reached {v:.3e} Pa at t = {:e} s, {what}",
                    r.names()[i],
                    r.time[k]
                ))
            })
            .collect::<Vec<_>>()
    };
    let mut warnings = first(
        &pressures,
        &|v| v.abs() > RUNAWAY_PRESSURE,
        "beyond any hydraulic component's range: check volumes, flow sources and relief paths",
    );
    warnings.extend(first(
        &volumes,
        &|v| v <= VACUUM_BAND - P_ATM,
        "absolute vacuum (-p_atm), where the fluid model ends (it has no cavitation): \
         check what draws the fluid there faster than it is fed",
    ));
    warnings
}

/// Largest circuit whose singular matrix is analysed (a dense SVD).
const MAX_ANALYSED: usize = 2000;

/// The unknowns that the iteration matrix at the current point leaves
/// undetermined: the largest components of its null vector (the right
/// singular vector of its smallest singular value), when that value is
/// negligible; `None` when the circuit is too large or the matrix is not
/// finite.
fn undetermined(ida: &mut Ida<Network>) -> Option<Vec<String>> {
    let n = ida.system().len();
    if n == 0 || n > MAX_ANALYSED {
        return None;
    }
    let t = ida.time();
    let (mut y, mut yp) = (vec![0.0; n], vec![0.0; n]);
    ida.solution_at(t, &mut y, &mut yp);
    let cj = if ida.cj > 0.0 { ida.cj } else { 1.0 };
    let pattern = ida.system().pattern();
    let mut values = vec![0.0; pattern.len()];
    ida.system_mut().jacobian(t, &y, &yp, cj, &mut values);
    let mut m = nalgebra::DMatrix::<f64>::zeros(n, n);
    for ((r, c), v) in pattern.iter().zip(&values) {
        m[(*r, *c)] += v;
    }
    if m.iter().any(|v| !v.is_finite()) {
        return None;
    }
    // rows to a common size, so that equations in small units (flows in
    // m^3/s) do not pass for dependent ones
    for mut row in m.row_iter_mut() {
        let s = row.amax();
        if s > 0.0 {
            row /= s;
        }
    }
    let svd = m.svd(false, true);
    let v_t = svd.v_t?;
    let (k, smallest) = svd
        .singular_values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))?;
    if *smallest > 1e-9 * svd.singular_values.max() {
        return None;
    }
    let null = v_t.row(k);
    let big = null.amax();
    Some(
        (0..n)
            .filter(|i| null[*i].abs() > 0.1 * big)
            .map(|i| ida.system().unknown_name(i))
            .collect(),
    )
}
