//! Checks and lowering: [`ComponentDef`] -> [`Model`] (residuals in the IR).
//!
//! Resolves every name (parameters, fluid properties, nodes, inputs,
//! variables, intermediates), checks the dimensions of every equation, sum,
//! relation and function argument against the declared units, counts
//! equations against variables, turns dynamic `if` conditions into
//! zero-crossing relations, and builds one residual `lhs - rhs` per
//! equation. Every mistake is collected with the span of the smallest
//! offending token; lowering goes on after a mistake so that all are
//! reported at once.

use std::collections::HashMap;

use hydro_units::{Dimension, Unit, default_registry};
use proc_macro2::Span;
use syn::{Ident, LitStr};

use crate::ast::*;
use crate::declared::Declared;
use crate::ir::{Arena, Cond, FLUID_NAMES, Func, Id, Names, Node, Rel};

/// Dimension of an expression; `None` for a bare number, which fits any
/// dimension; [`POISON`] for an expression that already has an error, which
/// fits anything silently so that one mistake is reported once.
type Dim = Option<Dimension>;

/// The dimension of an erroneous expression.
const POISON: Dim = Some(Dimension([i8::MIN; hydro_units::MAX_DIMS]));

fn poisoned(d: &Dim) -> bool {
    *d == POISON
}

/// How a table's interpolation method or extrapolation is chosen.
#[derive(Clone, PartialEq)]
pub(crate) enum Choice {
    /// By an enumerated parameter (its option index).
    Param(Ident),
    /// Fixed option name.
    Fixed(String),
}

/// A 1D or 2D table lookup used by the equations.
#[derive(Clone, PartialEq)]
pub(crate) struct TableSpec {
    pub axes: Vec<Ident>,
    pub values: Ident,
    pub method: Choice,
    pub extrapolation: Choice,
    /// A condition on enumerated parameters without which the table is
    /// never looked up (its lookups sit in branches of such `if`s); None:
    /// it may always be. An unused table is not built, so a table of a
    /// parameterization the block does not use is not checked.
    pub guard: Option<Cond>,
}

impl TableSpec {
    /// Whether `other` looks up the same table (whatever its guard).
    fn same_table(&self, other: &TableSpec) -> bool {
        self.axes == other.axes
            && self.values == other.values
            && self.method == other.method
            && self.extrapolation == other.extrapolation
    }
}

/// Whether `c` depends on enumerated parameters only.
fn enum_only(c: &Cond) -> bool {
    match c {
        Cond::Enum(..) => true,
        Cond::Not(x) => enum_only(x),
        Cond::And(x, y) | Cond::Or(x, y) => enum_only(x) && enum_only(y),
        Cond::Mode(_) | Cond::Static(..) => false,
    }
}

/// A node or signal slot.
pub(crate) struct Slot {
    pub name: String,
    pub dim: Dimension,
}

/// The lowered component.
pub(crate) struct Model {
    pub arena: Arena,
    pub names: Names,
    pub slots: Vec<Slot>,
    pub residuals: Vec<Id>,
    pub relations: Vec<(Id, Rel)>,
    /// Per relation: whether every use of it is `no_event` (a continuous
    /// law's switch, taken at the steps' ends with no zero crossing).
    pub continuous: Vec<bool>,
    pub starts: Vec<Id>,
    pub tables: Vec<TableSpec>,
    /// Branches: (variable index, from node, to node).
    pub branches: Vec<(usize, Option<usize>, Option<usize>)>,
    /// Scalar parameters (`Node::Param` index order): index in
    /// `declared.params`.
    pub scalar_params: Vec<usize>,
    /// Enumerated parameters (`Cond::Enum` index order): index in
    /// `declared.params`.
    pub enum_params: Vec<usize>,
    pub uses_fluid: bool,
    /// Start values of the discrete variables (parameter expressions).
    pub discrete_starts: Vec<Id>,
    /// Event actions.
    pub events: Vec<EventAction>,
    /// The declared intermediates and their nodes (for the printout, which
    /// names them where the code inlines them).
    pub intermediates: Vec<(String, Id)>,
    /// The declaration's interface (parameters with their units, ports,
    /// signals, variables, checks, a composite's parts and wiring).
    pub declared: Declared,
}

/// Assignments `discrete[k] = value` of an event action.
pub(crate) type Assignments = Vec<(u32, Id)>;

/// What a `when` does: on relation `relation` becoming true (`then`) or false (`otherwise`).
pub(crate) struct EventAction {
    pub relation: u32,
    pub then: Assignments,
    pub otherwise: Assignments,
}

#[derive(Clone)]
enum Sym {
    Scalar(u32, Dim),
    Enum(u32),
    Table(usize),
    Fluid(u8),
    Slot(u32),
    Value(Id, Dim),
    Discrete(u32, Dim),
}

pub(crate) struct Lowerer<'a> {
    def: &'a ComponentDef,
    errors: Vec<syn::Error>,
    arena: Arena,
    syms: HashMap<String, Sym>,
    slots: Vec<Slot>,
    relations: Vec<(Id, Rel)>,
    /// Per relation: used as an event somewhere (not only in `no_event`).
    event_use: Vec<bool>,
    tables: Vec<TableSpec>,
    names: Names,
    fluid_used: bool,
    param_units: Vec<Unit>,
    /// Inside `no_event(...)`: relations are continuous switches, not events.
    no_event: bool,
    /// The enumerated-parameter conditions of the branches being lowered.
    guards: Vec<Cond>,
    /// How deep DSL functions are being inlined.
    inlining: usize,
}

/// How deep DSL function calls may nest (a function calling a function ...).
const MAX_INLINING: usize = 16;

fn dim_of(d: &Dim) -> String {
    match d {
        Some(d) => default_registry().describe(*d),
        None => "any".into(),
    }
}

fn si(unit: &str) -> Dimension {
    default_registry()
        .parse(unit)
        .map(|u| u.dim)
        .unwrap_or_default()
}

