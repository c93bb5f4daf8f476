//! Zero-crossing location after each step (IDA's `IDARcheck`/`IDARootfind`).
//!
//! The root functions are evaluated at the end of every successful step on
//! the interpolating polynomial, so no extra step work is done. A sign change
//! over (t_lo, t_hi] is located by the Illinois-modified secant method to
//! `ttol = 100·U·(|t_n| + |h|)`; the reported root is the upper end of the
//! final bracket, so the functions there already have their new sign.
//! Functions exactly zero at the start of an interval are left out until
//! they move off zero; if one moves off to the side its mode does not hold
//! ([`DaeSystem::mode_contradicts`]), an event is reported at the start of
//! the interval, where it left.

use super::bdf::Ida;
use super::{DaeSystem, SolveError, StepOutcome};

/// Root-finding state kept between steps.
pub(crate) struct RootState {
    tlo: f64,
    glo: Vec<f64>,
    recheck: bool,
    /// Buffers kept between steps: the functions at the step's end, the
    /// interpolated solution they are evaluated at.
    ghi: Vec<f64>,
    y: Vec<f64>,
    yp: Vec<f64>,
}

impl RootState {
    pub(crate) fn new(n: usize, t: f64) -> Self {
        RootState {
            tlo: t,
            glo: vec![0.0; n],
            recheck: false,
            ghi: vec![0.0; n],
            y: Vec::new(),
            yp: Vec::new(),
        }
    }
}

/// How closely a root is located near time `t` with steps of size `h`:
/// 100·U·(|t| + |h|), IDA's `ttol`.
pub(crate) fn root_time_tolerance(t: f64, h: f64) -> f64 {
    100.0 * f64::EPSILON * (t.abs() + h.abs())
}

fn changed(lo: f64, hi: f64) -> bool {
    lo != 0.0 && (hi == 0.0 || (lo < 0.0) != (hi < 0.0))
}

impl<S: DaeSystem> Ida<S> {
    fn g_at(&mut self, t: f64) -> Vec<f64> {
        let mut g = vec![0.0; self.sys.n_roots()];
        self.g_into(t, &mut g);
        g
    }

    /// The root functions at `t` on the interpolated solution, into `g`.
    fn g_into(&mut self, t: f64, g: &mut [f64]) {
        let (mut y, mut yp) = (
            std::mem::take(&mut self.roots.y),
            std::mem::take(&mut self.roots.yp),
        );
        y.resize(self.n, 0.0);
        yp.resize(self.n, 0.0);
        match &self.root_support {
            Some(only) => self.solution_at_only(t, only, &mut y, &mut yp),
            None => self.solution_at(t, &mut y, &mut yp),
        }
        self.stats.root_evals += 1;
        self.sys.roots(t, &y, &yp, g);
        (self.roots.y, self.roots.yp) = (y, yp);
    }

    /// Root finding starts afresh at the current time, on the solution
    /// there with the current modes (at the start, after a restart, after a
    /// switch without restart).
    pub(crate) fn init_roots(&mut self) {
        let t = self.tn;
        let g = if self.sys.n_roots() == 0 {
            Vec::new()
        } else {
            self.g_at(t)
        };
        self.roots = RootState {
            tlo: t,
            glo: g,
            ..RootState::new(self.sys.n_roots(), t)
        };
    }

    pub(crate) fn check_roots_after_previous(&mut self) -> Result<Option<StepOutcome>, SolveError> {
        if !self.roots.recheck {
            return Ok(None);
        }
        self.roots.recheck = false;
        self.check_roots_after_step()
    }

