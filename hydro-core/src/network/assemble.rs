//! The flattened network: F(t, y, y') = 0 over all blocks and node balances.
//!
//! Unknowns: free node sets' across variables first, then every block's own
//! variables. Equations: every block's residuals, then one flow balance per
//! free node set (the sum of through variables leaving the node is zero).
//! Invariant: the Jacobian pattern is fixed at assembly; values are written
//! in that order on every evaluation, duplicates add.
//!
//! A circuit of index two is reduced at assembly (see [`super::index`]):
//! the equations Pantelides' algorithm selects are appended differentiated
//! once (rows after the balances), and each dummy derivative is an unknown
//! of its own after the block variables; wherever a block reads the
//! derivative of a dummy's unknown, it reads that unknown instead.

use crate::component::{Block, ComponentInfo, Eval, Priority, RelOp};
use crate::dae::{DaeSystem, ResidualError};
use crate::fluid::FluidProps;

use super::SolverSettings;
use super::alias;
use super::circuit::BuildError;
use super::index::{self, Incidence, IndexReduction};
use crate::matching::{Visited, augment};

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
    /// The block's description, kept here so that the hot loops do not
    /// ask the trait object for it.
    info: &'static ComponentInfo,
    relation_offset: usize,
    discrete_offset: usize,
    /// Where the block's slots and rows start in [`Network::gather_at`]
    /// and [`Network::row_at`].
    slot_start: usize,
    row_start: usize,
    /// The block's slots that an unknown stands behind, as a range of
    /// [`Network::live_slots`] (a grounded slot stays zero in the scratch).
    live_start: usize,
    live_end: usize,
    /// The block's first network row when every one of its equations has
    /// one (its rows are then consecutive and its residual is written in
    /// place); None when alias elimination dropped one of them.
    rows_in_place: Option<usize>,
    /// The block's slot, equation, relation and discrete-value counts
    /// (from `info`, kept here so that the hot loops do not load it).
    slots: usize,
    equations: usize,
    relations: usize,
    discrete: usize,
    /// Whether any of the block's relations is a continuous switch.
    continuous: bool,
    /// Whether any of the block's relations is an event (not continuous).
    events: bool,
}

impl Entry {
    /// The block's slots in [`Network::gather_at`] and the slot scratch.
    fn slot_range(&self) -> std::ops::Range<usize> {
        self.slot_start..self.slot_start + self.slots
    }
}

/// The assembled network, ready to simulate.
pub struct Network {
    blocks: Vec<(String, Box<dyn Block>)>,
    /// Every block's slots, flattened: the unknown behind each, [`NONE`]
    /// for the across variable of a grounded node set ([`Network::slot`]).
    gather_at: Vec<u32>,
    /// The slots of `gather_at` that an unknown stands behind, as (slot,
    /// unknown): what a gather copies into [`Network::scratch_y`].
    live_slots: Vec<(u32, u32)>,
    /// Every block equation's network row, flattened likewise ([`NONE`]:
    /// solved by alias elimination; [`Network::row`]).
    row_at: Vec<u32>,
    entries: Vec<Entry>,
    /// The (block, equation) of each block row.
    row_owner: Vec<(usize, usize)>,
    balances: Vec<Vec<(usize, f64)>>,
    balance_names: Vec<String>,
    names: Vec<String>,
    units: Vec<String>,
    fluids: Vec<FluidProps>,
    settings: SolverSettings,
    aliases: Vec<(String, Slot)>,
    n_eq: usize,
    n_rel: usize,
    pub(crate) modes: Vec<bool>,
    /// Modes follow the Newton iterate during initialisation (set when plain
    /// event iteration does not settle).
    pub(crate) semi_smooth: bool,
    /// The comparison of every relation, in network order.
    ops: Vec<RelOp>,
    /// Per relation: a continuous switch (no event; `ComponentInfo::continuous`).
    continuous: Vec<bool>,
    /// Whether any relation is a continuous switch.
    any_continuous: bool,
    /// Per relation: how often a continuous switch flipped in the current
    /// correction (it is frozen at [`MAX_FLIPS`], so that Newton cannot
    /// cycle between the two sides of a kink).
    flips: Vec<u8>,
    /// Continuous-switch changes so far (a counter, to tell whether a pass changed any).
    switched: u64,
    /// A switch was left unsettled since the last [`DaeSystem::verify_residual`]
    /// began: its mode against its function's sign, its flip frozen at
    /// [`MAX_FLIPS`], or its block's second pass still changing a mode.
    unsettled: bool,
    /// Scratch for one block's relation functions.
    scratch_g: Vec<f64>,
    /// Modes the event iteration may not change: those a located crossing
    /// just set, while the restart after it settles.
    pub(crate) held: Vec<bool>,
    /// Discrete values of all blocks (changed only by event actions).
    discrete: Vec<f64>,
    /// Every block's slot values and derivatives, each block at its
    /// `slot_start` (the grounded slots are zero, never written), so that
    /// one pass gathers the whole network.
    scratch_y: Vec<f64>,
    scratch_yp: Vec<f64>,
    /// A block's residuals before they are placed in their rows.
    scratch_r: Vec<f64>,
    /// The Jacobian pattern with the source of each value, built once
    /// (of the reduced system if the index was reduced).
    pattern: Vec<Nonzero>,
    /// The pattern of the circuit as built (before index reduction).
    base_pattern: Vec<Nonzero>,
    /// Every block's Jacobian values, and where each entry of `pattern`
    /// reads its own.
    jac: JacobianValues,
    /// Unknowns of the circuit as built (the dummy derivatives follow).
    n_base: usize,
    /// Boxed: every evaluation takes it out and puts it back, which moves
    /// a pointer instead of copying the whole struct twice (0.5 % of the
    /// 18 demos' instructions, callgrind).
    reduction: Option<Box<Reduction>>,
    /// Why a circuit of index two or more was not reduced.
    unreduced: Option<String>,
    /// The slot derivatives blocks see: y' with the dummy derivatives in
    /// place (empty when the index was not reduced: they read y' itself).
    yhat: Vec<f64>,
    /// What the build noticed but did not refuse.
    pub(crate) warnings: Vec<String>,
}

