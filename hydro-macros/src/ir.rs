//! The expression IR: a hash-consed DAG of scalar expressions.
//!
//! Every node is interned in an [`Arena`]: building a node that already
//! exists returns the existing id, so common subexpressions are shared by
//! construction (this is the CSE of the pipeline), and every new node passes
//! through the simplification passes of [`crate::simplify`] first. Children
//! always have smaller ids than their parents, so arena order is a
//! topological order, which codegen relies on.

use std::collections::HashMap;
use std::fmt::Write;

/// Index of a node in its arena.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) struct Id(pub u32);

/// Functions of one argument.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Func {
    Sqrt,
    Exp,
    Log,
    Log10,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Sinh,
    Cosh,
    Tanh,
    Abs,
    Sign,
}

impl Func {
    pub fn name(self) -> &'static str {
        match self {
            Func::Sqrt => "sqrt",
            Func::Exp => "exp",
            Func::Log => "log",
            Func::Log10 => "log10",
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Tan => "tan",
            Func::Asin => "asin",
            Func::Acos => "acos",
            Func::Atan => "atan",
            Func::Sinh => "sinh",
            Func::Cosh => "cosh",
            Func::Tanh => "tanh",
            Func::Abs => "abs",
            Func::Sign => "sign",
        }
    }

    pub fn from_name(s: &str) -> Option<Func> {
        use Func::*;
        [
            Sqrt, Exp, Log, Log10, Sin, Cos, Tan, Asin, Acos, Atan, Sinh, Cosh, Tanh, Abs, Sign,
        ]
        .into_iter()
        .find(|f| f.name() == s)
    }

    pub fn apply(self, x: f64) -> f64 {
        match self {
            Func::Sqrt => x.sqrt(),
            Func::Exp => x.exp(),
            Func::Log => x.ln(),
            Func::Log10 => x.log10(),
            Func::Sin => x.sin(),
            Func::Cos => x.cos(),
            Func::Tan => x.tan(),
            Func::Asin => x.asin(),
            Func::Acos => x.acos(),
            Func::Atan => x.atan(),
            Func::Sinh => x.sinh(),
            Func::Cosh => x.cosh(),
            Func::Tanh => x.tanh(),
            Func::Abs => x.abs(),
            Func::Sign => sign(x),
        }
    }
}

/// sign with sign(0) = 0 (as MATLAB's and the manual's; `f64::signum` gives ±1 at ±0).
pub(crate) fn sign(x: f64) -> f64 {
    if x == 0.0 { 0.0 } else { x.signum() }
}

/// Comparison of a relation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Rel {
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
}

impl Rel {
    #[cfg(test)]
    pub fn holds(self, a: f64, b: f64) -> bool {
        match self {
            Rel::Lt => a < b,
            Rel::Le => a <= b,
            Rel::Gt => a > b,
            Rel::Ge => a >= b,
            Rel::Eq => a == b,
            Rel::Ne => a != b,
        }
    }

    pub fn symbol(self) -> &'static str {
        match self {
            Rel::Lt => "<",
            Rel::Le => "<=",
            Rel::Gt => ">",
            Rel::Ge => ">=",
            Rel::Eq => "==",
            Rel::Ne => "!=",
        }
    }
}

/// A condition of a `Select`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Cond {
    /// The mode of zero-crossing relation `i` (held between events).
    Mode(u32),
    /// A relation between parameter-only expressions, evaluated directly.
    Static(Rel, Id, Id),
    /// Enumerated parameter `param` has option `option`.
    Enum(u32, u32),
    Not(Box<Cond>),
    And(Box<Cond>, Box<Cond>),
    Or(Box<Cond>, Box<Cond>),
}

/// A node of the DAG.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Node {
    /// A number, stored as its bits so that nodes hash.
    Num(u64),
    /// Scalar parameter.
    Param(u32),
    /// Fluid property: 0 rho, 1 nu, 2 beta, 3 alpha.
    Fluid(u8),
    Time,
    /// Slot value.
    Y(u32),
    /// Slot derivative.
    Yp(u32),
    /// Discrete variable (constant between events).
    Discrete(u32),
    Neg(Id),
    Add(Id, Id),
    Mul(Id, Id),
    Div(Id, Id),
    Pow(Id, Id),
    F1(Func, Id),
    Atan2(Id, Id),
    /// `if a <= b { x } else { y }`, evaluated directly (min, max and their derivatives).
    Le(Id, Id, Id, Id),
    Select(Cond, Id, Id),
    /// 1D table `t` at x, derivative of order `d`.
    Table1(u32, Id, u8),
    /// 2D table `t` at (x, y), derivatives of order (dx, dy).
    Table2(u32, Id, Id, u8, u8),
}

