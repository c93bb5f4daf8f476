//! The flattened network: F(t, y, y') = 0 over all blocks and node balances.
//!
//! Unknowns: free node sets' across variables first, then every block's own
//! variables. Equations: every block's residuals, then one flow balance per
//! free node set (the sum of through variables leaving the node is zero).
//! Invariant: the Jacobian pattern is fixed at assembly; values are written
//! in that order on every evaluation, duplicates add.

use crate::component::{Block, Eval, Priority};
use crate::dae::{DaeSystem, ResidualError};
use crate::fluid::FluidProps;

use super::SolverSettings;
use super::circuit::BuildError;

/// Where a block's slot lives in the network.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Slot {
    /// Across variable of a grounded node set.
    Zero,
    /// A network unknown.
    Unknown(usize),
}

struct Entry {
    block: usize,
    eq_offset: usize,
    relation_offset: usize,
    discrete_offset: usize,
}

/// The assembled network, ready to simulate.
pub struct Network {
    blocks: Vec<(String, Box<dyn Block>)>,
    slots: Vec<Vec<Slot>>,
    entries: Vec<Entry>,
    var_base: Vec<usize>,
    balances: Vec<Vec<(usize, f64)>>,
    balance_names: Vec<String>,
    names: Vec<String>,
    units: Vec<&'static str>,
    fluids: Vec<FluidProps>,
    settings: SolverSettings,
    aliases: Vec<(String, Slot)>,
    n_eq: usize,
    n_rel: usize,
    pub(crate) modes: Vec<bool>,
    /// Modes follow the Newton iterate during initialisation (set when plain
    /// event iteration does not settle).
    pub(crate) semi_smooth: bool,
    /// Discrete values of all blocks (changed only by event actions).
    discrete: Vec<f64>,
    scratch_y: Vec<f64>,
    scratch_yp: Vec<f64>,
    /// The Jacobian pattern with the source of each value, built once.
    pattern: Vec<(usize, usize, Source)>,
    jy: Vec<Vec<f64>>,
    jyp: Vec<Vec<f64>>,
}