impl<'a> Lowerer<'a> {
    pub fn new(def: &'a ComponentDef) -> Self {
        Lowerer {
            def,
            errors: Vec::new(),
            arena: Arena::default(),
            syms: HashMap::new(),
            slots: Vec::new(),
            relations: Vec::new(),
            event_use: Vec::new(),
            tables: Vec::new(),
            names: Names::default(),
            fluid_used: false,
            param_units: Vec::new(),
            guards: Vec::new(),
            inlining: 0,
            no_event: false,
        }
    }

    fn err(&mut self, span: Span, msg: impl Into<String>) {
        self.errors.push(syn::Error::new(span, msg.into()));
    }

    /// Parses a unit string (SI conversion) or reports it.
    pub fn unit(&mut self, lit: &Option<LitStr>) -> Unit {
        match lit {
            None => Unit::ONE,
            Some(l) => match default_registry().parse(&l.value()) {
                Ok(u) => u,
                Err(e) => {
                    self.err(l.span(), e.to_string());
                    Unit::ONE
                }
            },
        }
    }

    fn declare(&mut self, name: &Ident, sym: Sym) {
        let key = name.to_string();
        if self.syms.contains_key(&key) || ["time", "PI", "P_ATM"].contains(&key.as_str()) {
            self.err(name.span(), format!("duplicate name `{key}`"));
            return;
        }
        self.syms.insert(key, sym);
    }

    pub fn lower(mut self) -> Result<Model, syn::Error> {
        let def = self.def;
        let (scalar_params, enum_params) = self.parameters();
        self.check_dimensions();
        let var_base = self.slots_of_ports_and_variables();
        let discrete_starts = self.discrete_starts();
        let n_vars = self.slots.len() - var_base;
        let starts = self.start_values(var_base);
        let branches = self.branches(var_base);
        let intermediates = self.intermediates();
        // equations
        let mut residuals = Vec::new();
        for eq in &def.equations {
            residuals.extend(self.equation(eq));
        }
        let events = self.event_actions();
        let own_equations = !(def.variables.is_empty()
            && def.equations.is_empty()
            && def.branches.is_empty()
            && def.intermediates.is_empty());
        if !def.components.is_empty() && own_equations {
            self.err(
                def.name.span(),
                format!(
                    "composite `{}` cannot have variables, branches, intermediates or equations of its own",
                    def.name
                ),
            );
        }
        if residuals.len() != n_vars && self.errors.is_empty() && def.components.is_empty() {
            let vars: Vec<String> = self.slots[var_base..]
                .iter()
                .map(|s| format!("`{}`", s.name))
                .collect();
            self.err(
                def.name.span(),
                format!(
                    "`{}` has {} equations for {} variables ({})",
                    def.name,
                    residuals.len(),
                    n_vars,
                    vars.join(", ")
                ),
            );
        }
        if let Some(e) = self.errors.into_iter().reduce(|mut a, b| {
            a.combine(b);
            a
        }) {
            return Err(e);
        }
        Ok(Model {
            arena: self.arena,
            names: self.names,
            slots: self.slots,
            residuals,
            continuous: self.event_use.iter().map(|e| !e).collect(),
            relations: self.relations,
            starts,
            tables: self.tables,
            branches,
            scalar_params,
            enum_params,
            uses_fluid: self.fluid_used,
            discrete_starts,
            events,
            intermediates,
            declared: Declared::of(def, &self.param_units),
        })
    }

    /// Declares the parameters: scalar, enumerated and table parameters, in
    /// their index orders (declaration indices).
    fn parameters(&mut self) -> (Vec<usize>, Vec<usize>) {
        let def = self.def;
        let mut scalar_params = Vec::new();
        let mut enum_params = Vec::new();
        for (k, p) in def.params.iter().enumerate() {
            let unit = match &p.kind {
                ParamKind::Scalar { unit, .. }
                | ParamKind::Vector { unit, .. }
                | ParamKind::Matrix { unit, .. } => self.unit(unit),
                _ => Unit::ONE,
            };
            self.param_units.push(unit);
            match &p.kind {
                ParamKind::Scalar { .. } | ParamKind::Integer { .. } => {
                    let idx = scalar_params.len() as u32;
                    scalar_params.push(k);
                    self.names.params.push(p.name.to_string());
                    self.declare(&p.name, Sym::Scalar(idx, Some(unit.dim)));
                }
                ParamKind::Enum { default, options } => {
                    if !options.iter().any(|o| o.value() == default.value()) {
                        let list: Vec<String> = options
                            .iter()
                            .map(|o| format!("\"{}\"", o.value()))
                            .collect();
                        self.err(
                            default.span(),
                            format!(
                                "`{}` is not among the options {}",
                                default.value(),
                                list.join(", ")
                            ),
                        );
                    }
                    let idx = enum_params.len() as u32;
                    enum_params.push(k);
                    self.names.enums.push((
                        p.name.to_string(),
                        options.iter().map(|o| o.value()).collect(),
                    ));
                    self.names.enum_defaults.push(
                        options
                            .iter()
                            .position(|o| o.value() == default.value())
                            .unwrap_or(0) as u32,
                    );
                    self.declare(&p.name, Sym::Enum(idx));
                }
                ParamKind::Vector { .. } | ParamKind::Matrix { .. } => {
                    self.declare(&p.name, Sym::Table(k))
                }
            }
        }
        for f in &def.fluid {
            match FLUID_NAMES.iter().position(|n| f == n) {
                Some(i) => self.declare(f, Sym::Fluid(i as u8)),
                None => self.err(
                    f.span(),
                    format!("unknown fluid property `{f}`; expected one of: rho, nu, beta, alpha"),
                ),
            }
        }
        (scalar_params, enum_params)
    }

    /// Checks that both sides of every comparison of the `checks` agree in dimension.
    fn check_dimensions(&mut self) {
        let def = self.def;
        // checks compare parameters: both sides of each comparison must
        // agree in dimension (`resistance > area` is a mistake); lowered
        // into a scratch arena, since only the dimensions are wanted
        let arena = std::mem::take(&mut self.arena);
        for (check, _) in &def.checks {
            self.check_dim(check);
        }
        self.arena = arena;
    }