    pub(crate) fn check_roots_after_step(&mut self) -> Result<Option<StepOutcome>, SolveError> {
        if self.sys.n_roots() == 0 {
            return Ok(None);
        }
        let thi = self.tn;
        let mut ghi = std::mem::take(&mut self.roots.ghi);
        ghi.resize(self.sys.n_roots(), 0.0);
        self.g_into(thi, &mut ghi);
        let any = self
            .roots
            .glo
            .iter()
            .zip(&ghi)
            .any(|(l, h)| changed(*l, *h));
        if !any {
            if let Some(dirs) = self.against_mode(&ghi) {
                let tlo = self.roots.tlo;
                self.stats.roots += 1;
                self.roots.glo = self.g_at(tlo);
                self.roots.recheck = true;
                return Ok(Some(StepOutcome::Root(tlo, dirs)));
            }
            self.roots.tlo = thi;
            self.roots.ghi = std::mem::replace(&mut self.roots.glo, ghi);
            return Ok(None);
        }
        let (troot, groot) = self.illinois(self.roots.tlo, self.roots.glo.clone(), thi, ghi);
        let dirs = self
            .roots
            .glo
            .iter()
            .zip(&groot)
            .map(|(l, h)| {
                if changed(*l, *h) {
                    if *l < 0.0 { 1 } else { -1 }
                } else {
                    0
                }
            })
            .collect();
        self.stats.roots += 1;
        self.roots.tlo = troot;
        self.roots.glo = groot;
        self.roots.recheck = true;
        Ok(Some(StepOutcome::Root(troot, dirs)))
    }

    /// A function that sat at zero at the step's start (a command at a table
    /// breakpoint, a stop at its bound) and left it to the side its mode does
    /// not hold, or that started on that side (a mode a crossing set, which
    /// the re-initialisation put back across by its tolerance) and stayed
    /// there over the whole step: an event at the step's start. The
    /// directions, if any.
    fn against_mode(&self, ghi: &[f64]) -> Option<Vec<i32>> {
        let glo = &self.roots.glo;
        let contradicts = |k: usize| {
            ghi[k] != 0.0
                && self.sys.mode_contradicts(k, ghi[k])
                && (glo[k] == 0.0 || self.sys.mode_contradicts(k, glo[k]))
        };
        if !(0..ghi.len()).any(contradicts) {
            return None;
        }
        Some(
            (0..ghi.len())
                .map(|k| match (contradicts(k), ghi[k] > 0.0) {
                    (false, _) => 0,
                    (true, true) => 1,
                    (true, false) => -1,
                })
                .collect(),
        )
    }

    fn illinois(
        &mut self,
        mut tlo: f64,
        mut glo: Vec<f64>,
        mut thi: f64,
        mut ghi: Vec<f64>,
    ) -> (f64, Vec<f64>) {
        let ttol = root_time_tolerance(self.tn, self.h);
        let mut alpha = 1.0;
        let mut side = 0;
        let mut sideprev = -1;
        let mut passes = 0;
        while (thi - tlo).abs() > ttol && passes < 200 {
            passes += 1;
            // the component with the largest |g_hi| / |g_hi - g_lo| among those that changed
            let mut imax = 0;
            let mut best = -1.0;
            for i in 0..glo.len() {
                if changed(glo[i], ghi[i]) {
                    let r = ghi[i].abs() / (ghi[i] - glo[i]).abs();
                    if r > best {
                        best = r;
                        imax = i;
                    }
                }
            }
            if passes > 2 {
                if side == sideprev {
                    alpha = if side == 2 { alpha * 2.0 } else { alpha * 0.5 };
                } else {
                    alpha = 1.0;
                }
            }
            let mut tmid = if ghi[imax] == 0.0 {
                0.5 * (tlo + thi)
            } else {
                thi - (thi - tlo) * ghi[imax] / (ghi[imax] - alpha * glo[imax])
            };
            let interval = thi - tlo;
            if (tmid - tlo).abs() < 0.5 * ttol {
                let frac = interval.abs() / ttol;
                let sub = if frac > 5.0 { 0.1 } else { 0.5 / frac };
                tmid = tlo + sub * interval;
            }
            if (thi - tmid).abs() < 0.5 * ttol {
                let frac = interval.abs() / ttol;
                let sub = if frac > 5.0 { 0.1 } else { 0.5 / frac };
                tmid = thi - sub * interval;
            }
            let gmid = self.g_at(tmid);
            sideprev = side;
            if glo.iter().zip(&gmid).any(|(l, m)| changed(*l, *m)) {
                thi = tmid;
                ghi = gmid;
                side = 1;
            } else {
                tlo = tmid;
                glo = gmid;
                side = 2;
            }
        }
        (thi, ghi)
    }
}
