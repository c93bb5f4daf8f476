//! Algebraic identities: x+0, x*1, x*0, x/1, 0/x, --x, x^1, x^0, (-1)*x,
//! and selects whose branches agree.

use super::Rewrite;
use crate::ir::{Arena, Node};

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
        Node::Pow(a, b) if num(arena, b) == Some(1.0) => Rewrite::Done(a),
        Node::Pow(_, b) if arena.is_zero(b) => Rewrite::Done(arena.num(1.0)),
        Node::Select(_, a, b) | Node::Le(_, _, a, b) if a == b => Rewrite::Done(a),
        n => Rewrite::Next(n),
    }
}