impl Network {
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        blocks: Vec<(String, Box<dyn Block>)>,
        slots: Vec<Vec<Slot>>,
        var_base: Vec<usize>,
        balances: Vec<Vec<(usize, f64)>>,
        balance_names: Vec<String>,
        names: Vec<String>,
        units: Vec<&'static str>,
        fluids: Vec<FluidProps>,
        settings: SolverSettings,
        aliases: Vec<(String, Slot)>,
    ) -> Result<Network, BuildError> {
        let mut entries = Vec::new();
        let mut eq = 0;
        let mut rel = 0;
        let mut disc = Vec::new();
        for (bi, (_, b)) in blocks.iter().enumerate() {
            entries.push(Entry {
                block: bi,
                eq_offset: eq,
                relation_offset: rel,
                discrete_offset: disc.len(),
            });
            eq += b.info().variables.len();
            rel += b.info().relations.len();
            let k = disc.len();
            disc.resize(k + b.info().discrete.len(), 0.0);
            b.discrete_start(&mut disc[k..]);
        }
        let n_eq = eq + balances.len();
        let max_slots = blocks
            .iter()
            .map(|(_, b)| b.info().slots())
            .max()
            .unwrap_or(0);
        let mut net = Network {
            blocks,
            slots,
            entries,
            var_base,
            balances,
            balance_names,
            names,
            units,
            fluids,
            settings,
            aliases,
            n_eq,
            n_rel: rel,
            modes: vec![false; rel],
            semi_smooth: false,
            discrete: disc,
            scratch_y: vec![0.0; max_slots],
            scratch_yp: vec![0.0; max_slots],
            pattern: Vec::new(),
            jy: Vec::new(),
            jyp: Vec::new(),
        };
        net.pattern = net.full_pattern();
        net.jy = net
            .blocks
            .iter()
            .map(|(_, b)| vec![0.0; b.info().jac_y.len()])
            .collect();
        net.jyp = net
            .blocks
            .iter()
            .map(|(_, b)| vec![0.0; b.info().jac_yp.len()])
            .collect();
        net.check_structure()?;
        Ok(net)
    }

    /// Names of the unknowns (`block.var`, `block.A.p`).
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// SI units of the unknowns.
    pub fn units(&self) -> &[&'static str] {
        &self.units
    }

    /// Every port's across-variable name with the unknown it reads (None: grounded).
    pub fn port_aliases(&self) -> Vec<(String, Option<usize>)> {
        self.aliases
            .iter()
            .map(|(n, s)| {
                (
                    n.clone(),
                    match s {
                        Slot::Zero => None,
                        Slot::Unknown(u) => Some(*u),
                    },
                )
            })
            .collect()
    }

    /// Settings of the network's Solver Configuration block (defaults if none).
    pub fn settings(&self) -> &SolverSettings {
        &self.settings
    }

    /// Names of the equations, in order.
    pub fn equation_name(&self, i: usize) -> String {
        for (k, e) in self.entries.iter().enumerate().rev() {
            if i >= e.eq_offset && k < self.entries.len() {
                let (name, b) = &self.blocks[e.block];
                let local = i - e.eq_offset;
                if local < b.info().variables.len() {
                    return format!("`{name}` equation {local}");
                }
                break;
            }
        }
        let bal = i - (self.n_eq - self.balances.len());
        self.balance_names.get(bal).cloned().unwrap_or_default()
    }

    /// Start values of all unknowns.
    pub fn start(&self) -> Vec<f64> {
        let mut y = vec![0.0; self.names.len()];
        for (bi, (_, b)) in self.blocks.iter().enumerate() {
            let n = b.info().variables.len();
            let base = self.var_base[bi];
            b.start(&mut y[base..base + n]);
        }
        y
    }

    /// Which unknowns have high-priority start values.
    pub fn high_priority(&self) -> Vec<bool> {
        let mut v = vec![false; self.names.len()];
        for (bi, (_, b)) in self.blocks.iter().enumerate() {
            for (k, var) in b.info().variables.iter().enumerate() {
                v[self.var_base[bi] + k] = var.priority == Priority::High;
            }
        }
        v
    }

    /// Discontinuity times of the blocks within [t0, t1], sorted.
    pub fn time_events(&self, t0: f64, t1: f64) -> Vec<f64> {
        let mut v: Vec<f64> = self
            .blocks
            .iter()
            .flat_map(|(_, b)| b.time_events(t0, t1))
            .collect();
        v.retain(|t| *t > t0 && *t <= t1);
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    }

    fn gather(&mut self, bi: usize, y: &[f64], yp: &[f64]) {
        for (k, s) in self.slots[bi].iter().enumerate() {
            let (v, vp) = match s {
                Slot::Zero => (0.0, 0.0),
                Slot::Unknown(u) => (y[*u], yp[*u]),
            };
            self.scratch_y[k] = v;
            self.scratch_yp[k] = vp;
        }
    }

    /// Sets the modes at a located event: a relation whose function crossed
    /// zero takes the truth value of the side it crossed to (`dirs[k]` = +1:
    /// g now positive, −1: negative), since g may be exactly zero at the
    /// reported root; the others follow the sign of their function.
    pub(crate) fn set_modes_at_event(&mut self, t: f64, y: &[f64], yp: &[f64], dirs: &[i32]) {
        self.set_modes(t, y, yp);
        let mut k = 0;
        for (_, b) in &self.blocks {
            for op in b.info().relations {
                match dirs.get(k) {
                    Some(1) => self.modes[k] = op.holds(f64::MIN_POSITIVE),
                    Some(-1) => self.modes[k] = op.holds(-f64::MIN_POSITIVE),
                    _ => {}
                }
                k += 1;
            }
        }
    }

    /// Runs the event actions of every block whose relations flipped at an
    /// event (modes `before` → the current ones), updating its discrete values.
    pub(crate) fn run_event_actions(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        before: &[bool],
    ) -> bool {
        let mut ran = false;
        for k in 0..self.entries.len() {
            let (bi, roff, doff) = (
                self.entries[k].block,
                self.entries[k].relation_offset,
                self.entries[k].discrete_offset,
            );
            let info = self.blocks[bi].1.info();
            if info.discrete.is_empty() {
                continue;
            }
            let nr = info.relations.len();
            let flipped: Vec<(usize, bool)> = (0..nr)
                .filter(|r| before[roff + r] != self.modes[roff + r])
                .map(|r| (r, self.modes[roff + r]))
                .collect();
            if flipped.is_empty() {
                continue;
            }
            self.gather(bi, y, yp);
            let ns = info.slots();
            let nd = info.discrete.len();
            let old: Vec<f64> = self.discrete[doff..doff + nd].to_vec();
            let mut new = old.clone();
            let e = Eval {
                t,
                y: &self.scratch_y[..ns],
                yp: &self.scratch_yp[..ns],
                modes: &self.modes[roff..roff + nr],
                discrete: &old,
                fluid: &self.fluids[bi],
            };
            self.blocks[bi].1.on_event(&e, &flipped, &mut new);
            ran |= new != old;
            self.discrete[doff..doff + nd].copy_from_slice(&new);
        }
        ran
    }

    /// The current modes (for event actions).
    pub(crate) fn modes(&self) -> Vec<bool> {
        self.modes.clone()
    }

    /// Sets every mode from the sign of its zero-crossing function at (t, y, y').
    pub(crate) fn set_modes(&mut self, t: f64, y: &[f64], yp: &[f64]) -> bool {
        self.update_modes(t, y, yp, false)
    }

    /// Event iteration: re-evaluates the modes; with `keep_zero`, a relation
    /// whose function is exactly zero keeps its mode (it sits on its switching
    /// point, where the side is set by the crossing). Returns whether any changed.
    pub(crate) fn update_modes(&mut self, t: f64, y: &[f64], yp: &[f64], keep_zero: bool) -> bool {
        let mut g = vec![0.0; self.n_rel];
        DaeSystem::roots(self, t, y, yp, &mut g);
        let mut changed = false;
        let mut k = 0;
        for (_, b) in &self.blocks {
            for op in b.info().relations {
                if keep_zero && g[k] == 0.0 {
                    k += 1;
                    continue;
                }
                let m = op.holds(g[k]);
                changed |= m != self.modes[k];
                self.modes[k] = m;
                k += 1;
            }
        }
        changed
    }

    fn full_pattern(&self) -> Vec<(usize, usize, Source)> {
        let mut p = Vec::new();
        for e in &self.entries {
            let info = self.blocks[e.block].1.info();
            for (k, (i, s)) in info.jac_y.iter().enumerate() {
                if let Slot::Unknown(u) = self.slots[e.block][*s as usize] {
                    p.push((e.eq_offset + *i as usize, u, Source::Y(e.block, k)));
                }
            }
            for (k, (i, s)) in info.jac_yp.iter().enumerate() {
                if let Slot::Unknown(u) = self.slots[e.block][*s as usize] {
                    p.push((e.eq_offset + *i as usize, u, Source::Yp(e.block, k)));
                }
            }
        }
        let base = self.n_eq - self.balances.len();
        for (k, bal) in self.balances.iter().enumerate() {
            for (u, sign) in bal {
                p.push((base + k, *u, Source::Const(*sign)));
            }
        }
        p
    }

    /// Whether the DAE is structurally of index two or more: no matching of
    /// the equations to the algebraic unknowns and the derivatives of the
    /// differential ones (the unknowns of a consistent initialisation). An
    /// ideal velocity source driving a mass is such a circuit.
    pub fn high_index(&self) -> bool {
        !self.index_deficient_unknowns().is_empty()
    }

    /// For a circuit of index two or more, a diagnostic naming the unknowns
    /// that a maximum matching leaves without an equation: states that
    /// constraints fix (an ideal source imposing a chamber's pressure or a
    /// mass's velocity). None for an index-1 circuit.
    pub fn index_diagnostic(&self) -> Option<String> {
        let left = self.index_deficient_unknowns();
        if left.is_empty() {
            return None;
        }
        let names: Vec<&str> = left.iter().map(|&u| self.names[u].as_str()).collect();
        Some(format!(
            "the circuit is of index two or more: {} cannot be solved for at initialisation, \
             being fixed by constraints (an ideal source imposing a state); hydro does not \
             reduce the index yet: put a compliance or a resistance between the source and the state",
            names.join(", ")
        ))
    }

    /// Unknowns left unmatched when the equations are matched to the
    /// algebraic unknowns and the derivatives of the differential ones.
    fn index_deficient_unknowns(&self) -> Vec<usize> {
        let d = DaeSystem::differential(self);
        let n = self.names.len();
        let mut adj = vec![Vec::new(); self.n_eq];
        for &(r, c, src) in &self.pattern {
            let edge = match src {
                Source::Yp(..) => d[c],
                Source::Y(..) | Source::Const(_) => !d[c],
            };
            if edge && !adj[r].contains(&c) {
                adj[r].push(c);
            }
        }
        let mut match_col = vec![usize::MAX; n];
        for r in 0..self.n_eq {
            let mut seen = vec![false; n];
            augment(r, &adj, &mut match_col, &mut seen);
        }
        (0..n).filter(|&c| match_col[c] == usize::MAX).collect()
    }

    /// Maximum matching of equations to unknowns on the structure of dF/dy + dF/dy'.
    fn check_structure(&self) -> Result<(), BuildError> {
        let n = self.names.len();
        let mut adj = vec![Vec::new(); self.n_eq];
        for &(r, c, _) in &self.pattern {
            if !adj[r].contains(&c) {
                adj[r].push(c);
            }
        }
        let mut match_col = vec![usize::MAX; n];
        let mut matched_rows = vec![false; self.n_eq];
        for r in 0..self.n_eq {
            let mut seen = vec![false; n];
            if augment(r, &adj, &mut match_col, &mut seen) {
                matched_rows[r] = true;
            }
        }
        if self.n_eq == n && matched_rows.iter().all(|m| *m) {
            return Ok(());
        }
        Err(BuildError::StructurallySingular {
            unknowns: (0..n)
                .filter(|c| match_col[*c] == usize::MAX)
                .map(|c| format!("`{}`", self.names[c]))
                .collect(),
            equations: (0..self.n_eq)
                .filter(|r| !matched_rows[*r])
                .map(|r| self.equation_name(r))
                .collect(),
        })
    }
}

