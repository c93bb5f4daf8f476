//! The printout of a component's equations: what the snapshots pin and the
//! block reference shows, for a reviewer to hold against the manual.
//!
//! The generated code inlines everything; the printout does not. Shared
//! subexpressions are printed once, each on a line of its own before the
//! first line that reads it, and referred to by name afterwards:
//!
//! - a declared intermediate by its name (`Re = ...`), and a derivative of
//!   it that the Jacobian takes by `[dRe/dq]`;
//! - a parameter-only subexpression (what `prepare` computes once) as
//!   `c1, c2, ...`, when it is longer than a name or read twice;
//! - any other subexpression as `w1, w2, ...`, when it is read twice and
//!   long, or when a line would be longer than [`LINE`] otherwise.
//!
//! Options are resolved: the equations are printed in full for the
//! default of every option parameter, then, for every other combination
//! of options (or, where there are too many, each other option with the
//! rest at their defaults), the lines that differ under a
//! `with name = "option", ...:` heading.

use std::collections::{BTreeSet, HashMap, HashSet};
use std::fmt::Write;

use crate::codegen::{Derivatives, Entry};
use crate::ir::{Arena, Cond, Id, Node, Rel, children, print_named, with_operands};
use crate::lower::Model;

/// The longest expression a printed line should hold, in characters.
const LINE: usize = 150;

/// The printout snapshots pin: slots, modes, residuals, their derivatives,
/// then the time derivatives and theirs; the default configuration in
/// full, then what each other option changes.
pub(crate) fn derivatives_text(model: &Model, d: &Derivatives) -> String {
    let defaults = &model.names.enum_defaults;
    let mut text = configuration_text(model, d, defaults);
    let base: HashSet<String> = text.lines().map(str::to_string).collect();
    for choice in configurations(model, d) {
        let other = configuration_text(model, d, &choice);
        let changed = changed_lines(&other, &base);
        let options: Vec<String> = model
            .names
            .enums
            .iter()
            .zip(&choice)
            .zip(defaults)
            .filter(|((_, o), d)| o != d)
            .map(|(((name, options), o), _)| format!("{name} = \"{}\"", options[*o as usize]))
            .collect();
        let same = if changed.is_empty() {
            " the same equations"
        } else {
            ""
        };
        let _ = writeln!(text, "with {}:{same}", options.join(", "));
        for line in changed {
            let _ = writeln!(text, "{line}");
        }
    }
    text
}

/// The lines of `text` not in `base`; a changed derivative line after the
/// line of its row (`r2 = ...`, `dt r0 = ...`), changed or not.
fn changed_lines<'t>(text: &'t str, base: &HashSet<String>) -> Vec<&'t str> {
    let mut out = Vec::new();
    let mut row: Option<&str> = None;
    for line in text.lines() {
        let is_row = line.starts_with("dt r")
            || (line.starts_with('r') && line[1..].starts_with(|c: char| c.is_ascii_digit()));
        if is_row {
            row = Some(line);
        }
        if base.contains(line) {
            continue;
        }
        if line.starts_with(' ')
            && let Some(r) = row.take()
            && base.contains(r)
        {
            out.push(r);
        }
        if is_row {
            row = None;
        }
        out.push(line);
    }
    out
}

/// Most configurations printed as every combination of options; above,
/// each option parameter's options are printed with the others at their
/// defaults.
const COMBINATIONS: usize = 24;