    /// Declares the slots: the nodes' across variables, the inputs, the
    /// variables, then the outputs that are no variable; returns the first
    /// variable's slot.
    fn slots_of_ports_and_variables(&mut self) -> usize {
        let def = self.def;
        for n in &def.nodes {
            match def.domain(n) {
                Some(d) => {
                    self.slots.push(Slot {
                        name: format!("{}.{}", n.name, d.across.0),
                        dim: si(&d.across.1.value()),
                    });
                }
                None => {
                    self.err(
                        n.domain.span(),
                        format!("`{}` is no domain handed in by `domain!`", n.domain),
                    );
                    self.slots.push(Slot {
                        name: n.name.to_string(),
                        dim: Dimension::NONE,
                    });
                }
            }
        }
        let mut node_names: Vec<String> = Vec::new();
        for n in &def.nodes {
            if node_names.contains(&n.name.to_string())
                || self.syms.contains_key(&n.name.to_string())
            {
                self.err(n.name.span(), format!("duplicate name `{}`", n.name));
            }
            node_names.push(n.name.to_string());
        }
        for s in &def.inputs {
            let u = self.unit(&s.unit);
            let slot = self.slots.len() as u32;
            self.slots.push(Slot {
                name: s.name.to_string(),
                dim: u.dim,
            });
            self.declare(&s.name, Sym::Slot(slot));
        }
        let var_base = self.slots.len();
        for v in &def.variables {
            let u = self.unit(&v.unit);
            let slot = self.slots.len() as u32;
            self.slots.push(Slot {
                name: v.name.to_string(),
                dim: u.dim,
            });
            self.declare(&v.name, Sym::Slot(slot));
        }
        for s in def
            .outputs
            .iter()
            .filter(|s| !def.variables.iter().any(|v| v.name == s.name))
        {
            let u = self.unit(&s.unit);
            let slot = self.slots.len() as u32;
            self.slots.push(Slot {
                name: s.name.to_string(),
                dim: u.dim,
            });
            self.declare(&s.name, Sym::Slot(slot));
        }
        self.names.slots = self.slots.iter().map(|s| s.name.clone()).collect();
        var_base
    }

    /// Declares the discrete variables; their start values (parameter expressions).
    fn discrete_starts(&mut self) -> Vec<Id> {
        let def = self.def;
        let mut discrete_starts = Vec::new();
        for (k, d) in def.discrete.iter().enumerate() {
            let u = self.unit(&d.unit);
            let (id, dim) = self.expr(&d.start);
            if self.arena.is_dynamic(id) {
                self.err(d.start.span(), "a start value may use parameters only");
            }
            self.same_dim(
                d.start.span(),
                dim,
                Some(u.dim),
                "start value and discrete variable",
            );
            discrete_starts.push(id);
            self.names.discrete.push(d.name.to_string());
            self.declare(&d.name, Sym::Discrete(k as u32, Some(u.dim)));
        }
        discrete_starts
    }

    /// The variables' start values (parameter expressions), zero for the outputs.
    fn start_values(&mut self, var_base: usize) -> Vec<Id> {
        let def = self.def;
        let mut starts = Vec::new();
        for v in &def.variables {
            let (id, d) = self.expr(&v.start);
            if self.arena.is_dynamic(id) {
                self.err(v.start.span(), "a start value may use parameters only");
            }
            let want = self.slots[var_base + starts.len()].dim;
            self.same_dim(v.start.span(), d, Some(want), "start value and variable");
            starts.push(id);
        }
        for _ in def
            .outputs
            .iter()
            .filter(|s| !def.variables.iter().any(|v| v.name == s.name))
        {
            starts.push(self.arena.num(0.0));
        }
        starts
    }

    /// The branches: (variable index, from node, to node), checked against the
    /// nodes' domains.
    fn branches(&mut self, var_base: usize) -> Vec<(usize, Option<usize>, Option<usize>)> {
        let def = self.def;
        let mut branches = Vec::new();
        for b in &def.branches {
            let var = match self.syms.get(&b.var.to_string()) {
                Some(Sym::Slot(s)) if *s as usize >= var_base => *s as usize - var_base,
                _ => {
                    self.err(
                        b.var.span(),
                        format!("`{}` is not a variable of this component", b.var),
                    );
                    continue;
                }
            };
            if branches.iter().any(|(v, _, _)| *v == var) {
                self.err(
                    b.var.span(),
                    format!(
                        "`{}` already carries a branch: declared twice, its flow would count \
                         twice (or, reversed, cancel)",
                        b.var
                    ),
                );
                continue;
            }
            let mut domain = None;
            let mut ends = [None, None];
            for (k, end) in [&b.from, &b.to].into_iter().enumerate() {
                let Some((node, field)) = end else { continue };
                let Some(idx) = def.nodes.iter().position(|n| n.name == *node) else {
                    self.err(node.span(), self.unknown_node(node));
                    continue;
                };
                let Some(dom) = def.domain(&def.nodes[idx]) else {
                    continue;
                };
                let (dname, through, unit) = (dom.name(), &dom.through.0, dom.through.1.value());
                if field != through {
                    self.err(
                        field.span(),
                        format!("`{node}` is {dname}: its through variable is `{through}`, not `{field}`"),
                    );
                }
                let vdim = self.slots[var_base + var].dim;
                if !vdim.compatible(si(&unit)) {
                    self.err(
                        b.var.span(),
                        format!(
                            "`{}` has dimension {} but a {dname} flow is {unit}",
                            b.var,
                            dim_of(&Some(vdim))
                        ),
                    );
                }
                if let Some(d) = &domain
                    && *d != dname
                {
                    self.err(
                        node.span(),
                        format!("a branch cannot join a {d} node and a {dname} node"),
                    );
                }
                domain = Some(dname);
                ends[k] = Some(idx);
            }
            if b.from.is_none() && b.to.is_none() {
                self.err(b.var.span(), "a branch needs at least one node");
            }
            branches.push((var, ends[0], ends[1]));
        }
        branches
    }

