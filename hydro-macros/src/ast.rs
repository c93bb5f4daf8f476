//! The syntax tree of one `component!` declaration, spans kept on every name.

use proc_macro2::Span;
use syn::{Ident, LitStr, Visibility};

/// One component declaration.
pub(crate) struct ComponentDef {
    pub docs: Vec<String>,
    pub vis: Visibility,
    pub name: Ident,
    /// The partial components it extends (`Name extends Base, Other`),
    /// as written.
    pub extends: Vec<syn::Path>,
    /// New defaults for inherited parameters: `extends Base(x0: 1.0 "mm")`.
    pub modifiers: Vec<ParamDecl>,
    /// The members of the partials it extends, already merged into the
    /// sections below: each partial's name with its parameters' names
    /// (for `..Base` in a part's arguments).
    pub bases: Vec<(Ident, Vec<Ident>)>,
    /// The DSL functions it calls, handed in by their macros
    /// (`@function [..]`), inlined where they are called.
    pub functions: Vec<FunctionDef>,
    /// The domains its nodes name, handed in by their macros
    /// (`@domain [..]`).
    pub domains: Vec<crate::domain::DomainDef>,
    pub nodes: Vec<NodeDecl>,
    pub inputs: Vec<SignalDecl>,
    pub outputs: Vec<SignalDecl>,
    pub params: Vec<ParamDecl>,
    /// Checks with their source text.
    pub checks: Vec<(Expr, String)>,
    pub fluid: Vec<Ident>,
    pub variables: Vec<VarDecl>,
    pub branches: Vec<BranchDecl>,
    pub intermediates: Vec<(Ident, Expr)>,
    pub equations: Vec<Equation>,
    /// Discrete variables (changed only by event actions).
    pub discrete: Vec<VarDecl>,
    /// Event actions: `when relation { assignments } else { assignments }`.
    pub events: Vec<EventDecl>,
    /// Sub-components of a composite.
    pub components: Vec<SubDecl>,
    /// Connections of a composite.
    pub connections: Vec<Connection>,
}

impl ComponentDef {
    /// The domain a node names, as its macro handed it in (`None` when it
    /// was not: the expansion asks for every domain first, so only a
    /// hand-written `@domain` can miss one).
    pub fn domain(&self, node: &NodeDecl) -> Option<&crate::domain::DomainDef> {
        self.domains.iter().find(|d| d.label == node.domain)
    }
}

/// A function of the DSL (`function! { fn name(args) -> "unit" { .. } }`):
/// an expression of its arguments, with local names, inlined where it is
/// called, so it is differentiated as every expression is and its
/// conditions become the caller's relations.
pub(crate) struct FunctionDef {
    pub name: Ident,
    /// Name, unit (`None`: the dimension the call gives) and default
    /// (an expression of the arguments before it) of each argument.
    pub args: Vec<(Ident, Option<LitStr>, Option<Expr>)>,
    /// The unit of the result (`None`: the dimension the body has).
    pub ret: Option<LitStr>,
    /// The loop fluid's properties the body reads.
    pub fluid: Vec<Ident>,
    /// Local names, each an expression of the arguments and the names before it.
    pub locals: Vec<(Ident, Expr)>,
    pub body: Expr,
}

/// `when cond { d = expr; } else { d = expr; }`
pub(crate) struct EventDecl {
    pub cond: Expr,
    pub then: Vec<(Ident, Expr)>,
    pub otherwise: Vec<(Ident, Expr)>,
}

/// `chamber: VariableVolumeChamber { area: area, x0: x0 }`, or an array of
/// parts `tube[i in 0..=segments]: ResistiveTube { ... }`.
#[derive(Clone)]
pub(crate) struct SubDecl {
    pub name: Ident,
    pub ty: syn::Path,
    pub args: Vec<(Ident, Expr)>,
    /// `..Base`: every parameter of the partial `Base` that the composite
    /// extends, passed down under its own name (after `args`, which win).
    pub spread: Vec<Ident>,
    /// The index range of an array of parts.
    pub array: Option<IndexRange>,
}

/// `i in lo..=hi` (or `lo..hi`): integer expressions of integer parameters
/// (and of enclosing loop variables).
#[derive(Clone)]
pub(crate) struct IndexRange {
    pub var: Ident,
    pub lo: Expr,
    pub hi: Expr,
    /// `..=` (else `..`).
    pub inclusive: bool,
    /// The range as written, for printouts.
    pub text: String,
}