/// The configurations other than the default that the printout shows:
/// every combination of options if there are at most [`COMBINATIONS`],
/// else each option of each option parameter with the others at their
/// defaults.
fn configurations(model: &Model, d: &Derivatives) -> Vec<Vec<u32>> {
    let defaults = &model.names.enum_defaults;
    let read = options_read(model, d);
    // an option parameter the equations do not read (a table's method)
    // is left at its default
    let counts: Vec<u32> = model
        .names
        .enums
        .iter()
        .enumerate()
        .map(|(p, e)| {
            if read.contains(&(p as u32)) {
                e.1.len() as u32
            } else {
                1
            }
        })
        .collect();
    let total = counts
        .iter()
        .try_fold(1usize, |n, c| n.checked_mul(*c as usize))
        .unwrap_or(usize::MAX);
    let mut out = Vec::new();
    if total <= COMBINATIONS {
        let mut choice = vec![0u32; counts.len()];
        loop {
            if choice != *defaults {
                out.push(choice.clone());
            }
            // the next combination, the last parameter fastest
            let Some(k) = (0..choice.len())
                .rev()
                .find(|k| choice[*k] + 1 < counts[*k])
            else {
                break;
            };
            choice[k] += 1;
            choice[k + 1..].iter_mut().for_each(|c| *c = 0);
        }
    } else {
        for (p, n) in counts.iter().enumerate() {
            for o in (0..*n).filter(|o| *o != defaults[p]) {
                let mut choice = defaults.clone();
                choice[p] = o;
                out.push(choice);
            }
        }
    }
    out
}

/// The printout of one configuration (an option of every option parameter).
fn configuration_text(model: &Model, d: &Derivatives, choice: &[u32]) -> String {
    let mut a = model.arena.clone();
    let mut spec = Specialise {
        choice,
        memo: HashMap::new(),
    };
    let relations: Vec<(Id, Rel, bool)> = model
        .relations
        .iter()
        .zip(&model.continuous)
        .map(|((g, r), c)| (spec.node(&mut a, *g), *r, *c))
        .collect();
    let mut rows = |rows: Vec<(usize, Id)>, jac: &[Entry], a: &mut Arena| -> Vec<Row> {
        rows.into_iter()
            .map(|(i, r)| {
                let value = spec.node(a, r);
                let mut derivatives = Vec::new();
                for &(_, slot, prime, e) in jac.iter().filter(|e| e.0 == i) {
                    let e = spec.node(a, e);
                    if !a.is_zero(e) {
                        derivatives.push((slot, prime, e));
                    }
                }
                Row {
                    index: i,
                    value,
                    derivatives,
                }
            })
            .collect()
    };
    let residuals = rows(
        model.residuals.iter().copied().enumerate().collect(),
        &d.jac,
        &mut a,
    );
    let dt = rows(d.dt.clone(), &d.dt_jac, &mut a);
    let given: Vec<(Id, String)> = model
        .intermediates
        .iter()
        .map(|(n, id)| (*id, n.clone()))
        .chain(d.named.iter().cloned())
        .map(|(id, n)| (spec.node(&mut a, id), n))
        .collect();
    let mut roots: Vec<Id> = relations.iter().map(|r| r.0).collect();
    for row in residuals.iter().chain(&dt) {
        roots.push(row.value);
        roots.extend(row.derivatives.iter().map(|d| d.2));
    }
    let namer = Namer::new(&a, model, &roots);
    let named = namer.names(&given);
    let given: HashSet<Id> = given.iter().map(|g| g.0).collect();
    // printed once to learn the order in which names are defined, then
    // again with the fresh names numbered in that order
    let first = print_configuration(&a, model, named.clone(), &relations, &residuals, &dt);
    let mut fresh = Fresh::new(namer.taken_names());
    let mut renamed = named.clone();
    // every named node that is no given one has a fresh name, its kind
    // (`c` or `w`) its first letter
    for id in first.order.into_iter().filter(|id| !given.contains(id)) {
        let kind = named[&id].chars().next().unwrap_or('w');
        renamed.insert(id, fresh.name(kind));
    }
    print_configuration(&a, model, renamed, &relations, &residuals, &dt).s
}

/// The printout of one configuration with the names chosen.
fn print_configuration<'a>(
    a: &'a Arena,
    model: &'a Model,
    named: HashMap<Id, String>,
    relations: &[(Id, Rel, bool)],
    residuals: &[Row],
    dt: &[Row],
) -> Out<'a> {
    let mut out = Out {
        a,
        model,
        named,
        defined: HashSet::new(),
        walked: HashSet::new(),
        order: Vec::new(),
        s: String::new(),
    };
    let _ = writeln!(out.s, "slots: {}", model.names.slots.join(", "));
    for (k, (g, rel, continuous)) in relations.iter().enumerate() {
        // a relation's function by its name where it has one
        let e = if out.named.contains_key(g) {
            out.define(*g, "");
            out.named[g].clone()
        } else {
            out.expr(*g, "")
        };
        let note = if *continuous { " (no event)" } else { "" };
        let _ = writeln!(out.s, "mode{k}: {e} {} 0{note}", rel.symbol());
    }
    out.rows(residuals, "r", "");
    // definitions read only by time derivatives are indented like their
    // Jacobians, so that the block reference (which leaves out indented
    // and `dt` lines) shows the residuals and what they read alone
    out.rows(dt, "dt r", "  ");
    out
}