    /// Declares the intermediates, in order (each may use the ones before).
    fn intermediates(&mut self) -> Vec<(String, Id)> {
        let def = self.def;
        let mut intermediates = Vec::new();
        for (name, e) in &def.intermediates {
            let (id, d) = self.expr(e);
            self.declare(name, Sym::Value(id, d));
            intermediates.push((name.to_string(), id));
        }
        intermediates
    }

    /// The event actions of the `when` clauses.
    fn event_actions(&mut self) -> Vec<EventAction> {
        let def = self.def;
        let mut events = Vec::new();
        for ev in &def.events {
            if matches!(&ev.cond, Expr::Call(f, _) if f == "no_event") {
                self.err(
                    ev.cond.span(),
                    "a `when` condition is an event; `no_event` declares a condition that is none",
                );
                continue;
            }
            let rel = match self.cond(&ev.cond) {
                Cond::Mode(i) => i,
                _ => {
                    self.err(
                        ev.cond.span(),
                        "a `when` condition is one comparison of time-varying quantities",
                    );
                    continue;
                }
            };
            let mut arms = Vec::new();
            for list in [&ev.then, &ev.otherwise] {
                let mut out = Vec::new();
                for (name, e) in list {
                    let (id, d) = self.expr(e);
                    match self.syms.get(&name.to_string()).cloned() {
                        Some(Sym::Discrete(k, dk)) => {
                            self.same_dim(
                                e.span(),
                                d,
                                dk,
                                "the assigned value and the discrete variable",
                            );
                            out.push((k, id));
                        }
                        _ => self.err(name.span(), format!("`{name}` is not a discrete variable")),
                    }
                }
                arms.push(out);
            }
            let otherwise = arms.pop().unwrap_or_default();
            let then = arms.pop().unwrap_or_default();
            events.push(EventAction {
                relation: rel,
                then,
                otherwise,
            });
        }
        events
    }

    fn unknown_node(&self, node: &Ident) -> String {
        let names: Vec<String> = self
            .def
            .nodes
            .iter()
            .map(|n| format!("`{}`", n.name))
            .collect();
        format!(
            "unknown node `{node}`; `{}` declares nodes {}",
            self.def.name,
            names.join(", ")
        )
    }

    fn equation(&mut self, eq: &Equation) -> Vec<Id> {
        match eq {
            Equation::Eq { lhs, rhs, span } => {
                let (l, dl) = self.expr(lhs);
                let (r, dr) = self.expr(rhs);
                self.same_dim(*span, dl, dr, "the two sides of the equation");
                vec![self.arena.sub(l, r)]
            }
            Equation::If {
                arms,
                otherwise,
                span,
            } => {
                // the conditions on enumerated parameters, lowered first (they
                // make no relations) so that every branch knows its guard
                let early: Vec<Option<Cond>> = arms
                    .iter()
                    .map(|(c, _)| self.enum_only_expr(c).then(|| self.cond(c)))
                    .collect();
                let not = |c: &Cond| Cond::Not(Box::new(c.clone()));
                let none_before = |k: usize| {
                    early[..k]
                        .iter()
                        .flatten()
                        .map(not)
                        .reduce(|a, b| Cond::And(Box::new(a), Box::new(b)))
                };
                let otherwise_guard = none_before(arms.len());
                let mut out: Vec<Id> = self.guarded(otherwise_guard, |l| {
                    otherwise.iter().flat_map(|e| l.equation(e)).collect()
                });
                for (k, (cond, eqs)) in arms.iter().enumerate().rev() {
                    let c = match &early[k] {
                        Some(c) => c.clone(),
                        None => self.cond(cond),
                    };
                    let guard = match (early[k].clone(), none_before(k)) {
                        (Some(a), Some(b)) => Some(Cond::And(Box::new(b), Box::new(a))),
                        (a, b) => a.or(b),
                    };
                    let branch: Vec<Id> =
                        self.guarded(guard, |l| eqs.iter().flat_map(|e| l.equation(e)).collect());
                    if branch.len() != out.len() {
                        self.err(
                            *span,
                            format!(
                                "every branch of an `if` needs the same number of equations: found {} and {}",
                                branch.len(),
                                out.len()
                            ),
                        );
                        return out;
                    }
                    out = branch
                        .into_iter()
                        .zip(out)
                        .map(|(a, b)| self.arena.add(Node::Select(c.clone(), a, b)))
                        .collect();
                }
                out
            }
        }
    }

    /// `f` lowered under `guard` (a condition on enumerated parameters
    /// that holds wherever its result is used), if any.
    fn guarded<T>(&mut self, guard: Option<Cond>, f: impl FnOnce(&mut Self) -> T) -> T {
        let pushed = guard.map(|g| self.guards.push(g)).is_some();
        let out = f(self);
        if pushed {
            self.guards.pop();
        }
        out
    }

    /// Whether condition `e` compares enumerated parameters with their
    /// options only (so that lowering it makes no relation).
    fn enum_only_expr(&self, e: &Expr) -> bool {
        match e {
            Expr::Paren(x) | Expr::Not(x, _) => self.enum_only_expr(x),
            Expr::Binary(BinOp::And | BinOp::Or, a, b, _) => {
                self.enum_only_expr(a) && self.enum_only_expr(b)
            }
            Expr::Binary(BinOp::Eq | BinOp::Ne, a, b, _) => match (&**a, &**b) {
                (Expr::Name(n), Expr::Str(_)) | (Expr::Str(_), Expr::Name(n)) => {
                    matches!(self.syms.get(&n.to_string()), Some(Sym::Enum(_)))
                }
                _ => false,
            },
            _ => false,
        }
    }

