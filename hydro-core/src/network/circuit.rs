//! The circuit builder and its structural checks.

use crate::component::{
    Block, BlockId, Component, Input, Output, ParamError, Port, Role, domain::DomainType,
};

use super::assemble::{Network, Slot};
use std::sync::atomic::{AtomicU64, Ordering};

/// A structural or parameter error found before any numerics.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BuildError {
    /// Two blocks with one name.
    #[error("two blocks are named `{0}`")]
    DuplicateName(String),
    /// Parameter values refused by a block.
    #[error("block `{block}`: {}", errors.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("; "))]
    Parameters {
        /// Block name.
        block: String,
        /// What the block refused.
        errors: Vec<ParamError>,
    },
    /// A conserving port connected to nothing.
    #[error("port `{0}` is not connected")]
    UnconnectedPort(String),
    /// A signal input with no source.
    #[error("signal input `{0}` has no source")]
    UnconnectedInput(String),
    /// A signal input with two sources.
    #[error("signal input `{input}` is driven by both `{first}` and `{second}`")]
    TwoSources {
        /// The input.
        input: String,
        /// First source.
        first: String,
        /// Second source.
        second: String,
    },
    /// A hydraulic loop without a fluid block.
    #[error("hydraulic loop of {} has no Hydraulic Fluid or Custom Hydraulic Fluid block", .0.join(", "))]
    NoFluid(Vec<String>),
    /// A hydraulic loop with more than one fluid block.
    #[error("hydraulic loop has {} fluid blocks ({}); exactly one is allowed", .0.len(), .0.join(", "))]
    TwoFluids(Vec<String>),
    /// Two Solver Configuration blocks.
    #[error("more than one Solver Configuration block: {}", .0.join(", "))]
    TwoSolverConfigurations(Vec<String>),
    /// A port handle that is not one of this circuit's (from another
    /// circuit, or made by hand with a bad index).
    #[error("{0} is not a port of this circuit (a handle from another circuit?)")]
    ForeignPort(String),
    /// Several independent mistakes, each as it would be reported alone
    /// (every refused parameter, unconnected port or input, duplicate
    /// name and foreign handle of the circuit), in the order of the blocks.
    #[error("{} mistakes:\n  {}", .0.len(), .0.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("\n  "))]
    Several(Vec<BuildError>),
    /// Two nodes of different domains connected by index.
    #[error("`{0}` is {1} and `{2}` is {3}: they cannot be connected")]
    DomainMismatch(String, &'static str, String, &'static str),
    /// Two ports of different kinds connected by name (a conserving port
    /// to a signal, or two signal inputs).
    #[error("`{0}` is {1} and `{2}` is {3}: they cannot be connected")]
    KindMismatch(String, String, String, String),
    /// Equations and unknowns cannot be matched one to one.
    #[error("structurally singular system: no equation determines {}; {} equations are left over ({})", .unknowns.join(", "), .equations.len(), .equations.join(", "))]
    StructurallySingular {
        /// Unknowns no equation can be matched to.
        unknowns: Vec<String>,
        /// Equations left without an unknown.
        equations: Vec<String>,
    },
}