/// The index-reduced form: differentiated equations and dummy derivatives.
struct Reduction {
    /// Network equations differentiated once; equation `n_eq + d` is the
    /// derivative of `differentiated[d]`.
    differentiated: Vec<usize>,
    /// Unknowns whose derivative is a dummy; dummy `k` is unknown `n_base + k`.
    dummies: Vec<usize>,
    /// Blocks with differentiated equations: (block, [(block equation, row)]).
    blocks: Vec<(usize, Vec<(usize, usize)>)>,
    /// Differentiated balances: (balance, row).
    balances: Vec<(usize, usize)>,
    /// Scratch for a block's time derivatives.
    r: Vec<f64>,
}

impl Network {
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        blocks: Vec<(String, Box<dyn Block>)>,
        slots: Vec<Vec<Slot>>,
        balances: Vec<Vec<(usize, f64)>>,
        balance_names: Vec<String>,
        names: Vec<String>,
        units: Vec<String>,
        fluids: Vec<FluidProps>,
        settings: SolverSettings,
        aliases: Vec<(String, Slot)>,
    ) -> Result<Network, BuildError> {
        // alias elimination: renumber the unknowns, remap every reference
        let elim = alias::eliminate(&blocks, &slots, &units, names.len());
        let remap = |s: Slot| match s {
            Slot::Zero => Slot::Zero,
            Slot::Unknown(u) => elim.map[u],
        };
        let slots: Vec<Vec<Slot>> = slots
            .into_iter()
            .map(|s| s.into_iter().map(remap).collect())
            .collect();
        let balances: Vec<Vec<(usize, f64)>> = balances
            .into_iter()
            .map(|bal| {
                bal.into_iter()
                    .filter_map(|(u, s)| match elim.map[u] {
                        Slot::Unknown(v) => Some((v, s)),
                        Slot::Zero => None,
                    })
                    .collect()
            })
            .collect();
        let mut aliases: Vec<(String, Slot)> =
            aliases.into_iter().map(|(n, s)| (n, remap(s))).collect();
        let kept: std::collections::HashSet<usize> = elim.kept.iter().copied().collect();
        for (u, name) in names.iter().enumerate() {
            if !kept.contains(&u) {
                aliases.push((name.clone(), elim.map[u]));
            }
        }
        let units: Vec<String> = elim.kept.iter().map(|&u| units[u].clone()).collect();
        let names: Vec<String> = elim.kept.iter().map(|&u| names[u].clone()).collect();
        let mut entries = Vec::new();
        let mut row_owner = Vec::new();
        let (mut gather_at, mut row_at) = (Vec::new(), Vec::new());
        let mut live_slots = Vec::new();
        let mut rel = 0;
        let mut disc = Vec::new();
        for (bi, (_, b)) in blocks.iter().enumerate() {
            let rows = (0..b.info().variables.len())
                .map(|eq| {
                    (!elim.dropped.contains(&(bi, eq))).then(|| {
                        row_owner.push((bi, eq));
                        row_owner.len() - 1
                    })
                })
                .collect::<Vec<_>>();
            let (slot_start, row_start) = (gather_at.len(), row_at.len());
            gather_at.extend(slots[bi].iter().map(|s| match s {
                Slot::Zero => NONE,
                Slot::Unknown(u) => *u as u32,
            }));
            let live_start = live_slots.len();
            live_slots.extend(slots[bi].iter().enumerate().filter_map(|(i, s)| match s {
                Slot::Zero => None,
                Slot::Unknown(u) => Some(((slot_start + i) as u32, *u as u32)),
            }));
            row_at.extend(rows.iter().map(|r| r.map_or(NONE, |r| r as u32)));
            entries.push(Entry {
                block: bi,
                info: b.info(),
                slot_start,
                row_start,
                live_start,
                live_end: live_slots.len(),
                rows_in_place: rows
                    .first()
                    .copied()
                    .flatten()
                    .filter(|&first| rows.iter().enumerate().all(|(i, r)| *r == Some(first + i))),
                relation_offset: rel,
                discrete_offset: disc.len(),
                slots: b.info().slots(),
                equations: b.info().variables.len(),
                relations: b.info().relations.len(),
                discrete: b.info().discrete.len(),
                continuous: b.info().continuous.contains(&true),
                events: (0..b.info().relations.len())
                    .any(|j| !b.info().continuous.get(j).copied().unwrap_or(false)),
            });
            rel += b.info().relations.len();
            let k = disc.len();
            disc.resize(k + b.info().discrete.len(), 0.0);
            b.discrete_start(&mut disc[k..]);
        }
        let n_eq = row_owner.len() + balances.len();
        let ops: Vec<RelOp> = blocks
            .iter()
            .flat_map(|(_, b)| b.info().relations.iter().copied())
            .collect();
        let continuous: Vec<bool> = blocks
            .iter()
            .flat_map(|(_, b)| {
                let info = b.info();
                (0..info.relations.len()).map(|k| info.continuous.get(k).copied().unwrap_or(false))
            })
            .collect();
        let max_relations = blocks
            .iter()
            .map(|(_, b)| b.info().relations.len())
            .max()
            .unwrap_or(0);
        let max_slots = blocks
            .iter()
            .map(|(_, b)| b.info().slots())
            .max()
            .unwrap_or(0);
        let all_slots = gather_at.len();
        let mut net = Network {
            blocks,
            gather_at,
            live_slots,
            row_at,
            entries,
            row_owner,
            balances,
            balance_names,
            names,
            units,
            fluids,
            settings,
            aliases,
            n_eq,
            n_rel: rel,
            any_continuous: continuous.contains(&true),
            flips: vec![0; continuous.len()],
            continuous,
            switched: 0,
            unsettled: false,
            scratch_g: vec![0.0; max_relations],
            modes: vec![false; rel],
            ops,
            held: vec![false; rel],
            semi_smooth: false,
            discrete: disc,
            scratch_y: vec![0.0; all_slots],
            scratch_yp: vec![0.0; all_slots],
            scratch_r: vec![0.0; max_slots],
            pattern: Vec::new(),
            base_pattern: Vec::new(),
            jac: JacobianValues::default(),
            n_base: 0,
            reduction: None,
            unreduced: None,
            yhat: Vec::new(),
            warnings: Vec::new(),
        };
        net.n_base = net.names.len();
        net.base_pattern = net.full_pattern();
        net.pattern = net.base_pattern.clone();
        net.jac = JacobianValues::new(&net.blocks, &net.pattern);
        net.check_structure()?;
        net.reduce_index();
        Ok(net)
    }

    /// Names of the unknowns (`block.var`, `block.A.p`).
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// What the build noticed but did not refuse (a signal source whose
    /// outputs go nowhere); a run's [`Results::warnings`](crate::results::Results::warnings) start with them.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// SI units of the unknowns.
    pub fn units(&self) -> &[String] {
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

    /// Names of the equations, in order (a differentiated one: `d/dt of` its name).
    pub fn equation_name(&self, i: usize) -> String {
        if let Some(red) = self.reduction.as_ref().filter(|_| i >= self.n_eq) {
            return match red.differentiated.get(i - self.n_eq) {
                Some(&d) => format!("d/dt of {}", self.equation_name(d)),
                None => format!("equation {i}"),
            };
        }
        if let Some(&(bi, local)) = self.row_owner.get(i) {
            return format!("`{}` equation {local}", self.blocks[bi].0);
        }
        let bal = i - self.row_owner.len();
        self.balance_names.get(bal).cloned().unwrap_or_default()
    }

    /// The row of block `name`'s first equation, if it has one.
    pub fn block_row(&self, name: &str) -> Option<usize> {
        self.row_owner
            .iter()
            .position(|&(bi, local)| local == 0 && self.blocks[bi].0 == name)
    }

    /// Whether block `name` is a signal [`Source`](crate::signal::Source).
    pub fn is_source(&self, name: &str) -> bool {
        self.blocks
            .iter()
            .any(|(n, b)| n == name && b.info().name == "Source")
    }

    /// The unknown (or zero) behind slot `s` of block `bi`.
    fn slot(&self, bi: usize, s: usize) -> Slot {
        match self.gather_at[self.entries[bi].slot_start + s] {
            NONE => Slot::Zero,
            u => Slot::Unknown(u as usize),
        }
    }

    /// The network row of block `bi`'s equation `i` (None: solved by alias
    /// elimination).
    fn row(&self, bi: usize, i: usize) -> Option<usize> {
        match self.row_at[self.entries[bi].row_start + i] {
            NONE => None,
            r => Some(r as usize),
        }
    }

    /// The unknown (or zero) behind each of block `bi`'s own variables.
    fn own_slots(&self, bi: usize) -> impl Iterator<Item = Slot> + '_ {
        let e = &self.entries[bi];
        (e.slots - e.info.variables.len()..e.slots).map(move |s| self.slot(bi, s))
    }

    /// Start values of all unknowns. An unknown that several variables
    /// share (alias elimination) takes a high-priority start value over a
    /// low one, the first of each kind.
    pub fn start(&self) -> Vec<f64> {
        let n = self.names.len();
        let (mut y, mut set, mut high) = (vec![0.0; n], vec![false; n], vec![false; n]);
        for (bi, (_, b)) in self.blocks.iter().enumerate() {
            let info = b.info();
            let mut v = vec![0.0; info.variables.len()];
            b.start(&mut v);
            for ((slot, value), var) in self.own_slots(bi).zip(v).zip(info.variables) {
                let Slot::Unknown(u) = slot else { continue };
                let is_high = var.priority == Priority::High;
                if (is_high && !high[u]) || !set[u] {
                    y[u] = value;
                    set[u] = true;
                    high[u] |= is_high;
                }
            }
        }
        y
    }

    /// Which unknowns have high-priority start values (any variable behind them).
    pub fn high_priority(&self) -> Vec<bool> {
        let mut v = vec![false; self.names.len()];
        for (bi, (_, b)) in self.blocks.iter().enumerate() {
            for (slot, var) in self.own_slots(bi).zip(b.info().variables) {
                if let Slot::Unknown(u) = slot {
                    v[u] |= var.priority == Priority::High;
                }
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

    /// Copies the slots of block `bi` from (y, y') into its scratch.
    #[inline]
    fn gather(&mut self, bi: usize, y: &[f64], yp: &[f64]) {
        let e = &self.entries[bi];
        copy_slots(
            &self.live_slots[e.live_start..e.live_end],
            y,
            yp,
            &mut self.scratch_y,
            &mut self.scratch_yp,
        );
    }

    /// Copies every block's slots from (y, y') into the scratch: one pass
    /// before an evaluation of the whole network.
    fn gather_all(&mut self, y: &[f64], yp: &[f64]) {
        copy_slots(
            &self.live_slots,
            y,
            yp,
            &mut self.scratch_y,
            &mut self.scratch_yp,
        );
    }

    /// Sets the modes at a located event: a relation whose function crossed
    /// zero takes the truth value of the side it crossed to (`dirs[k]` = +1:
    /// g now positive, −1: negative), since g may be exactly zero at the
    /// reported root; the others follow the sign of their function.
    pub(crate) fn set_modes_at_event(&mut self, t: f64, y: &[f64], yp: &[f64], dirs: &[i32]) {
        self.set_modes(t, y, yp);
        for (k, op) in self.ops.iter().enumerate() {
            match dirs.get(k) {
                Some(1) => self.modes[k] = op.holds(f64::MIN_POSITIVE),
                Some(-1) => self.modes[k] = op.holds(-f64::MIN_POSITIVE),
                _ => {}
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
            let yhat = self.take_velocities(y, yp);
            self.gather(bi, y, velocities(&yhat, yp));
            self.yhat = yhat;
            let slots = self.entries[k].slot_range();
            let nd = info.discrete.len();
            let old: Vec<f64> = self.discrete[doff..doff + nd].to_vec();
            let mut new = old.clone();
            let e = Eval {
                t,
                y: &self.scratch_y[slots.clone()],
                yp: &self.scratch_yp[slots],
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

    /// Relation `rel` of the network for messages: its block, the block's
    /// type and the relation's name in the block's equations (`modeK`, as
    /// `hydro block NAME` lists them).
    pub(crate) fn relation_name(&self, rel: usize) -> String {
        self.entries
            .iter()
            .find(|e| (e.relation_offset..e.relation_offset + e.relations).contains(&rel))
            .map_or_else(
                || format!("relation {rel}"),
                |e| {
                    format!(
                        "`mode{}` of `{}` ({})",
                        rel - e.relation_offset,
                        self.blocks[e.block].0,
                        e.info.name
                    )
                },
            )
    }

    /// From now on relation `rel`, a located switch whose laws agree on
    /// its surface, is followed as the `no_event` ones are: no root
    /// function, its mode set from its sign at every evaluation and at each
    /// step's end (what `simulate` does to one that keeps crossing at one
    /// instant, its state on the surface).
    pub(crate) fn follow_instead(&mut self, rel: usize) {
        self.continuous[rel] = true;
        self.any_continuous = true;
        let continuous = &self.continuous;
        for e in &mut self.entries {
            let rels = e.relation_offset..e.relation_offset + e.relations;
            if rels.contains(&rel) {
                e.continuous = true;
                e.events = rels.clone().any(|j| !continuous[j]);
            }
        }
    }

    /// The current modes (for event actions).
    pub(crate) fn modes(&self) -> Vec<bool> {
        self.modes.clone()
    }

    /// Sets the modes to `modes` (as [`Network::modes`] gave them).
    pub(crate) fn set_mode_values(&mut self, modes: &[bool]) {
        self.modes.copy_from_slice(modes);
    }

    /// Sets every mode from the sign of its zero-crossing function at (t, y, y').
    pub(crate) fn set_modes(&mut self, t: f64, y: &[f64], yp: &[f64]) -> bool {
        self.update_modes(t, y, yp, false)
    }

    /// Every relation's function at (t, y, y') into `g`, the continuous
    /// switches following the state first. With `events_only`, a block
    /// whose relations are all continuous switches is left out (its
    /// entries of `g` are left as they are).
    fn zero_crossings(&mut self, t: f64, y: &[f64], yp: &[f64], g: &mut [f64], events_only: bool) {
        let yhat = self.take_velocities(y, yp);
        for k in 0..self.entries.len() {
            let (bi, roff) = (self.entries[k].block, self.entries[k].relation_offset);
            let nr = self.entries[k].relations;
            if nr == 0 || (events_only && !self.entries[k].events) {
                continue;
            }
            self.gather(bi, y, velocities(&yhat, yp));
            self.follow(k, t);
            self.blocks[bi]
                .1
                .zero_crossings(&self.eval_of(k, t), &mut g[roff..roff + nr]);
        }
        self.yhat = yhat;
    }

    /// Block entry `k`'s equations at the gathered slots into their rows
    /// of `r` (`rb`, the scratch the caller took once, for a block whose
    /// rows are not in place), its continuous switches following first.
    #[inline(always)]
    fn entry_residual(&mut self, k: usize, t: f64, r: &mut [f64], rb: &mut [f64]) {
        let e = &self.entries[k];
        let (bi, nv, in_place) = (e.block, e.equations, e.rows_in_place);
        let out = match in_place {
            Some(first) => &mut r[first..first + nv],
            None => &mut rb[..nv],
        };
        if self.entries[k].continuous {
            self.follow_switches(k, t, Some(out));
        } else {
            self.blocks[bi].1.residual(&self.eval_of(k, t), out);
        }
        if in_place.is_none() {
            // the entry is read again after the block's call rather than
            // kept across it: held over the dyn call, its fields cost the
            // 18 demos 0.37 % more instructions (805.3M → 808.3M, callgrind)
            let rows = self.entries[k].row_start..self.entries[k].row_start + nv;
            for (&row, v) in self.row_at[rows].iter().zip(rb.iter()) {
                if row != NONE {
                    r[row as usize] = *v;
                }
            }
        }
    }

    /// The continuous switches of entry `k` follow the gathered state: each
    /// mode is set from the sign of its function (twice, since one switch's
    /// function may depend on another's side, as an orifice's critical
    /// pressure on its opening's ramp), unless it is exactly zero or the
    /// switch flipped [`MAX_FLIPS`] times in this correction already.
    #[inline(always)]
    fn follow(&mut self, k: usize, t: f64) {
        if self.entries[k].continuous {
            self.follow_switches(k, t, None);
        }
    }

    /// [`Network::follow`] for an entry with continuous switches; with
    /// `r`, the block's residual at the modes it settles on is written
    /// there too, from the evaluation that found them settled
    /// ([`Block::residual_crossings`](crate::component::Block::residual_crossings)),
    /// or evaluated at the last modes where they did not settle.
    fn follow_switches(&mut self, k: usize, t: f64, mut r: Option<&mut [f64]>) {
        let (bi, roff, nr) = (
            self.entries[k].block,
            self.entries[k].relation_offset,
            self.entries[k].relations,
        );
        let rels = roff..roff + nr;
        let mut g = std::mem::take(&mut self.scratch_g);
        let mut settled = false;
        for _ in 0..2 {
            let (block, e) = (&self.blocks[bi].1, self.eval_of(k, t));
            match r.as_deref_mut() {
                Some(r) => block.residual_crossings(&e, r, &mut g[..nr]),
                None => block.zero_crossings(&e, &mut g[..nr]),
            }
            let mut changed = false;
            for ((((gj, mode), flips), op), continuous) in g[..nr]
                .iter()
                .zip(&mut self.modes[rels.clone()])
                .zip(&mut self.flips[rels.clone()])
                .zip(&self.ops[rels.clone()])
                .zip(&self.continuous[rels.clone()])
            {
                if !*continuous || *gj == 0.0 {
                    continue;
                }
                let m = op.holds(*gj);
                if m != *mode {
                    if *flips >= MAX_FLIPS {
                        self.unsettled = true;
                        continue;
                    }
                    *mode = m;
                    *flips += 1;
                    changed = true;
                }
            }
            if !changed {
                settled = true;
                break;
            }
            self.switched += 1;
        }
        self.unsettled |= !settled;
        self.scratch_g = g;
        if let (false, Some(r)) = (settled, r) {
            self.blocks[bi].1.residual(&self.eval_of(k, t), r);
        }
    }

    /// Event iteration: re-evaluates the modes; with `keep_zero`, a relation
    /// whose function is exactly zero keeps its mode (it sits on its switching
    /// point, where the side is set by the crossing). Returns whether any changed.
    pub(crate) fn update_modes(&mut self, t: f64, y: &[f64], yp: &[f64], keep_zero: bool) -> bool {
        self.flips.iter_mut().for_each(|f| *f = 0);
        let mut g = vec![0.0; self.n_rel];
        self.zero_crossings(t, y, yp, &mut g, false);
        let mut changed = false;
        for (k, op) in self.ops.iter().enumerate() {
            if (keep_zero && g[k] == 0.0) || self.held[k] {
                continue;
            }
            let m = op.holds(g[k]);
            changed |= m != self.modes[k];
            self.modes[k] = m;
        }
        changed
    }

    fn full_pattern(&self) -> Vec<Nonzero> {
        let mut p = Vec::new();
        for e in &self.entries {
            let info = self.blocks[e.block].1.info();
            for (k, (i, s)) in info.jac_y.iter().enumerate() {
                if let (Some(row), Slot::Unknown(u)) = (
                    self.row(e.block, *i as usize),
                    self.slot(e.block, *s as usize),
                ) {
                    p.push(Nonzero::new(row, u, Source::Y(e.block, k), false));
                }
            }
            for (k, (i, s)) in info.jac_yp.iter().enumerate() {
                if let (Some(row), Slot::Unknown(u)) = (
                    self.row(e.block, *i as usize),
                    self.slot(e.block, *s as usize),
                ) {
                    p.push(Nonzero::new(row, u, Source::Yp(e.block, k), true));
                }
            }
        }
        let base = self.n_eq - self.balances.len();
        for (k, bal) in self.balances.iter().enumerate() {
            for (u, sign) in bal {
                p.push(Nonzero::new(base + k, *u, Source::Const(*sign), false));
            }
        }
        p
    }

    /// Which unknowns of the circuit as built are differential.
    fn base_differential(&self) -> Vec<bool> {
        let mut d = vec![false; self.n_base];
        for nz in &self.base_pattern {
            d[nz.col] |= nz.cj;
        }
        d
    }

    /// The index reduction applied at assembly, if any: which equations
    /// were differentiated and which derivatives became dummy unknowns.
    pub fn index_reduction(&self) -> Option<IndexReduction> {
        let red = self.reduction.as_ref()?;
        Some(IndexReduction {
            differentiated: red
                .differentiated
                .iter()
                .map(|&i| self.equation_name(i))
                .collect(),
            dummy_derivatives: (0..red.dummies.len())
                .map(|k| self.names[self.n_base + k].clone())
                .collect(),
        })
    }

    /// Reduces a circuit of index two to index one, or records why not.
    fn reduce_index(&mut self) {
        if !self.high_index() {
            return;
        }
        match self.dummy_derivatives() {
            Ok((differentiated, dummies)) => self.apply_reduction(differentiated, dummies),
            Err(note) => self.unreduced = Some(note),
        }
    }

    /// Pantelides' algorithm on the circuit's structure, then the dummy
    /// derivatives chosen at the start values: (differentiated equations,
    /// unknowns whose derivative is a dummy).
    fn dummy_derivatives(&mut self) -> Result<(Vec<usize>, Vec<usize>), String> {
        let n = self.n_base;
        let mut eqs = vec![Vec::new(); self.n_eq];
        for nz in &self.base_pattern {
            let occ = (nz.col, u32::from(nz.cj));
            if !eqs[nz.row].contains(&occ) {
                eqs[nz.row].push(occ);
            }
        }
        let inc = Incidence { eqs, n_vars: n };
        let orders = index::pantelides(&inc, 1).map_err(|deep| {
            let eqs: Vec<String> = deep.equations.iter().map(|&i| self.equation_name(i)).collect();
            let vars: Vec<String> = deep.unknowns.iter().map(|&u| format!("`{}`", self.names[u])).collect();
            format!(
                "the circuit is of index three or more: its constraints ({}) fix {} only through \
                 second derivatives, and hydro reduces the index of circuits that need first \
                 derivatives only; put a compliance or a resistance between the source and the state",
                eqs.join(", "),
                vars.join(", ")
            )
        })?;
        let differentiated: Vec<usize> = (0..self.n_eq)
            .filter(|&i| orders.equations[i] > 0)
            .collect();
        let n_block_eqs = self.n_eq - self.balances.len();
        for &i in differentiated.iter().filter(|&&i| i < n_block_eqs) {
            let (bi, local) = self.block_equation(i);
            if !self.blocks[bi]
                .1
                .info()
                .dt
                .equations
                .contains(&(local as u32))
            {
                return Err(format!(
                    "the circuit is of index two and reducing it differentiates {}, which has no \
                     time derivative (a derivative appears in it)",
                    self.equation_name(i)
                ));
            }
        }
        // candidates: derivatives the differentiated equations contain
        let was_algebraic: Vec<bool> = self.base_differential().iter().map(|d| !d).collect();
        let mut candidates: Vec<usize> = Vec::new();
        for nz in self.base_pattern.iter().filter(|nz| !nz.cj) {
            if orders.equations[nz.row] > 0 && !candidates.contains(&nz.col) {
                candidates.push(nz.col);
            }
        }
        candidates.sort_unstable();
        // their coefficients: dF/dy of the differentiated equations at the start values
        let y0 = self.start();
        let zeros = vec![0.0; y0.len()];
        self.set_modes(0.0, &y0, &zeros);
        let mut values = vec![0.0; self.pattern.len()];
        DaeSystem::jacobian(self, 0.0, &y0, &zeros, 0.0, &mut values);
        let row_of = |i: usize| differentiated.iter().position(|&d| d == i);
        let col_of = |u: usize| candidates.iter().position(|&c| c == u);
        let mut h = vec![vec![0.0; candidates.len()]; differentiated.len()];
        let mut pattern = vec![vec![false; candidates.len()]; differentiated.len()];
        for (nz, v) in self.base_pattern.iter().zip(&values) {
            if let (false, Some(r), Some(c)) = (nz.cj, row_of(nz.row), col_of(nz.col)) {
                // a coefficient that cannot be evaluated at the start values counts as zero
                h[r][c] += if v.is_finite() { *v } else { 0.0 };
                pattern[r][c] = true;
            }
        }
        let prefer: Vec<bool> = candidates.iter().map(|&u| was_algebraic[u]).collect();
        let chosen = index::select_dummies(&h, &pattern, &prefer).ok_or_else(|| {
            format!(
                "the circuit is of index two but no choice of states is consistent with its \
                 constraints ({})",
                differentiated
                    .iter()
                    .map(|&i| self.equation_name(i))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })?;
        Ok((
            differentiated,
            chosen.into_iter().map(|c| candidates[c]).collect(),
        ))
    }

    /// The block and block equation of network equation `i` (a block equation).
    fn block_equation(&self, i: usize) -> (usize, usize) {
        self.row_owner[i]
    }

    /// Appends the dummy unknowns and the differentiated equations.
    fn apply_reduction(&mut self, differentiated: Vec<usize>, dummies: Vec<usize>) {
        let n = self.n_base;
        let mut dummy_of = vec![None; n];
        for (k, &u) in dummies.iter().enumerate() {
            dummy_of[u] = Some(k);
            let unit = if self.units[u] == "1" {
                "1/s".to_string()
            } else {
                format!("{}/s", self.units[u])
            };
            self.names.push(format!("der({})", self.names[u]));
            self.units.push(unit);
        }
        // a derivative that is a dummy is read from its unknown, without cj
        let velocity = |col: usize, src: Source| match dummy_of[col] {
            Some(k) => Nonzero::new(0, n + k, src, false),
            None => Nonzero::new(0, col, src, true),
        };
        let mut pattern: Vec<Nonzero> = self
            .base_pattern
            .iter()
            .map(|nz| {
                if nz.cj {
                    Nonzero {
                        row: nz.row,
                        ..velocity(nz.col, nz.src)
                    }
                } else {
                    *nz
                }
            })
            .collect();
        let n_block_eqs = self.n_eq - self.balances.len();
        let mut blocks: Vec<(usize, Vec<(usize, usize)>)> = Vec::new();
        let mut balances = Vec::new();
        for (d, &i) in differentiated.iter().enumerate() {
            let row = self.n_eq + d;
            if i >= n_block_eqs {
                let k = i - n_block_eqs;
                balances.push((k, row));
                for &(u, s) in &self.balances[k] {
                    pattern.push(Nonzero {
                        row,
                        ..velocity(u, Source::Const(s))
                    });
                }
                continue;
            }
            let (bi, local) = self.block_equation(i);
            match blocks.iter_mut().find(|(b, _)| *b == bi) {
                Some((_, rows)) => rows.push((local, row)),
                None => blocks.push((bi, vec![(local, row)])),
            }
            let dt = &self.blocks[bi].1.info().dt;
            for (k, (eq, s)) in dt.jac_y.iter().enumerate() {
                if let (true, Slot::Unknown(u)) =
                    (*eq as usize == local, self.slot(bi, *s as usize))
                {
                    pattern.push(Nonzero::new(row, u, Source::DtY(bi, k), false));
                }
            }
            for (k, (eq, s)) in dt.jac_yp.iter().enumerate() {
                if let (true, Slot::Unknown(u)) =
                    (*eq as usize == local, self.slot(bi, *s as usize))
                {
                    pattern.push(Nonzero {
                        row,
                        ..velocity(u, Source::DtYp(bi, k))
                    });
                }
            }
        }
        let max_vars = self
            .blocks
            .iter()
            .map(|(_, b)| b.info().variables.len())
            .max()
            .unwrap_or(0);
        self.yhat = vec![0.0; n];
        self.jac = JacobianValues::new(&self.blocks, &pattern);
        self.reduction = Some(Box::new(Reduction {
            differentiated,
            dummies,
            blocks,
            balances,
            r: vec![0.0; max_vars],
        }));
        self.pattern = pattern;
    }

    /// The slot derivatives the blocks see (y' with the dummies in place),
    /// taken out of `self` for the evaluation; put back with `self.yhat = ..`.
    /// Without a reduction it is empty and the blocks read y' itself
    /// ([`velocities`]): no copy on the evaluation path.
    fn take_velocities(&mut self, y: &[f64], yp: &[f64]) -> Vec<f64> {
        let mut v = std::mem::take(&mut self.yhat);
        if let Some(red) = &self.reduction {
            v.copy_from_slice(&yp[..self.n_base]);
            for (k, &u) in red.dummies.iter().enumerate() {
                v[u] = y[self.n_base + k];
            }
        }
        v
    }

    /// An evaluation of block `bi` at the gathered slots.
    #[inline(always)]
    fn eval_of(&self, k: usize, t: f64) -> Eval<'_> {
        let e = &self.entries[k];
        let slots = e.slot_range();
        Eval {
            t,
            y: &self.scratch_y[slots.clone()],
            yp: &self.scratch_yp[slots],
            modes: &self.modes[e.relation_offset..e.relation_offset + e.relations],
            discrete: &self.discrete[e.discrete_offset..e.discrete_offset + e.discrete],
            fluid: &self.fluids[e.block],
        }
    }

    /// Whether the DAE is structurally of index two or more: no matching of
    /// the equations to the algebraic unknowns and the derivatives of the
    /// differential ones (the unknowns of a consistent initialisation). An
    /// ideal velocity source driving a mass is such a circuit.
    pub fn high_index(&self) -> bool {
        !self.index_deficient_unknowns().is_empty()
    }

    /// For a circuit of index two or more whose index could not be reduced,
    /// a diagnostic naming the unknowns that a maximum matching leaves
    /// without an equation (states that constraints fix, as an ideal source
    /// imposing a chamber's pressure or a mass's velocity), the constraints
    /// and why. None for a circuit of index one or reduced to it.
    pub fn index_diagnostic(&self) -> Option<String> {
        let why = self.unreduced.as_ref()?;
        let left = self.index_deficient_unknowns();
        let names: Vec<&str> = left.iter().map(|&u| self.names[u].as_str()).collect();
        Some(format!(
            "{} cannot be solved for at initialisation, being fixed by constraints; {why}",
            names.join(", ")
        ))
    }

    /// Unknowns left unmatched when the equations are matched to the
    /// algebraic unknowns and the derivatives of the differential ones.
    fn index_deficient_unknowns(&self) -> Vec<usize> {
        let d = self.base_differential();
        let n = self.n_base;
        let mut adj = vec![Vec::new(); self.n_eq];
        for nz in &self.base_pattern {
            let (r, c) = (nz.row, nz.col);
            if nz.cj == d[c] && !adj[r].contains(&c) {
                adj[r].push(c);
            }
        }
        let mut match_col = vec![usize::MAX; n];
        let mut visited = Visited::new(n);
        for r in 0..self.n_eq {
            augment(r, &adj, &mut match_col, &mut visited);
        }
        (0..n).filter(|&c| match_col[c] == usize::MAX).collect()
    }

    /// Maximum matching of equations to unknowns on the structure of dF/dy + dF/dy'.
    fn check_structure(&self) -> Result<(), BuildError> {
        let n = self.names.len();
        let mut adj = vec![Vec::new(); self.n_eq];
        for &Nonzero { row: r, col: c, .. } in &self.base_pattern {
            if !adj[r].contains(&c) {
                adj[r].push(c);
            }
        }
        let mut match_col = vec![usize::MAX; n];
        let mut matched_rows = vec![false; self.n_eq];
        let mut visited = Visited::new(n);
        for r in 0..self.n_eq {
            if augment(r, &adj, &mut match_col, &mut visited) {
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

/// The slot derivatives the blocks read: y' with the dummies in place if
/// the index was reduced (`yhat`), else y' itself.
fn velocities<'a>(yhat: &'a [f64], yp: &'a [f64]) -> &'a [f64] {
    if yhat.is_empty() { yp } else { yhat }
}

/// The gather of `live` (slot, unknown) pairs from (y, y') into the slot
/// scratch (`sy`, `syp`).
#[inline(always)]
fn copy_slots(live: &[(u32, u32)], y: &[f64], yp: &[f64], sy: &mut [f64], syp: &mut [f64]) {
    // slices of one length each: one bounds check covers both of a pair
    let m = y.len().min(yp.len());
    let (y, yp) = (&y[..m], &yp[..m]);
    let k = sy.len().min(syp.len());
    let (sy, syp) = (&mut sy[..k], &mut syp[..k]);
    for &(s, u) in live {
        let (s, u) = (s as usize, u as usize);
        sy[s] = y[u];
        syp[s] = yp[u];
    }
}

/// Every block's Jacobian values in one buffer: block `bi`'s dF/dy values
/// from `at[bi][0]`, its dF/dy' values from `at[bi][1]`, those of its
/// equations' time derivatives (an index-reduced circuit's) from
/// `at[bi][2]` and `at[bi][3]`, up to `at[bi][4]` (zero where the index
/// was not reduced); after every block, the pattern's constants.
/// `source[i]` is where entry i of the pattern reads its value, so that
/// forming the matrix is one gather.
#[derive(Default)]
struct JacobianValues {
    values: Vec<f64>,
    at: Vec<[usize; 5]>,
    source: Vec<u32>,
}

impl JacobianValues {
    fn new(blocks: &[(String, Box<dyn Block>)], pattern: &[Nonzero]) -> Self {
        let mut at = Vec::with_capacity(blocks.len());
        let mut end = 0;
        for (_, b) in blocks {
            let info = b.info();
            let lens = [
                info.jac_y.len(),
                info.jac_yp.len(),
                info.dt.jac_y.len(),
                info.dt.jac_yp.len(),
            ];
            let mut offsets = [end; 5];
            for (i, len) in lens.iter().enumerate() {
                offsets[i + 1] = offsets[i] + len;
            }
            end = offsets[4];
            at.push(offsets);
        }
        let mut values = vec![0.0; end];
        let source = pattern
            .iter()
            .map(|nz| {
                let i = match nz.src {
                    Source::Y(b, k) => at[b][0] + k,
                    Source::Yp(b, k) => at[b][1] + k,
                    Source::DtY(b, k) => at[b][2] + k,
                    Source::DtYp(b, k) => at[b][3] + k,
                    Source::Const(c) => {
                        values.push(c);
                        values.len() - 1
                    }
                };
                i as u32
            })
            .collect();
        JacobianValues { values, at, source }
    }
}

/// Where a Jacobian value comes from.
#[derive(Clone, Copy, Debug)]
enum Source {
    /// A block's dF/dy value k.
    Y(usize, usize),
    /// A block's dF/dy' value k.
    Yp(usize, usize),
    /// A block's d(dF/dt)/dy value k.
    DtY(usize, usize),
    /// A block's d(dF/dt)/dy' value k.
    DtYp(usize, usize),
    /// A balance coefficient.
    Const(f64),
}

/// One non-zero of the iteration matrix: its value is the source's, times
/// cj where it is the derivative with respect to a y' the BDF forms.
#[derive(Clone, Copy, Debug)]
struct Nonzero {
    row: usize,
    col: usize,
    src: Source,
    cj: bool,
}

impl Nonzero {
    fn new(row: usize, col: usize, src: Source, cj: bool) -> Self {
        Nonzero { row, col, src, cj }
    }
}

/// No unknown (a grounded slot) or no row (an equation solved by alias
/// elimination) in [`Network::gather_at`] and [`Network::row_at`].
const NONE: u32 = u32::MAX;

/// How often a continuous switch may flip within one correction before it
/// is frozen there (A → B → A: Newton cycling between a kink's two sides).
const MAX_FLIPS: u8 = 2;

impl DaeSystem for Network {
    fn len(&self) -> usize {
        self.names.len()
    }

    fn equation_name(&self, i: usize) -> String {
        Network::equation_name(self, i)
    }

    fn unknown_name(&self, i: usize) -> String {
        format!("`{}`", self.names()[i])
    }
    fn mode_contradicts(&self, k: usize, g: f64) -> bool {
        !self.continuous[k]
            && self
                .ops
                .get(k)
                .is_some_and(|op| op.holds(g) != self.modes[k])
    }

    fn begin_correction(&mut self) {
        if self.any_continuous {
            self.flips.iter_mut().for_each(|f| *f = 0);
        }
    }

    fn settle_continuous(&mut self, t: f64, y: &[f64], yp: &[f64]) -> bool {
        if !self.any_continuous {
            return false;
        }
        self.begin_correction();
        let before = self.switched;
        let yhat = self.take_velocities(y, yp);
        for k in 0..self.entries.len() {
            if self.entries[k].continuous {
                self.gather(self.entries[k].block, y, velocities(&yhat, yp));
                self.follow(k, t);
            }
        }
        self.yhat = yhat;
        self.switched != before
    }

    fn residual(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), ResidualError> {
        let yhat = self.take_velocities(y, yp);
        let mut rb = std::mem::take(&mut self.scratch_r);
        self.gather_all(y, velocities(&yhat, yp));
        for k in 0..self.entries.len() {
            self.entry_residual(k, t, r, &mut rb);
        }
        self.scratch_r = rb;
        let base = self.n_eq - self.balances.len();
        for (k, bal) in self.balances.iter().enumerate() {
            r[base + k] = bal.iter().map(|(u, s)| s * y[*u]).sum();
        }
        if let Some(mut red) = self.reduction.take() {
            for (bi, rows) in &red.blocks {
                self.blocks[*bi]
                    .1
                    .time_derivative(&self.eval_of(*bi, t), &mut red.r);
                for &(local, row) in rows {
                    r[row] = red.r[local];
                }
            }
            for &(k, row) in &red.balances {
                r[row] = self.balances[k].iter().map(|(u, s)| s * yhat[*u]).sum();
            }
            self.reduction = Some(red);
        }
        self.yhat = yhat;
        Ok(())
    }

    fn pattern(&self) -> Vec<(usize, usize)> {
        self.pattern.iter().map(|nz| (nz.row, nz.col)).collect()
    }

    /// The equations of the blocks with relations (modes, switches): the
    /// laws whose slope can change within a step, as an orifice's or a
    /// valve area's at its kinks, where a matrix formed on one side misjudges
    /// a correction on the other. Checking every block cost the 18 demos
    /// 1.19x their instructions, these 1.07x (callgrind).
    fn verified_rows(&self) -> Option<Vec<bool>> {
        let mut rows = vec![false; self.names.len()];
        for e in self.entries.iter().filter(|e| e.relations > 0) {
            let nv = e.equations;
            match e.rows_in_place {
                Some(first) => rows[first..first + nv].iter_mut().for_each(|v| *v = true),
                None => {
                    for &row in &self.row_at[e.row_start..e.row_start + nv] {
                        if row != NONE {
                            rows[row as usize] = true;
                        }
                    }
                }
            }
        }
        Some(rows)
    }

    /// Every block with a continuous switch is among those
    /// [`DaeSystem::verify_residual`] evaluates, each following its switches
    /// first.
    fn verified_settled(&self) -> bool {
        !self.unsettled
    }

    /// Gathers and evaluates the blocks with relations only.
    fn verify_residual(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), ResidualError> {
        self.unsettled = false;
        let yhat = self.take_velocities(y, yp);
        let mut rb = std::mem::take(&mut self.scratch_r);
        for k in 0..self.entries.len() {
            if self.entries[k].relations > 0 {
                self.gather(k, y, velocities(&yhat, yp));
                self.entry_residual(k, t, r, &mut rb);
            }
        }
        self.scratch_r = rb;
        self.yhat = yhat;
        Ok(())
    }

    fn jacobian(&mut self, t: f64, y: &[f64], yp: &[f64], cj: f64, values: &mut [f64]) {
        let yhat = self.take_velocities(y, yp);
        self.gather_all(y, velocities(&yhat, yp));
        let mut buf = std::mem::take(&mut self.jac.values);
        for k in 0..self.entries.len() {
            let bi = self.entries[k].block;
            self.follow(k, t);
            let [y0, yp0, dt0, _, _] = self.jac.at[bi];
            let (jy, jyp) = buf[y0..dt0].split_at_mut(yp0 - y0);
            self.blocks[bi].1.jacobian(&self.eval_of(k, t), jy, jyp);
        }
        if let Some(red) = &self.reduction {
            for (bi, _) in &red.blocks {
                let [_, _, dt0, dtp0, end] = self.jac.at[*bi];
                let (jy, jyp) = buf[dt0..end].split_at_mut(dtp0 - dt0);
                self.blocks[*bi]
                    .1
                    .time_derivative_jacobian(&self.eval_of(*bi, t), jy, jyp);
            }
        }
        for ((v, nz), &at) in values.iter_mut().zip(&self.pattern).zip(&self.jac.source) {
            let x = buf[at as usize];
            *v = if nz.cj { cj * x } else { x };
        }
        self.jac.values = buf;
        self.yhat = yhat;
    }

    fn differential(&self) -> Vec<bool> {
        let mut d = vec![false; self.names.len()];
        for nz in &self.pattern {
            d[nz.col] |= nz.cj;
        }
        d
    }

    fn n_roots(&self) -> usize {
        self.n_rel
    }

    fn refresh_modes(&mut self, t: f64, y: &[f64], yp: &[f64]) -> bool {
        self.semi_smooth && self.update_modes(t, y, yp, true)
    }

    fn root_support(&self) -> Option<Vec<usize>> {
        // with the index reduced, blocks read y' with the dummy derivatives in place
        if self.reduction.is_some() {
            return None;
        }
        let mut read: Vec<usize> = self
            .entries
            .iter()
            .filter(|e| e.events)
            .flat_map(|e| &self.gather_at[e.slot_range()])
            .filter(|&&u| u != NONE)
            .map(|&u| u as usize)
            .collect();
        read.sort_unstable();
        read.dedup();
        Some(read)
    }

    fn roots(&mut self, t: f64, y: &[f64], yp: &[f64], g: &mut [f64]) {
        self.begin_correction();
        self.zero_crossings(t, y, yp, g, true);
        for (g, c) in g.iter_mut().zip(&self.continuous) {
            if *c {
                *g = 1.0;
            }
        }
    }
}
