//! Code generation: [`Model`] -> Rust items implementing hydro-core's contract.
//!
//! Emits the parameter struct (SI defaults, builder setters that take a
//! value with a unit), the typed port handles, and `impl Block`: static
//! metadata with the Jacobian sparsity, `prepare` (checks and tables),
//! `start`, `residual`, `jacobian` (exact symbolic entries, shared
//! subexpressions bound once with `let`), `zero_crossings`, and for a
//! block with continuous switches `residual_crossings` (the two in one).

use std::collections::BTreeSet;

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use syn::Ident;

use crate::ast::{BinOp, Expr, ParamKind};
use crate::declared::Declared;
use crate::diff::{Differ, Var};
use crate::ir::{Arena, Cond, Func, Id, Node, Rel, children, cond_operands};
use crate::lower::{Choice, Model};

fn lit(v: f64) -> TokenStream {
    let l = Literal::f64_suffixed(v.abs());
    if v < 0.0 || (v == 0.0 && v.is_sign_negative()) {
        quote!((-#l))
    } else {
        quote!(#l)
    }
}

/// A number as an engineer writes it: `1e-6`, `6e5`, `0.7`, `12`.
fn number_text(v: f64) -> String {
    if v != 0.0 && !(1e-3..1e4).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

pub(crate) fn doc_text(docs: &[String]) -> String {
    docs.join("\n")
}

struct Gen<'a> {
    m: &'a Model,
    /// Parameter-only subexpressions computed once in `prepare` (read as
    /// `self.hoisted[k]`); empty for the code that computes them.
    hoisted: &'a std::collections::HashMap<Id, usize>,
}

/// The largest parameter-only subexpressions that `roots` read (no
/// unknown, derivative, time, fluid property, mode or discrete value in
/// them), in creation order, which is dependency order: what `prepare`
/// computes once instead of every residual and Jacobian call.
fn parameter_only(a: &Arena, roots: &[Id]) -> Vec<Id> {
    fn po(a: &Arena, id: Id, memo: &mut std::collections::HashMap<Id, bool>) -> bool {
        if let Some(v) = memo.get(&id) {
            return *v;
        }
        let n = a.get(id);
        let v = match n {
            Node::Num(_) | Node::Param(_) => true,
            Node::Fluid(_) | Node::Time | Node::Y(_) | Node::Yp(_) | Node::Discrete(_) => false,
            Node::Select(c, ..) if !cond_po(c) => false,
            _ => children(n).into_iter().all(|c| po(a, c, memo)),
        };
        memo.insert(id, v);
        v
    }
    fn cond_po(c: &Cond) -> bool {
        match c {
            Cond::Mode(_) => false,
            Cond::Enum(..) | Cond::Static(..) => true,
            Cond::Not(x) => cond_po(x),
            Cond::And(x, y) | Cond::Or(x, y) => cond_po(x) && cond_po(y),
        }
    }
    let mut memo = std::collections::HashMap::new();
    let mut seen = BTreeSet::new();
    let mut found = BTreeSet::new();
    let mut stack: Vec<Id> = roots.to_vec();
    while let Some(id) = stack.pop() {
        if !seen.insert(id) {
            continue;
        }
        let n = a.get(id);
        if matches!(n, Node::Num(_) | Node::Param(_)) {
            continue;
        }
        if po(a, id, &mut memo) {
            found.insert(id);
        } else {
            stack.extend(children(n));
        }
    }
    found.into_iter().collect()
}

impl Gen<'_> {
    fn param_ident(&self, scalar: u32) -> TokenStream {
        let decl = &self.m.declared.params[self.m.scalar_params[scalar as usize]];
        let name = &decl.name;
        if matches!(decl.kind, ParamKind::Integer { .. }) {
            quote!((self.#name as f64))
        } else {
            quote!(self.#name)
        }
    }

    fn leaf(&self, a: &Arena, id: Id) -> Option<TokenStream> {
        if let Some(k) = self.hoisted.get(&id) {
            return Some(quote!(self.hoisted[#k]));
        }
        Some(match a.get(id) {
            Node::Num(b) => lit(f64::from_bits(*b)),
            Node::Param(i) => self.param_ident(*i),
            Node::Fluid(i) => {
                let f = format_ident!("{}", crate::ir::FLUID_NAMES[*i as usize]);
                quote!(e.fluid.#f)
            }
            Node::Time => quote!(e.t),
            Node::Discrete(i) => {
                let i = *i as usize;
                quote!(e.discrete[#i])
            }
            Node::Y(i) => {
                let i = *i as usize;
                quote!(e.y[#i])
            }
            Node::Yp(i) => {
                let i = *i as usize;
                quote!(e.yp[#i])
            }
            _ => return None,
        })
    }

    fn operand(&self, a: &Arena, id: Id) -> TokenStream {
        self.leaf(a, id).unwrap_or_else(|| {
            let t = format_ident!("t{}", id.0);
            quote!(#t)
        })
    }

    fn cond(&self, a: &Arena, c: &Cond) -> TokenStream {
        match c {
            Cond::Mode(i) => {
                let i = *i as usize;
                quote!(e.modes[#i])
            }
            Cond::Static(r, x, y) => {
                let (x, y) = (self.operand(a, *x), self.operand(a, *y));
                match r {
                    Rel::Lt => quote!((#x < #y)),
                    Rel::Le => quote!((#x <= #y)),
                    Rel::Gt => quote!((#x > #y)),
                    Rel::Ge => quote!((#x >= #y)),
                    Rel::Eq => quote!((#x == #y)),
                    Rel::Ne => quote!((#x != #y)),
                }
            }
            Cond::Enum(p, o) => {
                let name = &self.m.declared.params[self.m.enum_params[*p as usize]].name;
                let o = *o as usize;
                quote!((self.#name as usize == #o))
            }
            Cond::Not(x) => {
                let x = self.cond(a, x);
                quote!((!#x))
            }
            Cond::And(x, y) => {
                let (x, y) = (self.cond(a, x), self.cond(a, y));
                quote!((#x && #y))
            }
            Cond::Or(x, y) => {
                let (x, y) = (self.cond(a, x), self.cond(a, y));
                quote!((#x || #y))
            }
        }
    }

    /// The value of a non-leaf node from its operands; a selection's
    /// branches are blocks of their own, reading `outside` as computed.
    fn node(&self, a: &Arena, id: Id, outside: &BTreeSet<Id>) -> TokenStream {
        let o = |i: &Id| self.operand(a, *i);
        match a.get(id) {
            Node::Neg(x) => {
                let x = o(x);
                quote!(-#x)
            }
            Node::Add(x, y) => match a.get(*y) {
                Node::Neg(z) => {
                    let (x, z) = (o(x), o(z));
                    quote!(#x - #z)
                }
                _ => {
                    let (x, y) = (o(x), o(y));
                    quote!(#x + #y)
                }
            },
            Node::Mul(x, y) => {
                let (x, y) = (o(x), o(y));
                quote!(#x * #y)
            }
            Node::Div(x, y) => {
                let (x, y) = (o(x), o(y));
                quote!(#x / #y)
            }
            Node::Pow(x, y) => {
                let xs = o(x);
                match a.as_num(*y) {
                    Some(n) if n == n.trunc() && n.abs() <= 16.0 => {
                        let n = n as i32;
                        quote!(#xs.powi(#n))
                    }
                    Some(0.5) => quote!(#xs.sqrt()),
                    _ => {
                        let ys = o(y);
                        quote!(#xs.powf(#ys))
                    }
                }
            }
            Node::F1(f, x) => {
                let x = o(x);
                match f {
                    Func::Sign => quote!(::hydro_core::math::sign(#x)),
                    Func::Log => quote!(#x.ln()),
                    _ => {
                        let m = format_ident!("{}", f.name());
                        quote!(#x.#m())
                    }
                }
            }
            Node::Atan2(y, x) => {
                let (y, x) = (o(y), o(x));
                quote!(#y.atan2(#x))
            }
            Node::Le(p, q, x, y) => {
                let (p, q) = (o(p), o(q));
                let (x, y) = (self.branch(a, *x, outside), self.branch(a, *y, outside));
                quote!(if #p <= #q #x else #y)
            }
            Node::Select(c, x, y) => {
                let c = self.cond(a, c);
                let (x, y) = (self.branch(a, *x, outside), self.branch(a, *y, outside));
                quote!(if #c #x else #y)
            }
            Node::Table1(t, x, d) => {
                let (t, x, d) = (*t as usize, o(x), *d as usize);
                quote!(self.tables[#t].eval1(#x, #d))
            }
            Node::Table2(t, x, y, dx, dy) => {
                let (t, x, y, dx, dy) = (*t as usize, o(x), o(y), *dx as usize, *dy as usize);
                quote!(self.tables[#t].eval2(#x, #y, #dx, #dy))
            }
            _ => self.leaf(a, id).unwrap_or_default(),
        }
    }

    /// `let` bindings for every non-leaf node that `roots` need, in
    /// topological order; what only one branch of a selection reads is
    /// computed inside that branch ([`Gen::block`]).
    fn lets(&self, a: &Arena, roots: &[Id]) -> TokenStream {
        self.block(a, roots, &BTreeSet::new())
    }

    /// `out[k] = ...;` for each (k, node) of `outputs`: a function's
    /// results, read from its `let` bindings.
    fn assignments(
        &self,
        out: &str,
        outputs: impl Iterator<Item = (usize, Id)>,
    ) -> Vec<TokenStream> {
        let out = format_ident!("{out}");
        outputs
            .map(|(k, id)| {
                let v = self.operand(&self.m.arena, id);
                quote!(#out[#k] = #v;)
            })
            .collect()
    }

    /// The nodes whose values the code of node `id` reads: its children,
    /// but for a subtraction the negated operand itself (printed `x - z`,
    /// the negation is not computed), and for a selection only its
    /// condition's operands unless `branches`.
    fn reads(a: &Arena, id: Id, branches: bool) -> Vec<Id> {
        match a.get(id) {
            Node::Add(x, y) if matches!(a.get(*y), Node::Neg(_)) => {
                let mut v = vec![*x];
                v.extend(children(a.get(*y)));
                v
            }
            Node::Select(c, ..) if !branches => cond_operands(c),
            Node::Le(p, q, ..) if !branches => vec![*p, *q],
            n => children(n),
        }
    }

    /// The non-leaf nodes that `roots` read, not counting `avail`
    /// (computed outside); within this level only (not inside the branches
    /// of a selection, which are blocks of their own), or `deep`.
    fn closure(&self, a: &Arena, roots: &[Id], avail: &BTreeSet<Id>, deep: bool) -> BTreeSet<Id> {
        let mut need = BTreeSet::new();
        let mut stack: Vec<Id> = roots.to_vec();
        while let Some(id) = stack.pop() {
            if self.leaf(a, id).is_some() || avail.contains(&id) || !need.insert(id) {
                continue;
            }
            stack.extend(Self::reads(a, id, deep));
        }
        need
    }

    /// The branches of the selections among `nodes`.
    fn branches(a: &Arena, nodes: &BTreeSet<Id>) -> Vec<Id> {
        nodes
            .iter()
            .flat_map(|id| match a.get(*id) {
                Node::Select(_, x, y) | Node::Le(_, _, x, y) => vec![*x, *y],
                _ => vec![],
            })
            .collect()
    }

    /// The bindings of one block: the nodes `roots` read at this level,
    /// and for each selection among them its branches as nested blocks, so
    /// that a branch not taken costs nothing (the Resistive Tube computes
    /// only the friction law of its regime). A node that two branches
    /// read is computed at this level once, so that no node is computed
    /// more often than when every node was computed up front.
    fn block(&self, a: &Arena, roots: &[Id], avail: &BTreeSet<Id>) -> TokenStream {
        let mut need = self.closure(a, roots, avail, false);
        loop {
            let outside: BTreeSet<Id> = avail.union(&need).copied().collect();
            let mut readers: std::collections::HashMap<Id, usize> = Default::default();
            for b in Self::branches(a, &need) {
                for id in self.closure(a, &[b], &outside, true) {
                    *readers.entry(id).or_default() += 1;
                }
            }
            let shared: Vec<Id> = readers
                .into_iter()
                .filter(|(_, n)| *n > 1)
                .map(|(id, _)| id)
                .collect();
            if shared.is_empty() {
                break;
            }
            need.extend(self.closure(a, &shared, &outside, false));
        }
        let outside: BTreeSet<Id> = avail.union(&need).copied().collect();
        let lets = need.iter().map(|&id| {
            let t = format_ident!("t{}", id.0);
            let body = self.node(a, id, &outside);
            quote!(let #t: f64 = #body;)
        });
        quote!(#(#lets)*)
    }

    /// A branch of a selection as a block: its own bindings, then its value.
    fn branch(&self, a: &Arena, x: Id, outside: &BTreeSet<Id>) -> TokenStream {
        let lets = self.block(a, &[x], outside);
        let v = self.operand(a, x);
        quote!({ #lets #v })
    }
    /// The statements of `prepare` that build the tables (each only if
    /// the options select it).
    fn table_builds(&self) -> Vec<TokenStream> {
        let m = self.m;
        m.tables.iter().map(|t| {
            let axes = &t.axes;
            let vals = &t.values;
            let method = choice_tokens(&t.method);
            let extrap = choice_tokens(&t.extrapolation);
            let vs = vals.to_string();
            let build = if axes.len() == 1 {
                let ax = &axes[0];
                quote!(::hydro_core::table::Table::new1(&self.#ax, &self.#vals, #method, #extrap))
            } else {
                let (ax, ay) = (&axes[0], &axes[1]);
                quote!(::hydro_core::table::Table::new2(&self.#ax, &self.#ay, &self.#vals, #method, #extrap))
            };
            let build = quote! {
                match #build {
                    Ok(t) => tables.push(t),
                    Err(message) => errs.push(::hydro_core::component::ParamError { param: #vs.into(), message }),
                }
            };
            // a table of a configuration the parameters do not select is not
            // built (nor checked): its lookups are never the selected branch
            match &t.guard {
                Some(g) => {
                    let g = self.cond(&m.arena, g);
                    quote! {
                        if #g { #build } else { tables.push(::hydro_core::table::Table::Unused); }
                    }
                }
                None => build,
            }
        }).collect()
    }

    /// The time derivatives of the equations free of derivatives and
    /// their Jacobian (for index reduction); nothing if there are none.
    fn time_derivative_fns(&self, dt: &[(usize, Id)], dt_jac: &[Entry]) -> TokenStream {
        if dt.is_empty() {
            return quote!();
        }
        self.evaluation_fns(
            (
                format_ident!("time_derivative"),
                format_ident!("time_derivative_jacobian"),
            ),
            dt,
            dt_jac,
        )
    }

    /// Two functions of the `Block` contract: the first writes the values
    /// of `rows` (equation, expression) into `r`, the second the non-zeros
    /// `jac` of their derivatives over y and y' into `jy` and `jyp`.
    fn evaluation_fns(
        &self,
        (values, derivatives): (Ident, Ident),
        rows: &[(usize, Id)],
        jac: &[Entry],
    ) -> TokenStream {
        let a = &self.m.arena;
        let roots: Vec<Id> = rows.iter().map(|r| r.1).collect();
        let lets = self.lets(a, &roots);
        let assign = self.assignments("r", rows.iter().copied());
        let jac_roots: Vec<Id> = jac.iter().map(|j| j.3).collect();
        let jac_lets = self.lets(a, &jac_roots);
        let jac_assign = |prime: bool| {
            let entries = jac.iter().filter(|j| j.2 == prime).map(|j| j.3);
            self.assignments(if prime { "jyp" } else { "jy" }, entries.enumerate())
        };
        let (jy_assign, jyp_assign) = (jac_assign(false), jac_assign(true));
        quote! {
            fn #values(&self, e: &::hydro_core::component::Eval, r: &mut [f64]) {
                #lets
                #(#assign)*
            }

            fn #derivatives(&self, e: &::hydro_core::component::Eval, jy: &mut [f64], jyp: &mut [f64]) {
                let _ = (&e, &jy, &jyp);
                #jac_lets
                #(#jy_assign)*
                #(#jyp_assign)*
            }
        }
    }

    /// `residual_crossings` for a block with continuous switches (nothing
    /// for one without): the residual and the zero-crossing functions
    /// `g_roots` from one set of `let` bindings. The arena shares every
    /// subexpression the two read, and each is computed as `residual` and
    /// `zero_crossings` compute it, so both outputs are theirs to the bit.
    fn residual_crossings_fn(&self, g_roots: &[Id]) -> Option<TokenStream> {
        let (m, a) = (self.m, &self.m.arena);
        if !m.continuous.iter().any(|c| *c) {
            return None;
        }
        let roots: Vec<Id> = m.residuals.iter().chain(g_roots).copied().collect();
        let lets = self.lets(a, &roots);
        let r_assign = self.assignments("r", m.residuals.iter().copied().enumerate());
        let g_assign = self.assignments("g", g_roots.iter().copied().enumerate());
        Some(quote! {
            fn residual_crossings(&self, e: &::hydro_core::component::Eval, r: &mut [f64], g: &mut [f64]) {
                #lets
                #(#r_assign)*
                #(#g_assign)*
            }
        })
    }

    /// The discrete variables' start values and the event actions;
    /// nothing if there are none.
    fn discrete_fns(&self) -> TokenStream {
        let (g, m, a) = (self, self.m, &self.m.arena);
        let d_lets = g.lets(a, &m.discrete_starts);
        let d_assign = g.assignments("d", m.discrete_starts.iter().copied().enumerate());
        let event_arms = m.events.iter().map(|ev| {
            let (rel, then, otherwise) = (ev.relation as usize, &ev.then, &ev.otherwise);
            let arm = |list: &crate::lower::Assignments| {
                let roots: Vec<Id> = list.iter().map(|(_, id)| *id).collect();
                let lets = g.lets(a, &roots);
                let sets = g.assignments("d", list.iter().map(|(k, id)| (*k as usize, *id)));
                quote!({ #lets #(#sets)* })
            };
            let (t, o) = (arm(then), arm(otherwise));
            quote! {
                if let Some(&(_, now)) = flipped.iter().find(|(k, _)| *k == #rel) {
                    if now #t else #o
                }
            }
        });
        if self.m.declared.discrete.is_empty() {
            quote!()
        } else {
            quote! {
                fn discrete_start(&self, d: &mut [f64]) {
                    #d_lets
                    #(#d_assign)*
                }

                fn on_event(&self, e: &::hydro_core::component::Eval, flipped: &[(usize, bool)], d: &mut [f64]) {
                    let _ = (&e, &d);
                    #(#event_arms)*
                }
            }
        }
    }
}

/// A unit's text, `1` when none is given.
fn unit_of(u: &Option<syn::LitStr>) -> String {
    u.as_ref().map(|l| l.value()).unwrap_or_else(|| "1".into())
}

/// The fields of a leaf component's port struct and their values for
/// block `block`.
fn port_items(d: &Declared) -> (Vec<TokenStream>, Vec<TokenStream>) {
    let mut port_fields = Vec::new();
    let mut port_inits = Vec::new();
    for (k, n) in d.nodes.iter().enumerate() {
        let pn = &n.name;
        let ty = port_type(&n.domain);
        let doc = format!(
            "Conserving port `{pn}` ({}). {}",
            n.domain_name,
            doc_text(&n.docs)
        );
        port_fields.push(quote!(#[doc = #doc] pub #pn: #ty,));
        port_inits.push(quote!(#pn: ::hydro_core::component::Port::new(block, #k),));
    }
    for (k, s) in d.inputs.iter().enumerate() {
        let pn = &s.name;
        let doc = format!("Physical-signal input `{pn}`. {}", doc_text(&s.docs));
        port_fields.push(quote!(#[doc = #doc] pub #pn: ::hydro_core::component::Input,));
        port_inits.push(quote!(#pn: ::hydro_core::component::Input { block, index: #k },));
    }
    for s in &d.outputs {
        let (pn, var) = (&s.name, s.var);
        let doc = format!("Physical-signal output `{pn}`. {}", doc_text(&s.docs));
        port_fields.push(quote!(#[doc = #doc] pub #pn: ::hydro_core::component::Output,));
        port_inits.push(quote!(#pn: ::hydro_core::component::Output { block, var: #var },));
    }
    (port_fields, port_inits)
}

/// The handle type of a port of `domain` (the domain's marker type, as the
/// declaration names it).
pub(crate) fn port_type(domain: &Ident) -> TokenStream {
    quote!(::hydro_core::component::Port<#domain>)
}

/// `NodeInfo` metadata of the declared nodes.
pub(crate) fn node_infos(def: &Declared) -> Vec<TokenStream> {
    def.nodes
        .iter()
        .map(|n| {
            let s = n.name.to_string();
            let d = &n.domain;
            let doc = doc_text(&n.docs);
            quote!(::hydro_core::component::NodeInfo {
                name: #s,
                domain: <#d as ::hydro_core::component::domain::DomainType>::DOMAIN,
                doc: #doc,
            })
        })
        .collect()
}

/// Translates a `checks` condition into Rust over `self`.
pub(crate) fn check_tokens(def: &Declared, e: &Expr) -> Result<TokenStream, syn::Error> {
    let rec = |x: &Expr| check_tokens(def, x);
    Ok(match e {
        Expr::Num(v, _) | Expr::Quantity(v, _, _) => lit(*v),
        Expr::Paren(x) => {
            let x = rec(x)?;
            quote!((#x))
        }
        Expr::Name(n) if n == "PI" => quote!(::std::f64::consts::PI),
        Expr::Name(n) => match def.param(n).map(|p| &p.kind) {
            Some(ParamKind::Scalar { .. }) => quote!(self.#n),
            Some(ParamKind::Integer { .. }) => quote!((self.#n as f64)),
            _ => {
                return Err(syn::Error::new(
                    n.span(),
                    format!("`{n}` is not a scalar parameter"),
                ));
            }
        },
        Expr::Neg(x, _) => {
            let x = rec(x)?;
            quote!((-#x))
        }
        Expr::Not(x, _) => {
            let x = rec(x)?;
            quote!((!#x))
        }
        Expr::Binary(op @ (BinOp::Eq | BinOp::Ne), x, y, _)
            if matches!(**x, Expr::Str(_)) || matches!(**y, Expr::Str(_)) =>
        {
            let (name, lit) = match (&**x, &**y) {
                (Expr::Name(n), Expr::Str(l)) | (Expr::Str(l), Expr::Name(n)) => (n, l),
                _ => {
                    return Err(syn::Error::new(
                        x.span(),
                        "compare an enumerated parameter with one of its options",
                    ));
                }
            };
            let Some(ParamKind::Enum { options, .. }) = def.param(name).map(|p| &p.kind) else {
                return Err(syn::Error::new(
                    name.span(),
                    format!("`{name}` is not an enumerated parameter"),
                ));
            };
            let Some(idx) = options.iter().position(|o| o.value() == lit.value()) else {
                return Err(syn::Error::new(
                    lit.span(),
                    format!("`{}` is not an option of `{name}`", lit.value()),
                ));
            };
            if *op == BinOp::Eq {
                quote!((self.#name as usize == #idx))
            } else {
                quote!((self.#name as usize != #idx))
            }
        }
        Expr::If(c, a, b, _) => {
            let (c, a, b) = (rec(c)?, rec(a)?, rec(b)?);
            quote!((if #c { #a } else { #b }))
        }
        Expr::Binary(op, x, y, _) => {
            let (x, y) = (rec(x)?, rec(y)?);
            let op = match op {
                BinOp::Add => quote!(+),
                BinOp::Sub => quote!(-),
                BinOp::Mul => quote!(*),
                BinOp::Div => quote!(/),
                BinOp::Pow => return Ok(quote!((#x).powf(#y))),
                BinOp::Lt => quote!(<),
                BinOp::Le => quote!(<=),
                BinOp::Gt => quote!(>),
                BinOp::Ge => quote!(>=),
                BinOp::Eq => quote!(==),
                BinOp::Ne => quote!(!=),
                BinOp::And => quote!(&&),
                BinOp::Or => quote!(||),
            };
            quote!((#x #op #y))
        }
        Expr::Call(f, args) => {
            let vec_arg = |i: usize| -> Result<&Ident, syn::Error> {
                match args.get(i) {
                    Some(Expr::Name(n)) if def.param(n).is_some() => Ok(n),
                    _ => Err(syn::Error::new(
                        f.span(),
                        format!("`{f}` takes a vector or matrix parameter"),
                    )),
                }
            };
            match f.to_string().as_str() {
                "len" | "rows" => {
                    let v = vec_arg(0)?;
                    quote!((self.#v.len() as f64))
                }
                "cols" => {
                    let v = vec_arg(0)?;
                    quote!((self.#v.first().map_or(0, |r| r.len()) as f64))
                }
                "increasing" => {
                    let v = vec_arg(0)?;
                    quote!(::hydro_core::table::is_increasing(&self.#v))
                }
                "positive" => {
                    let v = vec_arg(0)?;
                    quote!(self.#v.iter().all(|x| *x > 0.0))
                }
                name @ ("abs" | "sqrt" | "sin" | "cos" | "tan" | "exp" | "log")
                    if args.len() == 1 =>
                {
                    let m = format_ident!("{}", if name == "log" { "ln" } else { name });
                    let x = rec(&args[0])?;
                    quote!((#x).#m())
                }
                _ => {
                    return Err(syn::Error::new(
                        f.span(),
                        format!(
                            "unknown parameter function `{f}`; expected one of: len, rows, cols, increasing, abs, sqrt, sin, cos, tan, exp, log"
                        ),
                    ));
                }
            }
        }
        other => {
            return Err(syn::Error::new(
                other.span(),
                "unsupported expression in a check",
            ));
        }
    })
}

fn first_param(def: &Declared, e: &Expr) -> Option<String> {
    match e {
        Expr::Name(n) if def.param(n).is_some() => Some(n.to_string()),
        Expr::Paren(x) | Expr::Neg(x, _) | Expr::Not(x, _) => first_param(def, x),
        Expr::Binary(_, x, y, _) => first_param(def, x).or_else(|| first_param(def, y)),
        Expr::Call(_, args) => args.iter().find_map(|a| first_param(def, a)),
        _ => None,
    }
}

fn choice_tokens(c: &Choice) -> TokenStream {
    match c {
        Choice::Fixed(s) => quote!(#s),
        Choice::Param(n) => quote!(::hydro_core::param::OptionSet::name(self.#n)),
    }
}

/// The parameter pieces shared by leaf and composite components.
pub(crate) struct Params {
    pub fields: Vec<TokenStream>,
    pub defaults: Vec<TokenStream>,
    pub setters: Vec<TokenStream>,
    pub infos: Vec<TokenStream>,
    pub values: Vec<TokenStream>,
    pub checks: Vec<TokenStream>,
    /// One `match` arm of `Configure::set` per parameter.
    pub arms: Vec<TokenStream>,
    /// `PARAM_DIMS`: each parameter's name and SI dimension, which a
    /// composite's values for the parameter are checked against.
    pub dims: TokenStream,
    /// The enum type of every option parameter (beside the struct).
    pub enums: TokenStream,
}

/// `snake_case` → `UpperCamelCase`.
fn camel(name: &str) -> String {
    name.split('_')
        .map(|w| {
            let mut c = w.chars();
            c.next()
                .map(|f| f.to_uppercase().chain(c).collect::<String>())
                .unwrap_or_default()
        })
        .collect()
}

/// The Rust name of an option: its words in UpperCamelCase, other
/// characters dropped ("From last 2 points" → `FromLast2Points`, "Non-circular"
/// → `NonCircular`); None if that is no identifier.
fn variant_name(option: &str) -> Option<String> {
    let v: String = option
        .split(|c: char| !c.is_ascii_alphanumeric())
        .map(|w| {
            let mut c = w.chars();
            c.next()
                .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
                .unwrap_or_default()
        })
        .collect();
    (v.starts_with(|c: char| c.is_ascii_alphabetic()) && v != "Self").then_some(v)
}

/// The enum type of option parameter `param` of `def`: the component's
/// name and the parameter's, `VariableOrificeMethod`.
pub(crate) fn option_type(def: &Declared, param: &Ident) -> Ident {
    format_ident!("{}{}", def.name, camel(&param.to_string()))
}

/// The enum of an option parameter: one variant per option, its
/// `OptionSet` and `Display` (the option's name).
fn option_enum(
    def: &Declared,
    p: &crate::declared::Param,
    options: &[syn::LitStr],
    default: &syn::LitStr,
) -> Result<TokenStream, syn::Error> {
    let ty = option_type(def, &p.name);
    let mut variants: Vec<Ident> = Vec::new();
    for o in options {
        let Some(v) = variant_name(&o.value()) else {
            return Err(syn::Error::new(
                o.span(),
                format!(
                    "option \"{}\" gives no Rust name (it needs a letter first)",
                    o.value()
                ),
            ));
        };
        let v = Ident::new(&v, o.span());
        if let Some(k) = variants.iter().position(|w| *w == v) {
            return Err(syn::Error::new(
                o.span(),
                format!(
                    "options \"{}\" and \"{}\" of `{}` have one Rust name, `{v}`",
                    options[k].value(),
                    o.value(),
                    p.name
                ),
            ));
        }
        variants.push(v);
    }
    let (vis, block) = (&def.vis, &def.name);
    let doc = format!(
        "The options of [`{block}`]'s parameter `{}` ({}).",
        p.name,
        doc_text(&p.docs)
            .lines()
            .next()
            .unwrap_or("")
            .trim_end_matches('.')
    );
    let items = variants.iter().zip(options).map(|(v, o)| {
        let d = format!("\"{}\"", o.value());
        let default_attr = (o.value() == default.value()).then(|| quote!(#[default]));
        quote!(#[doc = #d] #default_attr #v,)
    });
    Ok(quote! {
        #[doc = #doc]
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        #vis enum #ty {
            #(#items)*
        }
        impl ::hydro_core::param::OptionSet for #ty {
            const NAMES: &'static [&'static str] = &[#(#options),*];
            const ALL: &'static [Self] = &[#(Self::#variants),*];
            fn index(self) -> usize {
                self as usize
            }
        }
        impl ::std::fmt::Display for #ty {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str(::hydro_core::param::OptionSet::name(*self))
            }
        }
    })
}

/// `Configure` for a component (parameters by name, through `arms`) and
/// `PortList` for its port handles (`ports`: the field names), the same
/// for leaf and composite components; `infos` is the expression that gives
/// the parameters' `ParamInfo`s.
pub(crate) fn by_name(
    name: &Ident,
    ports_name: &Ident,
    arms: &[TokenStream],
    ports: &[&Ident],
    infos: TokenStream,
) -> TokenStream {
    let labels = ports.iter().map(|p| p.to_string());
    quote! {
        impl ::hydro_core::network::Configure for #name {
            fn parameter_infos(&self) -> &'static [::hydro_core::component::ParamInfo] {
                #infos
            }
            fn set(&mut self, name: &str, value: &::hydro_core::param::Value) -> ::std::result::Result<(), ::std::string::String> {
                let _ = value;
                match name {
                    #(#arms)*
                    _ => Err(::hydro_core::network::unknown_parameter(name, self.parameter_infos())),
                }
            }
        }

        impl ::hydro_core::network::PortList for #ports_name {
            fn port_list(&self) -> ::std::vec::Vec<(&'static str, ::hydro_core::network::AnyPort)> {
                vec![#((#labels, ::hydro_core::network::AnyPort::from(self.#ports))),*]
            }
        }
    }
}

/// The parameter checks of `prepare`: each refused value is an error
/// naming the first parameter the check reads.
fn check_items(def: &Declared) -> Result<Vec<TokenStream>, syn::Error> {
    let mut checks = Vec::new();
    for (c, src) in &def.checks {
        let t = check_tokens(def, c)?;
        let param = first_param(def, c).unwrap_or_default();
        let pid = format_ident!(
            "{}",
            if param.is_empty() {
                "errors".to_string()
            } else {
                param.clone()
            }
        );
        let msg = format!("must satisfy `{src}`");
        checks.push(quote! {
            if !(#t) {
                errs.push(::hydro_core::component::ParamError { param: #param.into(), message: format!("{} (value {:?})", #msg, self.#pid) });
            }
        });
    }
    Ok(checks)
}

/// A parameter's field type, default, `ParamDefault`, setter and default
/// as declared (for the docs), by its kind.
fn kind_items(
    def: &Declared,
    p: &crate::declared::Param,
    unit_str: &str,
    suffix: &str,
) -> KindItems {
    let (pn, ps, unit) = (&p.name, p.name.to_string(), p.unit);
    let (ty, default, info_default, setter, shown) = match &p.kind {
        ParamKind::Scalar { value, .. } => {
            let v = unit.to_si(*value);
            let l = lit(v);
            (
                quote!(f64),
                quote!(#l),
                quote!(::hydro_core::component::ParamDefault::Scalar(#l)),
                unit_setter(pn, &ps, quote!(Quantity), unit_str),
                format!("{}{suffix}", number_text(*value)),
            )
        }
        ParamKind::Integer { value } => (
            quote!(i64),
            quote!(#value),
            quote!(::hydro_core::component::ParamDefault::Integer(#value)),
            quote! {
                pub fn #pn(mut self, value: i64) -> Self {
                    self.#pn = value;
                    self
                }
            },
            format!("{value}"),
        ),
        ParamKind::Enum { default, .. } => {
            let ty = option_type(def, pn);
            (
                quote!(#ty),
                quote!(#ty::default()),
                quote!(::hydro_core::component::ParamDefault::Option(#default)),
                quote! {
                    pub fn #pn(mut self, option: impl ::hydro_core::param::OptionArg<#ty>) -> Self {
                        match option.resolve() {
                            Ok(o) => self.#pn = o,
                            Err(message) => self.errors.push(::hydro_core::component::ParamError { param: #ps.into(), message }),
                        }
                        self
                    }
                },
                format!("\"{}\"", default.value()),
            )
        }
        ParamKind::Vector { values, .. } => {
            let vs: Vec<TokenStream> = values.iter().map(|v| lit(unit.to_si(*v))).collect();
            (
                quote!(::std::vec::Vec<f64>),
                quote!(vec![#(#vs),*]),
                quote!(::hydro_core::component::ParamDefault::Vector(&[#(#vs),*])),
                unit_setter(pn, &ps, quote!(Values), unit_str),
                format!("[{}]{suffix}", list_text(values)),
            )
        }
        ParamKind::Matrix { rows, .. } => {
            let rs: Vec<Vec<TokenStream>> = rows
                .iter()
                .map(|r| r.iter().map(|v| lit(unit.to_si(*v))).collect())
                .collect();
            let rows_vec = rs.iter().map(|r| quote!(vec![#(#r),*]));
            let rows_ref = rs.iter().map(|r| quote!(&[#(#r),*]));
            (
                quote!(::std::vec::Vec<::std::vec::Vec<f64>>),
                quote!(vec![#(#rows_vec),*]),
                quote!(::hydro_core::component::ParamDefault::Matrix(&[#(#rows_ref),*])),
                unit_setter(pn, &ps, quote!(Rows), unit_str),
                format!(
                    "[{}]{suffix}",
                    rows.iter()
                        .map(|r| format!("[{}]", list_text(r)))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            )
        }
    };
    KindItems {
        ty,
        default,
        info_default,
        setter,
        shown,
    }
}

/// The setter of a parameter with a unit: takes `Into<hydro_core::param::#arg>`
/// (a quantity, values or rows with their unit), stores it in SI or
/// records the error for `prepare`.
fn unit_setter(pn: &Ident, ps: &str, arg: TokenStream, unit_str: &str) -> TokenStream {
    quote! {
        pub fn #pn(mut self, value: impl Into<::hydro_core::param::#arg>) -> Self {
            match value.into().to_si(#unit_str) {
                Ok(v) => self.#pn = v,
                Err(message) => self.errors.push(::hydro_core::component::ParamError { param: #ps.into(), message }),
            }
            self
        }
    }
}

/// Numbers as an engineer writes them, comma-separated.
fn list_text(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| number_text(*v))
        .collect::<Vec<_>>()
        .join(", ")
}

/// What [`kind_items`] gives.
struct KindItems {
    ty: TokenStream,
    default: TokenStream,
    info_default: TokenStream,
    setter: TokenStream,
    shown: String,
}

/// Fields with SI defaults, unit-aware setters, metadata and checks of the parameters.
pub(crate) fn params(def: &Declared) -> Result<Params, syn::Error> {
    let mut fields = Vec::new();
    let mut defaults = Vec::new();
    let mut setters = Vec::new();
    let mut infos = Vec::new();
    let mut values = Vec::new();
    let mut arms = Vec::new();
    let mut dim_entries = Vec::new();
    let mut enums = Vec::new();
    for p in &def.params {
        let pn = &p.name;
        let ps = pn.to_string();
        if let ParamKind::Enum { options, default } = &p.kind {
            enums.push(option_enum(def, p, options, default)?);
        }
        let unit = p.unit;
        let unit_str = match &p.kind {
            ParamKind::Scalar { unit: Some(u), .. }
            | ParamKind::Vector { unit: Some(u), .. }
            | ParamKind::Matrix { unit: Some(u), .. } => u.value(),
            _ => "1".into(),
        };
        let si_unit = hydro_units::default_registry().format_dim(unit.dim);
        let suffix = if unit_str == "1" {
            String::new()
        } else {
            format!(" {unit_str}")
        };
        let pdoc = doc_text(&p.docs);
        let exps = unit.dim.0;
        dim_entries.push(quote!((#ps, [#(#exps),*])));
        arms.push(match &p.kind {
            ParamKind::Scalar { .. } => {
                quote!(#ps => { self.#pn = value.scalar()?.to_si(#unit_str)?; Ok(()) })
            }
            ParamKind::Integer { .. } => quote!(#ps => { self.#pn = value.integer()?; Ok(()) }),
            ParamKind::Enum { .. } => {
                quote!(#ps => { self.#pn = value.choice()?; Ok(()) })
            }
            ParamKind::Vector { .. } => {
                quote!(#ps => { self.#pn = value.vector()?.to_si(#unit_str)?; Ok(()) })
            }
            ParamKind::Matrix { .. } => {
                quote!(#ps => { self.#pn = value.matrix()?.to_si(#unit_str)?; Ok(()) })
            }
        });
        let KindItems {
            ty,
            default,
            info_default,
            setter,
            shown,
        } = kind_items(def, p, &unit_str, &suffix);
        let full_doc = format!("{pdoc}\n\nDefault: {shown}. Stored in SI ({si_unit}).");
        let setter_doc = format!(
            "Sets `{ps}` ({}); see the field.",
            pdoc.lines().next().unwrap_or("")
        );
        fields.push(quote!(#[doc = #full_doc] pub #pn: #ty,));
        defaults.push(quote!(#pn: #default,));
        setters.push(quote!(#[doc = #setter_doc] #setter));
        let options: Vec<String> = match &p.kind {
            ParamKind::Enum { options, .. } => options.iter().map(|o| o.value()).collect(),
            _ => vec![],
        };
        let si_str = si_unit.clone();
        infos.push(quote! {
            ::hydro_core::component::ParamInfo { name: #ps, unit: #si_str, default: #info_default, declared: #shown, options: &[#(#options),*], doc: #pdoc }
        });
        values.push(match &p.kind {
            ParamKind::Enum { .. } => {
                quote!((#ps, format!("{:?}", ::hydro_core::param::OptionSet::name(self.#pn))))
            }
            _ => quote!((#ps, format!("{:?}", self.#pn))),
        });
    }

    let checks = check_items(def)?;
    Ok(Params {
        fields,
        defaults,
        setters,
        infos,
        values,
        checks,
        arms,
        dims: quote! {
            #[doc(hidden)]
            /// Each parameter's name and SI dimension (for composites' checks).
            pub const PARAM_DIMS: &'static [(&'static str, [i8; ::hydro_core::component::MAX_DIMS])] = &[#(#dim_entries),*];
        },
        enums: quote!(#(#enums)*),
    })
}

/// The two slots of a residual that is exactly `slot_a − slot_b`.
fn alias_of(a: &Arena, r: Id) -> Option<(u32, u32)> {
    let Node::Add(x, y) = a.get(r) else {
        return None;
    };
    let slot = |id: &Id| match a.get(*id) {
        Node::Y(s) => Some(*s),
        _ => None,
    };
    let negated = |id: &Id| match a.get(*id) {
        Node::Neg(z) => slot(z),
        _ => None,
    };
    match (slot(x), negated(y), negated(x), slot(y)) {
        (Some(p), Some(q), _, _) | (_, _, Some(q), Some(p)) => Some((p, q)),
        _ => None,
    }
}

/// A non-zero derivative: (equation, slot, with respect to the slot's
/// derivative, expression).
pub(crate) type Entry = (usize, usize, bool, Id);

/// The differentiation stage's output.
pub(crate) struct Derivatives {
    /// Non-zeros of dF/dy and dF/dy'.
    pub jac: Vec<Entry>,
    /// Total time derivatives (equation, expression) of the equations in
    /// which no slot derivative appears.
    pub dt: Vec<(usize, Id)>,
    /// Non-zeros of their Jacobians.
    pub dt_jac: Vec<Entry>,
    /// The derivatives of the intermediates that were taken, by name
    /// (`[dRe/dq]`), for the printout.
    pub named: Vec<(Id, String)>,
}

/// The non-zero derivatives of `rows` with respect to every slot and slot derivative.
fn jacobian_of(differ: &mut Differ, model: &mut Model, rows: &[(usize, Id)]) -> Vec<Entry> {
    let mut jac = Vec::new();
    for &(i, r) in rows {
        for j in 0..model.slots.len() {
            for prime in [false, true] {
                let v = if prime {
                    Var::Yp(j as u32)
                } else {
                    Var::Y(j as u32)
                };
                let d = differ.d(&mut model.arena, r, v);
                if !model.arena.is_zero(d) {
                    jac.push((i, j, prime, d));
                }
            }
        }
    }
    jac
}

/// Differentiates the lowered model: its Jacobian, and the time derivatives
/// of its algebraic equations with their Jacobian.
pub(crate) fn derivatives(model: &mut Model) -> Derivatives {
    let mut differ = Differ::default();
    let rows: Vec<(usize, Id)> = model.residuals.iter().copied().enumerate().collect();
    let jac = jacobian_of(&mut differ, model, &rows);
    let n_slots = model.slots.len();
    let mut dt = Vec::new();
    for (i, r) in rows {
        if jac.iter().any(|(eq, _, prime, _)| *eq == i && *prime) {
            continue;
        }
        dt.push((i, differ.time_derivative(&mut model.arena, r, n_slots)));
    }
    let dt_jac = jacobian_of(&mut differ, model, &dt);
    let mut named = Vec::new();
    for (name, id) in &model.intermediates {
        for (j, slot) in model.names.slots.iter().enumerate() {
            for (v, wrt) in [
                (Var::Y(j as u32), slot.clone()),
                (Var::Yp(j as u32), format!("der({slot})")),
            ] {
                if let Some(d) = differ.taken(*id, v) {
                    named.push((d, format!("[d{name}/d{wrt}]")));
                }
            }
        }
    }
    Derivatives {
        jac,
        dt,
        dt_jac,
        named,
    }
}

/// The leaf component's Rust items, in stages: differentiation, the
/// parameter-only subexpressions hoisted into `prepare`, the parameters,
/// the static metadata, the evaluation functions, and the items that hold
/// them together.
pub(crate) fn generate(mut model: Model) -> Result<TokenStream, syn::Error> {
    let derivs = derivatives(&mut model);
    let text = crate::text::derivatives_text(&model, &derivs);
    let m = &model;
    let hoisted = hoisted(m, &derivs);
    let params = params(&m.declared)?;
    let info = info(m, &derivs, &text, &params.infos);
    let g = Gen {
        m,
        hoisted: &hoisted.index,
    };
    let evaluation = evaluation(&g, &derivs);
    let prepare = prepare(m, &params.checks, &hoisted);
    Ok(items(&m.declared, params, info, prepare, evaluation))
}

/// The parameter-only subexpressions of the hot paths, computed once in
/// `prepare`.
struct Hoisted {
    /// Each one's position in `self.hoisted`.
    index: std::collections::HashMap<Id, usize>,
    /// The statements that compute them, from the parameters.
    lets: TokenStream,
    /// Their values, in order.
    values: Vec<TokenStream>,
}

fn hoisted(m: &Model, d: &Derivatives) -> Hoisted {
    let a = &m.arena;
    let hot: Vec<Id> = m
        .residuals
        .iter()
        .copied()
        .chain(d.jac.iter().map(|j| j.3))
        .chain(m.relations.iter().map(|(g, _)| *g))
        .chain(d.dt.iter().map(|d| d.1))
        .chain(d.dt_jac.iter().map(|j| j.3))
        .collect();
    let ids = parameter_only(a, &hot);
    let none = std::collections::HashMap::new();
    let plain = Gen { m, hoisted: &none };
    Hoisted {
        lets: plain.lets(a, &ids),
        values: ids.iter().map(|id| plain.operand(a, *id)).collect(),
        index: ids.iter().enumerate().map(|(k, id)| (*id, k)).collect(),
    }
}

/// `prepare`: the parameter checks, the tables, the hoisted values.
fn prepare(m: &Model, checks: &[TokenStream], hoisted: &Hoisted) -> TokenStream {
    let none = std::collections::HashMap::new();
    let tables = Gen { m, hoisted: &none }.table_builds();
    let (lets, values) = (&hoisted.lets, &hoisted.values);
    quote! {
        fn prepare(&mut self) -> ::std::result::Result<(), ::std::vec::Vec<::hydro_core::component::ParamError>> {
            let mut errs = self.errors.clone();
            #(#checks)*
            let mut tables = ::std::vec::Vec::new();
            #(#tables)*
            self.tables = tables;
            #lets
            self.hoisted = vec![#(#values),*];
            if errs.is_empty() { Ok(()) } else { Err(errs) }
        }
    }
}

/// The `(row, column)` patterns of the entries of `jac` over y' (`prime`)
/// or over y.
fn pattern(jac: &[Entry], prime: bool) -> Vec<TokenStream> {
    jac.iter()
        .filter(|j| j.2 == prime)
        .map(|(i, j, _, _)| {
            let (i, j) = (*i as u32, *j as u32);
            quote!((#i, #j))
        })
        .collect()
}

/// The `SignalInfo`s of the declared inputs and outputs; an output's `var`
/// is the variable it reads where `read` (a leaf block), else 0 (a
/// composite's outputs are its parts': `var` is never read).
pub(crate) fn signal_infos(decl: &Declared, read: bool) -> (Vec<TokenStream>, Vec<TokenStream>) {
    let inputs = decl
        .inputs
        .iter()
        .map(|s| signal_info(&s.name, &s.unit, &s.docs, 0))
        .collect();
    let outputs = decl
        .outputs
        .iter()
        .map(|s| signal_info(&s.name, &s.unit, &s.docs, if read { s.var } else { 0 }))
        .collect();
    (inputs, outputs)
}

/// A signal's metadata (`var`: the variable an output reads, 0 for an input).
fn signal_info(
    name: &Ident,
    unit: &Option<syn::LitStr>,
    docs: &[String],
    var: usize,
) -> TokenStream {
    let (n, u, d) = (name.to_string(), unit_of(unit), doc_text(docs));
    let var = Literal::usize_unsuffixed(var);
    quote!(::hydro_core::component::SignalInfo { name: #n, unit: #u, var: #var, doc: #d })
}

/// A variable's metadata.
fn var_info(v: &crate::declared::Variable) -> TokenStream {
    let (n, u, d) = (v.name.to_string(), unit_of(&v.unit), doc_text(&v.docs));
    let pr = if v.high { quote!(High) } else { quote!(Low) };
    quote!(::hydro_core::component::VarInfo { name: #n, unit: #u, priority: ::hydro_core::component::Priority::#pr, doc: #d })
}

/// The static `ComponentInfo`: ports, signals, variables, branches,
/// parameters, relations, the Jacobian patterns, the equations' text.
fn info(m: &Model, d: &Derivatives, text: &str, params: &[TokenStream]) -> TokenStream {
    let decl = &m.declared;
    let name_str = decl.name.to_string();
    let doc = doc_text(&decl.docs);
    let nodes = node_infos(decl);
    let (inputs, outputs) = signal_infos(decl, true);
    let vars = decl.variables.iter().map(var_info);
    let discrete = decl.discrete.iter().map(var_info);
    let branches = m.branches.iter().map(|(v, f, t)| {
        let f = f.map_or(quote!(None), |x| quote!(Some(#x)));
        let t = t.map_or(quote!(None), |x| quote!(Some(#x)));
        quote!(::hydro_core::component::BranchInfo { var: #v, from: #f, to: #t })
    });
    let continuous = m.continuous.iter();
    let rels = m.relations.iter().map(|(_, r)| match r {
        Rel::Lt => quote!(Lt),
        Rel::Le => quote!(Le),
        Rel::Gt => quote!(Gt),
        _ => quote!(Ge),
    });
    let (jy, jyp) = (pattern(&d.jac, false), pattern(&d.jac, true));
    let dt_eqs = d.dt.iter().map(|(i, _)| *i as u32);
    let (dt_jy, dt_jyp) = (pattern(&d.dt_jac, false), pattern(&d.dt_jac, true));
    let uses_fluid = m.uses_fluid;
    quote! {
        fn info(&self) -> &'static ::hydro_core::component::ComponentInfo {
            static INFO: ::hydro_core::component::ComponentInfo = ::hydro_core::component::ComponentInfo {
                name: #name_str,
                doc: #doc,
                nodes: &[#(#nodes),*],
                inputs: &[#(#inputs),*],
                outputs: &[#(#outputs),*],
                variables: &[#(#vars),*],
                branches: &[#(#branches),*],
                parameters: &[#(#params),*],
                relations: &[#(::hydro_core::component::RelOp::#rels),*],
                continuous: &[#(#continuous),*],
                discrete: &[#(#discrete),*],
                uses_fluid: #uses_fluid,
                jac_y: &[#(#jy),*],
                jac_yp: &[#(#jyp),*],
                equations_text: #text,
                dt: ::hydro_core::component::TimeDerivatives {
                    equations: &[#(#dt_eqs),*],
                    jac_y: &[#(#dt_jy),*],
                    jac_yp: &[#(#dt_jyp),*],
                },
            };
            &INFO
        }
    }
}

/// The functions the solver calls: start values, residual and Jacobian,
/// zero crossings, the alias equations, the time derivatives, the
/// discrete variables' start and event actions.
fn evaluation(g: &Gen, d: &Derivatives) -> TokenStream {
    let (m, a) = (g.m, &g.m.arena);
    let rows: Vec<(usize, Id)> = m.residuals.iter().copied().enumerate().collect();
    let evaluation_fns = g.evaluation_fns(
        (format_ident!("residual"), format_ident!("jacobian")),
        &rows,
        &d.jac,
    );
    let dt_fns = g.time_derivative_fns(&d.dt, &d.dt_jac);
    // alias equations `a − b = 0` between two slots: the network eliminates them
    let alias_eqs: Vec<TokenStream> = m
        .residuals
        .iter()
        .enumerate()
        .filter_map(|(i, r)| alias_of(a, *r).map(|(p, q)| (i as u32, p, q)))
        .map(|(i, p, q)| quote!((#i, #p, #q)))
        .collect();
    let alias_fn = (!alias_eqs.is_empty()).then(|| {
        quote! {
            fn alias_equations(&self) -> &'static [(u32, u32, u32)] {
                &[#(#alias_eqs),*]
            }
        }
    });
    let g_roots: Vec<Id> = m.relations.iter().map(|r| r.0).collect();
    let g_lets = g.lets(a, &g_roots);
    let g_assign = g.assignments("g", g_roots.iter().copied().enumerate());
    let fused_fn = g.residual_crossings_fn(&g_roots);
    let discrete_fns = g.discrete_fns();
    let s_lets = g.lets(a, &m.starts);
    let s_assign = g.assignments("y", m.starts.iter().copied().enumerate());
    let unused_e = m.relations.is_empty().then(|| quote!(let _ = e;));
    let unused_start = m.starts.is_empty().then(|| quote!(let _ = y;));
    quote! {
        fn start(&self, y: &mut [f64]) {
            #unused_start
            #s_lets
            #(#s_assign)*
        }

        #evaluation_fns

        fn zero_crossings(&self, e: &::hydro_core::component::Eval, g: &mut [f64]) {
            #unused_e
            let _ = &g;
            #g_lets
            #(#g_assign)*
        }

        #fused_fn

        #alias_fn

        #dt_fns

        #discrete_fns
    }
}

/// The items: the parameter struct with its defaults and setters, the
/// port handles, `Component`, `Configure` and `PortList`, and `Block`
/// from the metadata, `prepare` and the evaluation functions.
fn items(
    decl: &Declared,
    params: Params,
    info: TokenStream,
    prepare: TokenStream,
    evaluation: TokenStream,
) -> TokenStream {
    let Params {
        fields,
        defaults,
        setters,
        values,
        arms,
        dims,
        enums,
        ..
    } = params;
    let (name, vis, doc) = (&decl.name, &decl.vis, doc_text(&decl.docs));
    let ports_name = format_ident!("{}Ports", name);
    let (port_fields, port_inits) = port_items(decl);
    let ports_doc = format!("Port handles of a [`{name}`] in a circuit.");
    let port_idents: Vec<&Ident> = decl
        .nodes
        .iter()
        .map(|n| &n.name)
        .chain(decl.inputs.iter().map(|s| &s.name))
        .chain(decl.outputs.iter().map(|s| &s.name))
        .collect();
    let by_name = by_name(
        name,
        &ports_name,
        &arms,
        &port_idents,
        quote!(::hydro_core::component::Block::info(self).parameters),
    );
    quote! {
        #enums

        #[doc = #doc]
        #[derive(Clone, Debug)]
        #vis struct #name {
            #(#fields)*
            errors: ::std::vec::Vec<::hydro_core::component::ParamError>,
            tables: ::std::vec::Vec<::hydro_core::table::Table>,
            hoisted: ::std::vec::Vec<f64>,
        }

        // defaults converted to SI can print as approximations of constants (90 deg = π/2)
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        impl ::std::default::Default for #name {
            fn default() -> Self {
                #name { #(#defaults)* errors: ::std::vec::Vec::new(), tables: ::std::vec::Vec::new(), hoisted: ::std::vec::Vec::new() }
            }
        }

        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        impl #name {
            #(#setters)*
            #dims
        }

        #[doc = #ports_doc]
        #[allow(non_snake_case)]
        #[derive(Clone, Copy, Debug)]
        #vis struct #ports_name {
            #(#port_fields)*
        }

        impl ::hydro_core::component::Component for #name {
            type Ports = #ports_name;
            fn ports(block: ::hydro_core::component::BlockId) -> Self::Ports {
                #ports_name { #(#port_inits)* }
            }
        }

        #by_name

        #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::neg_multiply, clippy::double_parens, clippy::unnecessary_cast)]
        impl ::hydro_core::component::Block for #name {
            #info

            #prepare

            #evaluation

            fn parameter_values(&self) -> ::std::vec::Vec<(&'static str, ::std::string::String)> {
                vec![#(#values),*]
            }
        }
    }
}