/// A circuit under construction.
pub struct Circuit {
    /// This circuit's tag, which its block handles carry.
    id: u64,
    pub(crate) blocks: Vec<(String, Box<dyn Block>)>,
    pub(crate) links: Vec<((BlockId, usize), (BlockId, usize))>,
    pub(crate) signals: Vec<(Output, Input)>,
    deferred: Vec<(String, Vec<ParamError>)>,
    port_names: Vec<(String, (BlockId, usize))>,
    output_names: Vec<(String, Output, &'static str)>,
    /// Handles given to `connect`/`connect_signal` that are not this circuit's.
    foreign: Vec<String>,
    /// Composites being expanded, outermost first.
    expanding: Vec<String>,
    /// Composites nested too deep once: nothing more expands.
    too_deep: bool,
}

/// Anything a circuit holds under a name: a block, or a composite that adds its parts.
pub trait Addable {
    /// The port handles returned by [`Circuit::add`].
    type Ports;
    /// Adds `self` to `circuit` under `name`.
    fn add_to(self, circuit: &mut Circuit, name: &str) -> Self::Ports;
}

impl<C: Component> Addable for C {
    type Ports = C::Ports;
    fn add_to(self, circuit: &mut Circuit, name: &str) -> C::Ports {
        circuit.add_block(name, self)
    }
}

/// A port that can be connected to a `B`.
pub trait Connectable<B> {
    /// Records the connection in `circuit`.
    fn connect_in(self, circuit: &mut Circuit, b: B);
}

impl<D: DomainType> Connectable<Port<D>> for Port<D> {
    fn connect_in(self, circuit: &mut Circuit, b: Port<D>) {
        circuit.connect(self, b);
    }
}

impl Connectable<Input> for Output {
    fn connect_in(self, circuit: &mut Circuit, b: Input) {
        circuit.connect_signal(self, b);
    }
}

impl BuildError {
    /// One mistake as itself, several as [`BuildError::Several`].
    fn of(mut mistakes: Vec<BuildError>) -> BuildError {
        if mistakes.len() == 1 {
            mistakes.remove(0)
        } else {
            BuildError::Several(mistakes)
        }
    }

    /// Every mistake this error reports (itself, or those it gathers).
    pub fn mistakes(&self) -> Vec<&BuildError> {
        match self {
            BuildError::Several(list) => list.iter().collect(),
            one => vec![one],
        }
    }
}

impl Default for Circuit {
    fn default() -> Self {
        // tags from 1 (0 is no circuit's: `BlockId::NOWHERE`)
        static NEXT: AtomicU64 = AtomicU64::new(1);
        Circuit {
            id: NEXT.fetch_add(1, Ordering::Relaxed),
            blocks: Vec::new(),
            links: Vec::new(),
            signals: Vec::new(),
            deferred: Vec::new(),
            port_names: Vec::new(),
            output_names: Vec::new(),
            foreign: Vec::new(),
            expanding: Vec::new(),
            too_deep: false,
        }
    }
}

impl Circuit {
    /// An empty circuit.
    pub fn new() -> Self {
        Self::default()
    }

    /// The block `id` stands for here, if it is one of this circuit's.
    fn block(&self, id: BlockId) -> Option<&(String, Box<dyn Block>)> {
        if id.circuit() == self.id {
            self.blocks.get(id.index())
        } else {
            None
        }
    }

    /// Adds a block or a composite under `name`; returns its typed port handles.
    /// A composite's parts are named `name.part`.
    pub fn add<A: Addable>(&mut self, name: &str, item: A) -> A::Ports {
        item.add_to(self, name)
    }

    /// Adds one block under `name`.
    pub fn add_block<C: Component>(&mut self, name: &str, block: C) -> C::Ports {
        let id = BlockId::new(self.id, self.blocks.len());
        self.blocks.push((name.to_string(), Box::new(block)));
        C::ports(id)
    }

    /// Adds a block given as a trait object (a catalog entry's `make`, a
    /// block read from a model file); its nodes are addressed by index
    /// with [`Circuit::connect_nodes`], its signals with
    /// [`Circuit::connect_signal`].
    pub fn add_dyn(&mut self, name: &str, block: Box<dyn Block>) -> BlockId {
        let id = BlockId::new(self.id, self.blocks.len());
        self.blocks.push((name.to_string(), block));
        id
    }