/// `A` (a port of the composite), `chamber.A` (a port of a part) or
/// `tube[i - 1].B` (a port of an element of an array of parts).
#[derive(Clone)]
pub(crate) struct ConnEnd {
    pub part: Option<Ident>,
    pub index: Option<Expr>,
    pub port: Ident,
}

/// One statement of `connections`.
#[derive(Clone)]
pub(crate) enum Connection {
    /// `connect(a, b);`
    Connect(ConnEnd, ConnEnd),
    /// `for i in lo..=hi { ... }`
    For(IndexRange, Vec<Connection>),
}

/// `A: Hydraulic` (a node and the domain it names)
pub(crate) struct NodeDecl {
    pub docs: Vec<String>,
    pub name: Ident,
    pub domain: Ident,
}

/// `S: "m"`
#[derive(Clone)]
pub(crate) struct SignalDecl {
    pub docs: Vec<String>,
    pub name: Ident,
    pub unit: Option<LitStr>,
}

/// A parameter with its default.
pub(crate) struct ParamDecl {
    pub docs: Vec<String>,
    pub name: Ident,
    pub kind: ParamKind,
}

/// The kinds of parameter.
#[derive(Clone)]
pub(crate) enum ParamKind {
    /// `1e-4 "m^2"`
    Scalar { value: f64, unit: Option<LitStr> },
    /// `int 10`
    Integer { value: i64 },
    /// `"By volume" in ["By volume", "By length and diameter"]`
    Enum {
        default: LitStr,
        options: Vec<LitStr>,
    },
    /// `[0.0, 1.0] "m"`
    Vector {
        values: Vec<f64>,
        unit: Option<LitStr>,
    },
    /// `[[1.0, 2.0], [3.0, 4.0]] "Pa"`
    Matrix {
        rows: Vec<Vec<f64>>,
        unit: Option<LitStr>,
    },
}

/// `q: 0.0 "m^3/s" high`
pub(crate) struct VarDecl {
    pub docs: Vec<String>,
    pub name: Ident,
    pub start: Expr,
    pub unit: Option<LitStr>,
    pub high: bool,
}

/// `q: A.q -> B.q` (either end may be `*`, the reference).
pub(crate) struct BranchDecl {
    pub var: Ident,
    pub from: Option<(Ident, Ident)>,
    pub to: Option<(Ident, Ident)>,
}

/// An equation or an equation-level `if`.
pub(crate) enum Equation {
    Eq {
        lhs: Expr,
        rhs: Expr,
        span: Span,
    },
    If {
        arms: Vec<(Expr, Vec<Equation>)>,
        otherwise: Vec<Equation>,
        span: Span,
    },
}

/// Binary operators, with `^` as power.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    And,
    Or,
}

/// An expression of the DSL.
#[derive(Clone)]
pub(crate) enum Expr {
    Num(f64, Span),
    /// A number with a unit, `(1.0, "s")`, `{1.0, "s"}` or `1.0 "s"`: its
    /// SI value and dimension.
    Quantity(f64, hydro_units::Dimension, Span),
    Str(LitStr),
    Name(Ident),
    /// `A.p`
    Port(Ident, Ident),
    Call(Ident, Vec<Expr>),
    Neg(Box<Expr>, Span),
    Not(Box<Expr>, Span),
    Binary(BinOp, Box<Expr>, Box<Expr>, Span),
    If(Box<Expr>, Box<Expr>, Box<Expr>, Span),
    Paren(Box<Expr>),
}

impl Expr {
    /// The span of the smallest token that stands for the expression.
    pub fn span(&self) -> Span {
        match self {
            Expr::Num(_, s)
            | Expr::Quantity(_, _, s)
            | Expr::Neg(_, s)
            | Expr::Not(_, s)
            | Expr::Binary(_, _, _, s)
            | Expr::If(_, _, _, s) => *s,
            Expr::Str(l) => l.span(),
            Expr::Name(i) | Expr::Call(i, _) => i.span(),
            Expr::Port(n, _) => n.span(),
            Expr::Paren(e) => e.span(),
        }
    }
}