/// A residual (or time derivative) and its non-zero derivatives
/// (slot, with respect to its derivative, value).
struct Row {
    index: usize,
    value: Id,
    derivatives: Vec<(usize, bool, Id)>,
}

/// Rebuilds nodes with every option condition decided by `choice`.
struct Specialise<'a> {
    choice: &'a [u32],
    memo: HashMap<Id, Id>,
}

/// A condition after specialisation: decided, or still open.
enum Decided {
    Known(bool),
    Open(Cond),
}

impl Specialise<'_> {
    fn node(&mut self, a: &mut Arena, id: Id) -> Id {
        if let Some(r) = self.memo.get(&id) {
            return *r;
        }
        let r = match a.get(id).clone() {
            Node::Select(cond, x, y) => match self.cond(a, &cond) {
                Decided::Known(true) => self.node(a, x),
                Decided::Known(false) => self.node(a, y),
                Decided::Open(cond) => {
                    let (x, y) = (self.node(a, x), self.node(a, y));
                    a.add(Node::Select(cond, x, y))
                }
            },
            _ if is_leaf(a, id) => id,
            n => {
                let n = with_operands(&n, |x| self.node(a, x));
                a.add(n)
            }
        };
        self.memo.insert(id, r);
        r
    }

    fn cond(&mut self, a: &mut Arena, c: &Cond) -> Decided {
        match c {
            Cond::Enum(p, o) => Decided::Known(self.choice[*p as usize] == *o),
            Cond::Mode(_) => Decided::Open(c.clone()),
            Cond::Static(r, x, y) => {
                let (x, y) = (self.node(a, *x), self.node(a, *y));
                Decided::Open(Cond::Static(*r, x, y))
            }
            Cond::Not(x) => match self.cond(a, x) {
                Decided::Known(v) => Decided::Known(!v),
                Decided::Open(x) => Decided::Open(Cond::Not(Box::new(x))),
            },
            Cond::And(x, y) | Cond::Or(x, y) => {
                let and = matches!(c, Cond::And(..));
                match (self.cond(a, x), self.cond(a, y)) {
                    // false && _, true || _
                    (Decided::Known(v), _) | (_, Decided::Known(v)) if v != and => {
                        Decided::Known(v)
                    }
                    (Decided::Known(_), other) | (other, Decided::Known(_)) => other,
                    (Decided::Open(x), Decided::Open(y)) => {
                        let (x, y) = (Box::new(x), Box::new(y));
                        Decided::Open(if and { Cond::And(x, y) } else { Cond::Or(x, y) })
                    }
                }
            }
        }
    }
}

/// Chooses the subexpressions printed by name.
struct Namer<'a> {
    a: &'a Arena,
    model: &'a Model,
    /// Every node the printed lines read, in topological (id) order.
    order: Vec<Id>,
    /// How many printed lines and parent nodes read each node.
    uses: HashMap<Id, usize>,
    roots: HashSet<Id>,
}

impl<'a> Namer<'a> {
    fn new(a: &'a Arena, model: &'a Model, roots: &[Id]) -> Self {
        let mut seen = BTreeSet::new();
        let mut stack = roots.to_vec();
        while let Some(id) = stack.pop() {
            if seen.insert(id) {
                stack.extend(children(a.get(id)));
            }
        }
        let mut uses: HashMap<Id, usize> = HashMap::new();
        for &id in &seen {
            let mut distinct = children(a.get(id));
            distinct.sort();
            distinct.dedup();
            for c in distinct {
                *uses.entry(c).or_default() += 1;
            }
        }
        for r in roots {
            *uses.entry(*r).or_default() += 1;
        }
        Namer {
            a,
            model,
            order: seen.into_iter().collect(),
            uses,
            roots: roots.iter().copied().collect(),
        }
    }