fn augment(r: usize, adj: &[Vec<usize>], match_col: &mut [usize], seen: &mut [bool]) -> bool {
    for &c in &adj[r] {
        if seen[c] {
            continue;
        }
        seen[c] = true;
        if match_col[c] == usize::MAX || augment(match_col[c], adj, match_col, seen) {
            match_col[c] = r;
            return true;
        }
    }
    false
}

#[derive(Clone, Copy)]
enum Source {
    Y(usize, usize),
    Yp(usize, usize),
    Const(f64),
}

impl DaeSystem for Network {
    fn len(&self) -> usize {
        self.names.len()
    }

    fn equation_name(&self, i: usize) -> String {
        Network::equation_name(self, i)
    }

    fn mode_contradicts(&self, k: usize, g: f64) -> bool {
        let op = self
            .blocks
            .iter()
            .flat_map(|(_, b)| b.info().relations.iter())
            .nth(k);
        op.is_some_and(|op| op.holds(g) != self.modes[k])
    }

    fn residual(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), ResidualError> {
        for k in 0..self.entries.len() {
            let (bi, off, roff) = (
                self.entries[k].block,
                self.entries[k].eq_offset,
                self.entries[k].relation_offset,
            );
            self.gather(bi, y, yp);
            let (_, b) = &self.blocks[bi];
            let info = b.info();
            let nv = info.variables.len();
            let ns = info.slots();
            let e = Eval {
                t,
                y: &self.scratch_y[..ns],
                yp: &self.scratch_yp[..ns],
                modes: &self.modes[roff..roff + info.relations.len()],
                discrete: &self.discrete[self.entries[k].discrete_offset
                    ..self.entries[k].discrete_offset + info.discrete.len()],
                fluid: &self.fluids[bi],
            };
            b.residual(&e, &mut r[off..off + nv]);
        }
        let base = self.n_eq - self.balances.len();
        for (k, bal) in self.balances.iter().enumerate() {
            r[base + k] = bal.iter().map(|(u, s)| s * y[*u]).sum();
        }
        Ok(())
    }