    fn same_dim(&mut self, span: Span, a: Dim, b: Dim, what: &str) -> Dim {
        if poisoned(&a) || poisoned(&b) {
            return POISON;
        }
        match (a, b) {
            (Some(x), Some(y)) if !x.compatible(y) => {
                self.err(
                    span,
                    format!(
                        "unit mismatch between {what}: {} vs {}",
                        dim_of(&Some(x)),
                        dim_of(&Some(y))
                    ),
                );
                Some(x)
            }
            (Some(x), _) => Some(x),
            (None, y) => y,
        }
    }

    fn dimensionless(&mut self, span: Span, d: Dim, what: &str) {
        if poisoned(&d) {
            return;
        }
        if let Some(x) = d
            && !x.is_dimensionless()
        {
            self.err(
                span,
                format!("{what} must be dimensionless, found {}", dim_of(&d)),
            );
        }
    }

    fn cond(&mut self, e: &Expr) -> Cond {
        match e {
            Expr::Paren(x) => self.cond(x),
            Expr::Not(x, _) => Cond::Not(Box::new(self.cond(x))),
            Expr::Binary(op @ (BinOp::And | BinOp::Or), a, b, _) => {
                let (a, b) = (Box::new(self.cond(a)), Box::new(self.cond(b)));
                if *op == BinOp::And {
                    Cond::And(a, b)
                } else {
                    Cond::Or(a, b)
                }
            }
            Expr::Binary(op, a, b, span) if relation(*op).is_some() => {
                let rel = relation(*op).expect("checked");
                if let Some(c) = self.enum_cond(rel, a, b, *span) {
                    return c;
                }
                let (l, dl) = self.expr(a);
                let (r, dr) = self.expr(b);
                self.same_dim(*span, dl, dr, "the two sides of the comparison");
                if self.arena.is_dynamic(l) || self.arena.is_dynamic(r) {
                    if matches!(rel, Rel::Eq | Rel::Ne) {
                        self.err(*span, "`==` and `!=` of time-varying quantities cannot be events; use `<`, `<=`, `>` or `>=`");
                    }
                    let g = self.arena.sub(l, r);
                    let event = !self.no_event;
                    self.relation(g, rel, event)
                } else {
                    Cond::Static(rel, l, r)
                }
            }
            Expr::Call(f, args) if f == "no_event" => {
                if args.len() != 1 {
                    self.err(
                        f.span(),
                        format!("`no_event` takes one condition, found {}", args.len()),
                    );
                    return Cond::Static(Rel::Eq, self.arena.num(0.0), self.arena.num(0.0));
                }
                let outer = std::mem::replace(&mut self.no_event, true);
                let c = self.cond(&args[0]);
                self.no_event = outer;
                c
            }
            other => {
                self.err(
                    other.span(),
                    "expected a condition (a comparison, `&&`, `||` or `!`, or `no_event` of one)",
                );
                Cond::Static(Rel::Eq, self.arena.num(0.0), self.arena.num(0.0))
            }
        }
    }

    /// The dimension of a parameter check's expression, after checking
    /// that both sides of each comparison in it agree. A call (`len`,
    /// `increasing`, `sqrt`, ...), a table or an option is of no known
    /// dimension, which agrees with any.
    fn check_dim(&mut self, e: &Expr) -> Dim {
        match e {
            Expr::Paren(x) | Expr::Neg(x, _) => self.check_dim(x),
            Expr::Not(x, _) => {
                self.check_dim(x);
                None
            }
            Expr::Binary(op, a, b, span) => {
                let (da, db) = (self.check_dim(a), self.check_dim(b));
                match op {
                    BinOp::And | BinOp::Or => None,
                    _ if relation(*op).is_some() => {
                        self.same_dim(*span, da, db, "the two sides of the check");
                        None
                    }
                    BinOp::Add | BinOp::Sub => self.same_dim(*span, da, db, "the terms of the sum"),
                    BinOp::Mul => combine(da, db, false),
                    BinOp::Div => combine(da, db, true),
                    _ => None,
                }
            }
            Expr::Name(n) if matches!(self.syms.get(&n.to_string()), Some(Sym::Scalar(..))) => {
                self.expr(e).1
            }
            Expr::Num(..) => None,
            Expr::Quantity(_, d, _) => Some(*d),
            _ => None,
        }
    }

    /// The mode of relation `g rel 0` (shared when it already exists): a
    /// zero-crossing event if `event`, else (`no_event`, and no event use
    /// elsewhere) a continuous switch that the solver takes at its steps'
    /// ends without locating it.
    fn relation(&mut self, g: Id, rel: Rel, event: bool) -> Cond {
        let i = match self.relations.iter().position(|x| *x == (g, rel)) {
            Some(i) => i,
            None => {
                self.relations.push((g, rel));
                self.event_use.push(false);
                self.relations.len() - 1
            }
        };
        self.event_use[i] |= event;
        Cond::Mode(i as u32)
    }

    fn enum_cond(&mut self, rel: Rel, a: &Expr, b: &Expr, span: Span) -> Option<Cond> {
        let (name, lit) = match (a, b) {
            (Expr::Name(n), Expr::Str(s)) | (Expr::Str(s), Expr::Name(n)) => (n, s),
            (Expr::Str(s), _) | (_, Expr::Str(s)) => {
                self.err(
                    s.span(),
                    "a string can only be compared with an enumerated parameter",
                );
                return Some(Cond::Enum(0, 0));
            }
            _ => return None,
        };
        let Some(Sym::Enum(idx)) = self.syms.get(&name.to_string()).cloned() else {
            self.err(
                name.span(),
                format!("`{name}` is not an enumerated parameter"),
            );
            return Some(Cond::Enum(0, 0));
        };
        let opts = &self.names.enums[idx as usize].1;
        let Some(o) = opts.iter().position(|o| *o == lit.value()) else {
            let list: Vec<String> = opts.iter().map(|o| format!("\"{o}\"")).collect();
            self.err(
                lit.span(),
                format!(
                    "`{}` is not an option of `{name}`; options are {}",
                    lit.value(),
                    list.join(", ")
                ),
            );
            return Some(Cond::Enum(idx, 0));
        };
        let c = Cond::Enum(idx, o as u32);
        Some(match rel {
            Rel::Eq => c,
            Rel::Ne => Cond::Not(Box::new(c)),
            _ => {
                self.err(span, "options compare with `==` or `!=` only");
                c
            }
        })
    }