    /// The names: `given` where they name a node that is printed and no
    /// leaf, then the parameter-only and the shared or long subexpressions.
    fn names(&self, given: &[(Id, String)]) -> HashMap<Id, String> {
        let a = self.a;
        let mut named: HashMap<Id, String> = HashMap::new();
        let taken = self.taken_names();
        for (id, name) in given {
            if self.uses.contains_key(id) && !is_leaf(a, *id) && !named.contains_key(id) {
                named.insert(*id, name.clone());
            }
        }
        let fixed = parameter_only(a, &self.order);
        // the fixed nodes that a node depending on more than parameters reads
        let mut maximal: HashSet<Id> = HashSet::new();
        for p in self.order.iter().filter(|p| !fixed.contains(p)) {
            maximal.extend(
                children(a.get(*p))
                    .into_iter()
                    .filter(|c| fixed.contains(c)),
            );
        }
        let mut counter = Fresh::new(taken);
        // lengths as printed with the names chosen so far (an estimate
        // from above: naming an operand later only shortens a parent)
        let mut len: HashMap<Id, usize> = HashMap::new();
        for &id in &self.order {
            if is_leaf(a, id) || named.contains_key(&id) {
                continue;
            }
            let uses = self.uses[&id];
            let root = self.roots.contains(&id);
            let mut l = print_named(a, id, &self.model.names, &named).len();
            let maximal_fixed = fixed.contains(&id)
                && (root || maximal.contains(&id))
                && !matches!(a.get(id), Node::Neg(x) if is_leaf(a, *x));
            if maximal_fixed && (l > 24 || (uses > 1 && l > 8)) && !root {
                named.insert(id, counter.name('c'));
                continue;
            }
            if !root && uses > 1 && l > 30 {
                named.insert(id, counter.name('w'));
                continue;
            }
            if l > LINE {
                // name the longest operands until the line fits
                let mut ops: Vec<Id> = children(a.get(id))
                    .into_iter()
                    .filter(|c| !is_leaf(a, *c) && !named.contains_key(c))
                    .collect();
                ops.sort_by_key(|c| std::cmp::Reverse(len.get(c).copied().unwrap_or(0)));
                ops.dedup();
                for c in ops {
                    if l <= LINE || len.get(&c).copied().unwrap_or(0) < 12 {
                        break;
                    }
                    named.insert(c, counter.name('w'));
                    l = print_named(a, id, &self.model.names, &named).len();
                }
                if l > LINE && !root {
                    named.insert(id, counter.name('w'));
                    continue;
                }
            }
            len.insert(id, l);
        }
        named
    }

    /// The names a fresh name must not be.
    fn taken_names(&self) -> HashSet<&'a str> {
        let n = &self.model.names;
        n.params
            .iter()
            .chain(&n.slots)
            .chain(&n.tables)
            .chain(&n.discrete)
            .chain(n.enums.iter().map(|e| &e.0))
            .chain(self.model.intermediates.iter().map(|i| &i.0))
            .map(String::as_str)
            .collect()
    }
}

/// The option parameters that the conditions of the printed nodes read.
fn options_read(model: &Model, d: &Derivatives) -> HashSet<u32> {
    fn conds(c: &Cond, out: &mut HashSet<u32>) {
        match c {
            Cond::Enum(p, _) => {
                out.insert(*p);
            }
            Cond::Mode(_) | Cond::Static(..) => {}
            Cond::Not(x) => conds(x, out),
            Cond::And(x, y) | Cond::Or(x, y) => {
                conds(x, out);
                conds(y, out);
            }
        }
    }
    let a = &model.arena;
    let mut stack: Vec<Id> = model.relations.iter().map(|r| r.0).collect();
    stack.extend(&model.residuals);
    stack.extend(d.dt.iter().map(|r| r.1));
    let mut seen = HashSet::new();
    let mut out = HashSet::new();
    while let Some(id) = stack.pop() {
        if seen.insert(id) {
            if let Node::Select(c, ..) = a.get(id) {
                conds(c, &mut out);
            }
            stack.extend(children(a.get(id)));
        }
    }
    out
}

