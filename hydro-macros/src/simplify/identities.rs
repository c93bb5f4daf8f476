//! Algebraic identities: x+0, x*1, x*0, x/1, 0/x, --x, x^1, x^0, (-1)*x,
//! and selects whose branches agree; signs of factors move out of products
//! and quotients, (-a)*b = -(a*b), a/(-b) = -(a/b), (-2)*x = -(2*x), so
//! that -(-a*b)/c reads a*b/c. All are exact in floating point (rounding
//! is symmetric in sign), so the values computed do not change.

use super::Rewrite;
use crate::ir::{Arena, Id, Node};

pub(crate) fn identities(arena: &mut Arena, n: Node) -> Rewrite {
    let num = |a: &Arena, i| a.as_num(i);
    match n {
        Node::Add(a, b) if arena.is_zero(a) => Rewrite::Done(b),
        Node::Add(a, b) if arena.is_zero(b) => Rewrite::Done(a),
        Node::Mul(a, b) if arena.is_zero(a) || arena.is_zero(b) => Rewrite::Done(arena.num(0.0)),
        Node::Mul(a, b) if num(arena, a) == Some(1.0) => Rewrite::Done(b),
        Node::Mul(a, b) if num(arena, b) == Some(1.0) => Rewrite::Done(a),
        Node::Mul(a, b) if num(arena, a) == Some(-1.0) => Rewrite::Done(arena.neg(b)),
        Node::Mul(a, b) if num(arena, b) == Some(-1.0) => Rewrite::Done(arena.neg(a)),
        Node::Div(a, b) if num(arena, b) == Some(1.0) => Rewrite::Done(a),
        Node::Div(a, _) if arena.is_zero(a) => Rewrite::Done(a),
        Node::Neg(a) => match arena.get(a) {
            Node::Neg(x) => Rewrite::Done(*x),
            _ => Rewrite::Next(n),
        },
        Node::Mul(x, y) | Node::Div(x, y) if is_negated(arena, x) || is_negated(arena, y) => {
            let (nx, ny) = (negated(arena, x), negated(arena, y));
            let (a, b) = (nx.unwrap_or(x), ny.unwrap_or(y));
            let m = if matches!(n, Node::Mul(..)) {
                arena.mul(a, b)
            } else {
                arena.div(a, b)
            };
            // both negated: the signs cancel
            Rewrite::Done(if nx.is_some() && ny.is_some() {
                m
            } else {
                arena.neg(m)
            })
        }
        Node::Pow(a, b) if num(arena, b) == Some(1.0) => Rewrite::Done(a),
        Node::Pow(_, b) if arena.is_zero(b) => Rewrite::Done(arena.num(1.0)),
        Node::Select(_, a, b) | Node::Le(_, _, a, b) if a == b => Rewrite::Done(a),
        n => Rewrite::Next(n),
    }
}

/// Whether `id` is a negation or a negative number.
fn is_negated(arena: &Arena, id: Id) -> bool {
    matches!(arena.get(id), Node::Neg(_)) || arena.as_num(id).is_some_and(|v| v < 0.0)
}

/// The operand of a negation, or the magnitude of a negative number.
fn negated(arena: &mut Arena, id: Id) -> Option<Id> {
    match arena.get(id) {
        Node::Neg(x) => Some(*x),
        _ => match arena.as_num(id) {
            Some(v) if v < 0.0 => Some(arena.num(-v)),
            _ => None,
        },
    }
}