    /// Connects node `a_node` of block `a` to node `b_node` of block `b`
    /// (indices into the blocks' `info().nodes`), checked now: both must
    /// exist and be of one domain. What typed ports check at compile time.
    pub fn connect_nodes(
        &mut self,
        a: BlockId,
        a_node: usize,
        b: BlockId,
        b_node: usize,
    ) -> Result<(), BuildError> {
        let node = |id: BlockId, k: usize| {
            self.block(id)
                .and_then(|(name, blk)| blk.info().nodes.get(k).map(|n| (name, n)))
        };
        // a refused composite's placeholder: its parameter errors, which
        // `build` reports first, say why it has no ports
        if (a == BlockId::NOWHERE || b == BlockId::NOWHERE) && !self.deferred.is_empty() {
            return Ok(());
        }
        let (Some((na, da)), Some((nb, db))) = (node(a, a_node), node(b, b_node)) else {
            return Err(BuildError::ForeignPort(format!(
                "node #{a_node} of block #{} or node #{b_node} of block #{}",
                a.index(),
                b.index()
            )));
        };
        if da.domain != db.domain {
            return Err(BuildError::DomainMismatch(
                format!("{na}.{}", da.name),
                da.domain.name(),
                format!("{nb}.{}", db.name),
                db.domain.name(),
            ));
        }
        self.links.push(((a, a_node), (b, b_node)));
        Ok(())
    }

    /// Names a composite's conserving port (`cyl.A`), so results can address `cyl.A.p`.
    pub fn name_port<D>(&mut self, name: &str, port: Port<D>) {
        self.port_names
            .push((name.to_string(), (port.block, port.index)));
    }

    /// Names a composite's signal output (`cyl.P`), declared in `unit`, so
    /// results can address it. A part's unit-agnostic output (a PS Add
    /// inside) takes the declared unit.
    pub fn name_output(&mut self, name: &str, output: Output, unit: &'static str) {
        self.output_names.push((name.to_string(), output, unit));
    }

    /// Deepest nesting of composites inside composites.
    pub const MAX_NESTING: usize = 64;

    /// A composite starts expanding its parts under `name`; false (and an
    /// error for [`Circuit::build`]) when composites nest deeper than
    /// [`Circuit::MAX_NESTING`], which only one that contains itself does.
    pub fn enter_composite(&mut self, name: &str) -> bool {
        if self.too_deep {
            return false;
        }
        if self.expanding.len() >= Self::MAX_NESTING {
            self.too_deep = true;
            let outer = self.expanding.first().cloned().unwrap_or_default();
            self.defer_errors(
                &outer,
                vec![ParamError {
                    param: "parts".into(),
                    message: format!(
                        "composites nest more than {} deep (at `{name}`): a composite contains \
                         itself",
                        Self::MAX_NESTING
                    ),
                }],
            );
            return false;
        }
        self.expanding.push(name.to_string());
        true
    }

    /// The composite last entered is expanded.
    pub fn leave_composite(&mut self) {
        self.expanding.pop();
    }

    /// Records parameter errors of a composite, reported by [`Circuit::build`].
    pub fn defer_errors(&mut self, block: &str, errors: Vec<ParamError>) {
        if !errors.is_empty() {
            self.deferred.push((block.to_string(), errors));
        }
    }

    /// Connects two ports of any kind that fit: two conserving ports of one
    /// domain, or a signal output to a signal input (what composites emit).
    pub fn wire<A: Connectable<B>, B>(&mut self, a: A, b: B) {
        a.connect_in(self, b);
    }

    /// Connects two conserving ports of one domain.
    pub fn connect<D: DomainType>(&mut self, a: Port<D>, b: Port<D>) {
        for p in [&a, &b] {
            let fits = self.block(p.block).is_some_and(|(_, blk)| {
                blk.info()
                    .nodes
                    .get(p.index)
                    .is_some_and(|n| n.domain == D::DOMAIN)
            });
            if !fits {
                self.foreign
                    .push(format!("port #{} of block #{}", p.index, p.block.index()));
            }
        }
        self.links.push(((a.block, a.index), (b.block, b.index)));
    }

    /// Connects a signal output to a signal input.
    pub fn connect_signal(&mut self, from: Output, to: Input) {
        let output_fits = self
            .block(from.block)
            .is_some_and(|(_, b)| from.var < b.info().variables.len());
        let input_fits = self
            .block(to.block)
            .is_some_and(|(_, b)| to.index < b.info().inputs.len());
        if !output_fits {
            self.foreign.push(format!(
                "output #{} of block #{}",
                from.var,
                from.block.index()
            ));
        }
        if !input_fits {
            self.foreign.push(format!(
                "input #{} of block #{}",
                to.index,
                to.block.index()
            ));
        }
        self.signals.push((from, to));
    }