/// Fresh names of the two kinds, `c1, c2, ...` for parameter-only
/// subexpressions and `w1, w2, ...` for the others, none a declared name.
struct Fresh<'a> {
    taken: HashSet<&'a str>,
    counts: [usize; 2],
}

impl<'a> Fresh<'a> {
    fn new(taken: HashSet<&'a str>) -> Self {
        Fresh {
            taken,
            counts: [0, 0],
        }
    }

    fn name(&mut self, kind: char) -> String {
        let count = &mut self.counts[usize::from(kind != 'c')];
        loop {
            *count += 1;
            let name = format!("{kind}{count}");
            if !self.taken.contains(name.as_str()) {
                return name;
            }
        }
    }
}

fn is_leaf(a: &Arena, id: Id) -> bool {
    children(a.get(id)).is_empty()
}

/// The nodes among `order` that depend on parameters alone.
fn parameter_only(a: &Arena, order: &[Id]) -> HashSet<Id> {
    let mut fixed = HashSet::new();
    for &id in order {
        let n = a.get(id);
        let own = match n {
            Node::Num(_) | Node::Param(_) => true,
            Node::Fluid(_) | Node::Time | Node::Y(_) | Node::Yp(_) | Node::Discrete(_) => false,
            Node::Select(c, ..) if contains_mode(c) => false,
            _ => true,
        };
        if own && children(a.get(id)).iter().all(|c| fixed.contains(c)) {
            fixed.insert(id);
        }
    }
    fixed
}

fn contains_mode(c: &Cond) -> bool {
    match c {
        Cond::Mode(_) => true,
        Cond::Static(..) | Cond::Enum(..) => false,
        Cond::Not(x) => contains_mode(x),
        Cond::And(x, y) | Cond::Or(x, y) => contains_mode(x) || contains_mode(y),
    }
}

/// The printout under way: each named node is defined on a line of its
/// own before the first line that reads it.
struct Out<'a> {
    a: &'a Arena,
    model: &'a Model,
    named: HashMap<Id, String>,
    defined: HashSet<Id>,
    /// Nodes whose named operands are all defined.
    walked: HashSet<Id>,
    /// The named nodes in the order of their definitions.
    order: Vec<Id>,
    s: String,
}

impl Out<'_> {
    /// `id` as printed, after the definitions (at `indent`) of the names it
    /// reads that are not defined yet.
    fn expr(&mut self, id: Id, indent: &str) -> String {
        self.define_operands(id, indent);
        print_named(self.a, id, &self.model.names, &self.named)
    }

    fn define_operands(&mut self, id: Id, indent: &str) {
        if !self.walked.insert(id) {
            return;
        }
        for c in children(self.a.get(id)) {
            if self.named.contains_key(&c) {
                self.define(c, indent);
            } else {
                self.define_operands(c, indent);
            }
        }
    }

    fn define(&mut self, id: Id, indent: &str) {
        if !self.defined.insert(id) {
            return;
        }
        let e = self.expr(id, indent);
        self.order.push(id);
        let _ = writeln!(self.s, "{indent}{} = {e}", self.named[&id]);
    }

    /// A printed line's expression: in full, and introducing its name if
    /// it has one (`w3 = ...`), or only its name if that is defined.
    fn root(&mut self, id: Id, indent: &str) -> String {
        match self.named.get(&id).cloned() {
            Some(name) if self.defined.contains(&id) => name,
            Some(name) => {
                let e = self.expr(id, indent);
                self.defined.insert(id);
                self.order.push(id);
                format!("{name} = {e}")
            }
            None => self.expr(id, indent),
        }
    }

    fn rows(&mut self, rows: &[Row], label: &str, indent: &str) {
        for row in rows {
            let e = self.root(row.value, indent);
            let _ = writeln!(self.s, "{label}{} = {e}", row.index);
            for &(slot, prime, d) in &row.derivatives {
                let v = &self.model.names.slots[slot];
                let v = if prime {
                    format!("der({v})")
                } else {
                    v.clone()
                };
                let e = self.root(d, "  ");
                let _ = writeln!(self.s, "  d/d {v} = {e}");
            }
        }
    }
}