pub(crate) const FLUID_NAMES: [&str; 4] = ["rho", "nu", "beta", "alpha"];

/// Names used when printing or generating leaves.
#[derive(Default, Clone)]
pub(crate) struct Names {
    pub params: Vec<String>,
    pub slots: Vec<String>,
    pub tables: Vec<String>,
    pub enums: Vec<(String, Vec<String>)>,
    /// The default option of each enumerated parameter.
    pub enum_defaults: Vec<u32>,
    pub discrete: Vec<String>,
}

/// The interning arena.
#[derive(Default, Clone)]
pub(crate) struct Arena {
    pub nodes: Vec<Node>,
    map: HashMap<Node, Id>,
}

impl Arena {
    pub fn get(&self, id: Id) -> &Node {
        &self.nodes[id.0 as usize]
    }

    /// Interns `n` without simplification.
    pub fn intern(&mut self, n: Node) -> Id {
        if let Some(id) = self.map.get(&n) {
            return *id;
        }
        let id = Id(self.nodes.len() as u32);
        self.nodes.push(n.clone());
        self.map.insert(n, id);
        id
    }

    /// Simplifies `n`, then interns it.
    pub fn add(&mut self, n: Node) -> Id {
        crate::simplify::rewrite(self, n)
    }

    pub fn num(&mut self, v: f64) -> Id {
        self.intern(Node::Num((v + 0.0).to_bits()))
    }

    pub fn as_num(&self, id: Id) -> Option<f64> {
        match self.get(id) {
            Node::Num(b) => Some(f64::from_bits(*b)),
            _ => None,
        }
    }

    pub fn is_zero(&self, id: Id) -> bool {
        self.as_num(id) == Some(0.0)
    }

    pub fn neg(&mut self, a: Id) -> Id {
        self.add(Node::Neg(a))
    }
    pub fn sum(&mut self, a: Id, b: Id) -> Id {
        self.add(Node::Add(a, b))
    }
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        let nb = self.neg(b);
        self.sum(a, nb)
    }
    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        self.add(Node::Mul(a, b))
    }
    pub fn div(&mut self, a: Id, b: Id) -> Id {
        self.add(Node::Div(a, b))
    }
    pub fn pow(&mut self, a: Id, b: Id) -> Id {
        self.add(Node::Pow(a, b))
    }
    pub fn f1(&mut self, f: Func, a: Id) -> Id {
        self.add(Node::F1(f, a))
    }

    /// Whether the node depends on slots or time (else it is fixed by parameters).
    pub fn is_dynamic(&self, id: Id) -> bool {
        match self.get(id) {
            Node::Num(_) | Node::Param(_) | Node::Fluid(_) => false,
            Node::Time | Node::Y(_) | Node::Yp(_) | Node::Discrete(_) => true,
            n => children(n).into_iter().any(|c| self.is_dynamic(c)),
        }
    }
}

/// Children of a node (condition operands included).
pub(crate) fn children(n: &Node) -> Vec<Id> {
    match n {
        Node::Num(_)
        | Node::Param(_)
        | Node::Fluid(_)
        | Node::Time
        | Node::Y(_)
        | Node::Yp(_)
        | Node::Discrete(_) => {
            vec![]
        }
        Node::Neg(a) | Node::F1(_, a) | Node::Table1(_, a, _) => vec![*a],
        Node::Add(a, b)
        | Node::Mul(a, b)
        | Node::Div(a, b)
        | Node::Pow(a, b)
        | Node::Atan2(a, b) => vec![*a, *b],
        Node::Table2(_, a, b, _, _) => vec![*a, *b],
        Node::Le(a, b, x, y) => vec![*a, *b, *x, *y],
        Node::Select(c, a, b) => {
            let mut v = cond_operands(c);
            v.extend([*a, *b]);
            v
        }
    }
}

/// The node with its operands replaced by `f` of them (a selection's
/// branches, not its condition; a leaf as it is).
pub(crate) fn with_operands(n: &Node, mut f: impl FnMut(Id) -> Id) -> Node {
    match n.clone() {
        Node::Neg(x) => Node::Neg(f(x)),
        Node::Add(x, y) => Node::Add(f(x), f(y)),
        Node::Mul(x, y) => Node::Mul(f(x), f(y)),
        Node::Div(x, y) => Node::Div(f(x), f(y)),
        Node::Pow(x, y) => Node::Pow(f(x), f(y)),
        Node::F1(g, x) => Node::F1(g, f(x)),
        Node::Atan2(y, x) => Node::Atan2(f(y), f(x)),
        Node::Le(p, q, x, y) => Node::Le(f(p), f(q), f(x), f(y)),
        Node::Select(c, x, y) => Node::Select(c, f(x), f(y)),
        Node::Table1(t, x, d) => Node::Table1(t, f(x), d),
        Node::Table2(t, x, y, dx, dy) => Node::Table2(t, f(x), f(y), dx, dy),
        leaf => leaf,
    }
}