    pub fn expr(&mut self, e: &Expr) -> (Id, Dim) {
        match e {
            Expr::Num(v, _) => (self.arena.num(*v), None),
            Expr::Quantity(v, d, _) => (self.arena.num(*v), Some(*d)),
            Expr::Str(s) => {
                self.err(
                    s.span(),
                    "a string is allowed only in a comparison with an enumerated parameter",
                );
                (self.arena.num(0.0), POISON)
            }
            Expr::Paren(x) => self.expr(x),
            Expr::Name(n) => self.name(n),
            Expr::Port(node, field) => self.port(node, field),
            Expr::Neg(x, _) => {
                let (a, d) = self.expr(x);
                (self.arena.neg(a), d)
            }
            Expr::Not(_, s) | Expr::Binary(BinOp::And | BinOp::Or, _, _, s) => {
                self.err(*s, "a logical operator is allowed only in a condition");
                (self.arena.num(0.0), POISON)
            }
            Expr::Binary(op, a, b, span) => {
                if relation(*op).is_some() {
                    self.err(*span, "a comparison is allowed only in a condition");
                    return (self.arena.num(0.0), POISON);
                }
                let (x, dx) = self.expr(a);
                let (y, dy) = self.expr(b);
                match op {
                    BinOp::Add | BinOp::Sub => {
                        let d = self.same_dim(*span, dx, dy, "the terms of the sum");
                        let id = if *op == BinOp::Add {
                            self.arena.sum(x, y)
                        } else {
                            self.arena.sub(x, y)
                        };
                        (id, d)
                    }
                    BinOp::Mul => (self.arena.mul(x, y), combine(dx, dy, false)),
                    BinOp::Div => (self.arena.div(x, y), combine(dx, dy, true)),
                    _ => self.power(x, dx, y, dy, *span),
                }
            }
            Expr::If(c, a, b, span) => {
                let c = self.cond(c);
                let guard = enum_only(&c).then(|| c.clone());
                let (x, dx) = self.guarded(guard.clone(), |l| l.expr(a));
                let (y, dy) = self.guarded(guard.map(|g| Cond::Not(Box::new(g))), |l| l.expr(b));
                let d = self.same_dim(*span, dx, dy, "the branches of the `if`");
                (self.arena.add(Node::Select(c, x, y)), d)
            }
            Expr::Call(f, args) => self.call(f, args),
        }
    }

    fn power(&mut self, x: Id, dx: Dim, y: Id, dy: Dim, span: Span) -> (Id, Dim) {
        self.dimensionless(span, dy, "an exponent");
        let id = self.arena.pow(x, y);
        if poisoned(&dx) || poisoned(&dy) {
            return (id, POISON);
        }
        let d = match dx {
            Some(d) if !d.is_dimensionless() => match self.arena.as_num(y) {
                Some(n) if n == n.trunc() => Some(d.powi(n as i32)),
                Some(n) if (2.0 * n) == (2.0 * n).trunc() => match d.sqrt() {
                    Some(s) => Some(s.powi((2.0 * n) as i32)),
                    None => {
                        self.err(span, format!("cannot take a half power of {}", dim_of(&dx)));
                        POISON
                    }
                },
                _ => {
                    self.err(
                        span,
                        format!(
                            "a base of dimension {} needs a constant integer exponent",
                            dim_of(&dx)
                        ),
                    );
                    POISON
                }
            },
            other => other.map(|_| Dimension::NONE),
        };
        (id, d)
    }

    fn name(&mut self, n: &Ident) -> (Id, Dim) {
        let key = n.to_string();
        if key == "time" {
            return (self.arena.intern(Node::Time), Some(si("s")));
        }
        if key == "PI" {
            return (self.arena.num(std::f64::consts::PI), None);
        }
        if key == "P_ATM" {
            return (self.arena.num(101_325.0), Some(si("Pa")));
        }
        match self.syms.get(&key).cloned() {
            Some(Sym::Scalar(i, d)) => (self.arena.intern(Node::Param(i)), d),
            Some(Sym::Fluid(i)) => {
                self.fluid_used = true;
                let unit = ["kg/m^3", "m^2/s", "Pa", "1"][i as usize];
                (self.arena.intern(Node::Fluid(i)), Some(si(unit)))
            }
            Some(Sym::Slot(s)) => (
                self.arena.intern(Node::Y(s)),
                Some(self.slots[s as usize].dim),
            ),
            Some(Sym::Value(id, d)) => (id, d),
            Some(Sym::Discrete(i, d)) => (self.arena.intern(Node::Discrete(i)), d),
            Some(Sym::Enum(_)) => {
                self.err(
                    n.span(),
                    format!("`{n}` is an enumerated parameter: compare it with one of its options"),
                );
                (self.arena.num(0.0), POISON)
            }
            Some(Sym::Table(_)) => {
                self.err(
                    n.span(),
                    format!("`{n}` is a vector or matrix: use it in a table lookup"),
                );
                (self.arena.num(0.0), POISON)
            }
            None => {
                let is_node = self.def.nodes.iter().any(|x| x.name == *n);
                let msg = if is_node {
                    format!("`{n}` is a node: use its across variable, e.g. `{n}.p`")
                } else {
                    format!("unknown name `{n}`")
                };
                self.err(n.span(), msg);
                (self.arena.num(0.0), POISON)
            }
        }
    }