    fn pattern(&self) -> Vec<(usize, usize)> {
        self.full_pattern()
            .into_iter()
            .map(|(r, c, _)| (r, c))
            .collect()
    }

    fn jacobian(&mut self, t: f64, y: &[f64], yp: &[f64], cj: f64, values: &mut [f64]) {
        for k in 0..self.entries.len() {
            let (bi, roff) = (self.entries[k].block, self.entries[k].relation_offset);
            self.gather(bi, y, yp);
            let (_, b) = &self.blocks[bi];
            let info = b.info();
            let ns = info.slots();
            let e = Eval {
                t,
                y: &self.scratch_y[..ns],
                yp: &self.scratch_yp[..ns],
                modes: &self.modes[roff..roff + info.relations.len()],
                discrete: &self.discrete[self.entries[k].discrete_offset
                    ..self.entries[k].discrete_offset + info.discrete.len()],
                fluid: &self.fluids[bi],
            };
            b.jacobian(&e, &mut self.jy[bi], &mut self.jyp[bi]);
        }
        for (v, (_, _, src)) in values.iter_mut().zip(&self.pattern) {
            *v = match *src {
                Source::Y(b, k) => self.jy[b][k],
                Source::Yp(b, k) => cj * self.jyp[b][k],
                Source::Const(s) => s,
            };
        }
    }

