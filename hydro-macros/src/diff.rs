//! Symbolic differentiation of the IR.
//!
//! Rules (x a node, dx its derivative with respect to the variable):
//! ```text
//! d(-a) = -da            d(a+b) = da + db          d(a*b) = da*b + a*db
//! d(a/b) = (da - (a/b)*db)/b
//! d(a^b) = b*a^(b-1)*da              when b does not depend on the variable
//!        = a^b*(db*log(a) + b*da/a)  otherwise
//! d sqrt(a) = da/(2*sqrt(a))    (infinite at a = 0)
//! d exp(a) = exp(a)*da     d log(a) = da/a     d log10(a) = da/(a*log(10))
//! d sin = cos*da   d cos = -sin*da   d tan(a) = (1 + tan(a)^2)*da
//! d asin(a) = da/sqrt(1 - a^2)   d acos(a) = -da/sqrt(1 - a^2)   d atan(a) = da/(1 + a^2)
//! d sinh = cosh*da   d cosh = sinh*da   d tanh(a) = (1 - tanh(a)^2)*da
//! d atan2(a, b) = (b*da - a*db)/(a^2 + b^2)
//! d abs(a) = sign(a)*da    (0 at a = 0: the one-sided derivatives' mean)
//! d sign(a) = 0            (the jump at 0 is not differentiated)
//! d min/max: the derivative of the branch selected at the point (at a tie, the first)
//! d (if c then a else b) = if c then da else db   (c is a mode: held between events)
//! d table(a) = table'(a)*da   (one-sided at breakpoints: the segment in force)
//! ```
//! Results are memoised per (node, variable), so shared subexpressions are
//! differentiated once. The variables are the slots, their derivatives and
//! explicit time (discrete values and modes are constants between events).
//!
//! Time derivatives for index reduction: an equation F(t, y) = 0 in which no
//! slot derivative appears has the total derivative
//! `dF/dt = Σ_j ∂F/∂y_j · der(y_j) + ∂F/∂t`, built from these rules with the
//! slots' derivatives as the velocities; its Jacobian is taken by the same
//! rules (its y-part holds the second derivatives of F).

use std::collections::HashMap;

use crate::ir::{Arena, Func, Id, Node};

/// A variable of differentiation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Var {
    Y(u32),
    Yp(u32),
    /// Explicit time (`time`): the partial ∂/∂t.
    T,
}

/// Differentiates nodes of one arena, memoising.
#[derive(Default)]
pub(crate) struct Differ {
    memo: HashMap<(Id, Var), Id>,
}

impl Differ {
    pub fn d(&mut self, a: &mut Arena, id: Id, v: Var) -> Id {
        if let Some(r) = self.memo.get(&(id, v)) {
            return *r;
        }
        let r = self.rule(a, id, v);
        self.memo.insert((id, v), r);
        r
    }

    /// The derivative of `id` with respect to `v`, if it was taken.
    pub fn taken(&self, id: Id, v: Var) -> Option<Id> {
        self.memo.get(&(id, v)).copied()
    }

    /// The total time derivative Σ_j ∂f/∂y_j·der(y_j) + ∂f/∂t of an `f` over
    /// `n_slots` slots in which no slot derivative appears.
    pub fn time_derivative(&mut self, a: &mut Arena, f: Id, n_slots: usize) -> Id {
        let mut total = self.d(a, f, Var::T);
        for j in 0..n_slots as u32 {
            let dj = self.d(a, f, Var::Y(j));
            if !a.is_zero(dj) {
                let velocity = a.intern(Node::Yp(j));
                let term = a.mul(dj, velocity);
                total = a.sum(total, term);
            }
        }
        total
    }