    fn port(&mut self, node: &Ident, field: &Ident) -> (Id, Dim) {
        let Some(idx) = self.def.nodes.iter().position(|n| n.name == *node) else {
            let m = self.unknown_node(node);
            self.err(node.span(), m);
            return (self.arena.num(0.0), POISON);
        };
        let Some(dom) = self.def.domain(&self.def.nodes[idx]) else {
            return (self.arena.num(0.0), POISON);
        };
        let (dname, across, through) = (dom.name(), &dom.across.0, &dom.through.0);
        if field != across {
            let hint = if field == through {
                format!("; a through variable `{through}` is reached through a branch")
            } else {
                String::new()
            };
            self.err(
                field.span(),
                format!(
                    "`{node}` is {dname}: its across variable is `{across}`, not `{field}`{hint}"
                ),
            );
        }
        (
            self.arena.intern(Node::Y(idx as u32)),
            Some(si(&dom.across.1.value())),
        )
    }

    /// A call of the DSL function `g`: the arguments are lowered here
    /// and checked against the units `g` declares, then its locals and
    /// body in a scope of their own (the arguments, the locals before, the
    /// fluid properties it names, the constants): it reads nothing of the
    /// caller's. Its conditions become the caller's relations, events or
    /// continuous switches as written.
    fn inline(&mut self, g: &'a FunctionDef, f: &Ident, args: &[Expr]) -> (Id, Dim) {
        let required = g.args.iter().take_while(|(_, _, d)| d.is_none()).count();
        if args.len() < required || args.len() > g.args.len() {
            let list: Vec<String> = g
                .args
                .iter()
                .map(|(n, _, d)| {
                    if d.is_some() {
                        format!("[{n}]")
                    } else {
                        n.to_string()
                    }
                })
                .collect();
            let count = if required == g.args.len() {
                required.to_string()
            } else {
                format!("{required} or {}", g.args.len())
            };
            self.err(
                f.span(),
                format!(
                    "`{f}` takes {count} arguments ({}), found {}",
                    list.join(", "),
                    args.len()
                ),
            );
            return (self.arena.num(0.0), POISON);
        }
        if self.inlining >= MAX_INLINING {
            self.err(
                f.span(),
                format!("`{f}`: functions nested more than {MAX_INLINING} deep"),
            );
            return (self.arena.num(0.0), POISON);
        }
        let lowered: Vec<(Id, Dim)> = args.iter().map(|a| self.expr(a)).collect();
        let outer = std::mem::take(&mut self.syms);
        self.inlining += 1;
        for prop in &g.fluid {
            match crate::ir::FLUID_NAMES.iter().position(|n| prop == n) {
                Some(k) => {
                    // the nodes in the order the function names them
                    self.arena.intern(Node::Fluid(k as u8));
                    self.syms.insert(prop.to_string(), Sym::Fluid(k as u8));
                }
                None => {
                    self.err(
                        prop.span(),
                        format!(
                            "`{prop}` is no fluid property; expected one of: rho, nu, beta, alpha"
                        ),
                    );
                    // the one mistake is this one: its uses are not reported again
                    let zero = self.arena.num(0.0);
                    self.syms.insert(prop.to_string(), Sym::Value(zero, POISON));
                }
            }
        }
        for (k, (name, unit, default)) in g.args.iter().enumerate() {
            let ((id, d), span) = match lowered.get(k) {
                Some(v) => (*v, args[k].span()),
                None => {
                    let e = default.as_ref().expect("the count was checked");
                    (self.expr(e), e.span())
                }
            };
            let d = match unit {
                Some(u) => {
                    let want = self.unit(unit).dim;
                    let what = format!("the argument `{name}` of `{f}` and {}", u.value());
                    self.same_dim(span, d, Some(want), &what);
                    Some(want)
                }
                None => d,
            };
            self.syms.insert(name.to_string(), Sym::Value(id, d));
        }
        for (name, e) in &g.locals {
            let (id, d) = self.expr(e);
            self.syms.insert(name.to_string(), Sym::Value(id, d));
        }
        let (id, d) = self.expr(&g.body);
        self.inlining -= 1;
        self.syms = outer;
        match &g.ret {
            Some(u) => {
                let want = self.unit(&g.ret).dim;
                let what = format!("the result of `{f}` and {}", u.value());
                self.same_dim(g.body.span(), d, Some(want), &what);
                (id, Some(want))
            }
            None => (id, d),
        }
    }

    fn arity(&mut self, f: &Ident, args: &[Expr], n: usize) -> bool {
        if args.len() != n {
            self.err(
                f.span(),
                format!(
                    "`{f}` takes {n} argument{}, found {}",
                    if n == 1 { "" } else { "s" },
                    args.len()
                ),
            );
            return false;
        }
        true
    }