    fn differential(&self) -> Vec<bool> {
        let mut d = vec![false; self.names.len()];
        for (_, c, src) in &self.pattern {
            if matches!(src, Source::Yp(..)) {
                d[*c] = true;
            }
        }
        d
    }

    fn n_roots(&self) -> usize {
        self.n_rel
    }

    fn refresh_modes(&mut self, t: f64, y: &[f64], yp: &[f64]) -> bool {
        self.semi_smooth && self.update_modes(t, y, yp, true)
    }

    fn roots(&mut self, t: f64, y: &[f64], yp: &[f64], g: &mut [f64]) {
        for k in 0..self.entries.len() {
            let (bi, roff) = (self.entries[k].block, self.entries[k].relation_offset);
            self.gather(bi, y, yp);
            let (_, b) = &self.blocks[bi];
            let info = b.info();
            let ns = info.slots();
            let nr = info.relations.len();
            if nr == 0 {
                continue;
            }
            let e = Eval {
                t,
                y: &self.scratch_y[..ns],
                yp: &self.scratch_yp[..ns],
                modes: &self.modes[roff..roff + nr],
                discrete: &self.discrete[self.entries[k].discrete_offset
                    ..self.entries[k].discrete_offset + info.discrete.len()],
                fluid: &self.fluids[bi],
            };
            b.zero_crossings(&e, &mut g[roff..roff + nr]);
        }
    }
}