pub(crate) fn cond_operands(c: &Cond) -> Vec<Id> {
    match c {
        Cond::Static(_, a, b) => vec![*a, *b],
        Cond::Mode(_) | Cond::Enum(..) => vec![],
        Cond::Not(x) => cond_operands(x),
        Cond::And(a, b) | Cond::Or(a, b) => {
            let mut v = cond_operands(a);
            v.extend(cond_operands(b));
            v
        }
    }
}

/// Values of the leaves for [`eval`].
#[cfg(test)]
pub(crate) struct Env<'a> {
    pub params: &'a [f64],
    pub fluid: [f64; 4],
    pub t: f64,
    pub y: &'a [f64],
    pub yp: &'a [f64],
    pub modes: &'a [bool],
    pub enums: &'a [u32],
}

/// Evaluates a table-free node numerically (tests).
#[cfg(test)]
pub(crate) fn eval(a: &Arena, id: Id, env: &Env) -> f64 {
    let e = |i: Id| eval(a, i, env);
    match a.get(id) {
        Node::Num(b) => f64::from_bits(*b),
        Node::Param(i) => env.params[*i as usize],
        Node::Fluid(i) => env.fluid[*i as usize],
        Node::Time => env.t,
        Node::Y(i) => env.y[*i as usize],
        Node::Yp(i) => env.yp[*i as usize],
        Node::Neg(x) => -e(*x),
        Node::Add(x, y) => e(*x) + e(*y),
        Node::Mul(x, y) => e(*x) * e(*y),
        Node::Div(x, y) => e(*x) / e(*y),
        Node::Pow(x, y) => e(*x).powf(e(*y)),
        Node::F1(f, x) => f.apply(e(*x)),
        Node::Atan2(y, x) => e(*y).atan2(e(*x)),
        Node::Le(p, q, x, y) => {
            if e(*p) <= e(*q) {
                e(*x)
            } else {
                e(*y)
            }
        }
        Node::Select(c, x, y) => {
            if eval_cond(a, c, env) {
                e(*x)
            } else {
                e(*y)
            }
        }
        Node::Table1(..) | Node::Table2(..) | Node::Discrete(_) => f64::NAN,
    }
}

#[cfg(test)]
pub(crate) fn eval_cond(a: &Arena, c: &Cond, env: &Env) -> bool {
    match c {
        Cond::Mode(i) => env.modes[*i as usize],
        Cond::Static(r, x, y) => r.holds(eval(a, *x, env), eval(a, *y, env)),
        Cond::Enum(p, o) => env.enums[*p as usize] == *o,
        Cond::Not(x) => !eval_cond(a, x, env),
        Cond::And(x, y) => eval_cond(a, x, env) && eval_cond(a, y, env),
        Cond::Or(x, y) => eval_cond(a, x, env) || eval_cond(a, y, env),
    }
}

/// Prints a node as infix mathematics.
#[cfg(test)]
pub(crate) fn print(a: &Arena, id: Id, names: &Names) -> String {
    print_named(a, id, names, &HashMap::new())
}

/// Prints a node as infix mathematics, its operands that `named` names by
/// their names (the node itself in full).
pub(crate) fn print_named(a: &Arena, id: Id, names: &Names, named: &HashMap<Id, String>) -> String {
    let mut s = String::new();
    Writer { a, names, named }.node(id, 0, true, &mut s);
    s
}

fn prec(n: &Node) -> u8 {
    match n {
        Node::Add(..) => 1,
        Node::Neg(_) => 2,
        Node::Mul(..) | Node::Div(..) => 3,
        Node::Pow(..) => 4,
        Node::Num(b) if f64::from_bits(*b) < 0.0 => 2,
        _ => 5,
    }
}

/// A number as a reviewer writes it: `2`, `0.5`, `1.8`, `1e-6`, `1.5e9`,
/// `pi`.
fn fmt_num(v: f64) -> String {
    if v == std::f64::consts::PI {
        "pi".into()
    } else if v == v.trunc() && v.abs() < 1e6 {
        format!("{v:.0}")
    } else if (1e-3..1e6).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

struct Writer<'a> {
    a: &'a Arena,
    names: &'a Names,
    named: &'a HashMap<Id, String>,
}