    fn port_name(&self, b: BlockId, node: usize) -> String {
        let (name, blk) = &self.blocks[b.index()];
        format!("{name}.{}", blk.info().nodes[node].name)
    }

    /// Checks the circuit and assembles the network.
    pub fn build(mut self) -> Result<Network, BuildError> {
        // a refused composite returns placeholder handles: its parameter
        // errors say why, and what its ports were connected to is unknown,
        // so they are all that is reported
        if !self.deferred.is_empty() {
            let refused = self
                .deferred
                .iter()
                .map(|(block, errors)| BuildError::Parameters {
                    block: block.clone(),
                    errors: errors.clone(),
                });
            return Err(BuildError::of(refused.collect()));
        }
        // every independent mistake at once, as the compiler reports them
        let mut mistakes: Vec<BuildError> = self
            .foreign
            .iter()
            .cloned()
            .map(BuildError::ForeignPort)
            .collect();
        // names (a set: a search of the names before each made a
        // 2000-segment line's build quadratic, 9e6 comparisons) and parameters
        let mut names = std::collections::HashSet::with_capacity(self.blocks.len());
        for i in 0..self.blocks.len() {
            if !names.insert(self.blocks[i].0.clone()) {
                mistakes.push(BuildError::DuplicateName(self.blocks[i].0.clone()));
            }
            let (name, blk) = &mut self.blocks[i];
            if let Err(errors) = blk.prepare() {
                mistakes.push(BuildError::Parameters {
                    block: name.clone(),
                    errors,
                });
            }
        }
        if !mistakes.is_empty() {
            return Err(BuildError::of(mistakes));
        }
        // node sets by union-find over (block, node)
        let mut offsets = Vec::new();
        let mut total = 0;
        for (_, b) in &self.blocks {
            offsets.push(total);
            total += b.info().nodes.len();
        }
        let mut uf = UnionFind::new(total);
        for ((a, i), (b, j)) in &self.links {
            uf.union(offsets[a.index()] + i, offsets[b.index()] + j);
        }
        let mut members = vec![0usize; total];
        for k in 0..total {
            members[uf.find(k)] += 1;
        }
        for (bi, (_, b)) in self.blocks.iter().enumerate() {
            for n in 0..b.info().nodes.len() {
                if members[uf.find(offsets[bi] + n)] < 2 {
                    mistakes.push(BuildError::UnconnectedPort(
                        self.port_name(BlockId::new(self.id, bi), n),
                    ));
                }
            }
        }
        // grounded sets
        let mut grounded = vec![false; total];
        for (bi, (_, b)) in self.blocks.iter().enumerate() {
            if b.role() == Role::Reference {
                grounded[uf.find(offsets[bi])] = true;
            }
        }
        // signals
        let mut sources: Vec<Vec<Option<Output>>> = self
            .blocks
            .iter()
            .map(|(_, b)| vec![None; b.info().inputs.len()])
            .collect();
        for (from, to) in &self.signals {
            let slot = &mut sources[to.block.index()][to.index];
            if let Some(first) = slot {
                let name = |o: &Output| {
                    let (n, b) = &self.blocks[o.block.index()];
                    let var = b.info().variables[o.var].name;
                    format!("{n}.{var}")
                };
                let input = format!(
                    "{}.{}",
                    self.blocks[to.block.index()].0,
                    self.blocks[to.block.index()].1.info().inputs[to.index].name
                );
                mistakes.push(BuildError::TwoSources {
                    input,
                    first: name(first),
                    second: name(from),
                });
                continue;
            }
            *slot = Some(*from);
        }
        for (bi, (name, b)) in self.blocks.iter().enumerate() {
            for (k, s) in sources[bi].iter().enumerate() {
                if s.is_none() {
                    mistakes.push(BuildError::UnconnectedInput(format!(
                        "{name}.{}",
                        b.info().inputs[k].name
                    )));
                }
            }
        }
        if !mistakes.is_empty() {
            return Err(BuildError::of(mistakes));
        }
        // a signal source (outputs, and no other port) none of whose
        // outputs is used is a connection forgotten: its values are known
        // without running anything (a block with inputs computes something
        // of the circuit, which may be wanted in the results alone)
        let warnings: Vec<String> = self
            .blocks
            .iter()
            .enumerate()
            .filter(|(bi, (_, b))| {
                let info = b.info();
                info.nodes.is_empty()
                    && info.inputs.is_empty()
                    && !info.outputs.is_empty()
                    && !self.signals.iter().any(|(o, _)| o.block.index() == *bi)
            })
            .map(|(_, (name, b))| {
                let outs: Vec<String> = b
                    .info()
                    .outputs
                    .iter()
                    .map(|o| format!("`{name}.{}`", o.name))
                    .collect();
                format!(
                    "{} connected to nothing: source `{name}` has no effect on the circuit",
                    outs.join(", ")
                )
            })
            .collect();
        // fluids: loops of node sets of a fluid-carrying domain (hydraulic) joined through blocks
        let mut loops = UnionFind::new(total);
        for (bi, (_, b)) in self.blocks.iter().enumerate() {
            let hyd: Vec<usize> = (0..b.info().nodes.len())
                .filter(|n| b.info().nodes[*n].domain.fluid)
                .map(|n| uf.find(offsets[bi] + n))
                .collect();
            for w in hyd.windows(2) {
                loops.union(w[0], w[1]);
            }
        }
        let mut loop_fluid: std::collections::HashMap<
            usize,
            Vec<(usize, crate::fluid::FluidProps)>,
        > = Default::default();
        let mut loop_blocks: std::collections::HashMap<usize, Vec<usize>> = Default::default();
        for (bi, (_, b)) in self.blocks.iter().enumerate() {
            let info = b.info();
            if let Some(n) = (0..info.nodes.len()).find(|n| info.nodes[*n].domain.fluid) {
                let l = loops.find(uf.find(offsets[bi] + n));
                loop_blocks.entry(l).or_default().push(bi);
                if let Role::Fluid(f) = b.role() {
                    loop_fluid.entry(l).or_default().push((bi, f));
                }
            }
        }
        let mut fluids = vec![crate::fluid::FluidProps::default(); self.blocks.len()];
        let mut keys: Vec<&usize> = loop_blocks.keys().collect();
        keys.sort();
        for l in keys {
            let blocks = &loop_blocks[l];
            match loop_fluid.get(l).map(|v| v.as_slice()).unwrap_or(&[]) {
                [] => {
                    return Err(BuildError::NoFluid(
                        blocks
                            .iter()
                            .map(|b| format!("`{}`", self.blocks[*b].0))
                            .collect(),
                    ));
                }
                [(_, f)] => blocks.iter().for_each(|b| fluids[*b] = *f),
                many => {
                    return Err(BuildError::TwoFluids(
                        many.iter()
                            .map(|(b, _)| format!("`{}`", self.blocks[*b].0))
                            .collect(),
                    ));
                }
            }
        }
        // solver configuration
        let configs: Vec<usize> = (0..self.blocks.len())
            .filter(|b| matches!(self.blocks[*b].1.role(), Role::SolverConfiguration(_)))
            .collect();
        if configs.len() > 1 {
            return Err(BuildError::TwoSolverConfigurations(
                configs
                    .iter()
                    .map(|b| format!("`{}`", self.blocks[*b].0))
                    .collect(),
            ));
        }
        let settings = configs
            .first()
            .and_then(|b| match self.blocks[*b].1.role() {
                Role::SolverConfiguration(s) => Some(s),
                _ => None,
            })
            .unwrap_or_default();
        // unknowns: free node sets, then block variables
        let mut names = Vec::new();
        let mut units = Vec::new();
        let mut set_unknown = vec![usize::MAX; total];
        for (bi, (name, b)) in self.blocks.iter().enumerate() {
            for (n, node) in b.info().nodes.iter().enumerate() {
                let r = uf.find(offsets[bi] + n);
                if !grounded[r] && set_unknown[r] == usize::MAX {
                    set_unknown[r] = names.len();
                    let (across, unit, _, _) = node.domain.variables();
                    names.push(format!("{name}.{}.{across}", node.name));
                    units.push(unit.to_string());
                }
            }
        }
        let mut var_base = Vec::new();
        for (name, b) in &self.blocks {
            var_base.push(names.len());
            for v in b.info().variables {
                names.push(format!("{name}.{}", v.name));
                units.push(v.unit.to_string());
            }
        }
        let mut slots = Vec::new();
        let mut aliases = Vec::new();
        for (bi, (name, b)) in self.blocks.iter().enumerate() {
            let info = b.info();
            let mut s = Vec::new();
            for (n, node) in info.nodes.iter().enumerate() {
                let r = uf.find(offsets[bi] + n);
                let slot = if grounded[r] {
                    Slot::Zero
                } else {
                    Slot::Unknown(set_unknown[r])
                };
                let (across, _, _, _) = node.domain.variables();
                aliases.push((format!("{name}.{}.{across}", node.name), slot));
                s.push(slot);
            }
            for src in &sources[bi] {
                let o = src.expect("checked above");
                s.push(Slot::Unknown(var_base[o.block.index()] + o.var));
            }
            for v in 0..info.variables.len() {
                s.push(Slot::Unknown(var_base[bi] + v));
            }
            slots.push(s);
        }
        // composites' own ports read as their first part's port
        for (alias, (b, n)) in &self.port_names {
            let r = uf.find(offsets[b.index()] + n);
            let slot = if grounded[r] {
                Slot::Zero
            } else {
                Slot::Unknown(set_unknown[r])
            };
            let (across, _, _, _) = self.blocks[b.index()].1.info().nodes[*n].domain.variables();
            aliases.push((format!("{alias}.{across}"), slot));
        }
        for (alias, o, unit) in &self.output_names {
            let u = var_base[o.block.index()] + o.var;
            if units[u] == "1" {
                units[u] = unit.to_string();
            }
            aliases.push((alias.clone(), Slot::Unknown(u)));
        }
        // node balances: one per free node set, in unknown order
        let mut sets: Vec<(usize, usize)> = (0..total)
            .filter(|r| set_unknown[*r] != usize::MAX)
            .map(|r| (set_unknown[r], r))
            .collect();
        sets.sort();
        let balance_of: std::collections::HashMap<usize, usize> =
            sets.iter().enumerate().map(|(k, (_, r))| (*r, k)).collect();
        let balance_names: Vec<String> = sets
            .iter()
            .map(|(u, _)| format!("flow balance at `{}`", names[*u]))
            .collect();
        let mut balances: Vec<Vec<(usize, f64)>> = vec![Vec::new(); sets.len()];
        for (bi, (_, b)) in self.blocks.iter().enumerate() {
            for br in b.info().branches {
                for (node, sign) in [(br.from, 1.0), (br.to, -1.0)] {
                    let Some(n) = node else { continue };
                    let r = uf.find(offsets[bi] + n);
                    if let Some(k) = balance_of.get(&r) {
                        balances[*k].push((var_base[bi] + br.var, sign));
                    }
                }
            }
        }
        let blocks: Vec<(String, Box<dyn Block>)> = std::mem::take(&mut self.blocks);
        let mut net = Network::new(
            blocks,
            slots,
            balances,
            balance_names,
            names,
            units,
            fluids,
            settings,
            aliases,
        )?;
        net.warnings = warnings;
        Ok(net)
    }
}

struct UnionFind(Vec<usize>);

impl UnionFind {
    fn new(n: usize) -> Self {
        UnionFind((0..n).collect())
    }
    fn find(&mut self, mut x: usize) -> usize {
        while self.0[x] != x {
            self.0[x] = self.0[self.0[x]];
            x = self.0[x];
        }
        x
    }
    fn union(&mut self, a: usize, b: usize) {
        let (a, b) = (self.find(a), self.find(b));
        if a != b {
            self.0[a.max(b)] = a.min(b);
        }
    }
}