    fn rule(&mut self, a: &mut Arena, id: Id, v: Var) -> Id {
        let node = a.get(id).clone();
        match node {
            Node::Num(_) | Node::Param(_) | Node::Fluid(_) | Node::Discrete(_) => a.num(0.0),
            Node::Time => a.num(if v == Var::T { 1.0 } else { 0.0 }),
            Node::Y(i) => a.num(if v == Var::Y(i) { 1.0 } else { 0.0 }),
            Node::Yp(i) => a.num(if v == Var::Yp(i) { 1.0 } else { 0.0 }),
            Node::Neg(x) => {
                let dx = self.d(a, x, v);
                a.neg(dx)
            }
            Node::Add(x, y) => {
                let (dx, dy) = (self.d(a, x, v), self.d(a, y, v));
                a.sum(dx, dy)
            }
            Node::Mul(x, y) => {
                let (dx, dy) = (self.d(a, x, v), self.d(a, y, v));
                let l = a.mul(dx, y);
                let r = a.mul(x, dy);
                a.sum(l, r)
            }
            Node::Div(x, y) => {
                let (dx, dy) = (self.d(a, x, v), self.d(a, y, v));
                let q = a.mul(id, dy);
                let num = a.sub(dx, q);
                a.div(num, y)
            }
            Node::Pow(x, y) => {
                let (dx, dy) = (self.d(a, x, v), self.d(a, y, v));
                if a.is_zero(dy) {
                    let one = a.num(1.0);
                    let e = a.sub(y, one);
                    let p = a.pow(x, e);
                    let c = a.mul(y, p);
                    a.mul(c, dx)
                } else {
                    let lx = a.f1(Func::Log, x);
                    let t1 = a.mul(dy, lx);
                    let q = a.div(dx, x);
                    let t2 = a.mul(y, q);
                    let s = a.sum(t1, t2);
                    a.mul(id, s)
                }
            }
            Node::F1(f, x) => {
                let dx = self.d(a, x, v);
                if a.is_zero(dx) {
                    return dx;
                }
                let outer = self.outer(a, f, x, id);
                a.mul(outer, dx)
            }
            Node::Atan2(y, x) => {
                let (dy, dx) = (self.d(a, y, v), self.d(a, x, v));
                let l = a.mul(x, dy);
                let r = a.mul(y, dx);
                let num = a.sub(l, r);
                let two = a.num(2.0);
                let x2 = a.pow(x, two);
                let y2 = a.pow(y, two);
                let den = a.sum(x2, y2);
                a.div(num, den)
            }
            Node::Le(p, q, x, y) => {
                let (dx, dy) = (self.d(a, x, v), self.d(a, y, v));
                a.add(Node::Le(p, q, dx, dy))
            }
            Node::Select(c, x, y) => {
                let (dx, dy) = (self.d(a, x, v), self.d(a, y, v));
                a.add(Node::Select(c, dx, dy))
            }
            Node::Table1(t, x, k) => {
                let dx = self.d(a, x, v);
                let dt = a.add(Node::Table1(t, x, k + 1));
                a.mul(dt, dx)
            }
            Node::Table2(t, x, y, kx, ky) => {
                let (dx, dy) = (self.d(a, x, v), self.d(a, y, v));
                let tx = a.add(Node::Table2(t, x, y, kx + 1, ky));
                let ty = a.add(Node::Table2(t, x, y, kx, ky + 1));
                let l = a.mul(tx, dx);
                let r = a.mul(ty, dy);
                a.sum(l, r)
            }
        }
    }

    /// f'(x), given the node `fx` = f(x).
    fn outer(&mut self, a: &mut Arena, f: Func, x: Id, fx: Id) -> Id {
        let one = a.num(1.0);
        let two = a.num(2.0);
        match f {
            Func::Sqrt => {
                let d = a.mul(two, fx);
                a.div(one, d)
            }
            Func::Exp => fx,
            Func::Log => a.div(one, x),
            Func::Log10 => {
                let l = a.num(std::f64::consts::LN_10);
                let d = a.mul(l, x);
                a.div(one, d)
            }
            Func::Sin => a.f1(Func::Cos, x),
            Func::Cos => {
                let s = a.f1(Func::Sin, x);
                a.neg(s)
            }
            Func::Tan => {
                let t2 = a.pow(fx, two);
                a.sum(one, t2)
            }
            Func::Asin | Func::Acos => {
                let x2 = a.pow(x, two);
                let s = a.sub(one, x2);
                let r = a.f1(Func::Sqrt, s);
                let d = a.div(one, r);
                if f == Func::Asin { d } else { a.neg(d) }
            }
            Func::Atan => {
                let x2 = a.pow(x, two);
                let s = a.sum(one, x2);
                a.div(one, s)
            }
            Func::Sinh => a.f1(Func::Cosh, x),
            Func::Cosh => a.f1(Func::Sinh, x),
            Func::Tanh => {
                let t2 = a.pow(fx, two);
                a.sub(one, t2)
            }
            Func::Abs => a.f1(Func::Sign, x),
            Func::Sign => a.num(0.0),
        }
    }
}