impl Writer<'_> {
    fn node(&self, id: Id, outer: u8, top: bool, s: &mut String) {
        if !top && let Some(name) = self.named.get(&id) {
            s.push_str(name);
            return;
        }
        let (a, names) = (self.a, self.names);
        let n = a.get(id);
        let p = prec(n);
        let paren = p < outer;
        if paren {
            s.push('(');
        }
        let w = |i: Id, o: u8, s: &mut String| self.node(i, o, false, s);
        match n {
            Node::Num(b) => s.push_str(&fmt_num(f64::from_bits(*b))),
            Node::Param(i) => s.push_str(&names.params[*i as usize]),
            Node::Fluid(i) => s.push_str(FLUID_NAMES[*i as usize]),
            Node::Time => s.push_str("time"),
            Node::Discrete(i) => s.push_str(&names.discrete[*i as usize]),
            Node::Y(i) => s.push_str(&names.slots[*i as usize]),
            Node::Yp(i) => {
                let _ = write!(s, "der({})", names.slots[*i as usize]);
            }
            Node::Neg(x) => {
                s.push('-');
                w(*x, 3, s);
            }
            // a + -b reads as a - b, and -a + b as b - a
            Node::Add(x, y) => match (self.negated(*x), self.negated(*y)) {
                (_, Some(z)) => {
                    w(*x, 1, s);
                    s.push_str(" - ");
                    w(z, 2, s);
                }
                (Some(z), None) => {
                    w(*y, 1, s);
                    s.push_str(" - ");
                    w(z, 2, s);
                }
                (None, None) => {
                    w(*x, 1, s);
                    s.push_str(" + ");
                    w(*y, 2, s);
                }
            },
            Node::Mul(x, y) => {
                w(*x, 3, s);
                s.push('*');
                w(*y, 4, s);
            }
            Node::Div(x, y) => {
                w(*x, 3, s);
                s.push('/');
                w(*y, 4, s);
            }
            Node::Pow(x, y) if a.as_num(*y) == Some(0.5) => {
                s.push_str("sqrt(");
                w(*x, 0, s);
                s.push(')');
            }
            Node::Pow(x, y) => {
                w(*x, 5, s);
                s.push('^');
                w(*y, 5, s);
            }
            Node::F1(f, x) => {
                s.push_str(f.name());
                s.push('(');
                w(*x, 0, s);
                s.push(')');
            }
            Node::Atan2(y, x) => {
                s.push_str("atan2(");
                w(*y, 0, s);
                s.push_str(", ");
                w(*x, 0, s);
                s.push(')');
            }
            Node::Le(p, q, x, y) => self.choice(
                |s| {
                    w(*p, 0, s);
                    s.push_str(" <= ");
                    w(*q, 0, s);
                },
                *x,
                *y,
                s,
            ),
            Node::Select(c, x, y) => self.choice(|s| self.cond(c, s), *x, *y, s),
            Node::Table1(t, x, d) => {
                let _ = write!(
                    s,
                    "{}{}(",
                    names.tables[*t as usize],
                    "'".repeat(*d as usize)
                );
                w(*x, 0, s);
                s.push(')');
            }
            Node::Table2(t, x, y, dx, dy) => {
                let _ = write!(s, "{}", names.tables[*t as usize]);
                if *dx + *dy > 0 {
                    let _ = write!(s, "_x{dx}y{dy}");
                }
                s.push('(');
                w(*x, 0, s);
                s.push_str(", ");
                w(*y, 0, s);
                s.push(')');
            }
        }
        if paren {
            s.push(')');
        }
    }

    /// `(if <cond> then x else y)`.
    fn choice(&self, cond: impl FnOnce(&mut String), x: Id, y: Id, s: &mut String) {
        s.push_str("(if ");
        cond(s);
        s.push_str(" then ");
        self.node(x, 0, false, s);
        s.push_str(" else ");
        self.node(y, 0, false, s);
        s.push(')');
    }

    /// The operand of a negation printed in full (not by a name).
    fn negated(&self, id: Id) -> Option<Id> {
        match self.a.get(id) {
            Node::Neg(z) if !self.named.contains_key(&id) => Some(*z),
            _ => None,
        }
    }

    fn cond(&self, c: &Cond, s: &mut String) {
        match c {
            Cond::Mode(i) => {
                let _ = write!(s, "mode{i}");
            }
            Cond::Static(r, x, y) => {
                self.node(*x, 0, false, s);
                let _ = write!(s, " {} ", r.symbol());
                self.node(*y, 0, false, s);
            }
            Cond::Enum(p, o) => {
                let (name, opts) = &self.names.enums[*p as usize];
                let _ = write!(s, "{name} == \"{}\"", opts[*o as usize]);
            }
            Cond::Not(x) => {
                s.push_str("!(");
                self.cond(x, s);
                s.push(')');
            }
            Cond::And(x, y) | Cond::Or(x, y) => {
                s.push('(');
                self.cond(x, s);
                s.push_str(if matches!(c, Cond::And(..)) {
                    " && "
                } else {
                    " || "
                });
                self.cond(y, s);
                s.push(')');
            }
        }
    }
}