    fn call(&mut self, f: &Ident, args: &[Expr]) -> (Id, Dim) {
        let def = self.def;
        if let Some(g) = def.functions.iter().find(|g| g.name == *f) {
            return self.inline(g, f, args);
        }
        let name = f.to_string();
        let zero = (self.arena.num(0.0), POISON);
        if let Some(func) = Func::from_name(&name) {
            if !self.arity(f, args, 1) {
                return zero;
            }
            let (x, d) = self.expr(&args[0]);
            let dim = match func {
                _ if poisoned(&d) => POISON,
                Func::Sqrt => match d {
                    Some(d) => match d.sqrt() {
                        Some(s) => Some(s),
                        None => {
                            self.err(
                                args[0].span(),
                                format!("cannot take the square root of {}", dim_of(&Some(d))),
                            );
                            POISON
                        }
                    },
                    None => None,
                },
                Func::Abs => d,
                Func::Sign => Some(Dimension::NONE),
                _ => {
                    self.dimensionless(args[0].span(), d, &format!("the argument of `{name}`"));
                    Some(Dimension::NONE)
                }
            };
            return (self.arena.f1(func, x), dim);
        }
        match name.as_str() {
            "der" => {
                if !self.arity(f, args, 1) {
                    return zero;
                }
                let slot = match &args[0] {
                    Expr::Name(n) => match self.syms.get(&n.to_string()) {
                        Some(Sym::Slot(s)) => Some(*s),
                        _ => None,
                    },
                    Expr::Port(node, _) => {
                        let (id, _) = self.expr(&args[0]);
                        let _ = node;
                        match self.arena.get(id) {
                            Node::Y(s) => Some(*s),
                            _ => None,
                        }
                    }
                    _ => None,
                };
                match slot {
                    Some(s) => {
                        let d = self.slots[s as usize].dim.per(si("s"));
                        (self.arena.intern(Node::Yp(s)), Some(d))
                    }
                    None => {
                        self.err(
                            args[0].span(),
                            "`der` applies to a variable or a node's across variable only",
                        );
                        zero
                    }
                }
            }
            "pow" => {
                if !self.arity(f, args, 2) {
                    return zero;
                }
                let (x, dx) = self.expr(&args[0]);
                let (y, dy) = self.expr(&args[1]);
                self.power(x, dx, y, dy, f.span())
            }
            "min" | "max" => {
                if !self.arity(f, args, 2) {
                    return zero;
                }
                let (x, dx) = self.expr(&args[0]);
                let (y, dy) = self.expr(&args[1]);
                let d = self.same_dim(f.span(), dx, dy, &format!("the arguments of `{name}`"));
                let id = if name == "min" {
                    self.arena.add(Node::Le(x, y, x, y))
                } else {
                    self.arena.add(Node::Le(x, y, y, x))
                };
                (id, d)
            }
            "atan2" => {
                if !self.arity(f, args, 2) {
                    return zero;
                }
                let (y, dy) = self.expr(&args[0]);
                let (x, dx) = self.expr(&args[1]);
                self.same_dim(f.span(), dy, dx, "the arguments of `atan2`");
                (self.arena.add(Node::Atan2(y, x)), Some(Dimension::NONE))
            }
            "interp1" | "interp2" => self.table(f, args),
            _ => {
                self.err(
                    f.span(),
                    format!(
                        "unknown function `{name}`; expected one of: der, sqrt, abs, sign, exp, log, log10, pow, min, max, sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, interp1, interp2, no_event, or a DSL function in scope"
                    ),
                );
                zero
            }
        }
    }

    /// `interp1(xs, ys, x, method, extrapolation)`, `interp2(xs, ys, zs, x, y, method, extrapolation)`.
    fn table(&mut self, f: &Ident, args: &[Expr]) -> (Id, Dim) {
        let two = f == "interp2";
        let n_axes = if two { 2 } else { 1 };
        let zero = (self.arena.num(0.0), POISON);
        if !self.arity(f, args, 2 * n_axes + 3) {
            return zero;
        }
        let mut tables = Vec::new();
        for a in &args[..=n_axes] {
            match a {
                Expr::Name(n) if matches!(self.syms.get(&n.to_string()), Some(Sym::Table(_))) => {
                    tables.push(n.clone())
                }
                other => {
                    self.err(other.span(), "expected a vector or matrix parameter");
                    return zero;
                }
            }
        }
        let choice = |this: &mut Self, e: &Expr| match e {
            Expr::Str(s) => Choice::Fixed(s.value()),
            Expr::Name(n) if matches!(this.syms.get(&n.to_string()), Some(Sym::Enum(_))) => {
                Choice::Param(n.clone())
            }
            other => {
                this.err(
                    other.span(),
                    "expected an option string or an enumerated parameter",
                );
                Choice::Fixed(String::new())
            }
        };
        let method = choice(self, &args[2 * n_axes + 1]);
        let extrapolation = choice(self, &args[2 * n_axes + 2]);
        let guard = self
            .guards
            .iter()
            .cloned()
            .reduce(|a, b| Cond::And(Box::new(a), Box::new(b)));
        let spec = TableSpec {
            axes: tables[..n_axes].to_vec(),
            values: tables[n_axes].clone(),
            method,
            extrapolation,
            guard,
        };
        let t = match self.tables.iter().position(|s| s.same_table(&spec)) {
            Some(t) => {
                // used under either guard
                let known = &mut self.tables[t].guard;
                *known = match (known.take(), spec.guard) {
                    (Some(a), Some(b)) => Some(Cond::Or(Box::new(a), Box::new(b))),
                    _ => None,
                };
                t
            }
            None => {
                self.tables.push(spec);
                self.names.tables.push(tables[n_axes].to_string());
                self.tables.len() - 1
            }
        } as u32;
        let mut ids = Vec::new();
        for (k, axis) in tables[..n_axes].iter().enumerate() {
            let (x, dx) = self.expr(&args[n_axes + 1 + k]);
            let axis_dim = self.table_dim(axis);
            self.same_dim(
                args[n_axes + 1 + k].span(),
                dx,
                axis_dim,
                "the lookup argument and the breakpoints",
            );
            ids.push(x);
        }
        let node = if two {
            Node::Table2(t, ids[0], ids[1], 0, 0)
        } else {
            Node::Table1(t, ids[0], 0)
        };
        let d = self.table_dim(&tables[n_axes]);
        (self.arena.add(node), d)
    }

    fn table_dim(&self, name: &Ident) -> Dim {
        match self.syms.get(&name.to_string()) {
            Some(Sym::Table(k)) => Some(self.param_units[*k].dim),
            _ => None,
        }
    }
}

fn relation(op: BinOp) -> Option<Rel> {
    Some(match op {
        BinOp::Lt => Rel::Lt,
        BinOp::Le => Rel::Le,
        BinOp::Gt => Rel::Gt,
        BinOp::Ge => Rel::Ge,
        BinOp::Eq => Rel::Eq,
        BinOp::Ne => Rel::Ne,
        _ => return None,
    })
}

fn combine(a: Dim, b: Dim, div: bool) -> Dim {
    if poisoned(&a) || poisoned(&b) {
        return POISON;
    }
    match (a, b) {
        (None, None) => None,
        (a, b) => {
            let a = a.unwrap_or(Dimension::NONE);
            let b = b.unwrap_or(Dimension::NONE);
            Some(if div { a.per(b) } else { a.times(b) })
        }
    }
}
